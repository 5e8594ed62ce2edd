% -*- texinfo -*-
% @deftypefn  {} {@var{r} =} gfst_rt_run (@var{loop}, @var{V}, @var{fs}, @var{T})
% @deftypefnx {} {@var{r} =} gfst_rt_run (@dots{}, @var{name}, @var{value}, @dots{})
% Run GFST loop @var{loop} (@code{gfst_loop}) at speed @var{V} (m/s) with its force
% path sampled at @var{fs} (Hz) for @var{T} seconds in the real-time runner
% @code{gfst-rt-run} (a C program; @code{make} builds it into build/, @code{make
% install} into PREFIX/bin), and read its log.
%
% The force path is the one @code{gfst_loop_diagram} samples (condensed force at
% @var{V}, controller, one-sample compute delay, the loop's sensors, estimators and
% delay compensation), taking the measured signals only (z, zdot and zddot for ideal
% sensors, z for displacement, zddot for acceleration sensors, in that order per
% quantity).  The runner steps it at absolute deadlines (@code{clock_nanosleep}) under
% @code{SCHED_FIFO} with its memory locked when permitted, against the plant of its
% in-box backend: the SSCS and structure of @var{loop} (the diagram's plant,
% linearised) over one sample with the voltages held, exactly.  The backend
% interface (two callbacks, read the sensors and write the shaker voltages) is
% include/gfst/rt_backend.h.  The loop's sensor noise (@code{loop.sensor_noise}) is
% added by the backend to every measured signal at each sample (white, Gaussian, seed
% @code{loop.seed} + 1: the statistics of @code{gfst_loop}'s, another sequence); the
% noise on the condensed force (@code{loop.noise}) is not simulated.  The run starts from
% rest but for a displacement of @code{'z0'} at every measurement point.
%
% Options: @code{'realtime'} [true] (false: the steps as fast as possible, timing
% ignored, the same signals), @code{'z0'} [1e-3 m], @code{'decimate'} [1] (log every
% n-th sample), @code{'log'} (the log file [a temporary one, deleted]),
% @code{'runner'} (the program [build/gfst-rt-run of this tree, the package's own,
% else gfst-rt-run on the PATH]), @code{'plot'} [nargout == 0] (a figure of the latency histogram),
% @code{'design'}: @code{'c'} [the default: the runner designs the force path itself
% from the RFA, the controller and the sensor options, by @code{gfst_rt_create}] or
% @code{'octave'} (it runs the matrices of @code{gfst_loop}'s design); the two are the
% same system to rounding (tested to 1e-12).
%
% @var{r} has @code{fs}, @code{steps}, @code{realtime}, @code{sched_fifo} and
% @code{mlockall} (@code{'ok'}, @code{'off'} or why it failed), @code{latency} and
% @code{jitter} (structs of @code{median}, @code{p99}, @code{p999}, @code{max}, in
% us: the step latency from wake-up to the end of the step; the wake-up's lateness
% past the deadline), @code{misses} (steps ending after the next deadline),
% @code{hist} (@code{counts} and bin @code{edges}, us, of the latency), the logged
% @code{k}, @code{t}, @code{y} (measured signals), @code{u_c} (voltages written at
% t), @code{step_latency} and @code{step_jitter} (us), and the matrices run,
% @code{F} (force path) and @code{P} (plant: @code{A, B, C, D, x0}), and
% @code{text} (the runner's summary line).
% @seealso{gfst_loop, gfst_rt_discretise, gfst_loop_delay}
% @end deftypefn

function r = gfst_rt_run (loop, V, fs, T, varargin)
  fn = 'gfst_rt_run';
  if nargin < 4 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_rt_run');
  end
  loop = gfst_validate_loop (fn, 'loop', loop);
  gfst_check (fn, 'V', V, 'real', 'scalar', 'finite', 'positive');
  gfst_check (fn, 'fs', fs, 'real', 'scalar', 'finite', 'positive');
  gfst_check (fn, 'T', T, 'real', 'scalar', 'finite', 'positive');
  here = fileparts (mfilename ('fullpath'));
  o = gfst_opts (fn, struct ('realtime', true, 'z0', 1e-3, 'decimate', 1, 'log', '', 'runner', '', ...
                             'plot', nargout == 0, 'design', 'c'), varargin);
  if ~(ischar (o.design) && any (strcmp (o.design, {'c', 'octave'})))
    error ('gfst:badValue', '%s: design must be ''c'' or ''octave''', fn);
  end
  gfst_check (fn, 'z0', o.z0, 'real', 'scalar', 'finite');
  gfst_check (fn, 'decimate', o.decimate, 'real', 'scalar', 'integer', 'positive');
  if ~(isscalar (o.realtime) && (islogical (o.realtime) || isnumeric (o.realtime)) && any (o.realtime == [0 1]))
    error ('gfst:badValue', '%s: realtime must be true or false', fn);
  end
  if fs > 1e6 || T * fs > 1e8
    error ('gfst:outOfRange', '%s: fs (%g Hz) must be at most 1 MHz and T fs at most 1e8 samples', fn, fs);
  end
  if strcmp (loop.mode, 'ctrl') && loop.ctrl.Ts > 0
    error ('gfst:unsupported', '%s: a discrete controller (ctrl.Ts) is not run; give a continuous one', fn);
  end
  if loop.delay > 0
    error ('gfst:unsupported', '%s: a transport delay (loop.delay) is not run by the runner', fn);
  end
  steps = round (T * fs);
  if steps < 1
    error ('gfst:badValue', '%s: T (%g s) must hold at least one sample at fs (%g Hz)', fn, T, fs);
  end
  runner = o.runner;
  if isempty (runner)
    runner = fullfile (here, '..', 'build', 'gfst-rt-run');   % this source tree
    if ~exist (runner, 'file')
      runner = fullfile (here, 'private', 'gfst-rt-run');      % the Octave package
    end
    if ~exist (runner, 'file')
      runner = 'gfst-rt-run';                                  % make install
    end
  end
  [F, P] = gfst_rt_run_system (loop, V, fs, o.z0);
  loopfile = [tempname() '.gfstrt'];
  logfile = o.log;
  if isempty (logfile)
    logfile = [tempname() '.log'];
  end
  dsg = [];
  if strcmp (o.design, 'c')
    [dsg, F] = c_design (loop, V, fs);
  end
  noise = [];
  if isfield (loop, 'sensor_noise') && loop.sensor_noise > 0
    noise = [loop.sensor_noise, loop.seed + 1];
  end
  write_loop (loopfile, fs, steps, F, P, dsg, noise);
  args = sprintf ('--log "%s" --decimate %d', logfile, o.decimate);
  if ~o.realtime
    args = [args ' --no-realtime'];
  end
  [st, out] = system (sprintf ('OPENBLAS_NUM_THREADS=1 "%s" %s "%s" 2>&1', runner, args, loopfile));
  delete (loopfile);
  if st ~= 0
    error ('gfst:io', '%s: the runner %s failed (status %d): %s', fn, runner, st, strtrim (out));
  end
  r = read_log (logfile);
  if isempty (o.log)
    delete (logfile);
  end
  if ~all (isfinite (r.y(:))) || ~all (isfinite (r.u_c(:)))
    error ('gfst:notFinite', '%s: the run overflowed (the loop diverged beyond double range)', fn);
  end
  r.F = F;
  r.P = P;
  r.text = strtrim (out);
  if o.plot
    e = r.hist.edges;
    bar (e(1:end-1) + diff (e) / 2, r.hist.counts, 1);
    set (gca, 'yscale', 'log');
    xlabel ('step latency (us)'); ylabel ('steps');
    title (sprintf ('gfst-rt-run at %g Hz: median %.2f us, p99.9 %.2f us, max %.1f us, %d misses', ...
                    r.fs, r.latency.median, r.latency.p999, r.latency.max, r.misses));
  end
end

% the design the runner makes itself (gfst_rt_create) and, by the same C code
% (gfst_rt_mex), the path it runs
function [dsg, F] = c_design (loop, V, fs)
  if ~isfield (loop, 'sensor_feedthrough')   % a loop struct of before the sensors
    loop = gfst_loop_sensor_opts ('gfst_rt_run', loop, []);
  end
  n = numel (loop.sys.m);
  c = struct ('A', zeros (0), 'B', zeros (0, n), 'C', zeros (n, 0), 'D', eye (n));
  if strcmp (loop.mode, 'ctrl')
    c = loop.ctrl;
  end
  r = loop.rfa;
  kinds = {'ideal', 'displacement', 'acceleration'};
  sc = struct ('V', V, 'b', loop.b, 'rho', loop.rho, 'sensors', find (strcmp (loop.sensors, kinds)) - 1, ...
               'sensor_bandwidth', loop.sensor_bandwidth, 'sensor_order', loop.sensor_order, ...
               'sensor_highpass', loop.sensor_highpass, 'compensate', double (loop.compensate ~= 0), ...
               'tau', NaN);
  if ~islogical (loop.compensate)
    sc.tau = loop.compensate;
  end
  mt = {'rfa.A0', r.A0; 'rfa.A1', r.A1; 'rfa.A2', r.A2; 'rfa.D', r.D; 'rfa.E', r.E; ...
        'rfa.R', diag(r.R); 'ctrl.A', full(c.A); 'ctrl.B', full(c.B); 'ctrl.C', full(c.C); ...
        'ctrl.D', full(c.D); 'feedthrough', loop.sensor_feedthrough};
  dsg = struct ('scalars', sc, 'matrices', {mt});
  o = gfst_loop_rt_opts (loop);
  o.measured_inputs = true;
  [F.A, F.B, F.C, F.D] = gfst_rt_mex (r.A0, r.A1, r.A2, r.D, r.E, diag (r.R), V, loop.b, loop.rho, ...
                                      full (c.A), full (c.B), full (c.C), full (c.D), fs, o);
end

function write_loop (file, fs, steps, F, P, dsg, noise)
  f = fopen (file, 'w');
  if f < 0
    error ('gfst:io', 'gfst_rt_run: cannot write %s', file);
  end
  fprintf (f, 'gfst-rt-run 1\nfs %.17g\nsteps %d\n', fs, steps);
  put = @(name, M) fprintf (f, 'matrix %s %d %d\n%s\n', name, rows (M), columns (M), sprintf ('%.17g ', M(:)));
  if isempty (dsg)
    put ('F.A', F.A); put ('F.B', F.B); put ('F.C', F.C); put ('F.D', F.D);
  else   % the runner designs the path (gfst_rt_create)
    for k = fieldnames (dsg.scalars)'
      fprintf (f, 'scalar %s %.17g\n', k{1}, dsg.scalars.(k{1}));
    end
    for k = 1:rows (dsg.matrices)
      put (dsg.matrices{k, 1}, dsg.matrices{k, 2});
    end
  end
  put ('P.A', P.A); put ('P.B', P.B); put ('P.C', P.C); put ('P.D', P.D); put ('P.x0', P.x0);
  if ~isempty (noise)
    fprintf (f, 'scalar sensor_noise %.17g\nscalar seed %d\n', noise(1), noise(2));
  end
  fprintf (f, 'end\n');
  fclose (f);
end

function r = read_log (file)
  f = fopen (file, 'r');
  if f < 0
    error ('gfst:io', 'gfst_rt_run: the runner wrote no log %s', file);
  end
  if ~strcmp (strtrim (fgetl (f)), 'gfst-rt-run log 1')
    fclose (f);
    error ('gfst:parse', 'gfst_rt_run: %s is not a gfst-rt-run log', file);
  end
  r = struct ();
  q = @(v) struct ('median', v(1), 'p99', v(2), 'p999', v(3), 'max', v(4));
  while true
    s = fgetl (f);
    [key, rest] = strtok (s);
    rest = strtrim (rest);
    switch key
      case {'fs', 'steps', 'realtime', 'ny', 'nu', 'misses'}
        r.(key) = str2double (rest);
      case {'sched_fifo', 'mlockall'}
        r.(key) = rest;
      case 'latency_us'
        r.latency = q (sscanf (rest, '%f'));
      case 'jitter_us'
        r.jitter = q (sscanf (rest, '%f'));
      case 'hist_latency_ns'
        v = sscanf (rest, '%f');
        r.hist.counts = sscanf (fgetl (f), '%f')';
        r.hist.edges = (0:v(1)) * v(2) * 1e-3;
      case 'data'
        v = sscanf (rest, '%d');
        D = fread (f, [v(2), v(1)], 'double')';
        break;
    end
  end
  fclose (f);
  r.realtime = logical (r.realtime);
  ny = r.ny;  nu = r.nu;
  r.k = D(:, 1);
  r.t = D(:, 2);
  r.y = D(:, 3:2+ny);
  r.u_c = D(:, 3+ny:2+ny+nu);
  r.step_latency = D(:, 3+ny+nu) * 1e-3;
  r.step_jitter = D(:, 4+ny+nu) * 1e-3;
end

%!shared loop, sys, rfa
%! % the binary flutter of gfst_loop_flutter's tests, displacement sensors, compensated
%! mdl = gfst_modal_from_modes ([20 30], [0.02 0.02], [1 0; 0 1; 0.6 0.4]);
%! sh = gfst_shaker ([0.15 0.24], [6340 8440], [2.1 3.0], [1 1]);
%! sys = gfst_sscs (mdl, sh, [1 2]);
%! rfa = struct ('A0', 1.6 * [0 1; -1 0] - 0.2 * eye (2), 'A1', -0.1 * eye (2), ...
%!               'A2', -0.002 * eye (2), 'D', [0.05; -0.03], 'E', [0.02 0.04], 'R', -0.3);
%! loop = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'fs', 2000, 'dt', 5e-4, ...
%!                   'sensors', 'displacement', 'compensate', true);

%!test
%! % the runner's signals (timing ignored) against the loop discretised exactly by
%! % gfst_loop_eig (its closed-loop matrix over one sample, iterated): displacement
%! % and acceleration sensors, compensated, the path designed in C by the runner or
%! % in Octave
%! V = 95;
%! la = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'fs', 2000, 'dt', 5e-4, ...
%!                 'sensors', 'acceleration', 'compensate', true, 'sensor_highpass', 1);
%! for l = {loop, la}
%!   for dsg = {'c', 'octave'}
%!     r = gfst_rt_run (l{1}, V, 2000, 0.2, 'realtime', false, 'design', dsg{1});
%!     [~, lin] = gfst_loop_eig (l{1}, V);
%!     np = size (r.P.A, 1);
%!     X = [r.P.x0; zeros(size (lin.A, 1) - np, 1)];
%!     d = gfst_loop_diagram (l{1}, V);
%!     f = d.blocks(strcmp ({d.blocks.name}, 'aero')).params;
%!     y = zeros (size (r.y));
%!     for k = 1:rows (r.y)
%!       uc = f.C * X(np+1:end);
%!       y(k, :) = (r.P.C * X(1:np) + r.P.D * uc)';
%!       X = lin.A * X;
%!     end
%!     assert (r.y, y, 1e-9 * max (abs (y(:))));
%!     assert (r.steps, 400);
%!     assert (r.realtime, false);
%!   end
%! end
%! assert (columns (r.y), 2);   % acceleration sensors: zddot at the 2 points

%!test
%! % growth below and above flutter: the least-damped root of gfst_loop_eig
%! re = gfst_loop_flutter (loop, [70 120], 'method', 'eig');
%! for V = re.Vf * [0.95 1.05]
%!   r = gfst_rt_run (loop, V, 2000, 2, 'realtime', false);
%!   lam = gfst_loop_eig (loop, V);
%!   g = max (real (lam(abs (imag (lam)) > 1)));
%!   a = log (abs (r.y(:, 1)) + eps);
%!   n = rows (a);
%!   % slope of the log envelope: the peaks of the second second
%!   i = find (a(2:end-1) > a(1:end-2) & a(2:end-1) >= a(3:end)) + 1;
%!   i = i(i > n / 2);
%!   p = polyfit (r.t(i), a(i), 1);
%!   assert (sign (p(1)), sign (V - re.Vf));
%!   assert (abs (p(1) - g) < 0.02 * abs (g) + 0.02);
%! end

%!test
%! % sensor noise: the backend adds it to every measured signal (the same seed, the
%! % same run; the difference from the noise-free run is the noise through the loop,
%! % its first sample the noise alone, at the level asked)
%! ln = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'fs', 2000, 'dt', 5e-4, ...
%!                 'sensors', 'displacement', 'compensate', true, 'sensor_noise', 1e-6);
%! r0 = gfst_rt_run (loop, 95, 2000, 0.5, 'realtime', false);
%! r1 = gfst_rt_run (ln, 95, 2000, 0.5, 'realtime', false);
%! r2 = gfst_rt_run (ln, 95, 2000, 0.5, 'realtime', false);
%! assert (r1.y, r2.y);
%! e0 = r1.y(1, :) - r0.y(1, :);
%! assert (all (abs (e0) > 0) && all (abs (e0) < 5e-6));
%! d = r1.y - r0.y;
%! assert (std (d(:)) > 3e-7);

%!error <V must be positive> gfst_rt_run (loop, 0, 2000, 1)
%!error <design must be> gfst_rt_run (loop, 90, 2000, 1, 'design', 'matlab')
%!error <T \(0.0001 s\) must hold> gfst_rt_run (loop, 90, 2000, 1e-4)
%!error <loop.delay> gfst_rt_run (gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'delay', 1e-3), 90, 1000, 1)
