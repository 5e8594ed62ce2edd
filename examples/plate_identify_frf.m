function [H, f, info] = plate_identify_frf (sys, t)
% [H, f, info] = plate_identify_frf (sys, t): the n x n force FRF u_c -> f_er of the
% shaker-structure system SYS measured as the paper does (section 3.2): one virtual
% stepped-sine run per shaker through the time-domain model (gfst_sscs_ss,
% gfst_ss_simulate with a first-order hold), force-sensor noise, and the FRF of each
% step (gfst_frf_stepped_sine).  T holds the test settings: fs (Hz), f_steps (Hz),
% duration and amplitude ([near-mode, elsewhere] as gfst_signal_stepped_sine),
% noise (fraction of each channel's rms) and seed.  info.rel_err is the rms error
% of H against the model's exact FRF (gfst_force_frf), info.seconds the run length.
  n = numel (sys.m);
  plant = gfst_sscs_ss (sys);
  fcm = gfst_coupled_modes (sys);
  u = cell (1, n);
  y = cell (1, n);
  for r = 1:n
    [u{r}, ~, steps] = gfst_signal_stepped_sine (t.fs, t.f_steps, 'modes', fcm(fcm < max (t.f_steps)), ...
                                                 'duration', t.duration, 'amplitude', t.amplitude, ...
                                                 'channels', n, 'active', r);
    y{r} = gfst_ss_simulate (plant, u{r}, t.fs, 'hold', 'foh');
    st = randn ('state');
    randn ('state', t.seed + r);
    y{r} = y{r} + t.noise * randn (size (y{r})) .* sqrt (mean (y{r}.^2));
    randn ('state', st);
  end
  [H, f] = gfst_frf_stepped_sine (u, y, t.fs, steps);
  G = gfst_force_frf (sys, f);
  info.rel_err = sqrt (sum (abs (H(:) - G(:)).^2) / sum (abs (G(:)).^2));
  info.seconds = size (u{1}, 1) / t.fs;
  info.coupled_hz = fcm;
  info.nstates = size (plant.A, 1);
end
