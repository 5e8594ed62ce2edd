% plate_table4_modal.m: Table 4 redone on the paper's configuration, 3 shakers, with the
% condensation of the modal expansion (gfst_condensed_aero 'modal') and points placed
% against spill-over (gfst_place_problem 'spillover'); the loop's structure carries 8
% modes, twice the kept 1-4, so spill-over shows.  The 3 shakers (3 independent forces)
% fit the generalised forces of modes 1-8 by least squares weighted by the flexibility
% (omega_1/omega_i)^2 ('exc_weights'; the exact fit of modes 1-3 alone: -1.01 %), 8
% sensors expand modes 1-4 by least squares.  The sensor side's trade-off is printed at
% the end: 8 sensors for modes 1-8 are exact for the 8-mode structure (-0.65 %) but alias
% mode 9 (507 Hz) through their exact inverse: with 12 or 16 modes in the structure that
% condensed system goes unstable near 125-150 m/s, 496-499 Hz (a study outside this
% example, p-k with k up to 12), while the set below stays at -0.89 % (12 modes) and
% -0.92 % (16 modes).  gfst_table4.m (make demo) is not changed.
%
% For each point set (the 3-shaker modal set; the paper's 3 x 6 spline points of
% paper_plate; the 4-shaker set of paper_plate ('four') with the modal expansion) the rows
% are, as in gfst_table4.m, the modal-GAF and the condensed p-k flutter, the ideal loop
% (f_er = f_e), and the controllers fitted to a virtual stepped-sine test of that plant
% (controller 1 over 10-60 Hz, controller 2 over 10 Hz around the flutter frequency, the
% inverse fit, the model-based inverse) and no control, each against the ideal loop of the
% same plant (eigenvalues, gfst_loop_flutter 'eig').  The model-error column: the Monte
% Carlo (gfst_model_error) of the ideal condensed flutter on plants that differ from the
% design (0.2 +- 0.02 kg unmodelled at each shaker, normal draws, 200 samples): the median
% and the 95th percentile of |error|.
% Run from examples/: octave-cli --no-history plate_table4_modal.m     (some minutes)
%
% Measured (2026-12-23): 3 shakers x 8 sensors: condensed p-k -0.91 % against the
% 8-mode modal flutter (-0.81 % with modes 1-4), controller rows within 0.15 % of the
% ideal loop, model error median 0.99 %, 95th percentile 1.01 %; 3 x 6 splines: the ideal
% loop unstable at 188 m/s, 289 Hz, controller 1 and the inverse fit +1.5 % (they do not
% act there); 4 shakers x 5 sensors: +0.84 %, rows within 0.14 %, model error 0.67 %,
% 0.74 %.
warning ('off', 'Octave:gnuplot-graphics');
addpath ('../octave');
nmeas = 8;                               % sensors of the 3-shaker set (modes 1-4, least squares)
nmc = 200;                               % Monte Carlo samples
pert = struct ('mass_exc', [0.2 0.02]);  % the model error of the column
band1 = [10 60]; orders1 = 5:10; rms1 = 0.01; order2 = 2;   % the controllers of gfst_table4.m
configs = {'three', 'modal', sprintf('3 shakers x %d sensors, modal', nmeas); ...
           'ga', 'ips', 'paper''s 3 x 6 spline points'; ...
           'four', 'modal', '4 shakers x 5 sensors, modal'};
