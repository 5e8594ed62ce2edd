% Virtual force-FRF tests of the shaker-structure coupling system (paper section 3.1.4
% and 3.2, Figures 8, 9 and 12): the excitation signals of the paper run through the
% coupled system's state space (exact first-order-hold discretisation), force-sensor
% noise is added, the FRFs u_c -> f_er are estimated (H1 or stepped sine) and plotted
% against the model gfst_force_frf, with the amplifier's low-frequency corner.
% Run from examples/:  octave-cli --no-history virtual_fft_test.m

% ---- Assumed values (the paper gives the beam, sensors, shakers and gains; the
% ---- positions, damping, band and noise are not in the text) ----------------------
beam.L = 0.550; beam.b = 0.030; beam.h = 0.0048;   % cantilever, m (paper 3.1.1)
beam.E = 70e9; beam.rho = 2700;                    % aluminium (assumed typical values)
beam.ne = 40;                                      % Euler-Bernoulli elements (as beam_two_shakers.m)
beam.zeta = 0.01;                                  % modal damping of the bare beam (assumed)
beam.nmodes = 10;
acc_x = [0.150 0.300 0.450 0.540];                 % four PCB 333B30, 5.0 g each (positions assumed)
m_acc = 0.005;
shaker_x = [0.500 0.200];                          % shaker 1 outer, shaker 2 inner (assumed)
m_force = 0.023;                                   % Kistler 9712B250 force sensors, 23 g each
% Table 1: TIRA S511-M (outer) and TIRA TV 51110-M (inner)
m_c = [0.153 0.238]; k_c = [6340.5 8439.8]; c_c = [2.056 3.048];
gain_db = [28.4 26.7];                             % beam amplifier gains (paper)
fa_hz = 5;                                         % TIRA amplifier corner (about 5 Hz)
% Burst random test: 10 s frames repeated 15 times, H1 (paper)
fs = 2048; T_frame = 10; n_frames = 15;
burst_fraction = 0.5;                              % burst on for 5 s, then 5 s to decay (assumed)
band = [1 200];                                    % excitation band, Hz (assumed)
u_rms = 0.2;                                       % V (assumed)
snr_db = 50;                                       % force-sensor noise below the signal rms (assumed)
f_plot = [0 100];                                  % Hz, Figures 8 and 9
% Plate (Figure 12): the assumed plate of paper_plate.m, shared by the plate examples
P = paper_plate ();
plate.corners = P.corners;
plate.t = P.thick; plate.E = P.E; plate.nu = P.nu; plate.rho = P.rho;
plate.nx = P.nx; plate.ny = P.ny; plate.nmodes = P.nmodes; plate.zeta = P.zeta;
plate.shaker_xy = P.xy_exc;
plate.m_c = P.m_c; plate.k_c = P.k_c; plate.c_c = P.c_c;
plate.gain_db = P.gain_db;                         % plate amplifier gains (paper)
plate.f_steps = 1:0.1:60;                          % stepped sine, 0.1 Hz steps (paper)
plate.duration = [1 3]; plate.amplitude = [0.1 0.3];   % s, V (paper)
plate.settle = 0.5;                                % fraction of each step skipped (assumed)
% -----------------------------------------------------------------------------------

example_path ();   % ../octave, or the installed package
warning ('off', 'Octave:gnuplot-graphics');
set (0, 'defaultaxesfontsize', 8, 'defaulttextfontsize', 8);
outdir = '../out';

% ---- Beam: FE model, modes ------------------------------------------------------
[M, K, rows] = beam_matrices (beam, acc_x, m_acc, shaker_x, m_force);
mdl = gfst_modal (M, K, beam.nmodes, beam.zeta);
fprintf ('Beam %g x %g x %g mm, %d planar elements (gfst_fe_beam), %d modes, zeta %.3g\n', ...
         1000 * beam.L, 1000 * beam.b, 1000 * beam.h, beam.ne, beam.nmodes, beam.zeta);
fprintf ('Virtual test: burst random %g s x %d at %g Hz (burst %.0f %%, %g-%g Hz, %.2g V rms), force noise %g dB down, H1\n\n', ...
         T_frame, n_frames, fs, 100 * burst_fraction, band(1), band(2), u_rms, snr_db);
