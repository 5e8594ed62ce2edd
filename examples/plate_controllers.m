% Force controllers for the plate's three shakers (paper sections 4.3 and 4.5, Figures 17
% and 18): the 3 x 3 force FRF u_c -> f_er is identified by three single-channel virtual
% stepped-sine sweeps through the time-domain model of the shaker-structure system, fitted
% by vector fitting over a band (gfst_tf_fit), and turned into controllers u_c = C(s) f_e:
%   controller 1: decoupling (corrected Eq. 34, u_c = G~^-1 f_e), fitted over 10-60 Hz
%   controller 2: decoupling, fitted over 35-45 Hz (around the flutter frequency)
% plus controllers fitted to the inverse FRF over the same bands, and the model-based
% inverse of Eq. 25.  Their control effect f_er/f_e = G_u C (gfst_ctrl_effect) is
% tabulated in and out of their bands; the fits are compared with invfreqs (signal).
% Run from examples/:  octave-cli plate_controllers.m   (about 10 s)
%
% Indices: gfst's G(i,j) is f_er_i / u_c_j (output i over input j), the order of the
% paper's Eq. 29; its Eq. 30 is typeset transposed, so "G21" below is f_er2 / u_c1, the
% paper's G_c12 of Eq. 30.

% ---- Assumed values (the plate, shakers and points are those of paper_plate.m) -----
fs = 2048;                  % sample rate of the virtual test [Hz] (assumed)
f_steps = 1:0.1:60;         % stepped sine 1-60 Hz in 0.1 Hz steps (paper 3.2)
duration = [1 3];           % s per step, longer near the modes (paper)
amplitude = [0.1 0.3];      % V, lower near the modes (paper)
noise = 0.01;               % force-sensor noise: 1 % of each channel's rms (assumed)
gains = [1 1 1];            % amplifier gains 1, as in the paper's GFST simulation
band1 = [10 60];            % controller 1 (paper)
band2 = [35 45];            % controller 2 (paper)
% Fit orders (not in the paper): two poles per coupled mode near the band and one real
% pole for the amplifier corner.  Band 1 holds mode 1 (about 31 Hz) and ends just below
% mode 2 (above 60 Hz): 2 + 2 + 1 = 5; band 2 holds no mode: one pair, 2.  The table of
% orders below shows the others.
order1 = 5;
order2 = 2;
orders = 2:8;               % fits of several orders, all below the plant's 19 states
% -----------------------------------------------------------------------------------

example_path ();   % ../octave, or the installed package
warning ('off', 'Octave:gnuplot-graphics');
set (0, 'defaultaxesfontsize', 8, 'defaulttextfontsize', 8);
outdir = '../out';
t_start = tic;

% ---- The plate's shaker-structure system (gfst_sscs) -------------------------------
P = paper_plate ();
fe = gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny);
fe = gfst_fe_clamp (fe, 'edge', 1);
[exc, node] = gfst_fe_dof (fe, P.xy_exc);
fe = gfst_fe_mass (fe, fe.nodes(node, :), P.m_sensor);
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, P.nmodes, P.zeta);
sh = gfst_shaker (P.m_c, P.k_c, P.c_c, gains, 'fa', P.fa);
sys = gfst_sscs (mdl, sh, exc);
fcm = gfst_coupled_modes (sys);
plant = gfst_sscs_ss (sys);
fprintf ('Plate of paper_plate.m: %d modes; coupled with 3 shakers: %s Hz\n', P.nmodes, ...
         sprintf ('%.1f ', fcm));
fprintf ('Amplifier gains %s, corners fa %s Hz; the force FRF has %d states\n', ...
         mat2str (gains), mat2str (P.fa), size (plant.A, 1));

% ---- Virtual stepped-sine test: one shaker driven per run (paper 3.2) ----------------
test = struct ('fs', fs, 'f_steps', f_steps, 'duration', duration, 'amplitude', amplitude, ...
               'noise', noise, 'seed', 300);
[H, f, idn] = plate_identify_frf (sys, test);
fprintf ('Stepped sine: %d steps, %.0f s per run, %g %% sensor noise; |H - G_u| / |G_u| = %.2g %% (rms)\n\n', ...
         numel (f), idn.seconds, 100 * noise, 100 * idn.rel_err);