names = {'controller 1 (10-60 Hz)', 'controller 2 (flutter +- 5 Hz)', 'inverse fit', 'model-based', 'no control'};
fields = {'c1', 'c2', 'inv', 'model', ''};
L = paper_plate_loop ();                 % the virtual test settings of gfst_table4.m
w = warning ('off', 'gfst:noSignChange');
T = struct ();
for c = 1:rows (configs)
  t0 = tic;
  C = table4_modal_config (configs{c, 1}, nmeas, configs{c, 2});
  ri = gfst_loop_flutter (C.ideal, C.Vb, 'method', 'eig');
  [H, f] = plate_identify_frf (C.sys, L.test);
  [fit1, q1] = table4_fit_order (f, H, band1, orders1, rms1);
  ctrl.c1 = gfst_ctrl_decoupling (fit1);
  band2 = round (ri.ff) + [-5 5];
  if band2(2) <= max (f)
    ctrl.c2 = gfst_ctrl_decoupling (gfst_tf_fit (f, H, band2, order2));
  else   % a loop unstable above the test's band (spill-over): no controller 2 for it
    ctrl.c2 = [];
  end
  Hi = zeros (size (H));
  for j = 1:numel (f)
    Hi(:, :, j) = inv (H(:, :, j));
  end
  ctrl.inv = gfst_ctrl_inverse_fit (f, Hi, band1, q1);
  ctrl.model = gfst_ctrl_model_inverse (C.sys);
  rows_c = cell (1, numel (names));
  for j = 1:numel (names)
    if isempty (fields{j})
      lc = gfst_loop (C.sys, C.meas, C.rfa, 'open', C.opts{:});
    elseif isempty (ctrl.(fields{j}))
      rows_c{j} = struct ('Vf', NaN, 'ff', NaN);
      continue;
    else
      lc = gfst_loop (C.sys, C.meas, C.rfa, ctrl.(fields{j}), C.opts{:});
    end
    rows_c{j} = gfst_loop_flutter (lc, C.Vb, 'method', 'eig');
  end
  T(c).C = C; T(c).ideal = ri; T(c).rows = rows_c; T(c).order1 = q1; T(c).band2 = band2;
  T(c).time = toc (t0);
end
warning (w);
% the model-error column: the design as built (its FE, points and condensed forces)
mc = cell (1, rows (configs));
for c = [1 3]
  C = T(c).C;
  design = struct ('fe', C.fe, 'xy_meas', C.xy_meas, 'xy_exc', C.xy_exc, 'Qem', C.Qem, 'k', C.k, ...
                   'b', C.P.b, 'aero', C.aero, 'V', C.V, 'rho', C.P.rho_air, 'sym', C.P.sym, ...
                   'nmodes', 8, 'zeta', C.P.zeta);
  if c == 1
    [mc{c}, h] = gfst_model_error (design, pert, nmc, 1);
    gfst_save_plot (h, '../out/plate_table4_modal_mc.png', [700 450]);
    close (h);
  else
    mc{c} = gfst_model_error (design, pert, nmc, 1);
  end
end

fprintf ('Table 4 on the paper''s configuration: structure with 8 modes; modal condensation of modes 1-4 at\n');
fprintf ('the sensors (least squares) and 1-8 at the 3 shakers (flexibility-weighted least squares), of modes 1-4 (4 shakers)\n');
fprintf ('(V m/s, f Hz; %% against the ideal loop of the same plant; eigenvalues of the loop)\n\n');
for c = 1:rows (configs)
  C = T(c).C; ri = T(c).ideal;
  fprintf ('%s: shakers %s, sensors %s (%.0f s)\n', configs{c, 3}, mat2str (C.xy_exc, 3), mat2str (C.xy_meas, 3), T(c).time);
  if c == 2
    fprintf ('  (the controllers act in 10-60 Hz; this loop goes unstable near 290 Hz, spill-over of the splines)\n');
  end
  fprintf ('  %-34s %8.2f %8.2f\n', 'modal GAF, p-k', C.pk.Vf, C.pk.ff);
  fprintf ('  %-34s %8.2f %8.2f   %+7.3f %% against the modal GAF (with modes 1-4 only: %+.3f %%)\n', ...
           'condensed forces, p-k', C.pkc.Vf, C.pkc.ff, 100 * (C.pkc.Vf / C.pk.Vf - 1), 100 * (C.pkc4.Vf / C.pk4.Vf - 1));
  fprintf ('  %-34s %8.2f %8.2f\n', 'ideal loop', ri.Vf, ri.ff);
  for j = 1:numel (names)
    r = T(c).rows{j};
    lab = names{j};
    if j == 1
      lab = sprintf ('controller 1 (10-60 Hz, order %d)', T(c).order1);
    elseif j == 2
      lab = sprintf ('controller 2 (%d-%d Hz)', T(c).band2);
    end
    if isnan (r.Vf) && j == 2
      fprintf ('  %-34s %8s   (the band lies above the test''s 1-60 Hz)\n', lab, '-');
      continue;
    end
    fprintf ('  %-34s %8.2f %8.2f   %+7.3f %% %+7.3f %%\n', lab, r.Vf, r.ff, 100 * (r.Vf / ri.Vf - 1), ...
             100 * (r.ff / ri.ff - 1));
  end
  if ~isempty (mc{c})
    fprintf ('  %-34s median %.2f %%, 95th percentile %.2f %% (%d samples, %.0f s; design %+.2f %%)\n', ...
             'model error (0.2 +- 0.02 kg/shaker)', 100 * mc{c}.median, 100 * mc{c}.p95, nmc, mc{c}.time, ...
             100 * mc{c}.nominal);
  end
  fprintf ('\n');
