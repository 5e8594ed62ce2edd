function [H, f, info] = plate_frf_points (sys, meas, t)
% [H, f, info] = plate_frf_points (sys, meas, t): the structural FRF z_m / f_er at the
% measurement rows MEAS of sys.Phi per force sensed at the shakers, measured with the
% shakers attached as a ground test does: one virtual stepped-sine run per shaker
% through the time-domain model (gfst_sscs_ss with outputs [f_er; z_m], first-order
% hold), noise t.noise times each channel's rms on every channel, and per step the
% multi-reference estimate H = Z / F of all runs (gfst_frf_stepped_sine with the sensed
% forces as inputs).  T: fs, f_steps, duration, amplitude, noise, seed (as
% plate_identify_frf).  info.seconds is the length of one run.
  n = numel (sys.m);
  plant = gfst_sscs_ss (sys, meas);
  fcm = gfst_coupled_modes (sys);
  F = cell (1, n);
  Z = cell (1, n);
  for r = 1:n
    [u, ~, steps] = gfst_signal_stepped_sine (t.fs, t.f_steps, 'modes', fcm(fcm < max (t.f_steps)), ...
                                              'duration', t.duration, 'amplitude', t.amplitude, ...
                                              'channels', n, 'active', r);
    y = gfst_ss_simulate (plant, u, t.fs, 'hold', 'foh');
    st = randn ('state');
    randn ('state', t.seed + r);
    y = y + t.noise * randn (size (y)) .* sqrt (mean (y.^2));
    randn ('state', st);
    F{r} = y(:, 1:n);
    Z{r} = y(:, n+1:end);
  end
  [H, f] = gfst_frf_stepped_sine (F, Z, t.fs, steps);
  info.seconds = size (u, 1) / t.fs;
end
