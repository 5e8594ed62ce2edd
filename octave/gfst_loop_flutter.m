% -*- texinfo -*-
% @deftypefn {} {@var{res} =} gfst_loop_flutter (@var{loop}, [@var{Vlo} @var{Vhi}])
% @deftypefnx {} {@var{res} =} gfst_loop_flutter (@var{loop}, [@var{Vlo} @var{Vhi}], 'method', @var{m}, @dots{})
% Flutter speed and frequency of the GFST loop @var{loop} (@code{gfst_loop})
% in the speed bracket [@var{Vlo} @var{Vhi}].
%
% Method @code{'time'} (default), as on the rig: the loop is simulated
% (@code{gfst_simulate}, RK4 at @code{loop.dt} over @code{loop.tf}, algebraic
% loop solved) at trial speeds.  White noise of @code{loop.noise} excites the
% forces for the first @code{'burst'} seconds [0.2]; the free response of z at
% measurement point 1 that follows gives the growth rate and frequency of the
% least-damped oscillation: the FFT peak of the record's second half (Hann
% window, zero-padded, parabola through the log amplitudes) is the frequency;
% the slope of log |a(t)|, with a(t) the analytic signal band-limited to
% 0.6-1.4 times that frequency, is the growth rate (1/s; it equals the real
% part of the loop's least-damped root, which the tests check against
% @code{gfst_loop_eig}).  Method @code{'eig'}: the growth rate is the largest
% real part of the oscillatory closed-loop eigenvalues (@code{gfst_loop_eig},
% loop delay by a Pade approximation of order @code{'pade'} [4]), the frequency
% its imaginary part / 2 pi.
%
% The matrix of @code{'eig'} is assembled at each trial speed from parts
% linearised once (the loop opened at the condensed force; the RFA's state space
% is affine in V/b, q_inf and b/V), equal to the diagram's linearisation
% (@code{gfst_loop_eig} with two outputs) to rounding.
%
% The flutter speed is the zero of the growth rate: the bracket must change
% sign (otherwise a @code{gfst:noSignChange} warning, @code{Vf = ff = NaN}, and
% the trials are returned); then regula falsi (Illinois) steps, with
% bisection when they stall, until the bracket is narrower than @code{'tol'}
% [0.1 m/s for @code{'time'}, 1e-9 Vhi for @code{'eig'}]; Vf interpolates the
% growth rate linearly in the last bracket and ff the frequency.
% Options: @code{'burst'}, @code{'pade'}, @code{'tol'}, @code{'maxiter'} [60],
% @code{'progress'} (a progress line of the trials; default: the session's
% @code{gfst_options ('progress')}).
%
% Divergence (a real root crossing zero, as @code{fl.divergence} of
% @code{gfst_flutter_pk}) is reported beside flutter in @code{res.divergence}:
% @code{V}, the speed where the largest real root changes sign from negative at
% Vlo to positive at Vhi (refined as the flutter speed; NaN when it does not), and
% @code{root}, that root at Vhi (1/s; NaN when it is negative there).  For
% @code{'eig'} a root is real when |imag| <= 1e-6 |lambda|.  For @code{'time'} the
% real root is the growth rate of a record that keeps one sign over the second
% half of its free response (the slope of log |z|; NaN for an oscillating
% record); a record that overflows (the simulation stops at a NaN or Inf) is run
% again to 0.45 of that time and measured there.  Such a record has no flutter
% growth rate (@code{growth} and @code{freq} NaN), so with a divergence at Vhi
% @code{'time'} searches flutter only below the divergence speed (above it the
% divergence dominates the records) and sees a divergence only where the
% real root outgrows any flutter, while @code{'eig'} searches both over the whole
% bracket.  With a divergence and no flutter the @code{gfst:noSignChange}
% warning names the divergence speed.
%
% A sampled loop (@code{loop.fs} > 0) takes both methods (@code{'eig'} on the
% loop discretised exactly, @code{gfst_loop_eig}); a discrete controller
% (@code{ctrl.Ts}) the @code{'time'} method only.
%
% @var{res} has @code{Vf}, @code{ff}, @code{method}, @code{divergence}, and per
% trial (in the order run: the two ends, the divergence's, then the flutter's)
% @code{V}, @code{growth}, @code{freq}, @code{real_growth} (the largest real
% root, -Inf when there is none; @code{'time'}: NaN for an oscillating record);
% for @code{'time'} also @code{t}, @code{z1} and @code{spectrum} (fields
% @code{f}, @code{amp}: the amplitude spectrum of the free response) at the
% fastest trial below flutter (the paper's Figure 16).
% @seealso{gfst_loop, gfst_loop_eig, gfst_loop_diagram}
% @end deftypefn

function res = gfst_loop_flutter (loop, Vb, varargin)
  fn = 'gfst_loop_flutter';
  if nargin < 2 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_loop_flutter');
  end
  loop = gfst_validate_loop (fn, 'loop', loop);
  gfst_check (fn, 'V', Vb, 'real', 'finite', 'numel', 2, 'positive', 'increasing');
  o = gfst_opts (fn, struct ('method', 'time', 'burst', 0.2, 'pade', 4, 'tol', [], 'maxiter', 60, ...
                             'progress', []), varargin);
  for key = fieldnames (o)'
    key = key{1};
    val = o.(key);
    if isempty (val)
      continue;
    end
    switch key
      case 'method'
        if ~(ischar (val) && any (strcmp (val, {'time', 'eig'})))
          error ('gfst:badValue', '%s: method must be ''time'' or ''eig''', fn);
        end
      case {'burst', 'tol'}
        gfst_check (fn, key, val, 'real', 'scalar', 'finite', 'positive');
      case 'pade'
        o.pade = gfst_check (fn, key, val, 'real', 'scalar', 'integer', 'range', [1 20]);
      case 'maxiter'
        o.maxiter = gfst_check (fn, key, val, 'real', 'scalar', 'integer', 'range', [1 1000]);
      case 'progress'
        if ~isempty (val)
          gfst_check (fn, key, val, 'logical');
        end
    end
  end
  time = strcmp (o.method, 'time');
  if time && o.burst >= 0.5 * loop.tf
    error ('gfst:badValue', '%s: burst (%g s) must be less than half of loop.tf (%g s)', fn, o.burst, loop.tf);
  end
  if time && loop.noise == 0
    error ('gfst:badValue', '%s: loop.noise must be positive for the ''time'' method (it excites the loop)', fn);
  end
  if isempty (o.tol)
    o.tol = 0.1;
    if ~time
      o.tol = 1e-9 * Vb(2);
    end
  end
  d = [];
  P = [];
  if time
    d = gfst_loop_diagram (loop, Vb(1));
    d = gfst_set_param (d, 'window', 'time', o.burst);
  else
    if strcmp (loop.mode, 'ctrl') && loop.ctrl.Ts > 0
      error ('gfst:unsupported', '%s: a discrete controller (ctrl.Ts > 0) has no continuous-time eigenvalues; use fs, or the ''time'' method', fn);
    end
    P = gfst_loop_parts (loop, o.pade);   % A(V) from parts that do not depend on V
  end
  res = struct ('Vf', NaN, 'ff', NaN, 'method', o.method, 'V', [], 'growth', [], 'freq', [], ...
                'real_growth', [], 'divergence', struct ('V', NaN, 'root', NaN), ...
                't', [], 'z1', [], 'spectrum', struct ('f', [], 'amp', []));
  best = -Inf;
  % one progress line (octave/private/gfst_progress.m when it is there)
  if isempty (o.progress)
    o.progress = gfst_options ('progress');
  end
  say = struct ('on', logical (o.progress), 'h', []);
  if say.on
    % the expected trials: both ends of the bracket, then its refinement
    say.h = gfst_progress ('start', fn, 2 + gfst_bracket_steps (Vb(2) - Vb(1), o.tol, o.maxiter), ...
                           true, sprintf ('trials (%s)', o.method));
  end
  ctx = struct ('loop', loop, 'd', d, 'P', P, 'o', o, 'say', say, 'time', time, 'iaero', [], ...
                'rtctrl', eye (numel (loop.sys.m)));
  if time
    ctx.iaero = find (strcmp ({d.blocks.name}, 'aero'));
    if strcmp (loop.mode, 'ctrl')
      ctx.rtctrl = loop.ctrl;
    end
  end
  [res, best] = trial (res, ctx, Vb(1), best);
  [res, best] = trial (res, ctx, Vb(2), best);
  lo = 1;
  hi = 2;
  % divergence: the largest real root crosses zero (Vlo not diverging, Vhi diverging)
  note = '';
  if res.real_growth(2) > 0
    res.divergence.root = res.real_growth(2);
    if ~(res.real_growth(1) > 0)
      [res, best, ja, jb] = refine (res, ctx, best, 1, 2, 'divergence');
      ra = res.real_growth(ja);
      rb = res.real_growth(jb);
      if isfinite (ra) && isfinite (rb) && rb > ra
        w = -ra / (rb - ra);
      else
        w = 0.5;
      end
      res.divergence.V = res.V(ja) + w * (res.V(jb) - res.V(ja));
      note = sprintf ('; divergence at %g m/s', res.divergence.V);
      if time   % the records above divergence show the divergence: flutter below it
        hi = ja;
      end
    else
      note = sprintf ('; the loop diverges at both ends (largest real root %g and %g 1/s)', ...
                      res.real_growth(1), res.real_growth(2));
      if time
        hi = 0;
      end
    end
  end
  if hi == 0 || ~(res.growth(lo) < 0 && res.growth(hi) > 0)
    if ~isempty (say.h)
      gfst_progress ('done', say.h);
    end
    gh = NaN;
    Vtop = Vb(2);
    if hi > 0
      gh = res.growth(hi);
      Vtop = res.V(hi);
    end
    warning ('gfst:noSignChange', ...
             '%s: the growth rate does not change from negative to positive in [%g %g] m/s (%g and %g 1/s): no flutter found%s', ...
             fn, Vb(1), Vtop, res.growth(lo), gh, note);
    return;
  end
  [res, best, ja, jb] = refine (res, ctx, best, lo, hi, 'flutter');
  a = res.V(ja);
  b = res.V(jb);
  gl = res.growth(ja);
  gh = res.growth(jb);
  if b > a
    w = -gl / (gh - gl);
  else
    w = 0;
  end
  res.Vf = a + w * (b - a);
  res.ff = res.freq(ja) + w * (res.freq(jb) - res.freq(ja));
  % a [N/N] Pade approximant of exp(-s tau) keeps its phase to a few per cent only
  % while omega tau stays below about N: beyond, the 'eig' flutter is the Pade's
  if ~time && loop.delay > 0 && 2 * pi * res.ff * loop.delay > o.pade
    warning ('gfst:padeOrder', ...
             '%s: the delay (%g s) is %.3g rad of phase at the flutter frequency %.4g Hz, more than the Pade order %d represents (about %d rad): raise ''pade'' or use the ''time'' method', ...
             fn, loop.delay, 2 * pi * res.ff * loop.delay, res.ff, o.pade, o.pade);
  end
  if ~isempty (say.h)
    gfst_progress ('done', say.h);
  end
end

% Bracket refinement from trials ja (value < 0) and jb (value > 0) until narrower than
% tol: secant through the last two trials; regula falsi when it leaves the bracket,
% bisection when the bracket did not halve in the last two steps or a value is not
% finite.  The value is the flutter growth rate, or for 'divergence' the largest real
% root; a 'time' trial whose record diverges counts as unstable for flutter.
% Returns the trials of the last bracket (ja = jb when a trial hit zero exactly).
function [res, best, ja, jb] = refine (res, ctx, best, ja, jb, what)
  o = ctx.o;
  div = strcmp (what, 'divergence');
  a = res.V(ja);
  b = res.V(jb);
  gl = value (res, ja, div);
  gh = value (res, jb, div);
  p1 = [a gl];   % the last two trials, for the secant
  p2 = [b gh];
  width = b - a;
  for it = 1:o.maxiter
    if b - a <= o.tol
      break;
    end
    V = p2(1) - p2(2) * (p2(1) - p1(1)) / (p2(2) - p1(2));
    m = 1e-3 * (b - a);
    if ~(V > a + m && V < b - m)
      V = a - gl * (b - a) / (gh - gl);
    end
    if mod (it, 2) == 0
      if b - a > 0.5 * width
        V = 0.5 * (a + b);
      end
      width = b - a;
    end
    if ~(isfinite (gl) && isfinite (gh))
      V = 0.5 * (a + b);
    end
    V = min (max (V, a + m), b - m);
    [res, best] = trial (res, ctx, V, best);
    j = numel (res.V);
    g = value (res, j, div);
    if div
      up = g > 0;
    else
      up = g > 0 || (ctx.time && res.real_growth(j) > 0);
    end
    p1 = p2;
    p2 = [V g];
    if g == 0
      ja = j;
      jb = j;
      break;
    elseif ~up
      a = V;
      gl = g;
      ja = j;
    else
      b = V;
      gh = g;
      jb = j;
    end
  end
end

function v = value (res, j, div)
  if div
    v = res.real_growth(j);
  else
    v = res.growth(j);
  end
end

% One trial at V: the flutter growth rate g (oscillatory roots), its frequency f and
% the divergence growth r (the largest real root; 'time': the growth rate of a
% non-oscillating record, NaN when the record oscillates).
function [res, best] = trial (res, ctx, V, best)
  loop = ctx.loop;
  o = ctx.o;
  say = ctx.say;
  if ~ctx.time
    lam = gfst_loop_roots (ctx.P, V, 'gfst_loop_flutter');
    isreal_root = abs (imag (lam)) <= 1e-6 * abs (lam);
    osc = lam(~isreal_root);
    if isempty (osc)
      osc = lam;
    end
    [g, i] = max (real (osc));
    f = abs (imag (osc(i))) / (2 * pi);
    r = max ([-Inf; real(lam(isreal_root))]);
  else
    % the diagram of gfst_loop_diagram at V: only the aero block's parameters depend
    % on V (gfst_simulate validates the diagram it runs)
    d = ctx.d;
    k = ctx.iaero;
    if loop.fs > 0   % the discretised force path (and controller) at V
      sd = gfst_rt_discretise (loop.rfa, V, loop.b, loop.rho, ctx.rtctrl, loop.fs, 'delay', true);
      sd = gfst_loop_sensed (loop, sd, struct ('rfa', loop.rfa, 'V', V, 'b', loop.b, 'rho', loop.rho, ...
                                               'ctrl', ctx.rtctrl));   % as gfst_loop_diagram
      d.blocks(k).params.A = sd.A;
      d.blocks(k).params.B = sd.B;
      d.blocks(k).params.C = sd.C;
      d.blocks(k).params.D = sd.D;
    else
      d.blocks(k).params.V = V;
    end
    [t, z1] = run_loop (d, loop);
    r = gfst_loop_real_growth (t, z1, o.burst);
    if r > 0   % the divergence dominates the record: no oscillation to measure
      g = NaN;
      f = NaN;
    else
      [g, f, spec] = gfst_loop_growth (t, z1, o.burst);
      if g < 0 && V > best
        best = V;
        res.t = t;
        res.z1 = z1;
        res.spectrum = spec;
      end
    end
  end
  res.V(end + 1, 1) = V;
  res.growth(end + 1, 1) = g;
  res.freq(end + 1, 1) = f;
  res.real_growth(end + 1, 1) = r;
  if ~isempty (say.h)
    gfst_progress ('update', say.h, numel (res.V));
  elseif say.on
    fprintf ('gfst_loop_flutter (%s): V = %.4f m/s, growth %+.5g 1/s, %.3f Hz\n', o.method, V, g, f);
  end
end

% The loop's run; a record that overflows (a fast growth: the engine stops where a state
% becomes NaN or Inf) is run again to 0.45 of that time, where |z| is at most about
% sqrt (realmax), so the growth rate can be measured from it.
function [t, z1] = run_loop (d, loop)
  try
    r = gfst_simulate (d, loop.tf, loop.dt, 'algebraic', 'solve');
  catch err
    tk = regexp (err.message, 'became NaN or Inf at t = ([-+0-9.eE]+)', 'tokens', 'once');
    if ~strcmp (err.identifier, 'gfst:notFinite') || isempty (tk)
      rethrow (err);
    end
    n = floor (0.45 * str2double (tk{1}) / loop.dt);
    if n < 8
      rethrow (err);
    end
    r = gfst_simulate (d, n * loop.dt, loop.dt, 'algebraic', 'solve');
  end
  t = r.t;
  z1 = r.z1;
