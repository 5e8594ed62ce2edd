function [S, tau, parts] = gfst_loop_sensing (loop)
% [S, tau, parts] = gfst_loop_sensing (loop): the sensors, estimators and delay
% compensation of a sampled GFST loop (loop.fs > 0) as one discrete system S (fields
% A, B, C, D, Ts) from the sampled [z; zdot; zddot] (3 nm) to the estimated, and when
% compensated predicted, [z; zdot; zddot] that the force path takes; tau is the loop's
% own known delay (s) and parts its terms (compute, zoh, transport, sensor).
%
% The delay: compute (T = 1/fs) + zero-order hold (T/2) + loop.delay + the sensor
% low-pass (its analog group delay at 0 Hz, sum(-Re p / |p|^2) over its poles p).
% The amplifier corners are left out: the ideal loop has none and a controller
% inverts them.  Compensation predicts the measured signals by tau (loop.compensate
% true) or by the given delay: polynomial extrapolation (Horiuchi et al., Earthq.
% Eng. Struct. Dyn. 28, 1999), exact for polynomials of its order, for a sine of
% error O((wT)^(n+1)); chosen over a phase lead fitted into the controller because it
% needs no band, works for the ideal and open loops alike and is exact as T -> 0.
% Per measurement channel, at fs:
% - the sensor low-pass: Butterworth of order loop.sensor_order at
%   loop.sensor_bandwidth Hz (none when Inf), by the bilinear transform;
% - 'ideal': z, zdot, zddot measured, taken as they are; compensated, z alone is
%   used as for displacement sensors (extrapolating the sampled zdot amplifies the
%   loop at fs/2 enough to destabilise it at 2 kHz, and zddot steps with the held
%   force at every hit);
% - 'displacement': z measured; z, zdot and zddot are the derivatives of the
%   polynomial through the last samples at t_k - T (order 2: the centred
%   differences, a pure delay of T, magnitude errors sin(wT)/(wT) for zdot and
%   (sin(wT/2)/(wT/2))^2 for zddot) or, compensated, at t_k + tau (order NDISP);
% - 'acceleration': zddot measured; Z = Y / (s + wh)^2, V = s Z (drift-free
%   integration: a second-order high-pass s^2/(s + wh)^2 on z and zdot, phase lead
%   2 atan(wh/w), wh = 2 pi loop.sensor_highpass), by the zero-order hold (a sample
%   of zddot, which steps with the held force, stands for its interval: z and zdot
%   come T/2 late); zddot is the sample.  Compensated, z and zdot are extrapolated
%   by tau + T/2 (order NPRED) and zddot is the derivative of zdot's polynomial.
  NPRED = 3;    % ideal and acceleration sensors: cubic extrapolation
  NDISP = 4;    % displacement sensors, compensated: quartic (zddot needs order >= 3)
  T = 1 / loop.fs;
  nm = size (loop.Phi_m, 1);
  kind = fieldor (loop, 'sensors', 'ideal');
  order = fieldor (loop, 'sensor_order', 2);
  fb = fieldor (loop, 'sensor_bandwidth', Inf);
  fh = fieldor (loop, 'sensor_highpass', 0.1);
  comp = fieldor (loop, 'compensate', false);
  % the known delay
  parts = struct ('compute', T, 'zoh', T / 2, 'transport', loop.delay, 'sensor', 0);
  [lp, parts.sensor] = lowpass (order, fb, T);
  tau = parts.compute + parts.zoh + parts.transport + parts.sensor;
  if islogical (comp)
    tc = tau * comp;
  else
    tc = comp;   % a given delay (s)
  end
  switch kind
    case 'ideal'
      nin = 3;
      sel = eye (3);
      est = struct ('A', zeros (0), 'B', zeros (0, 3), 'C', zeros (3, 0), 'D', eye (3));
      if comp ~= 0   % from z alone, as displacement sensors (see the header)
        sel = [1 0 0];
        nin = 1;
        est = poly_fir (NDISP, tc / T, 0:2, T);
      end
    case 'displacement'
      nin = 1;
      sel = [1 0 0];
      if comp ~= 0
        est = poly_fir (NDISP, tc / T, 0:2, T);
      else
        est = poly_fir (2, -1, 0:2, T);
      end
    case 'acceleration'
      nin = 1;
      sel = [0 0 1];
      est = integrator (2 * pi * fh, T);
      if comp ~= 0   % the integrated z, zdot (T/2 late) predicted by tau + T/2
        est.C = est.C(1:2, :);
        est.D = est.D(1:2, :);
        est = series (est, predict_zzd (NPRED, tc / T + 0.5, T));
      end
  end
  % one channel: the measured signals (nin of z, zdot, zddot) -> low-pass -> estimator
  lpn = blk (repmat ({lp}, 1, nin));
  one = series (struct ('A', zeros (0), 'B', zeros (0, 3), 'C', zeros (nin, 0), 'D', sel), ...
                series (lpn, est));
  % nm channels; the inputs and outputs ordered [z1..z_nm; zdot1..; zddot1..]
  S = blk (repmat ({one}, 1, nm));
  P = reshape (reshape (1:3*nm, 3, nm)', [], 1);   % channel-major -> quantity-major
  S.B = S.B(:, P);  S.D = S.D(:, P);
  S.C = S.C(P, :);  S.D = S.D(P, :);
  S.Ts = T;
end

function v = fieldor (s, f, v)
  if isfield (s, f) && ~isempty (s.(f))
    v = s.(f);
  end
end

% Butterworth low-pass of order n at fb Hz, bilinear at T; its analog group delay at 0 Hz
function [lp, d] = lowpass (n, fb, T)
  if isinf (fb)
    lp = struct ('A', zeros (0), 'B', zeros (0, 1), 'C', zeros (1, 0), 'D', 1);
    d = 0;
    return;
  end
  wb = 2 * pi * fb;
  p = wb * exp (1i * pi * (2 * (1:n) + n - 1) / (2 * n));   % left half-plane poles
  d = sum (-real (p) ./ abs (p).^2);
  c = real (poly (p));                 % s^n + c(2) s^(n-1) + ... + c(n+1)
  A = [zeros(n - 1, 1), eye(n - 1); -fliplr(c(2:end))];   % companion form
  B = [zeros(n - 1, 1); 1];
  C = [c(end), zeros(1, n - 1)];       % H = c(n+1) / den: unit gain at 0 Hz
  lp = bilinear (A, B, C, 0, T);
end

% the bilinear (Tustin) transform of a state space (a half-step realisation)
function s = bilinear (A, B, C, D, T)
  n = size (A, 1);
  M = inv (eye (n) - A * T / 2);
  s.A = M * (eye (n) + A * T / 2);
  s.B = M * B * T;
  s.C = C * M;
  s.D = D + C * M * B * T / 2;
end

% drift-free integration of y = zddot: x1 = Y/(s+wh)^2, x2 = s x1; out [z; zdot; zddot],
% by the zero-order hold: a sample of zddot (which steps with the held force at every
% hit) stands for its interval, so z and zdot are T/2 late (a pure delay, magnitude
% error (wT/2)/sin(wT/2)); zddot is the sample itself
function s = integrator (wh, T)
  A = [0 1; -wh^2, -2 * wh];
  E = expm ([A, [0; 1]; 0 0 0] * T);
  s.A = E(1:2, 1:2);
  s.B = E(1:2, 3);
  s.C = [1 0; 0 1; 0 0];
  s.D = [0; 0; 1];
end

% [z; zdot] (or [z; zdot; zddot], zddot unused) -> [z; zdot; zddot] at t_k + a T:
% z and zdot by polynomial extrapolation of order n, zddot the derivative of
% zdot's polynomial (a sampled zddot steps with the held force at every hit)
function s = predict_zzd (n, a, T)
  pz = poly_fir (n, a, 0, T);
  pv = poly_fir (n, a, 0:1, T);
  s = blk ({pz, pv});
end

% FIR: the m-th derivatives (m in ms) at t_k + a T of the polynomial of order n
% through the samples y[k], y[k-1], ..., y[k-n] at t = 0, -T, ..., -n T
function s = poly_fir (n, a, ms, T)
  t = -(0:n)';
  V = t .^ (0:n);                       % V c = y
  W = zeros (numel (ms), n + 1);
  for i = 1:numel (ms)
    m = ms(i);
    e = zeros (1, n + 1);
    for j = m:n
      e(j+1) = prod (j-m+1:j) * a^(j - m);   % d^m/dt^m t^j at a
    end
    W(i, :) = (e / V) / T^m;
  end
  % states y[k-1..k-n]
  s.A = [zeros(1, n); eye(n - 1), zeros(n - 1, 1)];
  s.B = [1; zeros(n - 1, 1)];
  s.C = W(:, 2:end);
  s.D = W(:, 1);
end

% y = s2 (s1 (u))
function s = series (s1, s2)
  n1 = size (s1.A, 1);
  n2 = size (s2.A, 1);
  s.A = [s1.A, zeros(n1, n2); s2.B * s1.C, s2.A];
  s.B = [s1.B; s2.B * s1.D];
  s.C = [s2.D * s1.C, s2.C];
  s.D = s2.D * s1.D;
end

function s = blk (c)
  s = struct ('A', zeros (0), 'B', zeros (0), 'C', zeros (0), 'D', zeros (0));
  for i = 1:numel (c)
    q = c{i};
    s.A = blkdiag (s.A, q.A);
    s.B = blkdiag (s.B, q.B);
    s.C = blkdiag (s.C, q.C);
    s.D = blkdiag (s.D, q.D);
  end
end

%!function y = run_s (S, u)
%! x = zeros (size (S.A, 1), 1);
%! y = zeros (size (S.C, 1), size (u, 2));
%! for k = 1:size (u, 2)
%!   y(:, k) = S.C * x + S.D * u(:, k);
%!   x = S.A * x + S.B * u(:, k);
%! end
%!endfunction

%!function q = polyder_n (p, m)
%! q = p;
%! for i = 1:m
%!   q = polyder (q);
%! end
%!endfunction

%!shared base
%! base = struct ('fs', 1000, 'Phi_m', 1, 'delay', 0, 'sensors', 'ideal', 'compensate', false, ...
%!                'sensor_bandwidth', Inf, 'sensor_order', 2, 'sensor_highpass', 0.1);

%!test
%! % displacement sensors on a sine: the centred differences, one sample late, with
%! % the magnitudes sin(wT)/(wT) and (sin(wT/2)/(wT/2))^2
%! l = setfield (base, 'sensors', 'displacement');
%! [S, tau] = gfst_loop_sensing (l);
%! assert (tau, 1.5e-3, 1e-15);
%! w = 2 * pi * 40; T = 1e-3; k = 0:49; z = sin (w * k * T);
%! y = run_s (S, [z; zeros(2, 50)]);
%! t1 = (k(3:end) - 1) * T;
%! assert (y(1, 3:end), sin (w * t1), 1e-13);
%! assert (y(2, 3:end), w * cos (w * t1) * sin (w * T) / (w * T), 1e-10 * w);
%! assert (y(3, 3:end), -w^2 * sin (w * t1) * (sin (w * T / 2) / (w * T / 2))^2, 1e-8 * w^2);

%!test
%! % compensated: exact for a polynomial of order 4, z, zdot, zddot at t + tau
%! l = setfield (setfield (base, 'sensors', 'displacement'), 'compensate', 2.7e-3);
%! S = gfst_loop_sensing (l);
%! t = (0:9) * 1e-3; p = [3 -2 0.5 1 -0.7];   % polynomial in t / 0.01
%! f = @(t, m) polyval (polyder_n (p, m), t / 0.01) / 0.01^m;
%! y = run_s (S, [f(t, 0); zeros(2, 10)]);
%! ta = t(5:end) + 2.7e-3;
%! assert (y(:, 5:end), [f(ta, 0); f(ta, 1); f(ta, 2)], 1e-9 * max (abs (f (ta, 2))));

%!test
%! % a pure delay compensated: a sine delayed by tau comes back, to O((wT)^5)
%! l = setfield (base, 'compensate', 1.5e-3);
%! S = gfst_loop_sensing (l);
%! w = 2 * pi * 10; T = 1e-3; t = (0:199) * T; tau = 1.5e-3;
%! u = [sin(w * (t - tau)); w * cos(w * (t - tau)); -w^2 * sin(w * (t - tau))];
%! y = run_s (S, u);
%! e = y(:, 10:end) - [sin(w * t(10:end)); w * cos(w * t(10:end)); -w^2 * sin(w * t(10:end))];
%! assert (max (abs (e), [], 2) ./ [1; w; w^2] < [1e-4; 5e-4; 5e-3]);
%! assert (max (abs (e(1, :))) > 1e-7);   % not exact: a sine is not a polynomial

%!test
%! % acceleration sensors: the response to a sine is the high-passed integral,
%! % half a sample late: (iw)^2/(iw + wh)^2 e^(-iwT/2) (1 + O((wT)^2))
%! l = setfield (base, 'sensors', 'acceleration');
%! S = gfst_loop_sensing (l);
%! w = 2 * pi * 5; wh = 2 * pi * 0.1; z = exp (1i * w / 1000);
%! H = S.C * ((z * eye (size (S.A, 1)) - S.A) \ S.B(:, 3)) + S.D(:, 3);
%! hp = (1i * w)^2 / (1i * w + wh)^2 * exp (-1i * w / 2000);
%! assert (H(1:2) ./ ([1; 1i * w] / (1i * w)^2 * hp) - 1, [0; 0], 1e-4);
%! assert (H(3), 1);

%!test
%! % the sensor low-pass: unit gain at 0 Hz, its group delay sqrt(2)/wb for order 2
%! l = setfield (base, 'sensor_bandwidth', 50);
%! [S, tau, p] = gfst_loop_sensing (l);
%! assert (p.sensor, sqrt (2) / (2 * pi * 50), 1e-15);
%! assert (S.C * ((eye (size (S.A, 1)) - S.A) \ S.B) + S.D, eye (3), 1e-12);
%! w = 2 * pi * 2; z = exp (1i * w / 1000);
%! H = S.C(1, :) * ((z * eye (size (S.A, 1)) - S.A) \ S.B(:, 1)) + S.D(1, 1);
%! assert (-angle (H) / w, p.sensor, 2e-3 * p.sensor);
