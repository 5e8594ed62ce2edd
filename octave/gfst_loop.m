% -*- texinfo -*-
% @deftypefn {} {@var{loop} =} gfst_loop (@var{sys}, @var{meas}, @var{rfa}, @var{ctrl}, @var{name}, @var{value}, @dots{})
% The ground flutter simulation test (GFST) loop (paper sections 4.4-4.5).
%
% Sensors measure z_m = Phi(@var{meas},:) q at the measurement points; the
% condensed aerodynamic force f_e = q_inf Q_em(p) z_m of the RFA @var{rfa}
% (Eq. 32-33, n_exc x n_meas, from @code{gfst_rfa} of @code{gfst_condensed_aero})
% plus white noise goes to the force controller; its voltages u_c drive the
% shakers of @var{sys} (@code{gfst_sscs}), whose forces f_er act on the structure
% (Eq. 16-18, 35-36), and the loop closes.
%
% @var{ctrl} is a controller struct with fields @code{A}, @code{B}, @code{C},
% @code{D} (a state space from f_e to u_c, n_exc each, e.g. from the
% controllers' functions; a control-package @code{ss} or @code{tf} object too), or @code{'ideal'} (f_er = f_e exactly: the structure
% alone under the condensed forces, the ideal test) or @code{'open'} (u_c = f_e,
% no control).  An unstable controller gives the warning
% @code{gfst:unstableController} and is used as it is.
%
% Options: @code{'b'} reference semichord of the RFA [1], @code{'rho'} air
% density [1.225], @code{'noise'} standard deviation of the white noise added to
% each f_e, N [1], @code{'seed'} [0], @code{'delay'} a transport delay in the
% force path, s [0], @code{'dt'} the RK4 step [1e-4], @code{'tf'} the length of a
% run [2], @code{'fs'}, Hz [0]: when positive, the force path runs sampled, as
% on a rig: the condensed force and the controller in series, discretised at fs
% with a zero-order hold on the measured [z_m; zdot_m; zddot_m]
% (@code{gfst_rt_discretise}, the system of the C real-time step), their output
% u_c applied one sample later (@code{'compute_delay'}, true [the default]; false
% is refused: a sample computed and applied at the same instant makes an
% algebraic loop across the sample hit); 1/fs must be a multiple of @code{dt}.
% A discrete controller (field @code{Ts} > 0, without fs) must have a sample time
% that @code{dt} divides; it runs with a one-sample compute delay.
%
% Model error: @code{'plant', sys_p} (a @code{gfst_sscs} system with as many shakers) is
% the structure the loop simulates, while @var{sys}, @var{rfa} and @var{ctrl} stay the
% design (the condensation and the controllers built from the design model);
% @code{'plant_meas'} gives the sensors' DOFs in the plant (default @var{meas}, as many).
% Then @code{loop.sys} and @code{loop.meas} are the plant's and @code{loop.design} holds
% the design's @code{sys} and @code{meas}.  @code{gfst_model_error} runs the ideal case
% of this over random plants.
%
% Sensors and delay compensation (sampled path, fs > 0, only):
% @code{'sensors'}: @code{'ideal'} [the default: exact z, zdot, zddot at the
% samples], @code{'displacement'} (z measured; zdot and zddot the derivatives of
% the polynomial through the last three samples at their centre: a pure delay of
% one sample, magnitude errors sin(wT)/(wT) and (sin(wT/2)/(wT/2))^2, T = 1/fs) or
% @code{'acceleration'} (zddot measured; z and zdot by drift-free integration,
% H(s) Y/s^2 with the phase-corrected high-pass H = s^2 (s + 3 wh)/(s + wh)^3:
% in the band a magnitude error 3 (wh/w)^2 and a phase error 8 (wh/w)^3 rad,
% 1.2e-5 and 4e-6 deg at 50 Hz for the default corner, where the plain
% s^2/(s + wh)^2 leads by 2 atan(wh/w), 0.23 deg, worth -0.57 % in flutter speed
% on the plate of gfst_table4; uncompensated, by the zero-order hold: the smooth
% part of zddot half a sample late);
% @code{'sensor_noise'} the standard deviation of white noise on each measured
% signal, held over a sample [0]; @code{'sensor_bandwidth'} the corner of the
% sensors' Butterworth low-pass, Hz [Inf: none], of order @code{'sensor_order'}
% [2] (bilinear at fs; its group delay is sqrt(2)/(2 pi bandwidth) for order 2);
% @code{'sensor_highpass'} the corner wh/(2 pi) of the integration of
% accelerations, Hz [0.1].
% @code{'compensate'}: false [default], true (the loop's own known delay:
% @code{gfst_loop_delay (loop)}, the compute delay 1/fs, the hold 1/(2 fs),
% @code{'delay'} and the sensor low-pass), or a delay in seconds (e.g. one measured
% by @code{gfst_loop_delay (loop, V, band)}).  The measured signals are predicted
% by that delay: the estimators evaluate the polynomial through the last five
% samples of z at t + tau (Horiuchi's polynomial extrapolation; exact for
% polynomials of order 4, error O((wT)^5) for a sine), and the force path's own
% states (RFA lags, controller) take the first-order hold of their predicted input
% (a held input reaches them half a sample late).  Prediction was chosen over a
% phase lead fitted into the controller because it needs no band, works for the
% ideal and open loops alike and becomes exact as fs grows.  Estimators' error at
% 50 Hz against the signal tau later: zdot 0.3 % and zddot 2.4 % at 2 kHz, 0.01 %
% and 0.15 % at 5 kHz.
% Compensated acceleration sensors: a sampled zddot holds the structure's smooth
% response plus the steps of the held voltages, F u_c, and no rule integrating the
% samples alone is exact for both (the zero-order hold with a prediction T/2
% longer left a mode-dependent lag of 0.3-0.9 T: +2.5 % in flutter speed at
% 5 kHz); so the estimator subtracts F u_c (u_c its own output), integrates the
% rest by the first-order hold and F u_c by the zero-order hold, both exact, and
% predicts the integrated z as a displacement measurement.
% @code{'sensor_feedthrough'}: F, the step of zddot at the sensors per unit
% voltage step (sensors x shakers: the accelerance's direct term, as the
% high-frequency mass line of a ground-test FRF gives it), true [default] (the
% loop's own: Phi_m Mq^-1 Phi_e' for the ideal loop, the SSCS's with shakers, the
% design's with @code{'plant'}), false (none) or a matrix.
% Valid range of the compensation: the structure's highest mode below fs/10,
% where the prediction's error on z reaches 24 % (17 % for the plate's 187 Hz mode
% at 2 kHz, which stays stable; at 1 kHz, fs/5.4, it is 410 % and the loop goes
% unstable in that mode at any speed; uncompensated, the 1.5 ms delay itself makes
% that mode flutter at 60 % of the flutter speed): beyond it @code{gfst_loop} warns
% @code{gfst:compensationRange}.  (For tau = 1.5/fs the quartic's gain at fs/2
% is 68.)  A sensor low-pass well below fs/2 makes the prediction longer and can
% destabilise a mode near it (2 kHz with a 400 Hz low-pass: a 300 Hz root).  Measured on the plate of gfst_table4 (highest mode
% 187 Hz), compensated, against the continuous ideal loop in flutter speed and
% frequency: displacement sensors +0.015 / +0.054 % at 2 kHz, -0.010 / +0.020 % at
% 5 kHz (uncompensated +4.6 and +10.1 %); acceleration sensors +0.14 / +0.09 % at
% 2 kHz, +0.010 / +0.025 % at 5 kHz (uncompensated +5.2 and +10.5 %); at 1 kHz
% (beyond the range) unstable.  The real-time step runs the same system
% (@code{gfst_rt_run}; designed in C by @code{gfst_rt_create}, include/gfst/rt.h).
%
% @var{loop} keeps these (fields @code{sys}, @code{meas}, @code{Phi_m},
% @code{rfa}, @code{ctrl}, @code{mode}, and the options); the diagram at a speed
% V is @code{gfst_loop_diagram}, flutter is @code{gfst_loop_flutter}, and the
% closed-loop eigenvalues are @code{gfst_loop_eig}.
% @seealso{gfst_loop_diagram, gfst_loop_flutter, gfst_loop_eig, gfst_loop_delay, gfst_sscs, gfst_rfa}
% @end deftypefn