end

%!shared sys, rfa, loop, re
%! % binary flutter: modes at 20 and 30 Hz coupled by a circulatory stiffness,
%! % shakers on the modal DOFs 1 and 2, measured there (so the condensed
%! % force matrix is the modal one), one aerodynamic lag
%! mdl = gfst_modal_from_modes ([20 30], [0.02 0.02], [1 0; 0 1; 0.6 0.4]);
%! sh = gfst_shaker ([0.15 0.24], [6340 8440], [2.1 3.0], [1 1]);
%! sys = gfst_sscs (mdl, sh, [1 2]);
%! rfa = struct ('A0', 1.6 * [0 1; -1 0] - 0.2 * eye (2), 'A1', -0.1 * eye (2), ...
%!               'A2', -0.002 * eye (2), 'D', [0.05; -0.03], 'E', [0.02 0.04], 'R', -0.3);
%! loop = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'noise', 1);
%! re = gfst_loop_flutter (loop, [90 110], 'method', 'eig');

%!test
%! % 'eig' on the ideal loop against the closed-loop matrix assembled by hand:
%! % Mq q'' + Cq q' + Kq q = qinf (D xa + A0 q + (b/V) A1 q' + (b/V)^2 A2 q''),
%! % xa' = (V/b) R xa + E q'
%! b = 0.5;
%! function A = hand (V, sys, rfa, b)
%!   q = 0.5 * 1.225 * V^2;
%!   M = sys.Mq - q * (b / V)^2 * rfa.A2;
%!   C = sys.Cq - q * (b / V) * rfa.A1;
%!   K = sys.Kq - q * rfa.A0;
%!   A = [zeros(2), eye(2), zeros(2, 1); -M \ K, -M \ C, M \ (q * rfa.D); ...
%!        zeros(1, 2), rfa.E, (V / b) * rfa.R];
%! end
%! function g = grow (V, sys, rfa, b)
%!   l = eig (hand (V, sys, rfa, b));
%!   g = max (real (l(abs (imag (l)) > 1)));
%! end
%! Vf = fzero (@(V) grow (V, sys, rfa, b), [90 110], optimset ('TolX', 1e-12));
%! l = eig (hand (Vf, sys, rfa, b));
%! [~, i] = max (real (l) .* (abs (imag (l)) > 1) - 1e9 * (abs (imag (l)) <= 1));
%! assert (re.Vf, Vf, 1e-6 * Vf);
%! assert (re.ff, abs (imag (l(i))) / (2*pi), 1e-6 * re.ff);
%! assert (re.growth(1) < 0 && re.growth(2) > 0);

