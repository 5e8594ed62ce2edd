% Placement of the measurement and excitation points of the paper's plate by a genetic
% algorithm (paper section 4.2), and how many points the GFST needs.
%
% The points are chosen among every second FE node (136 candidates) so that the mode
% shapes splined from them onto the DLM boxes (the infinite-plate spline of
% gfst_condensed_aero) match the plate's own: the paper's objective,
% gfst_place_objective.  The shakers stand at least 0.12 m apart and off the clamp
% fixture (y > 0.05 m).  For 3 to 6 excitation and 3 to 12 measurement points the table
% gives the objective, the relative error of the condensed generalised force
% Phi_e' Qem Phi_m against the modal one, and the flutter of the ideal condensed system
% (the structure under the condensed forces, p-k on Phi_e' Qem Phi_m) against the flutter
% of the modal forces (p-k on the modal GAF).  Plate, mesh, wall image and the modes kept:
% paper_plate.m.  'none': no flutter from 150 to 900 m/s.  Writes ../out/plate_placement.png.
% A second part puts the interpolations of gfst_condensed_aero side by side (the paper's
% spline, the spline with zero points on the root, the modal expansion, each placed by its
% objective), with the kept modes and with a structure of twice as many, and says how many
% points each needs (../out/plate_placement_interp.png; it takes some minutes).
% Run from examples/:  octave-cli plate_placement.m
warning ('off', 'Octave:gnuplot-graphics');
example_path ();   % ../octave, or the installed package

P = paper_plate ();
% ---- this example's own settings ------------------------------------------------------
k = [0, logspace(-2, log10 (5), 36)]';   % reduced frequencies of the p-k tables (as plate_flutter)
V = 150:2:900;                           % velocities [m/s]
n_exc = 3:6;                             % table: excitation points
n_meas = 3:12;                           % and measurement points
ga_opts = {'population', 60, 'generations', 150, 'seed', 1, 'min_distance', 0.12};
tol = 0.02;                              % "the condensed system flutters where the modal one does"
% ---------------------------------------------------------------------------------------

fe = gfst_fe_clamp (gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny), 'edge', 1);
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, max (P.modes_kept), P.zeta);
Mq = mdl.Mq(P.modes_kept, P.modes_kept); Cq = mdl.Cq(P.modes_kept, P.modes_kept);
Kq = mdl.Kq(P.modes_kept, P.modes_kept);
aero = gfst_aero_mesh (P.panel);
node = (1:rows (fe.nodes))';
ix = mod (node - 1, P.nx + 1);
iy = floor ((node - 1) / (P.nx + 1));
cand = fe.nodes(mod (ix, 2) == 0 & mod (iy, 2) == 0 & iy > 0, :);
no_shaker = struct ('exc', find (cand(:, 2) <= 0.05));   % the clamp fixture

t0 = tic;
prob = gfst_place_problem (fe, mdl, aero, cand, 'modes', P.modes_kept);
probg = gfst_place_problem (fe, mdl, aero, cand, 'modes', P.modes_kept, 'objective', 'gaf', ...
                            'k', k, 'b', P.b, 'mach', P.mach, 'sym', P.sym);
t_prob = toc (t0);
pk_modal = gfst_flutter_pk (Mq, Cq, Kq, k, probg.gaf.Qhh, V, P.rho_air, P.b);

fprintf ('Plate: %d x %d MITC4, modes kept %s (%s Hz); DLM %d boxes, image at y = 0 (%s)\n', P.nx, P.ny, ...
         mat2str (P.modes_kept), sprintf ('%.1f ', mdl.freq_hz(P.modes_kept)), aero.nbox, P.sym);
fprintf ('%d candidates; problems factored in %.2f s (the GAF problem: %d k)\n', rows (cand), t_prob, numel (k));
fprintf ('Modal-GAF flutter (p-k): %.1f m/s, %.2f Hz\n\n', pk_modal.Vf, pk_modal.ff);

% the paper's 3 shakers with 6 sensors, with the convergence of the GA
t0 = tic;
[sel, info] = gfst_place_points (prob, 6, 3, ga_opts{:}, 'exclude', no_shaker);
t_ga = toc (t0);
fprintf ('GA, 3 excitation + 6 measurement points: J = %.4f after %d evaluations (%.2f s)\n', ...
         sel.J, info.evaluations, t_ga);
h = gfst_place_plot (prob, sel, info);
gfst_save_plot (h, '../out/plate_placement.png', [1000 500]);
close (h);

% the table
ne = numel (n_exc); nm = numel (n_meas);
J = zeros (ne, nm); Jg = J; Vf = J; ff = J; sels = cell (ne, nm);
t0 = tic;
for a = 1:ne
  for c = 1:nm
    s = gfst_place_points (prob, n_meas(c), n_exc(a), ga_opts{:}, 'exclude', no_shaker);
    [Jg(a, c), Qc] = gfst_place_objective (probg, s.meas, s.exc);
    pk = gfst_flutter_pk (Mq, Cq, Kq, k, Qc, V, P.rho_air, P.b);
    J(a, c) = s.J; Vf(a, c) = pk.Vf; ff(a, c) = pk.ff; sels{a, c} = s;
  end
