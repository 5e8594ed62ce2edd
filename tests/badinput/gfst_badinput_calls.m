function [calls, F] = gfst_badinput_calls ()
% [calls, F] = gfst_badinput_calls (): one valid call per public function, for the
% bad-input matrix.  calls(i).fn is the function, calls(i).nout its number of outputs,
% calls(i).args a string that evaluates (with the fixtures F in scope) to the cell of
% valid arguments.  To cover a new function add one line to the table below (and a
% fixture to F if it needs a model).  Models are small so that each case runs fast.
% calls(i).nan_ok lists the outputs that may be NaN or Inf by contract (e.g. no
% flutter speed in the range), which are not counted as silent non-finite results.
  F = fixtures ();
  tab = {
    % function                  nout  arguments
    'gfst_aero_mesh',             1,  '{F.panel}'
    'gfst_block',                 1,  '{F.d0, ''k'', ''gain'', ''K'', [1 2; 3 4]}'
    'gfst_condensed_aero',        1,  '{F.aero, 0.2, [0.05 0.4], 0.375, F.xm, F.xe}'
    'gfst_connect',               1,  '{F.dck, ''c'', ''k.u''}'
    'gfst_coupled_modes',         3,  '{F.sys}'
    'gfst_db2gain',               1,  '{[28.4 26.7]}'
    'gfst_diagram',               1,  '{}'
    'gfst_dlm',                   1,  '{F.aero, 0.5, [0 0.4], 0.375}'
    'gfst_dlm_kernel',            2,  '{[1.3 -0.7 2], [0.4 0.8 -1.5], [0.3 -0.2 0.7], 0.2, -0.3, 0.5, 1.7}'
    'gfst_fe_beam',               1,  '{[0 0 0], [1 2 2], F.sec, F.mat, 4}'
    'gfst_fe_clamp',              1,  '{F.fe, ''edge'', 4}'
    'gfst_fe_dof',                3,  '{F.fec, [0.74 0.52; 1 1], ''w''}'
    'gfst_fe_interp',             2,  '{F.fec, F.Phi_fe, [0.5 0.25; 0.31 0.47]}'
    'gfst_fe_mass',               1,  '{F.fe, [0.3 0.4; 1 1], [0.023 0.05]}'
    'gfst_fe_matrices',           2,  '{F.fec}'
    'gfst_fe_plate',              1,  '{[0 0; 2 0; 2 1; 0 1], 0.01, 70e9, 0.3, 2700, 4, 2}'
    'gfst_fe_plot',               1,  '{F.fec, F.u_fe}'
    'gfst_fe_spring',             1,  '{F.feb, [1 5], ''w'', 1000}'
    'gfst_flutter_pk',            1,  '{F.Mh, zeros(2), F.Kh, F.k, F.Q, F.V, 1, 1}'
    'gfst_flutter_ss',            1,  '{F.Mh, zeros(2), F.Kh, F.rfa, F.V, 1, 1}'
    'gfst_flutter_frf',           1,  '{F.f_frf, F.H_frf, F.aero_frf, linspace(1.5, 3, 7), 1}'
    'gfst_flutter_frf_mc',        1,  '{F.f_frf, F.modes_frf, F.aero_frf, linspace(1.8, 2.6, 5), 1, 2, ''noise'', 0.01, ''parallel'', false}'
    'gfst_force_frf',             1,  '{F.sys, [0 0.5 1.7 3.2 10]}'
    'gfst_frf_estimate',          2,  '{F.u_est, F.y_est, 100, ''nfft'', 64}'
    'gfst_frf_stepped_sine',      2,  '{F.u_st, F.y_st, 200, F.st}'
    'gfst_gaf',                   1,  '{F.aero, 0.2, [0 0.3], 0.375, F.xs, F.Phi_s}'
    'gfst_inverse_frf',           1,  '{F.sys, [0.5 1.7 3.2]}'
    'gfst_linearize',             1,  '{F.dloop}'
    'gfst_model_error',           1,  '{F.me_design, F.me_pert, 1, 1, ''parallel'', false}'
    'gfst_modal',                 1,  '{diag([2 1 1]), [300 -100 0; -100 200 -100; 0 -100 100], 3, 0.02}'
    'gfst_modal_from_modes',      1,  '{[10 25], 0.02, [1 0.5; 0.3 -1; 0.1 0.2], [2 3]}'
    'gfst_modal_from_test',       2,  '{[10 25], 0.02, [], ''residues'', cat(3, [1 0.5; 0.3 -1], [0.2 0.4; 0.1 0.2]), ''aero'', F.aero_frf}'
    'gfst_plot_vg',               1,  '{F.fl, F.fig}'
    'gfst_plot_nyquist',          1,  '{F.frf}'
    'gfst_rfa',                   1,  '{F.k, F.Q, ''roger'', [-0.2; -0.9], ''exact_k0'', true}'
    'gfst_rfa_eval',              1,  '{F.rfa, [0 0.3 2]}'
    'gfst_rfa_ss',                1,  '{F.rfa, 80, 0.5, 1500}'
    'gfst_save_plot',             0,  '{F.fig, [tempname() ''.png''], [320 240]}'
    'gfst_options',               1,  '{''progress''}'
    'gfst_set_param',             1,  '{F.dk, ''k'', ''K'', 5}'
    'gfst_shaker',                1,  '{[0.153 0.238], [6340.5 8439.8], [2.056 3.048], [26.3 21.6], ''fa'', [0 2]}'
    'gfst_shaker_identify',       1,  '{F.t_id, F.y1_id, F.y2_id, 0.1, ''skip'', 2}'
    'gfst_signal_burst_random',   2,  '{1000, 0.5, 2, ''burst'', 0.6, ''seed'', 7}'
    'gfst_signal_chirp',          2,  '{1000, 0.5, 5, 80}'
    'gfst_signal_stepped_sine',   3,  '{200, [3 4 5]}'
    'gfst_simulate',              1,  '{F.dlag, 0.5, 1e-2}'
    'gfst_spline_beam',           2,  '{F.xs_beam, [0 0.05; 0.5 0.3; 1 0.5]}'
    'gfst_spline_ips',            2,  '{[0 0; 1 0; 0 1; 1 1; 0.3 0.6; 0.8 0.2], [0.5 0.5; 2 -1; 0.1 0.9]}'
    'gfst_ss_simulate',           2,  '{F.ss, ones(50, 1), 50}'
    'gfst_sscs',                  1,  '{F.mdl, F.sh, [3 1]}'
    'gfst_sscs_ss',               1,  '{F.sys, [1 2]}'
    'gfst_theodorsen',            2,  '{[0 0.1 0.5], -0.2}'
    'gfst_uff_read',              1,  '{F.uff_file, ''strict'', false}'
    'gfst_uff_write',             0,  '{[tempname() ''.uff''], F.uff_ds}'
    'gfst_tf_fit',                1,  '{F.f_fit, F.H_fit, [0.5 5], 4}'
    'gfst_tf_eval',               1,  '{F.fit, [1 2 3]}'
    'gfst_ctrl_decoupling',       1,  '{F.fit}'
    'gfst_ctrl_inverse_fit',      1,  '{F.f_fit, F.Hi_fit, [0.5 5], 4}'
    'gfst_ctrl_model_inverse',    1,  '{F.sys}'
    'gfst_ctrl_effect',           2,  '{F.sys, F.ctrl, [0.5 1 2 3], [1 3]}'
    'gfst_loop',                  1,  '{F.sys, [1 2 3], F.rfa_c, ''ideal'', ''tf'', 0.2, ''delay'', 0.01}'
    'gfst_loop_diagram',          1,  '{F.loop, 20}'
    'gfst_loop_eig',              1,  '{F.loop, 20}'
    'gfst_loop_flutter',          1,  '{F.loop, [1 30], ''method'', ''eig'', ''maxiter'', 30}'
    'gfst_rt_discretise',         1,  '{F.rfa_c, 20, 1, 1.2, eye(2), 1000}'
    'gfst_loop_delay',            1,  '{F.loop_s}'
    'gfst_rt_run',                1,  '{F.loop_s, 20, 1000, 0.01, ''realtime'', false}'
    'gfst_place_problem',         1,  '{F.fe_p, F.mdl_fe, F.aero_p}'
    'gfst_place_objective',       1,  '{F.prob, [1 2 3], [4 5 6]}'
    'gfst_place_points',          1,  '{F.prob, 3, 3, ''generations'', 3, ''population'', 6}'
    'gfst_place_plot',            1,  '{F.prob, F.sel, F.info, F.fig}'
    'gfst_to_ss',                 1,  '{F.ss}'
  };
  nan_ok = struct ('gfst_flutter_pk', {{'out{1}.Vf', 'out{1}.ff', 'out{1}.divergence.V', 'out{1}.divergence.qinf'}}, ...
                   'gfst_flutter_ss', {{'out{1}.Vf', 'out{1}.ff', 'out{1}.divergence.V', 'out{1}.divergence.qinf'}}, ...
                   'gfst_shaker', {{'out{1}.f_hz', 'out{1}.zeta'}}, ...
                   'gfst_loop_flutter', {{'out{1}.Vf', 'out{1}.ff', 'out{1}.divergence.V', 'out{1}.divergence.root', ...
                                          'out{1}.real_growth', 'out{1}.growth', 'out{1}.freq'}}, ...
                   'gfst_flutter_frf', {{'out{1}.Vf', 'out{1}.ff', 'out{1}.refine.residual'}}, ...
                   'gfst_flutter_frf_mc', {{'out{1}.ref.Vf', 'out{1}.ref.ff', 'out{1}.Vf', 'out{1}.ff', ...
                                            'out{1}.err_V', 'out{1}.err_f', ...
                                            'out{1}.stats.err_V.mean', 'out{1}.stats.err_V.std', 'out{1}.stats.err_V.p05', 'out{1}.stats.err_V.p50', ...
                                            'out{1}.stats.err_V.p95', 'out{1}.stats.err_V.maxabs', 'out{1}.stats.err_f.mean', 'out{1}.stats.err_f.std', ...
                                            'out{1}.stats.err_f.p05', 'out{1}.stats.err_f.p50', 'out{1}.stats.err_f.p95', 'out{1}.stats.err_f.maxabs'}}, ...
                   'gfst_model_error', {{'out{1}.err', 'out{1}.Vf', 'out{1}.Vf_plant', 'out{1}.median', ...
                                         'out{1}.p95', 'out{1}.nominal', 'out{1}.raw.err', 'out{1}.raw.Vf', ...
                                         'out{1}.raw.Vf_plant'}});
  calls = struct ('fn', tab(:, 1), 'nout', tab(:, 2), 'args', tab(:, 3), 'nan_ok', {{}});
  for i = 1:numel (calls)
    if isfield (nan_ok, calls(i).fn)
      calls(i).nan_ok = nan_ok.(calls(i).fn);
    end
  end
