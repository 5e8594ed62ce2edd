% -*- texinfo -*-
% @deftypefn {} {[@var{u}, @var{t}] =} gfst_signal_chirp (@var{fs}, @var{T}, @var{f0}, @var{f1})
% @deftypefnx {} {[@var{u}, @var{t}] =} gfst_signal_chirp (@dots{}, @var{name}, @var{value}, @dots{})
% Swept sine (chirp) from @var{f0} to @var{f1} Hz in @var{T} seconds, sampled at @var{fs}.
%
% The phase is @code{2 pi (f0 t + (f1 - f0) t^2 / (2 T))} for a linear sweep and
% @code{2 pi f0 T / ln(f1/f0) ((f1/f0)^(t/T) - 1)} for a logarithmic one (equal time per
% octave), so the instantaneous frequency runs exactly from @var{f0} to @var{f1}.
% Options: @code{shape} (@code{'linear'} default, or @code{'log'}), @code{amplitude}
% (default 1), @code{repeats} (default 1; the sweeps follow each other), @code{gap}
% (seconds of silence after each sweep, default 0), @code{ramp} (fraction of the sweep
% tapered at each end by a raised cosine, default 0.01).
% @seealso{gfst_signal_burst_random, gfst_signal_stepped_sine, gfst_frf_estimate}
% @end deftypefn

function [u, t] = gfst_signal_chirp (fs, T, f0, f1, varargin)
  fn = 'gfst_signal_chirp';
  if nargin < 4
    gfst_usage ('gfst_signal_chirp');
  end
  gfst_check (fn, 'fs', fs, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'T', T, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'f0', f0, 'real', 'finite', 'scalar', 'nonnegative');
  gfst_check (fn, 'f1', f1, 'real', 'finite', 'scalar', 'nonnegative');
  if max (f0, f1) >= fs / 2
    error ('gfst:outOfRange', '%s: f0 and f1 must lie below the Nyquist frequency fs/2 = %g Hz', fn, fs / 2);
  end
  o = gfst_opts (fn, struct ('shape', 'linear', 'amplitude', 1, 'repeats', 1, 'gap', 0, ...
                             'ramp', 0.01), varargin);
  gfst_check (fn, 'shape', o.shape, 'string');
  gfst_check (fn, 'amplitude', o.amplitude, 'real', 'finite', 'scalar');
  gfst_check (fn, 'repeats', o.repeats, 'real', 'scalar', 'integer', 'positive');
  gfst_check (fn, 'gap', o.gap, 'real', 'finite', 'scalar', 'nonnegative');
  gfst_check (fn, 'ramp', o.ramp, 'real', 'scalar', 'range', [0 0.5]);
  gfst_check (fn, 'repeats', o.repeats, 'finite');
  n = round (T * fs);
  ntot = (n + round (o.gap * fs)) * o.repeats;
  gfst_mem_check (fn, sprintf ('u and t (%g samples)', ntot), 8 * (4 * n + 2 * ntot));
  if n < 1
    error ('gfst:badValue', '%s: T * fs must give at least one sample', fn);
  end
  tt = (0:n - 1)' / fs;
  switch lower (o.shape)
    case 'linear'
      ph = 2 * pi * (f0 * tt + (f1 - f0) * tt.^2 / (2 * T));
    case 'log'
      if f0 <= 0 || f1 <= 0 || f0 == f1
        error ('gfst:badValue', '%s: a logarithmic sweep needs positive f0 ~= f1', fn);
      end
      r = f1 / f0;
      ph = 2 * pi * f0 * T / log (r) * (r .^ (tt / T) - 1);
    otherwise
      error ('gfst:badValue', '%s: shape must be ''linear'' or ''log''', fn);
  end
  x = o.amplitude * sin (ph);
  nr = round (o.ramp * n);
  if nr > 0
    w = 0.5 - 0.5 * cos (pi * (1:nr)' / (nr + 1));
    x(1:nr) = x(1:nr) .* w;
    x(end-nr+1:end) = x(end-nr+1:end) .* flipud (w);
  end
  one = [x; zeros(round (o.gap * fs), 1)];
  u = repmat (one, o.repeats, 1);
  t = (0:numel (u) - 1)' / fs;
end

%!test
%! % instantaneous frequency from the zero crossings follows the linear law
%! fs = 8000; T = 2;
%! [u, t] = gfst_signal_chirp (fs, T, 10, 50, 'ramp', 0);
%! zc = find (u(1:end-1) < 0 & u(2:end) >= 0);
%! fi = fs ./ diff (zc); tm = (t(zc(1:end-1)) + t(zc(2:end))) / 2;
%! assert (fi, 10 + 20 * tm, 0.2);
%! assert (numel (u), 16000);

%!test
%! [u, t] = gfst_signal_chirp (1000, 1, 5, 80, 'shape', 'log', 'repeats', 3, 'gap', 0.5, 'amplitude', 0.2);
%! assert (numel (u), 4500);
%! assert (max (abs (u)), 0.2, 1e-3);
%! assert (all (u(1001:1500) == 0));
%! assert (u(1:1500), u(1501:3000));

%!error <below the Nyquist> gfst_signal_chirp (100, 1, 1, 60)
%!error <shape must be> gfst_signal_chirp (100, 1, 1, 20, 'shape', 'quadratic')
%!error <needs positive f0> gfst_signal_chirp (100, 1, 0, 20, 'shape', 'log')