function loop = gfst_loop (sys, meas, rfa, ctrl, varargin)
  fn = 'gfst_loop';
  if nargin < 4 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_loop');
  end
  sys = gfst_validate_sys (fn, 'sys', sys);
  ndof = size (sys.Phi, 1);
  gfst_check (fn, 'meas', meas, 'real', 'vector', 'integer', 'range', [1 ndof]);
  nexc = numel (sys.m);
  Phi_m = full (sys.Phi(meas(:), :));
  gfst_loop_rfa_arg (fn, 'rfa', rfa, nexc, numel (meas));
  loop = struct ('sys', sys, 'meas', meas(:)', 'Phi_m', Phi_m, ...
                 'rfa', struct ('A0', rfa.A0, 'A1', rfa.A1, 'A2', rfa.A2, 'D', rfa.D, ...
                                'E', rfa.E, 'R', rfa.R), ...
                 'ctrl', [], 'mode', '', 'b', 1, 'rho', 1.225, 'noise', 1, 'seed', 0, ...
                 'delay', 0, 'dt', 1e-4, 'tf', 2, 'fs', 0, 'compute_delay', true);
  if ischar (ctrl)
    if ~any (strcmp (ctrl, {'ideal', 'open'}))
      error ('gfst:badValue', '%s: ctrl must be a controller struct, ''ideal'' or ''open'' (got ''%s'')', fn, ctrl);
    end
    loop.mode = ctrl;
  else
    ctrl = gfst_validate_ctrl (fn, 'ctrl', ctrl, nexc);
    c = struct ('A', ctrl.A, 'B', ctrl.B, 'C', ctrl.C, 'D', ctrl.D, 'Ts', 0);
    if isfield (ctrl, 'Ts') && ~isempty (ctrl.Ts)
      gfst_check (fn, 'ctrl.Ts', ctrl.Ts, 'real', 'scalar', 'finite', 'nonnegative');
      c.Ts = ctrl.Ts;
    end
    loop.ctrl = c;
    loop.mode = 'ctrl';
  end
  o = gfst_opts (fn, struct ('b', 1, 'rho', 1.225, 'noise', 1, 'seed', 0, 'delay', 0, 'dt', 1e-4, ...
                             'tf', 2, 'fs', 0, 'compute_delay', true, 'sensors', 'ideal', ...
                             'sensor_noise', 0, 'sensor_bandwidth', Inf, 'sensor_order', 2, ...
                             'sensor_highpass', 0.1, 'compensate', false, 'sensor_feedthrough', true, ...
                             'plant', [], 'plant_meas', []), varargin);
  if ~isempty (o.plant)
    loop = with_plant (fn, loop, o.plant, o.plant_meas);
  elseif ~isempty (o.plant_meas)
    error ('gfst:badValue', '%s: plant_meas needs plant', fn);
  end
  for key = {'b', 'rho', 'dt', 'tf'}
    gfst_check (fn, key{1}, o.(key{1}), 'real', 'scalar', 'finite', 'positive');
  end
  for key = {'noise', 'delay', 'fs'}
    gfst_check (fn, key{1}, o.(key{1}), 'real', 'scalar', 'finite', 'nonnegative');
  end
  gfst_check (fn, 'seed', o.seed, 'real', 'scalar', 'integer', 'nonnegative');
  v = o.compute_delay;
  if ~(isscalar (v) && (islogical (v) || isnumeric (v)) && any (v == [0 1]))
    error ('gfst:badValue', '%s: compute_delay must be true or false', fn);
  end
  for key = {'b', 'rho', 'noise', 'seed', 'delay', 'dt', 'tf', 'fs'}
    loop.(key{1}) = double (o.(key{1}));
  end
  loop.compute_delay = logical (v);
  loop = gfst_loop_sensor_opts (fn, loop, o);
  loop = gfst_validate_loop (fn, 'loop', loop);
  if loop.fs > 0 && loop.compensate ~= 0
    % the prediction's valid range: the highest mode below fs/10 (there its error on z
    % is 24 %; at fs/5.4 it is 410 % and the loop goes unstable in that mode)
    fmax = sqrt (max (real (eig (loop.sys.Kq, loop.sys.Mq)))) / (2 * pi);
    if fmax > loop.fs / 10
      warning ('gfst:compensationRange', ...
               '%s: compensate: the structure''s highest mode (%.4g Hz) is above fs/10 (%.4g Hz): the prediction over the loop delay amplifies it and can destabilise the loop; raise fs to at least %.4g Hz', ...
               fn, fmax, loop.fs / 10, 10 * fmax);
    end
  end
  if loop.fs > 0
    r = 1 / (loop.fs * loop.dt);
    if abs (r - round (r)) > 1e-9 * r || round (r) < 1
      error ('gfst:badValue', '%s: dt (%g) must divide the sample time 1/fs (%g s)', fn, loop.dt, 1 / loop.fs);
    end
    if strcmp (loop.mode, 'ctrl') && loop.ctrl.Ts > 0
      error ('gfst:badValue', '%s: give either fs or a discrete controller (ctrl.Ts), not both', fn);
    end
    if ~loop.compute_delay
      error ('gfst:unsupported', '%s: compute_delay false with fs > 0 is not supported (a force computed and applied at the same sample hit is an algebraic loop across the hit; a rig needs at least one sample)', fn);
    end
  end
  if strcmp (loop.mode, 'ctrl')
    Ts = loop.ctrl.Ts;
    if Ts > 0 && abs (Ts / loop.dt - round (Ts / loop.dt)) > 1e-9 * Ts / loop.dt
      error ('gfst:badValue', '%s: dt (%g) must divide the sample time ctrl.Ts (%g)', fn, loop.dt, Ts);
    end
    if Ts > 0
      unstable = any (abs (eig (loop.ctrl.A)) >= 1);
    else
      unstable = any (real (eig (loop.ctrl.A)) >= 0);
    end
    if unstable
      warning ('gfst:unstableController', ...
               '%s: the controller ctrl is unstable (a pole on or beyond the stability boundary); the loop uses it as it is', fn);
    end
  end