end

function F = fixtures ()
  F.panel = struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.25 1.5 0], 'c4', 0.5, 'nspan', 4, 'nchord', 3);
  F.aero = gfst_aero_mesh (F.panel);
  F.xm = [0.1 0.1; 0.9 0.2; 0.4 1.4; 0.7 1.3];
  F.xe = [0.2 0.3; 0.8 0.4; 0.5 1.2];
  F.xs = [F.xm; F.xe];
  F.Phi_s = [ones(7, 1), -(F.xs(:, 1) - 0.3)];
  F.d0 = gfst_diagram ();
  F.dk = gfst_block (F.d0, 'k', 'gain', 'K', 2);
  F.dck = gfst_block (F.dk, 'c', 'constant');
  d = gfst_block (F.d0, 'u', 'step');
  d = gfst_block (d, 'lag', 'transfer_function', 'num', 1, 'den', [0.5 1]);
  d = gfst_block (d, 'y', 'logger');
  d = gfst_connect (d, 'u', 'lag');
  F.dlag = gfst_connect (d, 'lag', 'y');
  d = gfst_block (F.d0, 'r', 'constant', 'value', 0);
  d = gfst_block (d, 'e', 'sum', 'signs', '+-');
  d = gfst_block (d, 'p', 'transfer_function', 'num', 2, 'den', [1 3 0]);
  d = gfst_block (d, 'y', 'logger');
  d = gfst_connect (d, 'r', 'e.1');
  d = gfst_connect (d, 'p', 'e.2');
  d = gfst_connect (d, 'e', 'p');
  F.dloop = gfst_connect (d, 'p', 'y');
  M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
  F.mdl = gfst_modal (M, K, 3, 0.02);
  F.sh = gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7], [3 5], 'fa', [0 2]);
  F.sys = gfst_sscs (F.mdl, F.sh, [3 1]);
  F.sec = struct ('A', 1e-4, 'Iy', 2e-9, 'Iz', 3e-9, 'J', 4e-9);
  F.mat = struct ('E', 70e9, 'G', 26e9, 'rho', 2700);
  F.fe = gfst_fe_plate ([0 0; 2 0; 2 1; 0 1], 0.01, 70e9, 0.3, 2700, 4, 2);
  F.fec = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), 'edge', 1);
  F.Phi_fe = reshape (mod (1:2*size (F.fec.dof, 1), 7) / 7, [], 2);
  F.u_fe = F.Phi_fe(:, 1);
  % controllers, loop, placement (issues 10-12)
  F.f_fit = (0.5:0.25:5)';
  F.H_fit = gfst_force_frf (F.sys, F.f_fit);
  F.Hi_fit = gfst_inverse_frf (F.sys, F.f_fit);
  F.fit = gfst_tf_fit (F.f_fit, F.H_fit, [0.5 5], 4);
  F.ctrl = gfst_ctrl_model_inverse (F.sys);
  F.rfa_c = struct ('A0', [1 0 0.5; 0 1 0], 'A1', 0.1 * ones (2, 3), 'A2', zeros (2, 3), ...
                    'D', [0.2; 0.1], 'E', [0 0.3 0.1], 'R', -0.5);
  F.loop = gfst_loop (F.sys, [1 2 3], F.rfa_c, 'ideal', 'tf', 0.2);
  F.loop_s = gfst_loop (F.sys, [1 2 3], F.rfa_c, 'ideal', 'tf', 0.2, 'fs', 1000, 'dt', 1e-3);
  F.aero_p = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 2, 'nchord', 2));
  [Mf, Kf] = gfst_fe_matrices (gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 4, 4), 'edge', 1));
  F.fe_p = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 4, 4), 'edge', 1);
  F.mdl_fe = gfst_modal (Mf, Kf, 3, 0.02);
  F.prob = gfst_place_problem (F.fe_p, F.mdl_fe, F.aero_p);
  [F.sel, F.info] = gfst_place_points (F.prob, 3, 3, 'generations', 3, 'population', 6);
  xm_p = [0.3 0.5; 0.7 0.8; 0.9 0.3]; xe_p = [0.5 0.5; 0.8 0.9; 0.2 0.7];
  F.me_pert = struct ('mass_exc', [0.01 0.002]);
  F.me_design = struct ('fe', F.fe_p, 'xy_meas', xm_p, 'xy_exc', xe_p, 'k', [0 0.5], 'b', 0.5, ...
                        'aero', F.aero_p, 'V', 10:10:200, 'rho', 1.225, 'nmodes', 3, ...
                        'Qem', gfst_condensed_aero (F.aero_p, 0, [0 0.5], 0.5, xm_p, xe_p));
  F.feb = gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1e-4, 'Iy', 1e-9), struct ('E', 70e9, 'rho', 2700), 4, 'planar');
  % typical section (Hodges and Pierce), Theodorsen forces
  a = -1/5; xt = 0.1; mu = 20; r2 = 6/25; sig = 2/5; m = mu * pi;
  F.Mh = m * [1 xt; xt r2];  F.Kh = m * diag ([sig^2, r2]);
  F.k = [0, logspace(-2, log10 (2), 12)]';
  F.Q = gfst_theodorsen (F.k, a);
  F.V = linspace (0.5, 3, 11);
  F.rfa = gfst_rfa (F.k, F.Q, 'ms', 2);
  F.fl = gfst_flutter_pk (F.Mh, zeros (2), F.Kh, F.k, F.Q, F.V, 1, 1);
  % its FRF (1 % stiffness-proportional damping) for the FRF route
  F.f_frf = (0.004:0.004:0.3)';
  F.H_frf = zeros (2, 2, numel (F.f_frf));
  for j = 1:numel (F.f_frf)
    w = 2*pi * F.f_frf(j);
    F.H_frf(:,:,j) = inv (-w^2 * F.Mh + 0.01i*w * F.Kh + F.Kh);
  end
  F.aero_frf = struct ('Q', F.Q, 'k', F.k, 'b', 1);
  F.frf = gfst_flutter_frf (F.f_frf, F.H_frf, F.aero_frf, linspace (1.5, 3, 7), 1);
  [Ph, L] = eig (F.Kh, F.Mh);
  Ph = Ph ./ sqrt (diag (Ph' * F.Mh * Ph))';
  F.modes_frf = struct ('freq_hz', sqrt (diag (L)) / (2*pi), 'zeta', 0.005, ...
                        'shape', @(xy) interp1 ([1; 2], Ph, xy(:,1), 'linear', 'extrap'), ...
                        'xy_meas', [1 0; 2 0], 'xy_exc', [1 0; 2 0]);
  F.ss = struct ('A', -3, 'B', 2, 'C', 1, 'D', 0);
  n = 512;
  u = sin ((1:n)' * [0.3 0.71]) + cos ((1:n)' * [1.1 0.37]);
  F.u_est = u;
  F.y_est = u * [1 0.5; -0.3 2].' + 0.01 * cos ((1:n)' * [2.3 0.9]);
  [F.u_st, ~, F.st] = gfst_signal_stepped_sine (200, [3 4 5], 'duration', [0.5 0.5], 'settle', 0.1);
  F.y_st = 2 * F.u_st;
  fs = 1024; F.t_id = (0:1/fs:1)';
  w1 = sqrt (6340.5 / 0.153); z1 = 2.056 / (2 * sqrt (6340.5 * 0.153));
  w2 = sqrt (6340.5 / 0.253); z2 = 2.056 / (2 * sqrt (6340.5 * 0.253));
  F.y1_id = exp (-z1 * w1 * F.t_id) .* cos (w1 * sqrt (1 - z1^2) * F.t_id);
  F.y2_id = exp (-z2 * w2 * F.t_id) .* cos (w2 * sqrt (1 - z2^2) * F.t_id);
  F.xs_beam = [0.2 * ones(5, 1), [0; 0.1; 0.25; 0.4; 0.55]];
  F.fig = figure ('visible', 'off');
  plot (F.fig, 1:10, (1:10).^2);
  root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
  F.uff_file = fullfile (root, 'tests', 'data', 'uff', 'dataset58_ascii_time.uff');
  h.type = 58; h.func_type = 4; h.rsp_node = 3; h.rsp_dir = 3;
  h.abscissa_inc = 0.5; h.data = [1+2i; 3-1i; 0.5i];
  F.uff_ds = {h};
end
