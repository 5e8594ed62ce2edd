% Flutter of the paper's plate (Table 4; the GFST loop of paper_plate_loop.m) from the
% ground test's own data, beside the modal theory and the GFST loop (issue 26):
%   theory            p-k on the modal GAF (FE modes 1-4, DLM)
%   ideal loop        the GFST loop with f_er = f_e (gfst_loop 'ideal', eigenvalues)
%   FRF, exact        gfst_flutter_frf on the exact structural FRF at the points
%   FRF, stepped sine gfst_flutter_frf on the FRF of a virtual stepped-sine test with
%                     the shakers attached (z_m per sensed force f_er, 1 % noise)
%   identified modes  modes fitted to that FRF (gfst_tf_fit), gfst_modal_from_test,
%                     p-k with the generalised condensed forces
% then Nyquist plots at three speeds and a Monte Carlo of the FRF route over 1 mm point
% errors and 1 % FRF noise.  The FRF routes use the condensed forces' RFA (as the loop
% does).  Run from examples/:  octave-cli --no-history plate_test_flutter.m
% Measured (3 min, most of it the virtual test and the Monte Carlo): the exact FRF gives
% the ideal loop's 562.62 m/s, 50.253 Hz to 1e-11; the stepped sine +0.11 % in V and
% -0.05 % in f; the identified modes (2) +0.08 %, -0.03 %; theory -0.46 % (the
% condensation's error); Monte Carlo over 40 samples of 1 mm point errors and 1 %
% noise: V error mean 0.11 %, std 0.78 %, 5-95 % [-1.0, 1.3] %; over 20 samples of
% 0.5 % frequency and 10 % damping errors: std 0.82 %, at most 1.65 %.
addpath ('../octave');

% ---- assumed values (all in one place) --------------------------------------------
test = struct ('fs', 2048, 'f_steps', 2:0.2:100, 'duration', [1 2], 'amplitude', [0.1 0.3], ...
               'noise', 0.01, 'seed', 300);   % stepped sine over modes 1-2 (31, 67 Hz)
V = 300:10:800;                                % speeds scanned by the FRF route [m/s]
fit_band = [20 90];                            % band of the modal fit [Hz]
fit_order = 4;                                 % poles of the fit (modes 1 and 2)
nmc = 40;                                      % Monte Carlo samples
mc_pos = 1e-3;                                 % point position std [m] (1 mm)
mc_noise = 0.01;                               % FRF noise (relative std)
Vmc = 500:10:620;                              % speeds of the Monte Carlo scans [m/s]
nmc_modes = 20;                                % samples of the mode-error Monte Carlo
mc_freq = 0.005;                               % identified frequency error (relative std)
mc_zeta = 0.1;                                 % identified damping error (relative std)

% ---- model, condensed forces, the loop ----------------------------------------------
L = paper_plate_loop ();
[~, node_e] = gfst_fe_dof (L.fe, L.P.xy_exc);
[~, node_m] = gfst_fe_dof (L.fe, L.P.xy_meas);
xy_m = L.fe.nodes(node_m, 1:2);
xy_e = L.fe.nodes(node_e, 1:2);
[~, cond] = gfst_condensed_aero (L.aero, L.P.mach, L.k, L.P.b, xy_m, xy_e, 'sym', L.P.sym);
rho = L.P.rho_air;
ideal = gfst_loop_flutter (L.ideal, L.Vb, 'method', 'eig');

% ---- FRF route, exact FRF -----------------------------------------------------------
Pm = L.mdl.Phi(L.meas, :);
Pe = L.mdl.Phi(L.exc, :);
Hex = @(f) cell2mat (arrayfun (@(x) reshape (Pm * (((2i*pi*x)^2 * L.mdl.Mq + 2i*pi*x * L.mdl.Cq + L.mdl.Kq) \ Pe'), ...
                                               [], 1), f(:).', 'UniformOutput', false));
nm = numel (L.meas);
ne = numel (L.exc);
f = test.f_steps(:);
Hs = reshape (Hex (f), nm, ne, []);
tic;
r_ex = gfst_flutter_frf (f, Hs, cond, V, rho, 'rfa', L.rfa);
t_ex = toc;

% ---- FRF route, virtual stepped sine with the shakers attached --------------------
tic;
[Ht, ft, info] = plate_frf_points (L.sys, L.meas, test);
t_test = toc;
err_H = sqrt (sum (abs (Ht(:) - Hs(:)).^2) / sum (abs (Hs(:)).^2));
r_ss = gfst_flutter_frf (ft, Ht, cond, V, rho, 'rfa', L.rfa);

% ---- identified modes: a rational fit of the measured FRF ------------------------
fit = gfst_tf_fit (ft, Ht, fit_band, fit_order, 'proper', 'strict');
p = fit.poles(imag (fit.poles) > 0);
nmode = numel (p);
A = zeros (nm, ne, nmode);
for r = 1:nmode
  j = find (fit.poles == p(r), 1);
  % H = A / (w_r^2 - w^2 + 2 i zeta w_r w) has the residue A / (2 i w_d) at the pole
  A(:,:,r) = real (2i * imag (p(r)) * fit.residues(:,:,j));
end
fid_hz = abs (p) / (2*pi);
zid = -real (p) ./ abs (p);
[mid, gid] = gfst_modal_from_test (fid_hz, zid, [], 'residues', A, 'aero', cond);
pk_id = gfst_flutter_pk (mid, gid, linspace (L.Vb(1), L.Vb(2), 101), rho);

% ---- the table ----------------------------------------------------------------------
rows = {'theory (modal GAF p-k, 4 modes)', L.pk.Vf, L.pk.ff;
        'ideal loop (eigenvalues)', ideal.Vf, ideal.ff;
        'FRF route, exact FRF', r_ex.Vf, r_ex.ff;
        sprintf('FRF route, stepped sine (%g %% noise)', 100 * test.noise), r_ss.Vf, r_ss.ff;
        sprintf('identified modes (%d), p-k', nmode), pk_id.Vf, pk_id.ff};
fprintf ('\nPlate of Table 4 (paper_plate_loop: 4 shakers, 5 sensors, modes 1-4, RFA %d lags)\n', L.nlag);
fprintf ('%-42s %10s %9s %11s %11s\n', 'route', 'Vf [m/s]', 'ff [Hz]', 'dV vs ideal', 'df vs ideal');
for i = 1:size (rows, 1)
  fprintf ('%-42s %10.2f %9.3f %10.3f%% %10.3f%%\n', rows{i,1}, rows{i,2}, rows{i,3}, ...
           100 * (rows{i,2} / ideal.Vf - 1), 100 * (rows{i,3} / ideal.ff - 1));
end
fprintf (['stepped sine: %g-%g Hz in %g Hz steps, %.0f s per run, %d runs, FRF error %.2f %% rms', ...
          ' (simulated in %.0f s); FRF route %.2f s (%d speeds)\n'], test.f_steps(1), test.f_steps(end), ...
         test.f_steps(2) - test.f_steps(1), info.seconds, ne, 100 * err_H, t_test, t_ex, numel (V));
fprintf ('identified modes: %s Hz (FE %s), zeta %s, rank-one error %s\n', mat2str (fid_hz', 4), ...
         mat2str (L.mdl.freq_hz(1:nmode)', 4), mat2str (zid', 3), mat2str (mid.rank1_err', 2));
fprintf ('Nyquist count: winding outside the band at V(1) %.2f turns, refinement %s (%d iterations)\n', ...
         r_ss.closure(1), r_ss.refine.method, r_ss.refine.iterations);

% ---- Nyquist plots at three speeds --------------------------------------------------
h = gfst_plot_nyquist (r_ss, 'V', [400, floor(r_ss.Vf / 10) * 10, 700], 'radius', 1.5);
gfst_save_plot (h, '../out/plate_test_nyquist.png');
close (h);

% ---- Monte Carlo: 1 mm point errors, 1 % FRF noise ----------------------------------
% mode shapes at any point on the plate (points pushed off it are put back on its edge)
onplate = @(xy) [min(max(xy(:,1), L.P.corners(4,1) * xy(:,2) / L.P.span), L.P.root_chord), ...
                 min(max(xy(:,2), 0), L.P.span)];
W = @(xy) gfst_fe_interp (L.fe, L.mdl.Phi, onplate (xy));
modes = struct ('freq_hz', L.mdl.freq_hz, 'zeta', L.mdl.zeta, 'shape', @(xy) W (xy)(1:3:end, :), ...
                'xy_meas', xy_m, 'xy_exc', xy_e);
tic;
[mc, h] = gfst_flutter_frf_mc (f, modes, cond, Vmc, rho, nmc, 'position_std', mc_pos, 'noise', mc_noise, ...
                               'rfa', L.rfa, 'seed', 1);
t_mc = toc;
gfst_save_plot (h, '../out/plate_test_mc.png');
close (h);
s = mc.stats;
fprintf (['Monte Carlo (%d samples, %g mm points, %g %% noise, %.0f s; reference: the error-free H,', ...
          ' %.2f m/s): flutter speed error mean %.3f %%, std %.3f %%, 5-95 %% [%.3f, %.3f] %%;', ...
          ' frequency std %.3f %%; %d without flutter\n'], nmc, 1e3 * mc_pos, 100 * mc_noise, t_mc, mc.ref.Vf, ...
         100 * [s.err_V.mean, s.err_V.std, s.err_V.p05, s.err_V.p95], 100 * s.err_f.std, mc.failed);
% and over identified-mode errors alone (the modal H of perturbed modes)
mcm = gfst_flutter_frf_mc (f, modes, cond, Vmc, rho, nmc_modes, 'freq_std', mc_freq, 'zeta_std', mc_zeta, ...
                           'rfa', L.rfa, 'seed', 2);
s = mcm.stats;
fprintf (['Monte Carlo (%d samples, %g %% frequency and %g %% damping errors): flutter speed error', ...
          ' mean %.3f %%, std %.3f %%, max %.3f %%\n'], nmc_modes, 100 * mc_freq, 100 * mc_zeta, ...
         100 * [s.err_V.mean, s.err_V.std, s.err_V.maxabs]);
fprintf ('plots: ../out/plate_test_nyquist.png, ../out/plate_test_mc.png\n');