% ---- Fits and controllers ----------------------------------------------------------
fit1 = gfst_tf_fit (f, H, band1, order1);
fit2 = gfst_tf_fit (f, H, band2, order2);
Hi = zeros (size (H));
for k = 1:numel (f)
  Hi(:, :, k) = inv (H(:, :, k));
end
ctrls = {gfst_ctrl_decoupling(fit1), gfst_ctrl_decoupling(fit2), ...
         gfst_ctrl_inverse_fit(f, Hi, band1, order1), gfst_ctrl_inverse_fit(f, Hi, band2, order2), ...
         gfst_ctrl_model_inverse(sys)};
names = {sprintf('1: decoupling, %d-%d Hz, order %d', band1, order1), ...
         sprintf('2: decoupling, %d-%d Hz, order %d', band2, order2), ...
         sprintf('inverse fit, %d-%d Hz, order %d', band1, order1), ...
         sprintf('inverse fit, %d-%d Hz, order %d', band2, order2), ...
         sprintf('model-based (Eq. 25), corner %.2g Hz', ctrls{5}.corner)};
bands = {band1, band2, band1, band2, [f(1) f(end)]};
fprintf ('Fits: order %d over %d-%d Hz: rms %.2g %%, %d iterations; order %d over %d-%d Hz: rms %.2g %%\n\n', ...
         order1, band1, 100 * fit1.rms, fit1.iterations, order2, band2, 100 * fit2.rms);

% ---- Control effect f_er/f_e = G_u C on the model, in and out of each band ------------
fe_hz = linspace (1, 60, 1181)';
fprintf ('Control effect f_er/f_e in and out of the band (over 1-60 Hz): |E_ii| - 1, arg E_ii, |E_ij|\n');
fprintf ('  %-40s %6s  %8s %8s %8s   %8s %8s %8s\n', 'controller', 'stable', 'mag', 'phase', 'offdiag', ...
         'mag', 'phase', 'offdiag');
fprintf ('  %-40s %6s  %26s   %26s\n', '', '', '------------ in band ----', '------------ outside ----');
E = cell (1, 5);
for c = 1:5
  [E{c}, mi] = gfst_ctrl_effect (sys, ctrls{c}, fe_hz, bands{c});
  out = fe_hz < bands{c}(1) | fe_hz > bands{c}(2);
  if any (out)
    [~, mo] = gfst_ctrl_effect (sys, ctrls{c}, fe_hz(out));
    ostr = sprintf ('%7.1f%% %7.2fd %7.1f%%', 100 * mo.mag_err, mo.phase_err_deg, 100 * mo.offdiag);
  else
    ostr = sprintf ('%26s', '(band is all of 1-60 Hz)');
  end
  fprintf ('  %-40s %6s  %7.2f%% %7.2fd %7.2f%%   %s\n', names{c}, ifelse_str (ctrls{c}.stable, 'yes', 'NO'), ...
           100 * mi.mag_err, mi.phase_err_deg, 100 * mi.offdiag, ostr);
end
fprintf ('  targets in band (paper: 20 %% and 5 deg): controller 1 and 2 <= 5 %%, <= 3 deg, off-diagonal <= 5 %%\n');
fprintf ('  the model-based controller''s error is its high-pass s/(s + 2 pi %.2g Hz) (an exact inverse would\n', ctrls{5}.corner);
fprintf ('  need a pole at s = 0 for the amplifier corner): %.2g deg and %.2g %% at 1 Hz, %.2g deg at 10 Hz\n\n', ...
         atand (ctrls{5}.corner / 1), 100 * (1 - 1 / hypot (1, ctrls{5}.corner)), atand (ctrls{5}.corner / 10));