end
% the trade-off of the sensor side: the same 3 shakers with other sensor sets
fprintf ('The sensor side''s trade-off, 3 shakers (modes 1-8, weighted):\n');
fprintf ('  %-36s %-22s %-22s %s\n', '', 'condensed p-k, 8 modes', 'with modes 1-4 only', 'model error: median, 95th percentile');
fprintf ('  %-36s %+21.3f%% %+21.3f%% %.2f %%, %.2f %%\n', sprintf ('%d sensors for modes 1-4 (above)', nmeas), ...
         100 * (T(1).C.pkc.Vf / T(1).C.pk.Vf - 1), 100 * (T(1).C.pkc4.Vf / T(1).C.pk4.Vf - 1), 100 * mc{1}.median, 100 * mc{1}.p95);
for alt = {{4, 1:4}, {8, 1:8}}
  Ca = table4_modal_config ('three', alt{1}{1}, 'modal', alt{1}{2});
  design = struct ('fe', Ca.fe, 'xy_meas', Ca.xy_meas, 'xy_exc', Ca.xy_exc, 'Qem', Ca.Qem, 'k', Ca.k, ...
                   'b', Ca.P.b, 'aero', Ca.aero, 'V', Ca.V, 'rho', Ca.P.rho_air, 'sym', Ca.P.sym, ...
                   'nmodes', 8, 'zeta', Ca.P.zeta);
  mca = gfst_model_error (design, pert, nmc, 1);
  fprintf ('  %-36s %+21.3f%% %+21.3f%% %.2f %%, %.2f %%\n', sprintf ('%d sensors for modes 1-%d', alt{1}{1}, max (alt{1}{2})), ...
           100 * (Ca.pkc.Vf / Ca.pk.Vf - 1), 100 * (Ca.pkc4.Vf / Ca.pk4.Vf - 1), 100 * mca.median, 100 * mca.p95);
end
fprintf ('  (8 sensors for modes 1-8: exact for this 8-mode structure, but unstable near 150 m/s, 499 Hz with\n');
fprintf ('   12 or 16 modes (mode 9 aliased), and the most sensitive to the unmodelled masses)\n\n');
ctl = cell2mat (cellfun (@(t) cellfun (@(r) r.Vf, t.rows(1:4)) / t.ideal.Vf - 1, num2cell (T), 'UniformOutput', false)');
fprintf ('Controller rows against their ideal loops: at most %.3f %% (3 shakers), %.3f %% (3 x 6 splines), %.3f %% (4 shakers)\n', ...
         100 * max (abs (ctl), [], 2));   % max skips NaN
