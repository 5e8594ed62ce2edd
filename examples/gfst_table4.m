% The ground flutter simulation test of the paper's trapezoidal plate (sections
% 4.4-4.5, Table 4, Figure 16): the closed GFST loop in the block engine, each row
% by simulation ('time': RK4 at 1e-4 s over 2 s, growth rate of z at measurement
% point 1) and by the loop's eigenvalues ('eig'), and what each row differs from
% the ideal loop.  Run from examples/:  octave-cli gfst_table4.m
%
% This first version has the rows that need no force controller: theoretical (p-k
% on the modal forces), the ideal test on the chosen points (f_er = f_e: the
% structure alone under the condensed forces), and no control (u_c = f_e) with the
% paper's shakers and with shakers 5 and 10 times heavier; then a loop-delay study.
% The controller rows come with the controllers (their own issue).
%
% Modes kept: 4.  The condensed force (6 measurement, 3 excitation points) cannot
% see the plate's higher modes; with 8 modes the ideal loop drives them and goes
% unstable at a speed far below the flutter of the first two (a high-frequency root
% of mode 5), an artefact of the points, not of the plate: keep the modes the test
% is about (modes 1-2 flutter, 3-4 load them) as a rig would band-limit them.
% The theoretical row uses the same 4 modes.  The paper's 40.1 Hz cannot come
% from our plate data (its second mode is 66.5 Hz, the paper's model was updated
% to tests it does not print); compare each row with the ideal loop of the same
% model.  A loop delay of half a millisecond already destabilises modes 3-4
% (145-186 Hz) of the ideal loop: the delay study shows where.  Assumed values
% (points, mesh, air, shaker 3) are in paper_plate.m.
warning ('off', 'Octave:gnuplot-graphics');  % headless octave-cli plots through gnuplot
addpath ('../octave');
t_all = tic;

% ---- this example's own choices ---------------------------------------------------------
P = paper_plate ();
nmodes = 4;                                   % modes kept (see above)
k = [0, logspace(-2, log10 (3), 24)]';        % reduced frequencies of the RFA fit
nlag = 6;                                     % minimum-state lag states
Vb = [300 700];                               % speed bracket of the flutter search [m/s]
heavy = [1 5 10];                             % shaker masses times these (no-control rows)
delays = [0 0.25 0.5 1 1.5 2] * 1e-3;         % loop delays of the delay study [s]
paper = [516.7 40.1; 512.7 40.0; 515.8 40.0]; % Table 4: theoretical, controllers 1, 2
% ------------------------------------------------------------------------------------------

% Structure: clamped plate with the force sensors' masses at the shaker points
fe = gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny);
fe = gfst_fe_clamp (fe, 'edge', 1);
[exc, node] = gfst_fe_dof (fe, P.xy_exc);
fe = gfst_fe_mass (fe, fe.nodes(node, :), P.m_sensor);
meas = gfst_fe_dof (fe, P.xy_meas);
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, nmodes, P.zeta);

% Aerodynamics: modal forces (theoretical row) and the condensed matrix (Eq. 31)
aero = gfst_aero_mesh (P.panel);
W = gfst_fe_interp (fe, mdl.Phi, fe.nodes);
Qhh = gfst_gaf (aero, P.mach, k, P.b, fe.nodes, W(1:3:end, :));
Qem = gfst_condensed_aero (aero, P.mach, k, P.b, P.xy_meas, P.xy_exc);
rfa = gfst_rfa (k, Qem, 'ms', nlag, 'exact_k0', true);
pk = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, k, Qhh, 200:2:900, P.rho_air, P.b);

% The loops: gains 1 and no amplifier corner, as the paper's GFST simulation
opts = {'b', P.b, 'rho', P.rho_air, 'noise', 1, 'dt', 1e-4, 'tf', 2};
sys = gfst_sscs (mdl, gfst_shaker (P.m_c, P.k_c, P.c_c, ones (1, 3)), exc);
rows = struct ('name', {}, 'loop', {});
rows(end + 1) = struct ('name', 'ideal loop (condensed forces)', 'loop', gfst_loop (sys, meas, rfa, 'ideal', opts{:}));
for h = heavy
  s = gfst_sscs (mdl, gfst_shaker (h * P.m_c, P.k_c, P.c_c, ones (1, 3)), exc);
  rows(end + 1) = struct ('name', sprintf ('no control, shakers x%g', h), 'loop', gfst_loop (s, meas, rfa, 'open', opts{:}));
end

fprintf ('Plate: %d modes (Hz:%s), %d measurement and %d excitation points, DLM %d boxes\n', ...
         nmodes, sprintf (' %.1f', mdl.freq_hz), numel (meas), numel (exc), aero.nbox);