%!test
%! % 'time' against 'eig' (0.2 % in speed, 0.5 % in frequency), and the
%! % growth rate of every trial against the eigenvalues at its speed
%! rt = gfst_loop_flutter (loop, [96 106], 'method', 'time');
%! assert (abs (rt.Vf / re.Vf - 1) < 0.002);
%! assert (abs (rt.ff / re.ff - 1) < 0.005);
%! for j = 1:numel (rt.V)
%!   l = gfst_loop_eig (loop, rt.V(j));
%!   assert (rt.growth(j), max (real (l(abs (imag (l)) > 1))), 0.02);
%! end
%! assert (all (rt.V(rt.V < re.Vf) <= rt.V(end) + 10));
%! assert (numel (rt.t), numel (rt.z1));
%! [~, k] = max (rt.spectrum.amp);
%! assert (abs (rt.spectrum.f(k) / re.ff - 1) < 0.03);

%!test
%! % the exact model-inverse controller (Eq. 23-25, built here from the SSCS in
%! % state space) gives the ideal loop's flutter: u_c = (K_a K_b)^-1 F_c,
%! % F_c = f_e + Z_c Phi_e q with Mq q'' + Cq q' + Kq q = Phi_e' f_e
%! Pe = sys.Phi_e;
%! m = diag (sys.m); c = diag (sys.c); k = diag (sys.k);
%! A = [zeros(2), eye(2); -sys.Mq \ sys.Kq, -sys.Mq \ sys.Cq];
%! B = [zeros(2); sys.Mq \ Pe'];
%! C = diag (1 ./ sys.gain) * [k * Pe - m * Pe * (sys.Mq \ sys.Kq), c * Pe - m * Pe * (sys.Mq \ sys.Cq)];
%! D = diag (1 ./ sys.gain) * (eye (2) + m * Pe * (sys.Mq \ Pe'));
%! li = gfst_loop (sys, [1 2], rfa, struct ('A', A, 'B', B, 'C', C, 'D', D), 'b', 0.5);
%! ri = gfst_loop_flutter (li, [90 110], 'method', 'eig');
%! assert (ri.Vf, re.Vf, 1e-6 * re.Vf);
%! assert (ri.ff, re.ff, 1e-6 * re.ff);
%! % without control the shakers' moving masses change the flutter point
%! % (here -0.6 % in speed, +4 % in frequency)
%! ro = gfst_loop_flutter (gfst_loop (sys, [1 2], rfa, 'open', 'b', 0.5), [70 110], 'method', 'eig');
%! assert (abs (ro.Vf / re.Vf - 1) > 3e-3);
%! assert (abs (ro.ff / re.ff - 1) > 0.02);

%!test
%! % the force path sampled at 2 kHz (zero-order hold, one-sample compute delay):
%! % 'time' against 'eig' (the loop discretised exactly), and both against the
%! % continuous loop with a delay of 1.5 samples (hold + compute)
%! ls = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'fs', 2000);
%! rs = gfst_loop_flutter (ls, [70 100], 'method', 'time');
%! es = gfst_loop_flutter (ls, [70 100], 'method', 'eig');
%! assert (abs (rs.Vf / es.Vf - 1) < 2e-3);
%! assert (abs (rs.ff / es.ff - 1) < 5e-3);
%! ld = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'delay', 0.75e-3);
%! rd = gfst_loop_flutter (ld, [70 100], 'method', 'eig');
%! assert (abs (es.Vf / rd.Vf - 1) < 1e-3);
%! assert (abs (es.ff / rd.ff - 1) < 1e-3);
%! assert (es.Vf < 0.9 * re.Vf);
%! % with a controller in the sampled force path (discretised in series with it)
%! c = struct ('A', [-200 0; 0 -300], 'B', eye (2), 'C', [50 0; 0 80], 'D', 0.9 * eye (2));
%! lc = gfst_loop (sys, [1 2], rfa, c, 'b', 0.5, 'fs', 2000);
%! rc = gfst_loop_flutter (lc, [60 100], 'method', 'time');
%! ec = gfst_loop_flutter (lc, [60 100], 'method', 'eig');
%! assert (abs (rc.Vf / ec.Vf - 1) < 2e-3);
%! assert (abs (rc.ff / ec.ff - 1) < 5e-3);
%! assert (abs (ec.Vf / es.Vf - 1) > 0.05);
%! % a fast rate tends to the continuous loop
%! lf = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'fs', 1e5, 'dt', 1e-5);
%! ef = gfst_loop_flutter (lf, [90 110], 'method', 'eig');
%! assert (abs (ef.Vf / re.Vf - 1) < 3e-3);
%! assert (abs (ef.Vf / re.Vf - 1) < abs (es.Vf / re.Vf - 1) / 10);

