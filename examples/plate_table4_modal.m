% plate_table4_modal.m: Table 4 redone on the paper's configuration, 3 shakers, with the
% condensation of the modal expansion (gfst_condensed_aero 'modal', modes 1-4) and points
% placed against spill-over (gfst_place_problem 'spillover'); the loop's structure carries
% 8 modes.  Rows against the ideal loop of the same plant, as gfst_table4.m (which is not
% changed): the ideal loop and the model-based controller (gfst_ctrl_model_inverse), for
% the 3-shaker modal set, the paper's 3 x 6 spline points, and the 4-shaker set; and the
% model error of the 3-shaker set (gfst_model_error: 0.2 +- 0.02 kg at each shaker
% unmodelled).  Loop flutter by eigenvalues (gfst_loop_flutter 'eig').
% Run from examples/: octave-cli --no-history plate_table4_modal.m
warning ('off', 'Octave:gnuplot-graphics');
addpath ('../octave');
nmeas = 4;
nmc = 200;
configs = {'three', 'modal', sprintf('3 shakers x %d sensors, modal', nmeas); ...
           'ga', 'ips', '3 x 6 spline points (paper_plate)'; ...
           'four', 'modal', '4 shakers x 5 sensors, modal'};
fprintf ('%-36s %10s %10s %10s %12s %12s %12s\n', 'configuration', 'modal p-k', 'cond. p-k', 'err', ...
         'ideal loop', 'model-based', 'vs ideal');
w = warning ('off', 'gfst:noSignChange');
for c = 1:rows (configs)
  t0 = tic;
  C = table4_modal_config (configs{c, 1}, nmeas, configs{c, 2});
  ri = gfst_loop_flutter (C.ideal, C.Vb, 'method', 'eig');
  lc = gfst_loop (C.sys, C.meas, C.rfa, gfst_ctrl_model_inverse (C.sys), C.opts{:});
  rc = gfst_loop_flutter (lc, C.Vb, 'method', 'eig');
  fprintf ('%-36s %10.1f %10.1f %9.2f%% %12.1f %12.1f %11.2f%%   (%.0f s)\n', configs{c, 3}, C.pk.Vf, C.pkc.Vf, ...
           100 * (C.pkc.Vf / C.pk.Vf - 1), ri.Vf, rc.Vf, 100 * (rc.Vf / ri.Vf - 1), toc (t0));
  fprintf ('%36s %10.1f %10.1f %10s %12.1f %12.1f   (f_F, Hz)\n', '', C.pk.ff, C.pkc.ff, '', ri.ff, rc.ff);
  if c == 1
    C3 = C;
  end
end
warning (w);
design = struct ('fe', C3.fe, 'xy_meas', C3.xy_meas, 'xy_exc', C3.xy_exc, 'Qem', C3.Qem, 'k', C3.k, ...
                 'b', C3.P.b, 'aero', C3.aero, 'V', C3.V, 'rho', C3.P.rho_air, 'sym', C3.P.sym, ...
                 'nmodes', 8, 'zeta', C3.P.zeta);
[res, h] = gfst_model_error (design, struct ('mass_exc', [0.2 0.02]), nmc, 1);
fprintf ('\nModel error of the 3-shaker set, 0.2 +- 0.02 kg unmodelled at each shaker (%d samples, %.0f s, parallel %d):\n', ...
         nmc, res.time, res.parallel);
fprintf ('  flutter error |V_F,cond / V_F,plant - 1|: median %.2f %%, 95th percentile %.2f %% (design itself %+.2f %%)\n', ...
         100 * res.median, 100 * res.p95, 100 * res.nominal);
gfst_save_plot (h, '../out/plate_table4_modal_mc.png', [700 450]);
close (h);
