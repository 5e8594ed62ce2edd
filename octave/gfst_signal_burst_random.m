% -*- texinfo -*-
% @deftypefn {} {[@var{u}, @var{t}] =} gfst_signal_burst_random (@var{fs}, @var{T_frame}, @var{nframes})
% @deftypefnx {} {[@var{u}, @var{t}] =} gfst_signal_burst_random (@dots{}, @var{name}, @var{value}, @dots{})
% Burst random excitation: frames of band-limited Gaussian noise followed by silence.
%
% Each of the @var{nframes} frames lasts @var{T_frame} seconds (the paper: 10 s frames,
% 15 repeats, section 3.1.4); the first @code{burst} fraction of it is random, the rest
% zero so that the response dies out inside the frame and an FRF estimate with a
% rectangular window of one frame (@code{nfft = T_frame fs}) is free of leakage.
% The noise has a flat spectrum over @code{band}, a new realisation per frame and per
% channel (channels are uncorrelated, for MIMO H1), and short raised-cosine ramps at
% the burst's ends.  @var{u} is (nframes T_frame fs) x @code{channels}; @var{t} the time [s].
%
% Options: @code{channels} (default 1), @code{burst} (fraction of the frame, default 0.5),
% @code{band} ([f_lo f_hi] Hz, default [0 fs/2.56]), @code{rms} (of the burst part, default
% 1, e.g. volts), @code{seed} (default 0: the same signal on every call).  The global
% random state is left as it was.
% @seealso{gfst_frf_estimate, gfst_signal_stepped_sine, gfst_signal_chirp}
% @end deftypefn

function [u, t] = gfst_signal_burst_random (fs, T_frame, nframes, varargin)
  fn = 'gfst_signal_burst_random';
  if nargin < 3
    gfst_usage ('gfst_signal_burst_random');
  end
  fs = gfst_check (fn, 'fs', fs, 'real', 'finite', 'scalar', 'positive');
  T_frame = gfst_check (fn, 'T_frame', T_frame, 'real', 'finite', 'scalar', 'positive');
  nframes = gfst_check (fn, 'nframes', nframes, 'real', 'scalar', 'integer', 'positive');
  o = gfst_opts (fn, struct ('channels', 1, 'burst', 0.5, 'band', [0 fs/2.56], 'rms', 1, ...
                             'seed', 0), varargin);
  o.channels = gfst_check (fn, 'channels', o.channels, 'real', 'scalar', 'integer', 'positive');
  gfst_check (fn, 'burst', o.burst, 'real', 'scalar', 'range', [0 1]);
  gfst_check (fn, 'band', o.band, 'real', 'finite', 'numel', 2, 'range', [0 fs/2]);
  gfst_check (fn, 'rms', o.rms, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'seed', o.seed, 'real', 'finite', 'scalar');
  if o.band(2) <= o.band(1)
    error ('gfst:badValue', '%s: band must be [f_lo f_hi] with f_lo < f_hi', fn);
  end
  gfst_check (fn, 'nframes', nframes, 'finite');
  gfst_check (fn, 'channels', o.channels, 'finite');
  nframe = round (T_frame * fs);
  gfst_mem_check (fn, sprintf ('u and t (%g samples x %d channels)', nframe * nframes, o.channels), ...
                  8 * nframe * nframes * (o.channels + 1) + 16 * nframe);
  nb = round (o.burst * nframe);
  if nb < 8
    error ('gfst:badValue', '%s: the burst must span at least 8 samples (it has %d)', fn, nb);
  end
  % spectral lines of the burst inside the band
  fk = (0:floor (nb / 2))' * fs / nb;
  inband = fk >= o.band(1) & fk <= o.band(2);
  if ~any (inband(2:end))
    error ('gfst:badValue', '%s: band holds no frequency line of a %.3g s burst', fn, nb / fs);
  end
  nramp = max (1, round (0.01 * nb));
  ramp = 0.5 - 0.5 * cos (pi * (1:nramp)' / (nramp + 1));
  taper = ones (nb, 1);
  taper(1:nramp) = ramp;
  taper(end-nramp+1:end) = flipud (ramp);

  st = randn ('state');
  randn ('state', o.seed);
  u = zeros (nframe * nframes, o.channels);
  nl = numel (fk);
  for j = 1:nframes
    for c = 1:o.channels
      X = (randn (nl, 1) + 1i * randn (nl, 1)) .* inband;
      X(1) = real (X(1));
      if mod (nb, 2) == 0
        X(end) = real (X(end));
      end
      full_spec = [X; conj(X(end - 1 + mod (nb, 2):-1:2))];
      b = real (ifft (full_spec));
      b = b .* taper;
      b = b * (o.rms / sqrt (mean (b.^2)));
      u((j-1) * nframe + (1:nb), c) = b;
    end
  end
  randn ('state', st);
  gfst_finite_out (fn, 'u', u);   % an rms near realmax overflows at the peaks
  t = (0:size (u, 1) - 1)' / fs;
end

%!test
%! [u, t] = gfst_signal_burst_random (1000, 2, 3, 'channels', 2, 'burst', 0.6, 'band', [5 100], 'rms', 0.2, 'seed', 7);
%! assert (size (u), [6000 2]);
%! assert (t(2) - t(1), 1e-3, 1e-15);
%! % silence after the burst, rms on the burst
%! assert (all (all (u(1201:2000, :) == 0)));
%! assert (sqrt (mean (u(1:1200, 1).^2)), 0.2, 1e-12);
%! % band-limited: no power outside [5 100] Hz apart from the ramps' leakage
%! X = abs (fft (u(1:1200, 1))).^2; f = (0:1199)' * 1000 / 1200;
%! inb = f >= 5 & f <= 100;
%! assert (sum (X(f > 150 & f < 500)) / sum (X(inb)) < 1e-3);
%! % channels and frames are different realisations, uncorrelated
%! c = corr (u(1:1200, 1), u(1:1200, 2));
%! assert (abs (c) < 0.15);
%! assert (max (abs (u(1:1200, 1) - u(2001:3200, 1))) > 0.1);

%!test
%! % the seed reproduces the signal and the global random state is left alone
%! randn ('state', 42); r0 = randn ();
%! randn ('state', 42);
%! a = gfst_signal_burst_random (100, 1, 2, 'seed', 3);
%! r1 = randn ();
%! b = gfst_signal_burst_random (100, 1, 2, 'seed', 3);
%! c = gfst_signal_burst_random (100, 1, 2, 'seed', 4);
%! assert (a, b);
%! assert (r1, r0);
%! assert (any (a ~= c));

%!error <band must be> gfst_signal_burst_random (100, 1, 2, 'band', [20 10])
%!error <burst must lie in> gfst_signal_burst_random (100, 1, 2, 'burst', 1.5)
%!error <unknown option> gfst_signal_burst_random (100, 1, 2, 'color', 'pink')
%!error <nframes must hold integers> gfst_signal_burst_random (100, 1, 2.5)
%!error id=gfst:notFinite gfst_signal_burst_random (1000, 2, 3, 'rms', 1e308)