end

function loop = with_plant (fn, loop, plant, pm)
% the structure simulated is the plant; the design's system is kept beside it
  plant = gfst_validate_sys (fn, 'plant', plant);
  nexc = numel (loop.sys.m);
  if numel (plant.m) ~= nexc
    error ('gfst:badSize', '%s: plant must have as many shakers as sys (%d)', fn, nexc);
  end
  if isempty (pm)
    pm = loop.meas;
  end
  gfst_check (fn, 'plant_meas', pm, 'real', 'vector', 'integer', 'range', [1 size(plant.Phi, 1)]);
  if numel (pm) ~= numel (loop.meas)
    error ('gfst:badSize', '%s: plant_meas must hold as many sensors as meas (%d)', fn, numel (loop.meas));
  end
  loop.design = struct ('sys', loop.sys, 'meas', loop.meas);
  loop.sys = plant;
  loop.meas = pm(:)';
  loop.Phi_m = full (plant.Phi(pm(:), :));
end

%!shared sys, rfa
%! mdl = gfst_modal_from_modes ([3 7], [0.01 0.01], [1 0.4; 0.5 -1; 0.2 0.9]);
%! sh = gfst_shaker ([0.1 0.2], [2000 3000], [1 2], [1 1]);
%! sys = gfst_sscs (mdl, sh, [1 2]);
%! rfa = struct ('A0', [1 0 0; 0 1 0], 'A1', zeros (2, 3), 'A2', zeros (2, 3), ...
%!               'D', zeros (2, 1), 'E', zeros (1, 3), 'R', -1);

