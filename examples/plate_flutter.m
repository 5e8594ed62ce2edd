% Theoretical flutter of the paper's trapezoidal plate (section 4, Table 4 first row:
% 516.7 m/s, 40.1 Hz): FE modes, doublet-lattice generalised forces Q(k), the p-k
% method on the tabulated forces, and the eigenvalues of the minimum-state RFA state
% space (Eq. 32-33) over V, with V-g and V-f diagrams.
% Run from examples/:  octave-cli --no-history plate_flutter.m
warning ('off', 'Octave:gnuplot-graphics');  % headless octave-cli plots through gnuplot
example_path ();   % ../octave, or the installed package

% ---- Assumed values: the plate, mesh, Mach number and air density are in paper_plate.m
% (the paper gives neither air density nor Mach number); these are this example's own.
P = paper_plate ();
with_sensors = true;                          % force-sensor masses at the shaker points
k = [0, logspace(-2, log10 (5), 36)]';        % tabulated reduced frequencies k = w b / V
V = 150:2:900;                                % velocities [m/s]
nlag = 8;                                     % minimum-state lag states (default roots)
paper = [516.7, 40.1];                        % Table 4, theoretical V [m/s] and f [Hz]
% ---------------------------------------------------------------------------------------

fe = gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny);
fe = gfst_fe_clamp (fe, 'edge', 1);
if with_sensors
  [~, node] = gfst_fe_dof (fe, P.xy_exc);
  fe = gfst_fe_mass (fe, fe.nodes(node, :), P.m_sensor);
end
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, P.nmodes, P.zeta);
W = gfst_fe_interp (fe, mdl.Phi, fe.nodes);
Phi_nodes = W(1:3:end, :);                    % w at every node (clamped root: 0)

aero = gfst_aero_mesh (P.panel);
t0 = tic;
[Qhh, gaf] = gfst_gaf (aero, P.mach, k, P.b, fe.nodes, Phi_nodes, 'sym', P.sym);   % modal force = q_inf Qhh eta; wall image
t_aero = toc (t0);

t0 = tic;
pk = gfst_flutter_pk (mdl, gaf, V, P.rho_air);   % roots tracked (b, k from the aero result)
t_pk = toc (t0);
t0 = tic;
pke = gfst_flutter_pk (mdl, gaf, V, P.rho_air, 'method', 'eig');
t_pke = toc (t0);
% Minimum-state fit, exact at k = 0, elements weighted by 1/sqrt(max|Q_ii| max|Q_jj|)
% so that the small low-mode terms count as much as the large high-mode ones.
qd = sqrt (max (abs (Qhh), [], 3));
wts = 1 ./ (diag (qd) * diag (qd)');
t0 = tic;
rfa = gfst_rfa (k, Qhh, 'ms', nlag, 'exact_k0', true, 'weights', wts);
t_rfa = toc (t0);
t0 = tic;
fss = gfst_flutter_ss (mdl.Mq, mdl.Cq, mdl.Kq, rfa, V, P.rho_air, P.b);
t_ss = toc (t0);
% The same lag roots, also exact at the p-k flutter reduced frequency:
% the state space then flutters where p-k does.
kf = 2*pi*pk.ff * P.b / pk.Vf;
rfak = gfst_rfa (k, Qhh, 'ms', nlag, 'exact_k0', true, 'weights', wts, 'exact_at', kf);
ssk = gfst_flutter_ss (mdl.Mq, mdl.Cq, mdl.Kq, rfak, V, P.rho_air, P.b);
roger = gfst_rfa (k, Qhh, 'roger', 2, 'exact_k0', true);
ssr = gfst_flutter_ss (mdl.Mq, mdl.Cq, mdl.Kq, roger, V, P.rho_air, P.b);

fprintf ('Plate: %d x %d MITC4 elements, zeta %.3f, sensor masses %s; DLM %d boxes\n', ...
         P.nx, P.ny, P.zeta, mat2str (with_sensors), aero.nbox);
fprintf ('Air: Mach %g, rho %.3f kg/m^3 (assumed); b = %.3f m; %d k from %.2f to %.2f\n', ...
         P.mach, P.rho_air, P.b, numel (k), k(2), k(end));
fprintf ('Modes (Hz):'); fprintf (' %.2f', mdl.freq_hz); fprintf ('\n');
fprintf ('Times: Q(k) %.2f s, p-k tracked %.2f s (eig %.2f s), MS fit (%d lags) %.2f s, state space %.2f s\n', ...
         t_aero, t_pk, t_pke, nlag, t_rfa, t_ss);
fprintf ('p-k tracked: %d speeds taken for %d in V, %d of %d modes followed to the end\n', ...
         numel (pk.steps), numel (V), sum (pk.followed), numel (pk.followed));
fprintf ('RFA fit error (overall, weighted): minimum state %d states %.2e, %.2e when also exact at k_F = %.3f;\n', ...
         size (rfa.R, 1), rfa.err.total, rfak.err.total, kf);
fprintf ('  Roger 2 lags (%d states, unweighted) %.2e\n', size (roger.R, 1), roger.err.total);
[emax, imax] = max (rfa.err.element(:));
[ie, je] = ind2sub (size (rfa.err.element), imax);
fprintf ('  worst minimum-state element Q(%d,%d): relative RMS error %.2e; Q(1:2,1:2): %s\n', ie, je, emax, ...
         mat2str (rfa.err.element(1:2, 1:2), 2));
fprintf ('\n%-34s %12s %10s %6s\n', 'method', 'V_F (m/s)', 'f_F (Hz)', 'mode');
fprintf ('%-34s %12.1f %10.1f %6s\n', 'paper, theoretical (Table 4)', paper, '-');
fprintf ('%-34s %12.1f %10.2f %6d\n', 'p-k, DLM Q(k), roots tracked', pk.Vf, pk.ff, pk.flutter_mode);
fprintf ('%-34s %12.1f %10.2f %6d\n', 'p-k, DLM Q(k), k iteration (eig)', pke.Vf, pke.ff, pke.flutter_mode);
fprintf ('%-34s %12.1f %10.2f %6d\n', sprintf ('state space, minimum state %d', nlag), fss.Vf, fss.ff, ...
         fss.flutter_mode);
fprintf ('%-34s %12.1f %10.2f %6d\n', sprintf ('state space, MS %d exact at k_F', nlag), ssk.Vf, ssk.ff, ...
         ssk.flutter_mode);
fprintf ('%-34s %12.1f %10.2f %6d\n', 'state space, Roger 2 lags', ssr.Vf, ssr.ff, ssr.flutter_mode);
if isnan (pk.divergence.V)
  fprintf ('no static divergence\n');
else
  fprintf ('static divergence at %.1f m/s\n', pk.divergence.V);
end
fprintf ('(V_F above the speed of sound of sea-level air: with Mach 0 this is a model check,\n');
fprintf (' as in the paper, not a prediction for compressible flow)\n');

h = gfst_plot_vg (pk);
gfst_save_plot (h, '../out/plate_flutter_vg_pk.png');
close (h);
h = gfst_plot_vg (fss, 'method', sprintf ('state space, MS %d lags', nlag));
gfst_save_plot (h, '../out/plate_flutter_vg_ms.png');
close (h);
fprintf ('V-g / V-f plots: ../out/plate_flutter_vg_pk.png, ../out/plate_flutter_vg_ms.png\n');
