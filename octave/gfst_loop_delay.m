% -*- texinfo -*-
% @deftypefn  {} {[@var{tau}, @var{info}] =} gfst_loop_delay (@var{loop})
% @deftypefnx {} {[@var{tau}, @var{info}] =} gfst_loop_delay (@var{loop}, @var{V}, @var{band})
% The delay of the sampled force path of GFST loop @var{loop} (@code{gfst_loop}
% with @code{'fs'} > 0), in seconds.
%
% With one argument, the loop's own known delay, the one @code{'compensate', true}
% compensates: @var{info} has its terms @code{compute} (1/fs, the one-sample compute
% delay), @code{zoh} (1/(2 fs), the zero-order hold), @code{transport}
% (@code{loop.delay}) and @code{sensor} (the sensor low-pass: the group delay at
% 0 Hz of the Butterworth filter of @code{loop.sensor_order} at
% @code{loop.sensor_bandwidth}; in the band it grows: for order 2 at 2.5 times the
% band's top the measured delay was 6 % longer, at 7.5 times the same).
%
% With @var{V} (m/s) and @var{band} [f1 f2] (Hz), estimated as a ground test would
% measure it: the force path (sensors, estimators, condensed force at @var{V},
% controller, as compensation runs them but predicting by nothing) is driven by a multisine z(t) = sum cos(2 pi f t + phi_f)
% over the integer frequencies f in @var{band}, the same at every measurement point
% times the first column of @code{loop.Phi_m}, and its held output u_c is recorded at
% 8 fs (each value the mean over its interval, as an integrating converter records)
% over one period of 1 s in the periodic steady state.  The FRF of the path
% (@code{gfst_frf_estimate}, H1, rectangular window over the period) divided by the
% continuous model force path gives a phase whose slope over @var{band} (a straight
% line fitted to the unwrapped phase, each output weighted by the model's magnitude)
% is -2 pi @var{tau}.  @var{info} then has @code{f} (Hz), @code{ratio} (ne x nf, the
% measured over the model FRF), @code{known} (the known delay) and @code{phase0}
% (the fitted line's intercept, rad).
%
% Compensate a measured rather than an assumed delay with
% @code{gfst_loop (..., 'compensate', gfst_loop_delay (loop, V, band))}.
% @seealso{gfst_loop, gfst_frf_estimate, gfst_rt_discretise}
% @end deftypefn

function [tau, info] = gfst_loop_delay (loop, V, band)
  fn = 'gfst_loop_delay';
  if ~(nargin == 1 || nargin == 3)
    gfst_usage ('gfst_loop_delay');
  end
  loop = gfst_validate_loop (fn, 'loop', loop);
  if ~(loop.fs > 0)
    error ('gfst:badValue', '%s: loop.fs must be positive (the sampled force path has the delay)', fn);
  end
  [~, tau, info] = gfst_loop_sensing (loop);
  if nargin == 1
    return;
  end
  gfst_check (fn, 'V', V, 'real', 'scalar', 'finite', 'positive');
  gfst_check (fn, 'band', band, 'real', 'finite', 'numel', 2, 'positive', 'increasing');
  fs = loop.fs;
  if band(2) >= fs / 2 || band(2) - band(1) < 2
    error ('gfst:badValue', '%s: band must span at least 2 Hz below fs/2 (%g Hz)', fn, fs / 2);
  end
  known = tau;
  % the path as compensation runs it (its estimators at t_k, its states' first-order
  % hold: gfst_loop_sensed) but predicting by nothing: the delay measured is the
  % rig's, the one the prediction must remove
  loop.compensate = realmin;
  loop.sensor_feedthrough(:) = 0;   % the drive's zddot has no held-voltage steps
  n = numel (loop.sys.m);
  c = eye (n);
  if strcmp (loop.mode, 'ctrl')
    c = loop.ctrl;
  end
  fp = struct ('rfa', loop.rfa, 'V', V, 'b', loop.b, 'rho', loop.rho, 'ctrl', c);
  sd = gfst_rt_discretise (loop.rfa, V, loop.b, loop.rho, c, fs, 'delay', true);
  sd = gfst_loop_sensed (loop, sd, fp);
  % the multisine and its derivatives at the samples, two periods of 1 s
  f = (ceil (band(1)):floor (band(2)))';
  ph = 2 * pi * mod ((1:numel (f))' .* ((1:numel (f))' + 1) / (2 * numel (f)), 1);   % Schroeder
  v = loop.Phi_m(:, 1);
  v = v / max (abs (v));
  N = round (fs);
  tk = (0:2*N-1) / fs;   % two periods of 1 s
  w = 2 * pi * f;
  z0 = sum (cos (w * tk + ph), 1);
  z1 = sum (-w .* sin (w * tk + ph), 1);
  z2 = sum (-w.^2 .* cos (w * tk + ph), 1);
  u = [v * z0; v * z1; v * z2];
  % the periodic steady state: x_p = A^N x_p + x_N (x_N: one period from rest)
  x = zeros (size (sd.A, 1), 1);
  for k = 1:N
    x = sd.A * x + sd.B * u(:, k);
  end
  x = pinv (eye (numel (x)) - sd.A^N) * x;   % (pinv: a lag root near 0 is a mode at 1)
  y = zeros (n, 2 * N);
  for k = N+1:2*N
    y(:, k) = sd.C * x + sd.D * u(:, k);
    x = sd.A * x + sd.B * u(:, k);
  end
  % the held output and the input at 8 fs over the second period
  m = 8;
  tf = ((0:m*N-1)' + 0.5) / (m * fs);   % each record value the mean over its interval
  zin = sum (cos (tf * w' + ph'), 2);
  uc = kron (y(:, N+1:end)', ones (m, 1));
  [H, ~, fr] = gfst_frf_estimate (zin, uc, m * fs, 'nfft', m * N, 'window', 'rect');
  [~, ib] = ismember (round (f), round (fr));
  Hm = reshape (H(:, 1, ib), n, []);
  % the continuous model path at the same frequencies
  a = gfst_rfa_ss (loop.rfa, V, loop.b, loop.rho * V^2 / 2);
  if isnumeric (c)
    c = struct ('A', zeros (0), 'B', zeros (0, n), 'C', zeros (n, 0), 'D', c);
  end
  Hc = zeros (n, numel (f));
  for j = 1:numel (f)
    s = 1i * w(j);
    fe = (a.C * ((s * eye (size (a.A, 1)) - a.A) \ a.B) + a.D) * [v; s * v; s^2 * v];
    Hc(:, j) = (c.C * ((s * eye (size (c.A, 1)) - c.A) \ c.B) + c.D) * fe;
  end
  R = Hm ./ Hc;
  phi = unwrap (angle (R), [], 2);
  wt = abs (Hc);
  % weighted least squares phi = p0 + p1 w over all outputs
  X = [ones(numel (phi), 1), reshape(repmat (w', n, 1), [], 1)];
  W = wt(:);
  p = (X .* W) \ (phi(:) .* W);
  tau = -p(2);
  info.f = f;
  info.ratio = R;
  info.known = known;
  info.phase0 = p(1);
end

%!shared loop
%! mdl = gfst_modal_from_modes ([3 7], [0.02 0.01], [1 0.4; 0.5 -1; 0.2 0.9]);
%! sh = gfst_shaker ([0.1 0.2], [2000 3000], [1 2], [2 3]);
%! sys = gfst_sscs (mdl, sh, [1 2]);
%! rfa = struct ('A0', [-0.2 0.1 0; 0.05 -0.1 0.2], 'A1', [-0.1 0 0; 0 -0.05 0], ...
%!               'A2', -0.01 * [1 0 0; 0 1 0], 'D', [0.1; -0.2], 'E', [0.3 0 0.1], 'R', -0.5);
%! loop = gfst_loop (sys, [1 2 3], rfa, 'ideal', 'b', 0.2, 'fs', 2000, 'dt', 5e-4, 'tf', 0.5);

%!test
%! % the known delay: 1.5 samples, plus a second-order Butterworth's sqrt(2)/wb
%! [tau, p] = gfst_loop_delay (loop);
%! assert (tau, 1.5 / 2000, 1e-15);
%! assert ([p.compute p.zoh p.transport p.sensor], [5e-4 2.5e-4 0 0], 1e-15);
%! l2 = gfst_loop (loop.sys, [1 2 3], loop.rfa, 'ideal', 'b', 0.2, 'fs', 2000, 'dt', 5e-4, ...
%!                 'tf', 0.5, 'sensor_bandwidth', 200, 'sensors', 'displacement');
%! assert (gfst_loop_delay (l2), 7.5e-4 + sqrt (2) / (2 * pi * 200), 1e-12);

%!test
%! % estimated from the virtual FRF: the pure delay of ideal sensors (1.5 samples;
%! % the RFA lag's held input adds up to T/2 on its share of the force)
%! [tau, info] = gfst_loop_delay (loop, 3, [5 40]);
%! assert (abs (tau / info.known - 1) < 0.05);
%! assert (abs (info.phase0) < 0.02);

%!test
%! % displacement sensors behind a 300 Hz Butterworth: the estimate finds the filter too
%! l2 = gfst_loop (loop.sys, [1 2 3], loop.rfa, 'ideal', 'b', 0.2, 'fs', 2000, 'dt', 5e-4, ...
%!                 'tf', 0.5, 'sensors', 'displacement', 'sensor_bandwidth', 300);
%! [tau, info] = gfst_loop_delay (l2, 3, [5 40]);
%! assert (info.known, 7.5e-4 + sqrt (2) / (2 * pi * 300), 1e-12);
%! assert (abs (tau / info.known - 1) < 0.05);

%!error <loop.fs must be positive> gfst_loop_delay (setfield (loop, 'fs', 0))
%!error <band must span> gfst_loop_delay (loop, 3, [5 1200])
%!error <V must be positive> gfst_loop_delay (loop, -3, [5 100])