%!test
%! % sensors and compensation in the time method too (the diagram's force path with its
%! % estimators): acceleration sensors, compensated, at 2 kHz: 'time' against 'eig',
%! % both back on the continuous loop (0.03 % here; uncompensated 18 % below it)
%! la = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'fs', 2000, 'dt', 5e-4, ...
%!                 'sensors', 'acceleration', 'compensate', true, 'sensor_highpass', 0.2);
%! ea = gfst_loop_flutter (la, [90 110], 'method', 'eig');
%! ra = gfst_loop_flutter (la, [96 106], 'method', 'time');
%! assert (abs (ra.Vf / ea.Vf - 1) < 2e-3);
%! assert (abs (ra.ff / ea.ff - 1) < 5e-3);
%! assert (abs (ea.Vf / re.Vf - 1) < 1e-3);
%! assert (abs (ea.ff / re.ff - 1) < 1e-3);

%!test
%! % a bracket without a sign change: a warning, NaN, and the two trials
%! warning ('off', 'gfst:noSignChange', 'local');
%! r = gfst_loop_flutter (loop, [60 80], 'method', 'eig');
%! assert (isnan (r.Vf) && isnan (r.ff));
%! assert (r.V, [60; 80]);
%! assert (all (r.growth < 0));

%!test
%! out = evalc ('r = gfst_loop_flutter (loop, [95 105], ''method'', ''eig'', ''progress'', true);');
%! assert (~isempty (strfind (out, 'gfst_loop_flutter: trials (eig)')));
%! out = evalc ('r = gfst_loop_flutter (loop, [95 105], ''method'', ''eig'', ''progress'', false);');
%! assert (isempty (strfind (out, 'trials')));
%! assert (r.Vf, re.Vf, 1e-6 * re.Vf);

