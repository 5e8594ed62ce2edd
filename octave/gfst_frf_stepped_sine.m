% -*- texinfo -*-
% @deftypefn {} {[@var{H}, @var{f}] =} gfst_frf_stepped_sine (@var{u}, @var{y}, @var{fs}, @var{steps})
% @deftypefnx {} {[@var{H}, @var{f}, @var{U}, @var{Y}] =} gfst_frf_stepped_sine (@dots{})
% @deftypefnx {} {@dots{} =} gfst_frf_stepped_sine (@dots{}, 'progress', @var{on})
% FRF from a stepped-sine test: per step, skip the settling, correlate with the step's frequency.
%
% @var{steps} is the schedule of @code{gfst_signal_stepped_sine} (fields @code{f_hz},
% @code{t_start}, @code{duration}, @code{settle}, in s, times from the first sample).
% In step k, the samples after @code{settle(k)} are cut to a whole number of periods of
% @code{f_hz(k)} and each channel is correlated with @code{exp(-i 2 pi f_hz(k) t)}, giving
% its complex amplitude (a discrete Fourier coefficient at exactly that frequency).
%
% @var{u} (n x ni) and @var{y} (n x no) are the inputs and outputs of one run, one column
% per channel.  With several inputs, give one run per input as cell arrays
% @code{@{u_run1, u_run2, ...@}} and @code{@{y_run1, ...@}} (all with the same schedule, e.g.
% one shaker driven per run as in the paper): per step the amplitudes of the runs are stacked,
% @code{H = Y / U} (least squares with more runs than inputs).
% @var{H} is no x ni x nsteps, @var{f} = @code{steps.f_hz}; @var{U} (ni x nruns x nsteps)
% and @var{Y} (no x nruns x nsteps) are the amplitudes.  @var{fs} is the sample rate in
% Hz.  Option @code{'progress'}: a progress line over the steps (default:
% @code{gfst_options ('progress')}).
% @seealso{gfst_signal_stepped_sine, gfst_frf_estimate}
% @end deftypefn

function [H, f, Ua, Ya] = gfst_frf_stepped_sine (u, y, fs, steps, varargin)
  fn = 'gfst_frf_stepped_sine';
  if nargin < 4 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_frf_stepped_sine', varargin);
  end
  o = gfst_opts (fn, struct ('progress', []), varargin);
  if ~iscell (u)
    u = {u};
  end
  if ~iscell (y)
    y = {y};
  end
  nr = numel (u);
  if numel (y) ~= nr || nr < 1
    error ('gfst:badSize', '%s: u and y must hold the same number of runs', fn);
  end
  fs = gfst_check (fn, 'fs', fs, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'steps', steps, 'struct');
  if ~isscalar (steps)
    error ('gfst:badSize', '%s: steps must be one struct (the schedule of gfst_signal_stepped_sine)', fn);
  end
  for fld = {'f_hz', 't_start', 'duration', 'settle'}
    if ~isfield (steps, fld{1})
      error ('gfst:badValue', '%s: steps has no field ''%s''', fn, fld{1});
    end
  end
  f = gfst_check (fn, 'steps.f_hz', steps.f_hz, 'real', 'finite', 'positive', 'nonempty');
  f = f(:);
  ns = numel (f);
  if any (f >= fs / 2)
    error ('gfst:outOfRange', '%s: steps.f_hz must lie below the Nyquist frequency fs/2 = %g Hz (%g Hz does not)', ...
           fn, fs / 2, max (f));
  end
  steps.t_start = gfst_check (fn, 'steps.t_start', steps.t_start, 'real', 'finite', 'nonnegative', 'numel', ns);
  steps.duration = gfst_check (fn, 'steps.duration', steps.duration, 'real', 'finite', 'positive', 'numel', ns);
  steps.settle = gfst_check (fn, 'steps.settle', steps.settle, 'real', 'finite', 'nonnegative', 'numel', ns);
  for r = 1:nr
    u{r} = gfst_check (fn, 'u', u{r}, 'real', 'finite', 'nonempty');
    y{r} = gfst_check (fn, 'y', y{r}, 'real', 'finite');
    if isvector (u{r})
      u{r} = u{r}(:);
    end
    if isvector (y{r})
      y{r} = y{r}(:);
    end
    gfst_check (fn, 'u', u{r}, 'size', [NaN NaN]);
    gfst_check (fn, 'y', y{r}, 'size', [size(u{r}, 1) NaN]);
  end
  ni = size (u{1}, 2);
  no = size (y{1}, 2);
  for r = 2:nr
    if size (u{r}, 2) ~= ni || size (y{r}, 2) ~= no
      error ('gfst:badSize', '%s: every run must have the same channels', fn);
    end
  end
  if nr < ni
    error ('gfst:badSize', '%s: %d inputs need at least %d runs (one per input), got %d', fn, ni, ni, nr);
  end
  n = min (cellfun (@(a) size (a, 1), u));
  Ua = zeros (ni, nr, ns);
  Ya = zeros (no, nr, ns);
  H = complex (zeros (no, ni, ns));
  h = gfst_progress ('start', fn, ns, o.progress, 'steps');
  every = max (1, round (ns / 50));   % about 50 updates
  for k = 1:ns
    if mod (k, every) == 0
      gfst_progress ('update', h, k - 1);
    end
    i0 = round ((steps.t_start(k) + steps.settle(k)) * fs) + 1;
    i1 = round ((steps.t_start(k) + steps.duration(k)) * fs);
    if i1 > n
      error ('gfst:badSize', '%s: step %d (%.4g Hz) ends at sample %d, after the records (%d)', ...
             fn, k, f(k), i1, n);
    end
    m = i1 - i0 + 1;
    np = floor (m * f(k) / fs);
    if np < 1
      error ('gfst:badValue', '%s: step %d (%.4g Hz) holds less than one period after settling', ...
             fn, k, f(k));
    end
    m = round (np * fs / f(k));
    idx = i0:i0 + m - 1;
    e = exp (-2i * pi * f(k) * (idx(:) - 1) / fs) * (2 / m);
    for r = 1:nr
      Ua(:, r, k) = u{r}(idx, :).' * e;
      Ya(:, r, k) = y{r}(idx, :).' * e;
    end
    if rank (Ua(:, :, k)) < ni
      error ('gfst:singular', '%s: the input amplitudes of step %d (%.4g Hz) are zero or dependent', ...
             fn, k, f(k));
    end
    H(:, :, k) = Ya(:, :, k) / Ua(:, :, k);
  end
  gfst_progress ('done', h);