%!test
%! loop = gfst_loop (sys, [1 2 3], rfa, 'ideal', 'b', 0.3, 'noise', 0.5);
%! assert (loop.Phi_m, sys.Phi([1 2 3], :));
%! assert ([loop.b loop.noise loop.dt loop.tf loop.delay], [0.3 0.5 1e-4 2 0]);
%! assert (loop.mode, 'ideal');
%! c = struct ('A', -eye (2), 'B', eye (2), 'C', eye (2), 'D', zeros (2));
%! loop = gfst_loop (sys, [1 2 3], rfa, c);
%! assert (loop.mode, 'ctrl');
%! assert (loop.ctrl.A, -eye (2));

%!test
%! % a control-package ss object is taken as the controller it realises
%! if ~isempty (pkg ('list', 'control'))
%!   pkg load control
%!   c = struct ('A', [-3 1; 0 -5], 'B', [1 0; 0 2], 'C', [1 0; 1 1], 'D', 0.5 * eye (2));
%!   l1 = gfst_loop (sys, [1 2 3], rfa, c);
%!   l2 = gfst_loop (sys, [1 2 3], rfa, ss (c.A, c.B, c.C, c.D));
%!   assert (gfst_loop_eig (l2, 20), gfst_loop_eig (l1, 20), 1e-10);
%! else
%!   disp ('control package not installed: ss controller not tested');
%! end