%!test
%! % divergence: a third mode, uncoupled, with a destabilising aerodynamic stiffness
%! % a3 diverges where Kq(3,3) - qinf a3 = 0 (closed form V_D = 80 m/s here), below the
%! % flutter of modes 1-2; z1 (point 4) sees all modes.  'eig' reports both; 'time'
%! % finds the divergence (its record overflows at 300 m/s: run again short) and no
%! % flutter below it (the records above it show the divergence)
%! mdl = gfst_modal_from_modes ([20 30 40], [0.02 0.02 0.02], [eye(3); 0.6 0.4 0.2]);
%! s3 = gfst_sscs (mdl, gfst_shaker ([0.15 0.24 0.2], [6340 8440 7000], [2.1 3.0 2.5], [1 1 1]), [1 2 3]);
%! VD = 80;
%! a3 = 2 * s3.Kq(3,3) / (1.225 * VD^2);
%! z = zeros (3, 1);
%! r3 = struct ('A0', [z, blkdiag(1.6 * [0 1; -1 0] - 0.2 * eye (2), a3)], 'A1', [z, -0.1 * eye(3)], ...
%!              'A2', [z, -0.002 * eye(3)], 'D', [0.05; -0.03; 0], 'E', [0 0.02 0.04 0], 'R', -0.3);
%! l3 = gfst_loop (s3, [4 1 2 3], r3, 'ideal', 'b', 0.5, 'noise', 1);
%! e3 = gfst_loop_flutter (l3, [60 300], 'method', 'eig');
%! assert (e3.divergence.V, VD, 1e-7 * VD);
%! lam = gfst_loop_eig (l3, 300);
%! assert (e3.divergence.root, max (real (lam(imag (lam) == 0))), 1e-9 * abs (lam(1)));
%! assert (e3.divergence.root > 500);
%! % no control: the shaker's spring k_3 adds to the static stiffness of mode 3
%! eo = gfst_loop_flutter (gfst_loop (s3, [4 1 2 3], r3, 'open', 'b', 0.5), [60 300], 'method', 'eig');
%! assert (eo.divergence.V, VD * sqrt ((s3.Kq(3,3) + s3.k(3)) / s3.Kq(3,3)), 1e-7 * VD);
%! % the flutter of modes 1-2 beside it, as without the third mode's stiffness
%! r0 = r3;
%! r0.A0(3, 4) = -a3;
%! e0 = gfst_loop_flutter (gfst_loop (s3, [4 1 2 3], r0, 'ideal', 'b', 0.5), [60 300], 'method', 'eig');
%! assert (isnan (e0.divergence.V));
%! assert (e3.Vf, e0.Vf, 1e-6 * e0.Vf);
%! assert (e3.ff, e0.ff, 1e-6 * e0.ff);
%! % rounding-level noise on the inputs (the real-root test has a tolerance)
%! rand ('seed', 1);
%! for k = 1:3
%!   rp = r3;
%!   rp.A0 = r3.A0 .* (1 + 1e-15 * (rand (size (r3.A0)) - 0.5));
%!   rp.A2 = r3.A2 .* (1 + 1e-15 * (rand (size (r3.A2)) - 0.5));
%!   ep = gfst_loop_flutter (gfst_loop (s3, [4 1 2 3], rp, 'ideal', 'b', 0.5), [60 300], 'method', 'eig');
%!   assert (ep.divergence.V, e3.divergence.V, 1e-9 * VD);
%! end
%! lastwarn ('');
%! evalc ('t3 = gfst_loop_flutter (l3, [60 300], ''method'', ''time'');');
%! [msg, id] = lastwarn ();
%! assert (id, 'gfst:noSignChange');
%! assert (~isempty (strfind (msg, 'no flutter found; divergence at 80.0')));
%! assert (abs (t3.divergence.V / VD - 1) < 1e-3);
%! assert (t3.divergence.root, e3.divergence.root, 0.01 * e3.divergence.root);
%! assert (isnan (t3.Vf));
%! assert (all (t3.real_growth(t3.V > t3.divergence.V) > 0));
%! assert (all (isnan (t3.growth(t3.V > t3.divergence.V))));
%! assert (all (t3.growth(t3.V < t3.divergence.V) < 0));
%!warning <does not change from negative to positive> gfst_loop_flutter (loop, [60 80], 'method', 'eig');
%!error <V must be positive> gfst_loop_flutter (loop, [-10 100])
%!error <V must be strictly increasing> gfst_loop_flutter (loop, [100 90])
%!error <method must be 'time' or 'eig'> gfst_loop_flutter (loop, [90 110], 'method', 'pk')
%!error <burst \(1.5 s\) must be less than half> gfst_loop_flutter (loop, [90 110], 'burst', 1.5)
%!error <unknown option 'speed'> gfst_loop_flutter (loop, [90 110], 'speed', 1)
%!error <discrete controller> gfst_loop_flutter (gfst_loop (sys, [1 2], rfa, struct ('A', 0.5 * eye (2), 'B', eye (2), 'C', eye (2), 'D', zeros (2), 'Ts', 1e-3)), [90 110], 'method', 'eig')
%!error <maxiter must hold integers> gfst_loop_flutter (loop, [90 110], 'maxiter', Inf)
%!error <maxiter must lie in> gfst_loop_flutter (loop, [90 110], 'maxiter', 1e308)
%!error <progress must be true or false> gfst_loop_flutter (loop, [90 110], 'progress', NaN)

%!test
%! % a delay beyond what the Pade order represents at the flutter frequency is told
%! l8 = gfst_loop (sys, [1 2], rfa, 'ideal', 'b', 0.5, 'noise', 1, 'delay', 8e-3);
%! warning ('error', 'gfst:padeOrder', 'local');
%! fail ('gfst_loop_flutter (l8, [20 300], ''method'', ''eig'', ''pade'', 1)', 'more than the Pade order 1 represents');
%! r4 = gfst_loop_flutter (l8, [20 300], 'method', 'eig', 'pade', 4);   % no warning (an error here)
%! assert (2 * pi * r4.ff * 8e-3 > 1 && 2 * pi * r4.ff * 8e-3 < 4);
