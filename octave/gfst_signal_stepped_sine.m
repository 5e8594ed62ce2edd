% -*- texinfo -*-
% @deftypefn {} {[@var{u}, @var{t}, @var{steps}] =} gfst_signal_stepped_sine (@var{fs}, @var{f_hz})
% @deftypefnx {} {[@var{u}, @var{t}, @var{steps}] =} gfst_signal_stepped_sine (@dots{}, @var{name}, @var{value}, @dots{})
% Stepped-sine excitation: a sine dwelling at each frequency of @var{f_hz} in turn.
%
% The paper's plate test (section 3.2): 1 to 60 Hz in 0.1 Hz steps (@code{f_hz = 1:0.1:60}),
% 1-3 s per step, longer near the modes, 0.1-0.3 V, lower near the modes.  Near a mode
% frequency of @code{modes} (within about @code{width} Hz, a Gaussian weight
% @code{w = exp(-((f - f_mode)/width)^2)}) a step lasts @code{d_min + (d_max - d_min) w}
% and has the amplitude @code{a_max - (a_max - a_min) w}.  The phase runs on continuously
% from step to step and the amplitude changes little between neighbouring steps, so
% the transients at each step are small; the first @code{settle} fraction of every step
% is for them to die out and is skipped by @code{gfst_frf_stepped_sine} (less when that
% would leave under one period).  A lead-in of @code{lead_in} seconds at the first
% frequency, faded in from rest, comes before the first step.
%
% Options: @code{duration} ([d_min d_max] s, default [1 3]), @code{amplitude}
% ([a_min a_max], default [0.1 0.3]), @code{modes} (Hz, default none: every step lasts
% d_min at a_max), @code{width} (Hz, default 1), @code{settle} (default 0.5),
% @code{channels} (default 1), @code{active} (the channel driven, default 1; the
% others stay zero, one run per input as in the paper), @code{lead_in} (s, default d_max).
% @var{u} is n x channels, @var{t} (n x 1) the time, @var{steps} a struct with column
% vectors @code{f_hz}, @code{t_start}, @code{duration}, @code{settle} (s), @code{amplitude}.
% @seealso{gfst_frf_stepped_sine, gfst_signal_burst_random}
% @end deftypefn

