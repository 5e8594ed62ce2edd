function C = table4_modal_config (points, nmeas, interp, sensor_modes)
% C = table4_modal_config (points, nmeas, interp, sensor_modes): a GFST loop of the paper's plate for the
% Table 4 redo on the paper's configuration (plate_table4_modal.m; gfst_table4.m is not
% changed).  points: 'three' (the paper's 3 shakers with nmeas sensors, placed for the
% modal interpolation by the spill-over objective), 'ga' (the paper's 3 x 6 spline points
% of paper_plate) or 'four' (paper_plate ('four')); interp: 'modal' or 'ips'.  The loop's
% structure carries 8 modes, twice the P.modes_kept (1-4), so spill-over shows.  The
% modal condensation of 'three' expands modes 1-4 on the sensor side (least squares from
% nmeas >= 4 sensors); its 3 shakers fit the generalised forces of modes 1-8 by
% flexibility-weighted least squares (gfst_condensed_aero 'exc_weights', the default for
% more modes than shakers; the points are placed for the exact fit of modes 1-3); that of
% 'four' modes 1-4 on both sides (5 sensors).  sensor_modes (optional, 'three' only) replaces the
% sensor side's modes 1-4.  Fields:
% P, fe (design FE, force-sensor masses at the shakers), mdl (8 modes), aero, k,
% xy_meas, xy_exc, exc, meas (DOFs), Qem, cond (result struct), pk (modal-GAF p-k, 8
% modes), pkc (ideal condensed p-k, 8 modes), pkc4 (the same with modes 1-4), rfa, sys
% (paper's shakers), ideal (ideal loop), opts, Vb, modes, modes_exc.
  P = paper_plate (ifelse_str (strcmp (points, 'four'), 'four', 'ga'));
  k = [0, logspace(-2, log10 (3), 24)]';
  V = 20:2:900;
  fe = gfst_fe_clamp (gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny), 'edge', 1);
  aero = gfst_aero_mesh (P.panel);
  m = P.modes_kept;
  m2 = 1:2 * numel (m);
  modes = m;
  modes_exc = [];
  if strcmp (points, 'three')
    if nargin > 3
      modes = sensor_modes;
    end
    modes_exc = m2;                      % flexibility-weighted least squares
    [M, K] = gfst_fe_matrices (fe);
    mdl0 = gfst_modal (M, K, numel (m2), P.zeta);
    node = (1:rows (fe.nodes))';
    ix = mod (node - 1, P.nx + 1);
    iy = floor ((node - 1) / (P.nx + 1));
    cand = fe.nodes(mod (ix, 2) == 0 & mod (iy, 2) == 0 & iy > 0, :);
    prob = gfst_place_problem (fe, mdl0, aero, cand, 'modes', modes, 'modes_exc', 1:3, ...
                               'objective', 'spillover', 'interp', 'modal');
    s = gfst_place_points (prob, nmeas, 3, 'population', 60, 'generations', 100, 'seed', 1, ...
                           'min_distance', 0.12, 'exclude', struct ('exc', find (cand(:, 2) <= 0.05)));
    P.xy_exc = s.xy_exc;
    P.xy_meas = s.xy_meas;
  end
  [exc, node_e] = gfst_fe_dof (fe, P.xy_exc);
  fe = gfst_fe_mass (fe, fe.nodes(node_e, :), P.m_sensor);
  meas = gfst_fe_dof (fe, P.xy_meas);
  [M, K] = gfst_fe_matrices (fe);
  mdl = gfst_modal (M, K, numel (m2), P.zeta);
  dlm = {'sym', P.sym};
  if strcmp (interp, 'modal')
    ew = ifelse_str (isempty (modes_exc), 'none', 'flexibility');
    io = {'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes', modes, 'modes_exc', modes_exc, 'exc_weights', ew};
  else
    io = {};
  end
  [Qem, cond] = gfst_condensed_aero (aero, P.mach, k, P.b, P.xy_meas, P.xy_exc, io{:}, dlm{:});
  Qhh = gfst_gaf (aero, P.mach, k, P.b, [], mdl.Phi, 'fe', fe, dlm{:});
  pk = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, k, Qhh, V, P.rho_air, P.b);
  Pm = mdl.Phi(meas, :);
  Pe = mdl.Phi(exc, :);
  Qc = zeros (numel (m2), numel (m2), numel (k));
  for j = 1:numel (k)
    Qc(:, :, j) = Pe' * Qem(:, :, j) * Pm;
  end
  pkc = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, k, Qc, V, P.rho_air, P.b);
  pk4 = gfst_flutter_pk (mdl.Mq(m, m), mdl.Cq(m, m), mdl.Kq(m, m), k, Qhh(m, m, :), V, P.rho_air, P.b);
  pkc4 = gfst_flutter_pk (mdl.Mq(m, m), mdl.Cq(m, m), mdl.Kq(m, m), k, Qc(m, m, :), V, P.rho_air, P.b);
  kF = 2 * pi * pkc.ff * P.b / pkc.Vf;
  if isfinite (kF) && kF <= max (k)
    rfa = gfst_rfa (cond, 'ms', 6, 'exact_k0', true, 'exact_at', kF);
  else
    rfa = gfst_rfa (cond, 'ms', 6, 'exact_k0', true);
  end
  opts = {'b', P.b, 'rho', P.rho_air, 'noise', 1};
  shakers = gfst_shaker (P.m_c, P.k_c, P.c_c, ones (size (P.m_c)), 'fa', P.fa);
  sys = gfst_sscs (mdl, shakers, exc);
  ideal = gfst_loop (sys, meas, rfa, 'ideal', opts{:});
  C = struct ('P', P, 'fe', fe, 'mdl', mdl, 'aero', aero, 'k', k, 'V', V, 'xy_meas', P.xy_meas, ...
              'xy_exc', P.xy_exc, 'exc', exc, 'meas', meas, 'Qem', Qem, 'cond', cond, 'pk', pk, ...
              'pkc', pkc, 'pk4', pk4, 'pkc4', pkc4, 'modes', modes, 'modes_exc', modes_exc, 'rfa', rfa, 'sys', sys, 'ideal', ideal, 'opts', {opts}, 'Vb', [150 800]);
end
