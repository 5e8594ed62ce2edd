function test_place_plate ()
% The plate target of the point placement (issue 12): with the points the genetic
% algorithm chooses for the smallest counts that reach it (4 excitation + 5 measurement
% points, plate_placement.m), the ideal condensed system (p-k on Phi_e' Qem Phi_m) flutters
% within 2 % of the modal-GAF flutter speed and frequency; paper_plate ('four') holds
% those points.  The plate, mesh, image and modes are those of examples/paper_plate.m.
end

%!test
%! here = fileparts (which ('test_place_plate'));
%! addpath (fullfile (here, '..', '..', 'examples'));
%! P = paper_plate ('four');
%! fe = gfst_fe_clamp (gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, max (P.modes_kept), P.zeta);
%! aero = gfst_aero_mesh (P.panel);
%! node = (1:rows (fe.nodes))';
%! ix = mod (node - 1, P.nx + 1); iy = floor ((node - 1) / (P.nx + 1));
%! cand = fe.nodes(mod (ix, 2) == 0 & mod (iy, 2) == 0 & iy > 0, :);
%! prob = gfst_place_problem (fe, mdl, aero, cand, 'modes', P.modes_kept);
%! sel = gfst_place_points (prob, 5, 4, 'population', 60, 'generations', 150, 'seed', 1, ...
%!                          'min_distance', 0.12, 'exclude', struct ('exc', find (cand(:, 2) <= 0.05)));
%! assert (sel.xy_exc, P.xy_exc, 1e-12);
%! assert (sel.xy_meas, P.xy_meas, 1e-12);
%! k = [0, logspace(-2, log10 (2), 16)]';
%! V = 300:4:800;
%! probg = gfst_place_problem (fe, mdl, aero, cand, 'modes', P.modes_kept, 'objective', 'gaf', ...
%!                             'k', k, 'b', P.b, 'mach', P.mach, 'sym', P.sym);
%! [~, Qc] = gfst_place_objective (probg, sel.meas, sel.exc);
%! pm = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, k, probg.gaf.Qhh, V, P.rho_air, P.b);
%! pc = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, k, Qc, V, P.rho_air, P.b);
%! assert (abs (pc.Vf / pm.Vf - 1) < 0.02);
%! assert (abs (pc.ff / pm.ff - 1) < 0.02);
%! assert (pm.Vf > 540 && pm.Vf < 580);     % the modal flutter of plate_placement.m, 560.6 m/s