function [u, t, steps] = gfst_signal_stepped_sine (fs, f_hz, varargin)
  fn = 'gfst_signal_stepped_sine';
  if nargin < 2
    gfst_usage ('gfst_signal_stepped_sine');
  end
  gfst_check (fn, 'fs', fs, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'f_hz', f_hz, 'real', 'finite', 'vector', 'nonempty', 'positive');
  if any (f_hz >= fs / 2)
    error ('gfst:outOfRange', '%s: f_hz must lie below the Nyquist frequency fs/2 = %g Hz', fn, fs / 2);
  end
  o = gfst_opts (fn, struct ('duration', [1 3], 'amplitude', [0.1 0.3], 'modes', [], ...
                             'width', 1, 'settle', 0.5, 'channels', 1, 'active', 1, ...
                             'lead_in', []), varargin);
  gfst_check (fn, 'duration', o.duration, 'real', 'finite', 'positive', 'numel', 2);
  gfst_check (fn, 'amplitude', o.amplitude, 'real', 'finite', 'nonnegative', 'numel', 2);
  gfst_check (fn, 'modes', o.modes, 'real', 'finite', 'vector');
  gfst_check (fn, 'width', o.width, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'settle', o.settle, 'real', 'scalar', 'range', [0 0.95]);
  gfst_check (fn, 'channels', o.channels, 'real', 'scalar', 'integer', 'positive');
  gfst_check (fn, 'active', o.active, 'real', 'scalar', 'integer', 'range', [1 o.channels]);
  if isempty (o.lead_in)
    o.lead_in = o.duration(2);
  end
  gfst_check (fn, 'lead_in', o.lead_in, 'real', 'finite', 'scalar', 'nonnegative');
  gfst_check (fn, 'channels', o.channels, 'finite');
  ntot = (numel (f_hz) * max (o.duration) + o.lead_in) * fs;
  gfst_mem_check (fn, sprintf ('u and t (%g samples x %d channels)', ntot, o.channels), ...
                  8 * ntot * (o.channels + 3));
  f = f_hz(:);
  w = zeros (size (f));
  for fm = o.modes(:)'
    w = max (w, exp (-((f - fm) / o.width).^2));
  end
  dur = o.duration(1) + (o.duration(2) - o.duration(1)) * w;
  amp = o.amplitude(2) - (o.amplitude(2) - o.amplitude(1)) * w;
  ns = round (dur * fs);
  dur = ns / fs;
  i0 = [0; cumsum(ns(1:end-1))];
  n = sum (ns);
  phase = 0;
  x = zeros (n, 1);
  for k = 1:numel (f)
    tk = (0:ns(k) - 1)' / fs;
    x(i0(k) + (1:ns(k))) = amp(k) * sin (phase + 2 * pi * f(k) * tk);
    phase = mod (phase + 2 * pi * f(k) * dur(k), 2 * pi);
  end
  % settle, but leave at least one period to correlate over
  settle = min (o.settle * dur, max (0, dur - 1 ./ f - 2 / fs));
  % lead-in: the first frequency, faded in from rest, ending in phase with step 1
  nl = round (o.lead_in * fs);
  tl = (-nl:-1)' / fs;
  lead = amp(1) * sin (2 * pi * f(1) * tl) .* (0.5 - 0.5 * cos (pi * (0:nl-1)' / max (nl, 1)));
  u = zeros (nl + n, o.channels);
  u(:, o.active) = [lead; x];
  t = (0:nl + n - 1)' / fs;
  steps = struct ('f_hz', f, 't_start', (nl + i0) / fs, 'duration', dur, 'settle', settle, ...
                  'amplitude', amp);
end

%!test
%! fs = 512;
%! [u, t, st] = gfst_signal_stepped_sine (fs, 1:0.5:10, 'modes', 5, 'width', 0.5, 'duration', [1 2]);
%! assert (numel (st.f_hz), 19);
%! assert (st.duration(1), 1, 1/fs);
%! assert (st.duration(st.f_hz == 5), 2, 1/fs);
%! assert (st.amplitude(st.f_hz == 5), 0.1, 1e-12);
%! assert (st.amplitude(1), 0.3, 1e-12);
%! assert (numel (u), round ((sum (st.duration) + 2) * fs));
%! assert (st.t_start(1), 2);
%! assert (u(1), 0);
%! % inside a step: a sine of the step's frequency and amplitude
%! k = 7; i0 = round (st.t_start(k) * fs) + 1; idx = i0:i0 + round (st.duration(k) * fs) - 1;
%! np = floor (numel (idx) / fs * st.f_hz(k)); idx = idx(1:round (np * fs / st.f_hz(k)));
%! X = u(idx)' * exp (-2i * pi * st.f_hz(k) * t(idx)) * 2 / numel (idx);
%! assert (abs (X), st.amplitude(k), 1e-3);
%! % phase-continuous: no jump larger than one sample's change
%! assert (max (abs (diff (u))) < 2 * pi * 10 * 0.3 / fs + max (abs (diff (st.amplitude))));

%!test
%! [u, t, st] = gfst_signal_stepped_sine (100, [2 3 1.5], 'channels', 3, 'active', 2);
%! assert (size (u, 2), 3);
%! assert (all (all (u(:, [1 3]) == 0)) && any (u(:, 2) ~= 0));
%! f = [2; 3; 1.5]; assert (st.settle, min (0.5 * st.duration, st.duration - 1 ./ f - 2 / 100), 1e-12);

%!error <f_hz must lie below the Nyquist> gfst_signal_stepped_sine (100, [10 60])
%!error <active must lie in> gfst_signal_stepped_sine (100, 10, 'active', 2)
%!error <f_hz must be positive> gfst_signal_stepped_sine (100, [0 1])