systems = {1, 2, [1 2]};
labels = {'shaker 1 (outer)', 'shaker 2 (inner)', 'shakers 1 and 2'};
fprintf ('  %-18s  %s\n', 'system', 'modes: f (Hz) / zeta (%)');
fprintf ('  %-18s  %s\n', 'beam alone', sprintf ('%7.2f / %4.2f  ', [mdl.freq_hz(1:3)'; 100 * mdl.zeta(1:3)']));
for s = 1:3
  sys = coupled (mdl, m_c, k_c, c_c, gain_db, fa_hz, rows, systems{s});
  [fc, zc] = gfst_coupled_modes (sys);
  fprintf ('  %-18s  %s\n', labels{s}, sprintf ('%7.2f / %4.2f  ', [fc(1:3)'; 100 * zc(1:3)']));
end
fprintf ('\n');

% ---- Figure 8: single-shaker systems ------------------------------------------------
h8 = figure ('visible', 'off');
for s = 1:2
  sys = coupled (mdl, m_c, k_c, c_c, gain_db, fa_hz, rows, s);
  sys0 = coupled (mdl, m_c, k_c, c_c, gain_db, 0, rows, s);
  [H, coh, f] = burst_random_test (sys, fs, T_frame, n_frames, burst_fraction, band, u_rms, snr_db, s);
  G = gfst_force_frf (sys, f); G0 = gfst_force_frf (sys0, f);
  name = sprintf ('G_{c%d%d} (shaker %d alone)', s, s, s);
  fprintf ('Figure 8, %s:\n', labels{s});
  report (f, H, coh, G, {sprintf('G%d%d', s, s)}, [1 1], [band(1) f_plot(2)]);
  plot_pair (f, squeeze (H), squeeze (G), squeeze (G0), name, s, 2, f_plot);
  res8{s} = struct ('f', f, 'H', squeeze (H), 'G', squeeze (G), 'G0', squeeze (G0));
end
gfst_save_plot (h8, fullfile (outdir, 'virtual_fig8_single_shaker.png'), [1000 700]);
close (h8);

% ---- Figure 9: both shakers ---------------------------------------------------------
sys = coupled (mdl, m_c, k_c, c_c, gain_db, fa_hz, rows, [1 2]);
sys0 = coupled (mdl, m_c, k_c, c_c, gain_db, 0, rows, [1 2]);
[H, coh, f] = burst_random_test (sys, fs, T_frame, n_frames, burst_fraction, band, u_rms, snr_db, 3);
G = gfst_force_frf (sys, f); G0 = gfst_force_frf (sys0, f);
pairs = [1 1; 1 2; 2 1; 2 2];
names = {'G11', 'G12', 'G21', 'G22'};
fprintf ('Figure 9, both shakers (2 x 2 MIMO H1):\n');
report (f, H, coh, G, names, pairs, [band(1) f_plot(2)]);
h9 = figure ('visible', 'off');
for k = 1:4
  i = pairs(k, 1); j = pairs(k, 2);
  plot_pair (f, squeeze (H(i, j, :)), squeeze (G(i, j, :)), squeeze (G0(i, j, :)), ...
             sprintf ('G_{c%d%d}', i, j), k, 4, f_plot);
end
gfst_save_plot (h9, fullfile (outdir, 'virtual_fig9_two_shakers.png'), [1000 1100]);
close (h9);

% ---- The amplifier corner at low frequency (both Figures) ------------------------
hc = figure ('visible', 'off');
for s = 1:2
  r = res8{s};
  sel = r.f >= 0.5 & r.f <= 8;
  subplot (2, 2, 2*s - 1);
  loglog (r.f(sel), abs (r.H(sel)), 'r-', 'linewidth', 2.5, r.f(sel), abs (r.G(sel)), 'b--', ...
            r.f(sel), abs (r.G0(sel)), 'k:');
  grid on; ylabel ('N/V'); title (sprintf ('|G_{c%d%d}|, shaker %d alone: corner f_a = %g Hz', s, s, s, fa_hz));
  set (gca, 'fontsize', 6);
  if s == 1
    lg = legend ('test (virtual, H1)', 'model', 'model, f_a = 0', 'location', 'northwest');
    set (lg, 'fontsize', 6);
  end
  subplot (2, 2, 2*s);
  semilogx (r.f(sel), phase_deg (r.H(sel)), 'r-', 'linewidth', 2.5, r.f(sel), phase_deg (r.G(sel)), 'b--', ...
            r.f(sel), phase_deg (r.G0(sel)), 'k:');
  grid on; ylabel ('deg'); title ('phase: the corner leads');
  set (gca, 'fontsize', 6);