%!warning <unstable> gfst_loop (sys, [1 2 3], rfa, struct ('A', eye (2), 'B', eye (2), 'C', eye (2), 'D', zeros (2)));

%!test
%! % an unstable controller is used as it is (after the warning): its poles at
%! % +1 stay in the loop when its output does not reach the plant (C = 0)
%! warning ('off', 'gfst:unstableController', 'local');
%! c = struct ('A', eye (2), 'B', eye (2), 'C', zeros (2), 'D', eye (2));
%! loop = gfst_loop (sys, [1 2 3], rfa, c, 'b', 0.3);
%! lam = gfst_loop_eig (loop, 1);
%! assert (sum (abs (lam - 1) < 1e-9), 2);
%!error <rfa.A0 must be 2 x 2> gfst_loop (sys, [1 2], rfa, 'ideal')
%!error <ctrl.B must be 1 x 2> gfst_loop (sys, [1 2 3], rfa, struct ('A', -1, 'B', 1, 'C', [1; 1], 'D', eye (2)))
%!error <ctrl must be a controller struct, 'ideal' or 'open'> gfst_loop (sys, [1 2 3], rfa, 'closed')
%!error <dt \(0.003\) must divide the sample time ctrl.Ts> gfst_loop (sys, [1 2 3], rfa, struct ('A', 0.5 * eye (2), 'B', eye (2), 'C', eye (2), 'D', zeros (2), 'Ts', 0.01), 'dt', 0.003, 'tf', 0.3)
%!error <dt \(0.003\) must divide loop.tf|loop.dt \(0.003\) must divide> gfst_loop (sys, [1 2 3], rfa, 'open', 'dt', 0.003)
%!error <dt \(0.0001\) must divide the sample time 1/fs> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 3000)
%!error <compute_delay false with fs> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'compute_delay', false)
%!error <compute_delay must be true or false> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'compute_delay', 2)
%!error <b must be positive> gfst_loop (sys, [1 2 3], rfa, 'open', 'b', 0)
%!error <sensors must be> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'sensors', 'laser')
%!error <need the sampled force path> gfst_loop (sys, [1 2 3], rfa, 'open', 'sensors', 'displacement')
%!error <need the sampled force path> gfst_loop (sys, [1 2 3], rfa, 'open', 'compensate', true)
%!error <compensate must be> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'compensate', -1)
%!error <sensor_bandwidth \(600 Hz\) must be below fs/2> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'sensor_bandwidth', 600)
%!error <sensor_order must lie in> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'sensor_order', 0)
%!warning <highest mode \(7 Hz\) is above fs/10> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 50, 'compensate', true);
%!test
%! % just inside the valid range (7 Hz < fs/10 = 8 Hz): no warning
%! lastwarn ('');
%! gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 80, 'dt', 1 / 80, 'tf', 1, 'compensate', true);
%! assert (lastwarn (), '');
%!test
%! % the feedthrough: the SSCS's (with shakers), the structure's alone for the ideal loop,
%! % its step response of zddot to a voltage step by the state space
%! lo = gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'sensors', 'acceleration');
%! li = gfst_loop (sys, [1 2 3], rfa, 'ideal', 'fs', 1000, 'sensors', 'acceleration');
%! assert (li.sensor_feedthrough, sys.Phi([1 2 3], :) * (sys.Mq \ sys.Phi_e'), 1e-12);
%! assert (size (lo.sensor_feedthrough), [3 2]);
%! assert (norm (lo.sensor_feedthrough - li.sensor_feedthrough) > 1e-3 * norm (li.sensor_feedthrough));
%! l0 = gfst_loop (sys, [1 2 3], rfa, 'ideal', 'fs', 1000, 'sensor_feedthrough', false);
%! assert (l0.sensor_feedthrough, zeros (3, 2));
%!error <sensor_feedthrough must be true, false or a real 3 x 2 matrix> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'sensor_feedthrough', ones (2, 3))
%!error <sensor_noise must not be negative> gfst_loop (sys, [1 2 3], rfa, 'open', 'fs', 1000, 'sensor_noise', -1)

%!function lam = gfst_eig1 (loop, V)
%!  lam = gfst_loop_eig (loop, V);
%!  lam = lam(imag (lam) > 2 * pi * 8 & imag (lam) < 2 * pi * 20);
%!  [~, i] = max (real (lam));
%!  lam = lam(i);
%!endfunction

%!test
%! % compensation: the sampled loop's roots back on the continuous loop's.  A
%! % 12 Hz mode sampled at 500 Hz (wT = 0.15, as 50 Hz at 2 kHz): uncompensated
%! % the delay moves its root by ~10 % of its damping-scale, compensated < 1e-3
%! mdl = gfst_modal_from_modes ([4 12], [0.02 0.02], [1 0.4; 0.5 -1; 0.2 0.9]);
%! s2 = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [2000 3000], [1 2], [1 1]), [1 2]);
%! r2 = struct ('A0', [-0.2 0.1 0; 0.05 -0.1 0.2], 'A1', [-0.1 0 0; 0 -0.05 0], ...
%!              'A2', -0.01 * [1 0 0; 0 1 0], 'D', [0.1; -0.2], 'E', [0.3 0 0.1], 'R', -0.5);
%! o = {'b', 0.2, 'dt', 2e-3, 'tf', 0.5};
%! V = 30;
%! l0 = gfst_eig1 (gfst_loop (s2, [1 2 3], r2, 'ideal', o{:}), V);
%! for kind = {'ideal', 'displacement', 'acceleration'}
%!   lu = gfst_eig1 (gfst_loop (s2, [1 2 3], r2, 'ideal', o{:}, 'fs', 500, 'sensors', kind{1}), V);
%!   lc = gfst_eig1 (gfst_loop (s2, [1 2 3], r2, 'ideal', o{:}, 'fs', 500, 'sensors', kind{1}, ...
%!                              'compensate', true, 'sensor_highpass', 0.01), V);
%!   assert (abs (lc - l0) < 0.1 * abs (lu - l0));
%! end
%!error <meas> gfst_loop (sys, [1 9], rfa, 'open')
%!error <unknown option 'speed'> gfst_loop (sys, [1 2 3], rfa, 'open', 'speed', 3)
%!error <loop.delay \(1e\+09 s\) must be below the length of a run> gfst_loop (sys, [1 2 3], rfa, 'open', 'delay', 1e9)

