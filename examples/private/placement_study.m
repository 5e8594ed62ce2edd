function S = placement_study (P, fe, aero, cand, k, V, n_exc, n_meas, ga_opts, no_shaker)
% S = placement_study (P, fe, aero, cand, k, V, n_exc, n_meas, ga_opts, no_shaker): for
% each count of shakers n_exc and sensors n_meas and each interpolation of the condensation,
% place the points (gfst_place_points) and compute the ideal condensed flutter error
% against the modal-GAF flutter, with the kept modes (P.modes_kept) and with a structure
% of twice as many.  Interpolations (S.names): the paper's spline with its mode-shape
% objective; the spline with zero points on the clamped root, placed by the spill-over
% objective; the modal expansion, placed by the spill-over objective.  S.err(a, c, i, s):
% n_exc(a), n_meas(c), interpolation i, structure s (1: kept modes, 2: twice as many).
  m = P.modes_kept;
  m2 = 1:2 * numel (m);
  mdl = gfst_modal (gfst_fe_matrices (fe), nthargout (2, @gfst_fe_matrices, fe), numel (m2), P.zeta);
  dlm = {'sym', P.sym};
  root = fe.nodes(fe.nodes(:, 2) == 0, 1:2);
  root = root(1:2:end, :);
  Q = {gfst_gaf(aero, P.mach, k, P.b, [], mdl.Phi(:, m), 'fe', fe, dlm{:}), ...
       gfst_gaf(aero, P.mach, k, P.b, [], mdl.Phi(:, m2), 'fe', fe, dlm{:})};
  sets = {m, m2};
  for s = 1:2
    q = sets{s};
    pk = gfst_flutter_pk (mdl.Mq(q, q), mdl.Cq(q, q), mdl.Kq(q, q), k, Q{s}, V, P.rho_air, P.b);
    S.Vf_modal(s) = pk.Vf;
  end
  mdl_k = mdl;
  mdl_k.Phi = mdl.Phi(:, m);
  mdl_k.freq_hz = mdl.freq_hz(m);
  S.names = {'ips, mode-shape objective', 'ips + zero points, spill-over', 'modal, spill-over'};
  probs = {gfst_place_problem(fe, mdl_k, aero, cand), ...
           gfst_place_problem(fe, mdl, aero, cand, 'modes', m, 'objective', 'spillover', 'zero_points', root), ...
           gfst_place_problem(fe, mdl, aero, cand, 'modes', m, 'objective', 'spillover', 'interp', 'modal')};
  cond = {{}, {'zero_points', root}, {'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes', m}};
  S.err = nan (numel (n_exc), numel (n_meas), 3, 2);
  w = warning ('off', 'gfst:underdetermined');   % fewer sensors than modes: a fit, as intended
  cleanup = onCleanup (@() warning (w));
  S.sel = cell (numel (n_exc), numel (n_meas), 3);
  for a = 1:numel (n_exc)
    for c = 1:numel (n_meas)
      for i = 1:3
        sel = gfst_place_points (probs{i}, n_meas(c), n_exc(a), ga_opts{:}, 'exclude', no_shaker);
        S.sel{a, c, i} = sel;
        Qem = gfst_condensed_aero (aero, P.mach, k, P.b, sel.xy_meas, sel.xy_exc, cond{i}{:}, dlm{:});
        for s = 1:2
          q = sets{s};
          pe = gfst_fe_interp (fe, mdl.Phi(:, q), sel.xy_exc)(1:3:end, :);
          pm = gfst_fe_interp (fe, mdl.Phi(:, q), sel.xy_meas)(1:3:end, :);
          Qc = zeros (numel (q), numel (q), numel (k));
          for j = 1:numel (k)
            Qc(:, :, j) = pe' * Qem(:, :, j) * pm;
          end
          pk = gfst_flutter_pk (mdl.Mq(q, q), mdl.Cq(q, q), mdl.Kq(q, q), k, Qc, V, P.rho_air, P.b);
          S.err(a, c, i, s) = pk.Vf / S.Vf_modal(s) - 1;
        end
      end
    end
  end
  S.n_exc = n_exc;
  S.n_meas = n_meas;
end