% ---- Fits of several orders: where the band matters ---------------------------------
fprintf ('Decoupling controllers of several orders (in band: mag / phase / offdiag; outside: mag)\n');
fprintf ('  %5s  %-44s  %-44s\n', 'order', sprintf ('band %d-%d Hz', band1), sprintf ('band %d-%d Hz', band2));
for N = orders
  row = '';
  for b = {band1, band2}
    ft = gfst_tf_fit (f, H, b{1}, N);
    ct = gfst_ctrl_decoupling (ft);
    [~, mi] = gfst_ctrl_effect (sys, ct, fe_hz, b{1});
    out = fe_hz < b{1}(1) | fe_hz > b{1}(2);
    [~, mo] = gfst_ctrl_effect (sys, ct, fe_hz(out));
    row = [row, sprintf('%-8s %5.1f%% %5.2fd %5.1f%% | %7.0f%%     ', ...
                        ifelse_str (ct.stable, 'stable', 'UNSTABLE'), 100 * mi.mag_err, ...
                        mi.phase_err_deg, 100 * mi.offdiag, 100 * mo.mag_err)];
  end
  fprintf ('  %5d  %s\n', N, row);
end
fprintf ('\n');

% ---- invfreqs (signal package) per SISO entry at the same orders -----------------------
% gfst MIMO: the fit above (order poles shared by the nine entries); gfst SISO and
% invfreqs: each entry alone with its own order poles (nine times as many in all).
pkg load signal
fprintf ('Relative RMS error in the band per entry: gfst_tf_fit MIMO (common poles), gfst_tf_fit SISO, invfreqs SISO\n');
fprintf ('  %5s  %-30s  %-30s\n', 'entry', sprintf ('%d-%d Hz, order %d', band1, order1), ...
         sprintf ('%d-%d Hz, order %d', band2, order2));
fits = {fit1, fit2}; bb = {band1, band2}; oo = [order1 order2];
tot = zeros (2, 3); hn = zeros (2, 1); nunst = zeros (2, 2);
for i = 1:3
  for j = 1:3
    row = '';
    for q = 1:2
      in = f >= bb{q}(1) & f <= bb{q}(2);
      h = squeeze (H(i, j, in));
      hv = gfst_tf_eval (fits{q}, f(in));
      hv = squeeze (hv(i, j, :));
      fs1 = gfst_tf_fit (f, squeeze (H(i, j, :)), bb{q}, oo(q));
      hs = squeeze (gfst_tf_eval (fs1, f(in)));
      w = 2 * pi * f(in);
      [bq, aq] = invfreqs (h, w, oo(q), oo(q));
      hq = freqs (bq, aq, w);
      nunst(q, :) = nunst(q, :) + [~fs1.stable, any(real (roots (aq)) >= 0)];
      e = [norm(hv - h), norm(hs - h), norm(hq(:) - h)];
      tot(q, :) = tot(q, :) + e.^2;
      hn(q) = hn(q) + norm (h)^2;
      row = [row, sprintf('%8.2g%% %8.2g%% %8.2g%%     ', 100 * e / norm (h))];
    end
    fprintf ('  G%d%d    %s\n', i, j, row);
  end
end
fprintf ('  all    %8.2g%% %8.2g%% %8.2g%%     %8.2g%% %8.2g%% %8.2g%%\n', ...
         100 * sqrt (tot(1, :) / hn(1)), 100 * sqrt (tot(2, :) / hn(2)));
fprintf ('  entries with right-half-plane poles: gfst SISO %d and %d, invfreqs %d and %d of 9\n\n', ...
         nunst(1, 1), nunst(2, 1), nunst(1, 2), nunst(2, 2));

% ---- Figures 17 and 18 (examples/private/plot_fig17.m, plot_fig18.m) ----------------
g = squeeze (H(2, 1, :));
g1 = gfst_tf_eval (fit1, fe_hz); g1 = squeeze (g1(2, 1, :));
g2 = gfst_tf_eval (fit2, fe_hz); g2 = squeeze (g2(2, 1, :));
close (plot_fig17 (f, g, fe_hz, g1, g2, band1, band2, order1, order2, fullfile (outdir, 'plate_fig17_fits.png')));
close (plot_fig18 (fe_hz, E{1}, E{2}, band1, band2, 2, fullfile (outdir, 'plate_fig18_control_effect.png')));
fprintf ('Plots in out/: plate_fig17_fits.png, plate_fig18_control_effect.png (%.0f s)\n', toc (t_start));