%!test
%! % a plant beside the design: the loop simulates the plant (the same as a loop built on
%! % it), and the design is kept; the plant here: 10 % heavier modes, 3 modes, other DOFs
%! mdl_p = gfst_modal_from_modes ([2.8 6.5 11], [0.01 0.01 0.01], [0.9 0.4 0.1; 0.5 -1 0.3; 0.2 0.9 1; 0.1 0.1 0.1]);
%! sys_p = gfst_sscs (mdl_p, gfst_shaker ([0.1 0.2], [2000 3000], [1 2], [1 1]), [1 2]);
%! c = struct ('A', -eye (2), 'B', eye (2), 'C', eye (2), 'D', zeros (2));
%! for ctrl = {'ideal', c}
%!   l1 = gfst_loop (sys, [1 2 3], rfa, ctrl{1}, 'plant', sys_p, 'plant_meas', [1 2 4]);
%!   l2 = gfst_loop (sys_p, [1 2 4], rfa, ctrl{1});
%!   assert (l1.design.sys, sys);
%!   assert (l1.design.meas, [1 2 3]);
%!   assert (l1.Phi_m, sys_p.Phi([1 2 4], :));
%!   assert (gfst_loop_eig (l1, 20), gfst_loop_eig (l2, 20));
%!   l3 = gfst_loop (sys, [1 2 3], rfa, ctrl{1});
%!   assert (max (abs (gfst_loop_eig (l3, 20)(1:4) - gfst_loop_eig (l1, 20)(1:4))) > 0.1);
%! end
%!error <plant must have as many shakers> gfst_loop (sys, [1 2 3], rfa, 'ideal', 'plant', gfst_sscs (gfst_modal_from_modes (3, 0.01, [1; 1]), gfst_shaker (0.1, 2000, 1, 1), 1))
%!error <plant_meas must hold as many sensors> gfst_loop (sys, [1 2 3], rfa, 'ideal', 'plant', sys, 'plant_meas', [1 2])
%!error <plant_meas needs plant> gfst_loop (sys, [1 2 3], rfa, 'ideal', 'plant_meas', [1 2])