end

%!test
%! % a known SDOF with feedthrough, simulated exactly (first-order hold) at each step
%! fs = 1000; wn = 2*pi*12; z = 0.03;
%! S = struct ('A', [0 1; -wn^2 -2*z*wn], 'B', [0; 1], 'C', [-wn^2 0], 'D', 1);
%! [u, t, st] = gfst_signal_stepped_sine (fs, 8:0.25:16, 'modes', 12, 'duration', [1 3], 'settle', 0.6);
%! y = gfst_ss_simulate (S, u, fs, 'hold', 'foh');
%! [H, f] = gfst_frf_stepped_sine (u, y, fs, st);
%! s = 2i * pi * f;
%! Hx = 1 - wn^2 ./ (s.^2 + 2*z*wn*s + wn^2);
%! assert (max (abs (squeeze (H) - Hx) ./ abs (Hx)) < 0.02);

%!test
%! % two inputs, one run each: H recovers a static 2 x 2 gain
%! fs = 200; A = [1 2; -0.5 3];
%! [u1, t, st] = gfst_signal_stepped_sine (fs, [3 4 5], 'channels', 2, 'active', 1);
%! u2 = gfst_signal_stepped_sine (fs, [3 4 5], 'channels', 2, 'active', 2);
%! [H, f, U, Y] = gfst_frf_stepped_sine ({u1, u2}, {u1 * A.', u2 * A.'}, fs, st);
%! assert (H(:, :, 2), A, 1e-10);
%! assert (size (U), [2 2 3]);

%!error <need at least 2 runs> gfst_frf_stepped_sine (ones (100, 2), ones (100, 1), 10, struct ('f_hz', 1, 't_start', 0, 'duration', 5, 'settle', 1))
%!error <steps has no field 'settle'> gfst_frf_stepped_sine (ones (100, 1), ones (100, 1), 10, struct ('f_hz', 1, 't_start', 0, 'duration', 5))
%!error <after the records> gfst_frf_stepped_sine (ones (10, 1), ones (10, 1), 10, struct ('f_hz', 1, 't_start', 0, 'duration', 5, 'settle', 1))
%!error <less than one period> gfst_frf_stepped_sine (ones (100, 1), ones (100, 1), 10, struct ('f_hz', 0.1, 't_start', 0, 'duration', 5, 'settle', 1))
%!error <y must be 100 x n \(100 rows> gfst_frf_stepped_sine (ones (100, 1), ones (90, 1), 10, struct ('f_hz', 1, 't_start', 0, 'duration', 5, 'settle', 1))
%!test
%! % 'progress': the same FRF, a line per group of steps ending with the total time
%! fs = 1000;
%! st = struct ('f_hz', [10 20 30], 't_start', [0 1 2], 'duration', [1 1 1], 'settle', [0.2 0.2 0.2]);
%! t = (0:3*fs-1)' / fs;
%! u = zeros (size (t));
%! for k = 1:3
%!   idx = t >= st.t_start(k) & t < st.t_start(k) + 1;
%!   u(idx) = cos (2*pi*st.f_hz(k)*t(idx));
%! end
%! y = 2 * u;
%! H0 = gfst_frf_stepped_sine (u, y, fs, st);
%! out = evalc ('H1 = gfst_frf_stepped_sine (u, y, fs, st, ''progress'', true);');
%! assert (H1, H0);
%! assert (squeeze (H0), [2; 2; 2], 1e-12);
%! assert (~isempty (regexp (out, 'gfst_frf_stepped_sine: steps 3/3 \(100%\), done in', 'once')));
%! assert (evalc ('gfst_frf_stepped_sine (u, y, fs, st, ''progress'', false);'), '');
%!error <option 'progress' needs a value> gfst_frf_stepped_sine (1, 1, 10, struct (), 'progress')
