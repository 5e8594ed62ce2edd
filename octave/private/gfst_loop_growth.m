function [sigma, f, spec] = gfst_loop_growth(t, z, t0)
% Growth rate sigma (1/s) and frequency f (Hz) of the dominant oscillation of
% the record z(t) after time t0 (the end of the excitation), and its spectrum.
%   1. The part t >= t0 + 0.1 (tf - t0), mean removed: spec (one-sided FFT
%      amplitude, Hann window, zero padding to 4x a power of 2).
%   2. Its second half, y: a first growth rate sigma0 from the RMS of 8 equal
%      chunks (log-linear fit); y is scaled by exp(-sigma0 t) so that a fast
%      growth or decay keeps its early part above rounding in the FFTs below
%      (the scaling moves every root by -sigma0, sigma0 is added back).
%      FFT peak (Hann, padded) with the parabola through the log amplitudes
%      of the peak bin and its neighbours -> f.
%   3. The analytic signal of that half, tapered at both ends (Tukey window,
%      20 % cosine tapers, so the band limit does not ring from the ends) and
%      band-limited to 0.6 f .. 1.4 f (FFT, positive frequencies only, inverse
%      FFT): envelope |a(t)|; sigma is the least-squares slope of log |a| over
%      the untapered middle (the central 60 % of the half).  For a free response whose
%      least-damped mode dominates late, sigma is that mode's real part.
  t = t(:);
  z = z(:);
  dt = t(2) - t(1);
  tf = t(end);
  seg = t >= t0 + 0.1 * (tf - t0) - dt / 2;
  y = z(seg) - mean(z(seg));
  [spec.f, spec.amp] = amplitude_spectrum(y, dt);
  ts = t(seg);
  h = ts >= ts(1) + 0.5 * (ts(end) - ts(1)) - dt / 2;
  y = z(seg);
  y = y(h);
  th = ts(h);
  n = numel(y);
  nc = floor(n / 8);
  r = sqrt(mean(reshape(y(1:8 * nc), nc, 8).^2, 1))';
  tc = th(1) + ((0:7)' + 0.5) * nc * dt;
  p = polyfit(tc - th(1), log(r + realmin), 1);
  sigma0 = p(1);
  y = y .* exp(-sigma0 * (th - th(1)));
  y = y - mean(y);
  [fa, amp] = amplitude_spectrum(y, dt);
  [~, k] = max(amp(2:end - 1));
  k = k + 1;
  la = log(amp(k - 1:k + 1) + realmin);
  den = la(1) - 2 * la(2) + la(3);
  delta = 0;
  if den < 0
    delta = 0.5 * (la(1) - la(3)) / den;
  end
  f = fa(k) + delta * (fa(2) - fa(1));
  nt = round(0.2 * n);
  w = ones(n, 1);
  w(1:nt) = 0.5 - 0.5 * cos(pi * (0:nt - 1)' / nt);
  w(end - nt + 1:end) = flipud(w(1:nt));
  Y = fft(y .* w);
  fr = (0:n - 1)' / (n * dt);
  keep = fr >= 0.6 * f & fr <= 1.4 * f & (0:n - 1)' < n / 2;
  a = ifft(2 * Y .* keep);
  m = numel(th);
  mid = nt + 1:m - nt;
  p = polyfit(th(mid) - th(mid(1)), log(abs(a(mid)) + realmin), 1);
  sigma = sigma0 + p(1);
end

function [f, amp] = amplitude_spectrum(y, dt)
  n = numel(y);
  w = 0.5 - 0.5 * cos(2 * pi * (0:n - 1)' / (n - 1));
  nf = 4 * 2^nextpow2(n);
  Y = fft(y .* w, nf);
  amp = 2 * abs(Y(1:nf / 2 + 1)) / sum(w);
  f = (0:nf / 2)' / (nf * dt);
end

%!test
%! % a growing and a decaying 40 Hz oscillation plus a damped 70 Hz one
%! t = (0:20000)' * 1e-4;
%! for s = [-1.3 0.4 90 -12]
%!   z = exp (s * t) .* sin (2*pi*40*t + 0.3) + 3 * exp (-20 * t) .* cos (2*pi*70*t);
%!   [sigma, f, spec] = gfst_loop_growth (t, z, 0);
%!   assert (sigma, s, 2e-3);
%!   assert (f, 40, 0.02);
%!   assert (numel (spec.f), numel (spec.amp));
%! end
%! % near zero growth, with a damped partner mode at 44 Hz in the band
%! z = sin (2*pi*40*t) + 0.5 * exp (-3 * t) .* sin (2*pi*44*t);
%! [sigma, f] = gfst_loop_growth (t, z, 0);
%! assert (abs (sigma) < 0.01);
%! assert (f, 40, 0.02);