end
subplot (2, 2, 3); xlabel ('frequency (Hz)'); subplot (2, 2, 4); xlabel ('frequency (Hz)');
gfst_save_plot (hc, fullfile (outdir, 'virtual_amplifier_corner.png'), [1000 700]);
close (hc);
k2 = find (res8{1}.f >= 2, 1);
fprintf ('\nAmplifier corner at %.1f Hz, shaker 1: |test| %.3g N/V, model %.3g, model without corner %.3g; phase lead %.1f deg\n', ...
         res8{1}.f(k2), abs (res8{1}.H(k2)), abs (res8{1}.G(k2)), abs (res8{1}.G0(k2)), ...
         180/pi * angle (res8{1}.H(k2) / res8{1}.G0(k2)));

% ---- Figure 12: the trapezoidal plate, stepped sine --------------------------------
if exist ('gfst_fe_plate', 'file')
  fe = gfst_fe_plate (plate.corners, plate.t, plate.E, plate.nu, plate.rho, plate.nx, plate.ny);
  fe = gfst_fe_clamp (fe, 'edge', 1);
  [exc, node] = gfst_fe_dof (fe, plate.shaker_xy);
  fe = gfst_fe_mass (fe, fe.nodes(node, :), m_force);
  [Mp, Kp] = gfst_fe_matrices (fe);
  mdlp = gfst_modal (Mp, Kp, plate.nmodes, plate.zeta);
  shp = gfst_shaker (plate.m_c, plate.k_c, plate.c_c, gfst_db2gain (plate.gain_db), 'fa', fa_hz);
  sysp = gfst_sscs (mdlp, shp, exc);
  shp0 = gfst_shaker (plate.m_c, plate.k_c, plate.c_c, gfst_db2gain (plate.gain_db));
  sysp0 = gfst_sscs (mdlp, shp0, exc);
  fcp = gfst_coupled_modes (sysp);
  fprintf ('\nPlate: coupled modes %s Hz; stepped sine %g-%g Hz in %g Hz steps, %g-%g s, %g-%g V, one run per shaker\n', ...
           sprintf ('%.1f ', fcp(fcp < 60)), plate.f_steps(1), plate.f_steps(end), ...
           plate.f_steps(2) - plate.f_steps(1), plate.duration, plate.amplitude);
  ssp = gfst_sscs_ss (sysp);
  ur = cell (1, 3); yr = cell (1, 3);
  for r = 1:3
    % lower voltages for the outer shaker and near the modes (paper 3.2)
    amp = plate.amplitude;
    if r == 1
      amp = amp * 2 / 3;
    end
    [ur{r}, ~, steps] = gfst_signal_stepped_sine (fs, plate.f_steps, 'modes', fcp(fcp < 60), ...
                                                  'duration', plate.duration, 'amplitude', amp, ...
                                                  'settle', plate.settle, 'channels', 3, 'active', r);
    yr{r} = gfst_ss_simulate (ssp, ur{r}, fs, 'hold', 'foh');
    st = randn ('state'); randn ('state', 200 + r);
    yr{r} = yr{r} + randn (size (yr{r})) .* (10^(-snr_db/20) * sqrt (mean (yr{r}.^2)));
    randn ('state', st);
  end
  [Hp, fp] = gfst_frf_stepped_sine (ur, yr, fs, steps);
  Gp = gfst_force_frf (sysp, fp); Gp0 = gfst_force_frf (sysp0, fp);
  pairs = [1 1; 2 2; 3 3; 3 2];
  h12 = figure ('visible', 'off');
  fprintf ('Figure 12 (stepped sine):\n');
  for k = 1:4
    i = pairs(k, 1); j = pairs(k, 2);
    h = squeeze (Hp(i, j, :)); g = squeeze (Gp(i, j, :));
    e = abs (h - g) ./ abs (g);
    fprintf ('  G%d%d: |H - G|/|G| median %.2f %%, 95 %% %.2f %%, max %.2f %% (at %.1f Hz)\n', i, j, ...
             100 * median (e), 100 * prctile (e, 95), 100 * max (e), fp(find (e == max (e), 1)));
    plot_pair (fp, h, g, squeeze (Gp0(i, j, :)), sprintf ('G_{c%d%d}', i, j), k, 4, [0 60]);
  end
  gfst_save_plot (h12, fullfile (outdir, 'virtual_fig12_plate.png'), [1000 1100]);
  close (h12);
else
  fprintf ('\nFigure 12 skipped: gfst_fe_plate (the FE module) is not on the path.\n');
end
fprintf ('\nPlots in %s: virtual_fig8_single_shaker.png, virtual_fig9_two_shakers.png, virtual_amplifier_corner.png%s\n', ...
         outdir, ifelse_str (exist ('gfst_fe_plate', 'file'), ', virtual_fig12_plate.png', ''));
