function L = paper_plate_loop ()
% L = paper_plate_loop (): the GFST loop of the paper's plate as gfst_table4.m runs it
% (make demo), in one struct for the examples and the tests: the plate (P =
% paper_plate ('four'), the genetic algorithm's 4 shakers and 5 sensors), FE (fe, M,
% K), modes 1-4 (mdl), DLM mesh (aero) with the wall image, the modal p-k flutter (pk)
% and that of the condensed forces (pkc), the condensed minimum-state RFA (rfa, nlag
% lags, exact at k = 0 and at pkc's reduced frequency kF), the loop options (opts: b,
% rho, noise), shakers (mult) (the paper's shakers with moving masses times mult,
% gains 1, amplifier corners P.fa), the plant sys = gfst_sscs of shakers (1), the ideal
% loop, the speed bracket Vb and the virtual stepped-sine test (test) of
% plate_identify_frf.  See gfst_table4.m for why these points, modes and meshes.
  P = paper_plate ('four');
  k = [0, logspace(-2, log10 (3), 24)]';   % reduced frequencies of the tabulated forces
  nlag = 6;                                % minimum-state lag states of the condensed RFA
  Vb = [300 800];                          % speed bracket of the flutter searches [m/s]
  noise = 1;                               % white noise on each condensed force [N]
  test = struct ('fs', 2048, 'f_steps', 1:0.1:60, 'duration', [1 3], 'amplitude', [0.1 0.3], ...
                 'noise', 0.01, 'seed', 300);   % the virtual stepped sine (paper 3.2)
  % ---- Structure, aerodynamics -------------------------------------------------------------
  fe = gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny);
  fe = gfst_fe_clamp (fe, 'edge', 1);
  [exc, node_e] = gfst_fe_dof (fe, P.xy_exc);
  fe = gfst_fe_mass (fe, fe.nodes(node_e, :), P.m_sensor);
  [meas, node_m] = gfst_fe_dof (fe, P.xy_meas);
  [M, K] = gfst_fe_matrices (fe);
  mdl = gfst_modal (M, K, max (P.modes_kept), P.zeta);
  aero = gfst_aero_mesh (P.panel);
  W = gfst_fe_interp (fe, mdl.Phi, fe.nodes);
  [~, gaf] = gfst_gaf (aero, P.mach, k, P.b, fe.nodes, W(1:3:end, :), 'sym', P.sym);
  pk = gfst_flutter_pk (mdl, gaf, linspace (Vb(1), Vb(2), 101), P.rho_air);
  [~, cond] = gfst_condensed_aero (aero, P.mach, k, P.b, fe.nodes(node_m, 1:2), fe.nodes(node_e, 1:2), ...
                                   'sym', P.sym);
  % the condensed generalised force Phi_e' Q_em Phi_m by p-k: what the ideal loop must give
  Pm = mdl.Phi(meas, :);
  Pe = mdl.Phi(exc, :);
  Qc = zeros (size (Pe, 2), size (Pm, 2), numel (k));
  for j = 1:numel (k)
    Qc(:, :, j) = Pe' * cond.Q(:, :, j) * Pm;
  end
  pkc = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, k, Qc, linspace (Vb(1), Vb(2), 101), P.rho_air, P.b);
  % minimum-state RFA exact at k = 0 and at that flutter point (the RFA's own error would
  % otherwise move the loop's flutter by 1-2 %, more than the controllers do)
  kF = 2 * pi * pkc.ff * P.b / pkc.Vf;
  rfa = gfst_rfa (cond, 'ms', nlag, 'exact_k0', true, 'exact_at', kF);
  opts = {'b', P.b, 'rho', P.rho_air, 'noise', noise};
  gains = ones (size (P.m_c));
  shakers = @(mult) gfst_shaker (mult * P.m_c, P.k_c, P.c_c, gains, 'fa', P.fa);
  sys = gfst_sscs (mdl, shakers (1), exc);
  ideal = gfst_loop (sys, meas, rfa, 'ideal', opts{:});

  L = struct ('P', P, 'fe', fe, 'M', M, 'K', K, 'mdl', mdl, 'aero', aero, 'k', k, 'nlag', nlag, ...
              'exc', exc, 'meas', meas, 'pk', pk, 'pkc', pkc, 'kF', kF, 'rfa', rfa, 'opts', {opts}, ...
              'shakers', shakers, 'sys', sys, 'ideal', ideal, 'Vb', Vb, 'test', test, 'noise', noise);
end