fprintf ('RFA of the condensed forces: minimum state, %d lags, overall error %.2e\n\n', nlag, rfa.err.total);
fprintf ('%-34s %20s %20s %16s\n', '', 'time: V (m/s), f (Hz)', 'eig: V (m/s), f (Hz)', 'vs ideal (eig)');
fprintf ('%-34s %11.1f %8.1f\n', 'paper, theoretical (Table 4)', paper(1, :));
fprintf ('%-34s %11.1f %8.1f\n', 'paper, controller 1 / 2', paper(2, :));
fprintf ('%-34s %11.1f %8.1f\n', '', paper(3, :));
fprintf ('%-34s %11s %8s %11.1f %8.2f\n', sprintf ('theoretical, p-k (%d modes)', nmodes), '-', '-', pk.Vf, pk.ff);
res = struct ('t', {}, 'e', {});
for i = 1:numel (rows)
  res(i).e = gfst_loop_flutter (rows(i).loop, Vb, 'method', 'eig');
  res(i).t = gfst_loop_flutter (rows(i).loop, Vb, 'method', 'time');
  dv = 100 * (res(i).e.Vf / res(1).e.Vf - 1);
  df = 100 * (res(i).e.ff / res(1).e.ff - 1);
  fprintf ('%-34s %11.2f %8.2f %11.2f %8.2f   %+6.2f %% %+6.2f %%\n', rows(i).name, res(i).t.Vf, ...
           res(i).t.ff, res(i).e.Vf, res(i).e.ff, dv, df);
end
fprintf ('time vs eig, largest difference: %.1e in speed, %.1e in frequency (relative)\n', ...
         max (arrayfun (@(r) abs (r.t.Vf / r.e.Vf - 1), res)), max (arrayfun (@(r) abs (r.t.ff / r.e.ff - 1), res)));

% Loop delay study: the ideal loop with a transport delay in the force path
fprintf ('\nIdeal loop with a loop delay (eig: Pade order 4; time: transport delay block)\n');
fprintf ('%10s %20s %20s\n', 'delay (ms)', 'eig: V (m/s), f (Hz)', 'time: V (m/s), f (Hz)');
warning ('off', 'gfst:noSignChange');   % reported in the table instead
for j = 1:numel (delays)
  l = gfst_loop (sys, meas, rfa, 'ideal', opts{:}, 'delay', delays(j));
  e = gfst_loop_flutter (l, [100 Vb(2)], 'method', 'eig');
  line = sprintf ('%10.2f %11.2f %8.2f', 1e3 * delays(j), e.Vf, e.ff);
  if any (abs (delays(j) - [0.25e-3 1e-3]) < 1e-12)
    t = gfst_loop_flutter (l, [100 Vb(2)], 'method', 'time');
    line = [line, sprintf(' %11.2f %8.2f', t.Vf, t.ff)];
  end
  if isnan (e.Vf)
    line = sprintf ('%10.2f   unstable already at %g m/s: growth %+.2f 1/s at %.1f Hz', 1e3 * delays(j), ...
                    e.V(1), e.growth(1), e.freq(1));
  end
  fprintf ('%s\n', line);
end
warning ('on', 'gfst:noSignChange');

% Figure 16: the response just below flutter and its spectrum (ideal loop); growth rates
r = res(1).t;
h = figure ('visible', 'off');
subplot (2, 1, 1);
plot (r.t, 1e3 * r.z1);
xlabel ('t (s)'); ylabel ('z_1 (mm)');
title (sprintf ('ideal loop at %.1f m/s (flutter %.1f m/s): noise burst, then free response', max (r.V(r.growth < 0)), r.Vf));
subplot (2, 1, 2);
plot (r.spectrum.f, 1e3 * r.spectrum.amp);
xlim ([0 150]); xlabel ('f (Hz)'); ylabel ('|Z_1| (mm)');
gfst_save_plot (h, '../out/gfst_table4_fig16.png');
close (h);
Vs = linspace (Vb(1), Vb(2), 41);
g = zeros (numel (Vs), 2);
for j = 1:numel (Vs)
  for i = 1:2
    lam = gfst_loop_eig (rows(i).loop, Vs(j));
    g(j, i) = max (real (lam(abs (imag (lam)) > 1)));
  end
end
h = figure ('visible', 'off');
plot (Vs, g(:, 1), 'b-', Vs, g(:, 2), 'r-', res(1).t.V, res(1).t.growth, 'bo', res(2).t.V, res(2).t.growth, 'rs');
xlabel ('V (m/s)'); ylabel ('growth rate (1/s)'); grid on;
legend ('ideal, eig', 'no control, eig', 'ideal, time trials', 'no control, time trials', 'location', 'northwest');
gfst_save_plot (h, '../out/gfst_table4_growth.png');
close (h);
fprintf ('\nPlots: ../out/gfst_table4_fig16.png, ../out/gfst_table4_growth.png\n');
fprintf ('Total time %.1f s\n', toc (t_all));
