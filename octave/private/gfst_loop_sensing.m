function [S, tau, parts] = gfst_loop_sensing (loop)
% [S, tau, parts] = gfst_loop_sensing (loop): the sensors, estimators and delay
% compensation of a sampled GFST loop (loop.fs > 0) as one discrete system S (fields
% A, B, C, D, Ts) from the sampled [z; zdot; zddot] (3 nm) and the feedthrough
% signals w = F u_c (nm: the held voltages' share of the sampled zddot, F of
% loop.sensor_feedthrough; used by compensated acceleration sensors only, else zero
% columns) to the estimated, and when compensated predicted, [z; zdot; zddot] that
% the force path takes; tau is the loop's own known delay (s) and parts its terms
% (compute, zoh, transport, sensor).  The C design (src/rt_sensing.c) builds the
% same system.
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
% - 'acceleration': zddot measured; drift-free integration Z = H(s) Y / s^2,
%   V = s Z with the phase-corrected high-pass H = s^2 (s + 3 wh) / (s + wh)^3
%   (wh = 2 pi loop.sensor_highpass): H = 1 - 3 (wh/s)^2 + O((wh/s)^3), so in the band
%   a magnitude error 3 (wh/w)^2 and a phase error 8 (wh/w)^3 rad (1.2e-5 and 4e-6
%   deg at 50 Hz for 0.1 Hz), where s^2/(s + wh)^2 leads by 2 atan (wh/w) (0.23 deg:
%   -0.57 % in flutter speed on the plate of gfst_table4); a constant bias gives
%   a constant z, not a drift.  Uncompensated, by the zero-order hold (a sample
%   stands for its interval: the smooth part of zddot comes T/2 late, the part of
%   the held force, which steps at every hit, on time); zddot is the sample.
%   Compensated: a sampled zddot mixes the structure's smooth response with the
%   held voltages' steps w = F u_c (F: the sensors' acceleration per unit voltage
%   step, the plant's feedthrough), and no one integration rule of the samples is
%   exact for both (the ZOH with the prediction lengthened by T/2 left a lag of
%   0.3-0.9 T by mode, +2.5 % in flutter speed at 5 kHz); so g = y - w is
%   integrated by the first-order hold (exact for g linear over a sample), w by the
%   zero-order hold (exact: it is held); the integrated z is then taken as a
%   displacement measurement (z, zdot, zddot from its polynomial at t_k + tau, order
%   NDISP): the integrated zdot and the sampled zddot carry the held voltages'
%   ripple at fs/2, which extrapolating them amplifies (at 2 kHz a root at fs/2
%   grew +610 1/s at 560 m/s); z is smooth.
  NDISP = 4;    % compensated: quartic extrapolation of z (zddot needs order >= 3)
  T = 1 / loop.fs;
  nm = size (loop.Phi_m, 1);
  kind = fieldor (loop, 'sensors', 'ideal');
  order = fieldor (loop, 'sensor_order', 2);
  fb = fieldor (loop, 'sensor_bandwidth', Inf);
  fh = fieldor (loop, 'sensor_highpass', 0.1);
  comp = fieldor (loop, 'compensate', false);
  ft = 0;   % the feedthrough input used (acceleration, compensated)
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
      if comp ~= 0   % [y; w] -> z at t_k, then as a displacement measurement
        nin = 2;
        ft = 1;
        est = series (integrator_split (2 * pi * fh, T), poly_fir (NDISP, tc / T, 0:2, T));
      else
        est = integrator (2 * pi * fh, T);
      end
  end
  % one channel: the measured signals (nin of z, zdot, zddot, w) -> low-pass -> estimator
  lpn = blk (repmat ({lp}, 1, nin));
  sel4 = [sel, zeros(size (sel, 1), 1); zeros(ft, 3), ones(ft, 1)];   % inputs [z zdot zddot w]
  one = series (struct ('A', zeros (0), 'B', zeros (0, 4), 'C', zeros (nin, 0), 'D', sel4), ...
                series (lpn, est));
  % nm channels; the inputs [z1..z_nm; zdot1..; zddot1..; w1..], the outputs the first 3 nm
  S = blk (repmat ({one}, 1, nm));
  P = reshape (reshape (1:4*nm, 4, nm)', [], 1);   % channel-major -> quantity-major
  Q = reshape (reshape (1:3*nm, 3, nm)', [], 1);
  S.B = S.B(:, P);  S.D = S.D(:, P);
  S.C = S.C(Q, :);  S.D = S.D(Q, :);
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

% drift-free integration of y = zddot: x' = Ah x + b y with x1 = Y/(s + wh)^3, x2 = s x1,
% x3 = s^2 x1; Z = (s + 3 wh) x1 = Ci(1,:) x, V = s Z = Ci(2,:) x
function [Ah, b, Ci] = hp_integrator (wh)
  Ah = [0 1 0; 0 0 1; -wh^3, -3 * wh^2, -3 * wh];
  b = [0; 0; 1];
  Ci = [3 * wh, 1, 0; 0, 3 * wh, 1];
end

% uncompensated, by the zero-order hold: a sample of zddot stands for its interval
% (the smooth part of zddot T/2 late); out [z; zdot; zddot], zddot the sample itself
function s = integrator (wh, T)
  [Ah, b, Ci] = hp_integrator (wh);
  [s.A, s.B] = gfst_zoh (Ah, b, T);
  s.C = [Ci; 0 0 0];
  s.D = [0; 0; 1];
end

% compensated: inputs [y; w], g = y - w by the first-order hold (linear between its
% samples: Gam0 g[k-1] + Gam1 (g[k] - g[k-1]) / T over [t_(k-1), t_k]), w (held over
% the sample) by the zero-order hold; out z at t_k from y[k] (states x(t_(k-1)),
% g[k-1], w[k-1])
function s = integrator_split (wh, T)
  [Ah, b, Ci] = hp_integrator (wh);
  % the first-order hold as the zero-order hold of the system extended by g's slope
  [Pe, Ge] = gfst_zoh ([Ah, b; zeros(1, 4)], [0; 0; 0; 1], T);
  Phi = Pe(1:3, 1:3);  G0 = Pe(1:3, 4);  G1 = Ge(1:3);
  M = [Phi, G0 - G1 / T, G0];       % x(t_k) = M [x; g[k-1]; w[k-1]] + (G1/T) g[k]
  Bg = (G1 / T) * [1, -1];          % g[k] = [1 -1] [y; w]
  s.A = [M; zeros(2, 5)];
  s.B = [Bg; 1, -1; 0, 1];
  s.C = Ci(1, :) * M;
  s.D = Ci(1, :) * Bg;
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
%! y = run_s (S, [z; zeros(3, 50)]);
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
%! y = run_s (S, [f(t, 0); zeros(3, 10)]);
%! ta = t(5:end) + 2.7e-3;
%! assert (y(:, 5:end), [f(ta, 0); f(ta, 1); f(ta, 2)], 1e-9 * max (abs (f (ta, 2))));

%!test
%! % a pure delay compensated: a sine delayed by tau comes back, to O((wT)^5)
%! l = setfield (base, 'compensate', 1.5e-3);
%! S = gfst_loop_sensing (l);
%! w = 2 * pi * 10; T = 1e-3; t = (0:199) * T; tau = 1.5e-3;
%! u = [sin(w * (t - tau)); w * cos(w * (t - tau)); -w^2 * sin(w * (t - tau))];
%! y = run_s (S, [u; zeros(1, 200)]);
%! e = y(:, 10:end) - [sin(w * t(10:end)); w * cos(w * t(10:end)); -w^2 * sin(w * t(10:end))];
%! assert (max (abs (e), [], 2) ./ [1; w; w^2] < [1e-4; 5e-4; 5e-3]);
%! assert (max (abs (e(1, :))) > 1e-7);   % not exact: a sine is not a polynomial

%!test
%! % acceleration sensors: the response to a sine is the high-passed integral,
%! % half a sample late: (iw)^2 (iw + 3 wh)/(iw + wh)^3 e^(-iwT/2) (1 + O((wT)^2)),
%! % the high-pass within 3 (wh/w)^2 of 1 in magnitude and 8 (wh/w)^3 rad in phase
%! l = setfield (base, 'sensors', 'acceleration');
%! S = gfst_loop_sensing (l);
%! w = 2 * pi * 5; wh = 2 * pi * 0.1; z = exp (1i * w / 1000);
%! H = S.C * ((z * eye (size (S.A, 1)) - S.A) \ S.B(:, 3)) + S.D(:, 3);
%! hp = (1i * w)^2 * (1i * w + 3 * wh) / (1i * w + wh)^3;
%! assert (H(1:2) ./ ([1; 1i * w] / (1i * w)^2 * hp * exp (-1i * w / 2000)) - 1, [0; 0], 1e-4);
%! assert (H(3), 1);
%! assert (abs (hp) - 1, 3 * (wh / w)^2, 0.1 * 3 * (wh / w)^2);
%! assert (abs (angle (hp)) < 8 * (wh / w)^3 * 1.1);
%! assert (abs (angle (hp)) > 8 * (wh / w)^3 * 0.9);

%!test
%! % compensated acceleration sensors: zddot = g + w, g linear in t, w held steps (the
%! % voltages' share, given as the w input): z at t_k is the exact high-passed double
%! % integral, computed here independently as a sum of responses to a ramp and steps
%! l = setfield (setfield (setfield (base, 'sensors', 'acceleration'), 'compensate', realmin), ...
%!               'sensor_highpass', 2);
%! S = gfst_loop_sensing (l);
%! T = 1e-3; wh = 2 * pi * 2; n = 30; t = (0:n-1) * T;
%! Ah = [0 1 0; 0 0 1; -wh^3, -3 * wh^2, -3 * wh]; b = [0; 0; 1]; c = [3 * wh, 1, 0];
%! randn ('state', 7);
%! g1 = -40; w = [0, cumsum(randn (1, n - 1))];   % w held over [t_k, t_(k+1)); g(0) = 0
%! y = run_s (S, [zeros(2, n); g1 * t + w; w]);
%! zr = zeros (1, n);
%! for k = 1:n
%!   E = expm ([Ah, b, zeros(3, 1); zeros(1, 4), 1; zeros(1, 5)] * t(k));
%!   x = E(1:3, 5) * g1;                            % the ramp from t = 0
%!   for j = 1:k-1                                  % the steps of w at t_j
%!     Es = expm ([Ah, b; zeros(1, 4)] * (t(k) - t(j)));
%!     x = x + Es(1:3, 4) * (w(j) - [0, w](j));
%!   end
%!   zr(k) = c * x;
%! end
%! % two discretisations (C's Pade ZOH against expm) that agree to rounding per step; z
%! % is a small difference of the states, so 30 steps leave ~1e-12 of max |z|
%! assert (y(1, :), zr, 1e-11 * max (abs (zr)));

%!test
%! % the sensor low-pass: unit gain at 0 Hz, its group delay sqrt(2)/wb for order 2
%! l = setfield (base, 'sensor_bandwidth', 50);
%! [S, tau, p] = gfst_loop_sensing (l);
%! assert (p.sensor, sqrt (2) / (2 * pi * 50), 1e-15);
%! assert (S.C * ((eye (size (S.A, 1)) - S.A) \ S.B) + S.D, [eye(3), zeros(3, 1)], 1e-12);
%! w = 2 * pi * 2; z = exp (1i * w / 1000);
%! H = S.C(1, :) * ((z * eye (size (S.A, 1)) - S.A) \ S.B(:, 1)) + S.D(1, 1);
%! assert (-angle (H) / w, p.sensor, 2e-3 * p.sensor);