end
t_table = toc (t0);
err = Vf / pk_modal.Vf - 1;
fprintf ('\nIdeal condensed system vs the modal-GAF flutter (%.1f m/s, %.2f Hz); %.1f s for the table\n', ...
         pk_modal.Vf, pk_modal.ff, t_table);
fprintf ('%5s %5s %9s %9s %10s %9s %9s\n', 'n_exc', 'n_meas', 'J', 'GAF err', 'V_F (m/s)', 'dV_F', 'f_F (Hz)');
for a = 1:ne
  for c = 1:nm
    if isnan (Vf(a, c))
      fprintf ('%5d %5d %9.4f %9.3f %10s %9s %9s\n', n_exc(a), n_meas(c), J(a, c), Jg(a, c), 'none', '-', '-');
    else
      fprintf ('%5d %5d %9.4f %9.3f %10.1f %8.1f%% %9.2f\n', n_exc(a), n_meas(c), J(a, c), Jg(a, c), ...
               Vf(a, c), 100 * err(a, c), ff(a, c));
    end
  end
end
% smallest counts within tol (fewest points, then fewest shakers), both V_F and f_F
ok = abs (err) <= tol & abs (ff / pk_modal.ff - 1) <= tol;
[A, C] = ndgrid (n_exc, n_meas);
tot = A + C + 0.01 * A;
tot(~ok) = Inf;
[best, ib] = min (tot(:));
if isfinite (best)
  [a, c] = ind2sub (size (tot), ib);
  s = sels{a, c};
  fprintf ('\nSmallest counts within %g %% (V_F and f_F): %d excitation + %d measurement points\n', ...
           100 * tol, n_exc(a), n_meas(c));
  fprintf ('  V_F %.1f m/s (%+.1f %%), f_F %.2f Hz; excitation points %s; measurement points %s\n', ...
           Vf(a, c), 100 * err(a, c), ff(a, c), mat2str (s.xy_exc, 4), mat2str (s.xy_meas, 4));
else
  fprintf ('\nNo count in the table reaches %g %%\n', 100 * tol);
end
ok3 = find (ok(n_exc == 3, :));
if isempty (ok3)
  fprintf ('With the paper''s 3 shakers no measurement count up to %d reaches %g %%.\n', n_meas(end), 100 * tol);
end
fprintf ('(The objective and the GAF error fall with more points; the flutter error does not follow\n');
fprintf (' them closely: flutter is a sensitive coupling of modes, and a few percent of force\n');
fprintf (' error in the wrong term move it.)\n');
fprintf ('Plot: ../out/plate_placement.png\n');

% ---- Side by side: each interpolation of the condensation (gfst_condensed_aero 'interp') --
% The ideal condensed flutter error with the kept modes and with a structure of twice as
% many modes (spill-over shows there), for each count; the placement objective of each
% interpolation: the paper's mode-shape objective for the plain spline, the spill-over
% objective (gfst_place_problem 'spillover', over the 8 modes) for the spline with zero
% points on the root and for the modal expansion.
n_meas_s = [3 4 5 6 8 10 12];
t0 = tic;
S = placement_study (P, fe, aero, cand, k, V, n_exc, n_meas_s, ga_opts, no_shaker);
fprintf ('\nIdeal condensed flutter error, %%, kept modes / twice as many (modal-GAF %.1f / %.1f m/s); %.0f s\n', ...
         S.Vf_modal, toc (t0));
fprintf ('%5s %6s', 'n_exc', 'n_meas');
fprintf (' %27s', S.names{:});
fprintf ('\n');
for a = 1:numel (n_exc)
  for c = 1:numel (n_meas_s)
    fprintf ('%5d %6d', n_exc(a), n_meas_s(c));
    fprintf ('       %+8.2f / %+8.2f', 100 * squeeze (S.err(a, c, :, :))');
    fprintf ('\n');
  end
end
tol_s = 0.01;
for i = 1:numel (S.names)
  ok = all (abs (S.err(:, :, i, :)) <= tol_s, 4);
  [A, C] = ndgrid (n_exc, n_meas_s);
  tot = A + C;
  tot(~ok) = Inf;
  [best, ib] = min (tot(:));
  if isfinite (best)
    fprintf ('%s: within %g %% with both structures from %d shakers + %d sensors\n', S.names{i}, ...
             100 * tol_s, A(ib), C(ib));
  else
    fprintf ('%s: no count in the table within %g %% with both structures\n', S.names{i}, 100 * tol_s);
  end
end
h = figure ('visible', 'off');
for i = 1:numel (S.names)
  subplot (1, numel (S.names), i);
  semilogy (n_meas_s, max (abs (squeeze (S.err(:, :, i, :))), [], 3)' * 100, 'o-');
  xlabel ('sensors'); ylabel ([S.names{i} ': max |V_F error| [%]']);
  title (S.names{i}); grid on; set (gca, 'fontsize', 8);
  if i == 1
    legend (arrayfun (@(n) sprintf ('%d shakers', n), n_exc, 'UniformOutput', false), 'location', 'southwest');
  end
end
gfst_save_plot (h, '../out/plate_placement_interp.png', [1400 450]);
close (h);
fprintf ('Plot: ../out/plate_placement_interp.png\n');
