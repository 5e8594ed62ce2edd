% The GFST loop on a condensation by the modal expansion (gfst_condensed_aero 'modal'):
% on a coarse plate, the RFA fitted to its Qem, the ideal loop's flutter (eigenvalues)
% is the modal-GAF p-k flutter of the same modes (the condensation is exact there), and
% a plant beside the design (gfst_loop 'plant': 0.1 kg at each shaker unmodelled) is the
% loop built on that plant, whose flutter is the p-k of its modes on the RFA's forces; it
% is far below the plant's own (gfst_model_error).
function test_condensation_loop ()
end

%!test
%! fe0 = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 6, 'nchord', 4));
%! xe = fe0.nodes([13 24 33 42], :); xm = fe0.nodes([12 16 25 35 44], :);
%! exc = gfst_fe_dof (fe0, xe); meas = gfst_fe_dof (fe0, xm);
%! [M, K] = gfst_fe_matrices (fe0);
%! mdl = gfst_modal (M, K, 4, 0.01);
%! k = [0, logspace(-2, log10 (3), 16)]; b = 0.375; rho = 1.225;
%! [Qem, cond] = gfst_condensed_aero (aero, 0, k, b, xm, xe, 'interp', 'modal', 'fe', fe0, 'mdl', mdl, 'sym', 'symmetric');
%! [Q, gaf] = gfst_gaf (aero, 0, k, b, [], mdl.Phi, 'fe', fe0, 'sym', 'symmetric');
%! pk = gfst_flutter_pk (mdl, gaf, 100:5:900, rho);
%! kF = 2 * pi * pk.ff * b / pk.Vf;
%! rfa = gfst_rfa (cond, 'ms', 4, 'exact_k0', true, 'exact_at', kF);
%! sh = gfst_shaker ([0.15 0.2 0.2 0.2], [6000 8000 7000 7000], [2 3 2.5 2.5], [1 1 1 1]);
%! opts = {'b', b, 'rho', rho, 'noise', 1};
%! ideal = gfst_loop (gfst_sscs (mdl, sh, exc), meas, rfa, 'ideal', opts{:});
%! Vb = pk.Vf * [0.8 1.2];
%! r = gfst_loop_flutter (ideal, Vb, 'method', 'eig');
%! assert (abs (r.Vf / pk.Vf - 1) < 2e-3);
%! % the plant: 0.1 kg at each shaker, not in the design (the condensation and rfa stay)
%! fe1 = gfst_fe_mass (fe0, xe, 0.1);
%! [M1, K1] = gfst_fe_matrices (fe1);
%! mdl1 = gfst_modal (M1, K1, 4, 0.01);
%! lp = gfst_loop (gfst_sscs (mdl, sh, exc), meas, rfa, 'ideal', opts{:}, 'plant', gfst_sscs (mdl1, sh, exc));
%! lo = gfst_loop (gfst_sscs (mdl1, sh, exc), meas, rfa, 'ideal', opts{:});
%! assert (gfst_loop_eig (lp, 300), gfst_loop_eig (lo, 300));
%! % the plant loop is the p-k of the plant's modes on the RFA's forces (an independent
%! % assembly).  The unmodelled masses make the condensed system of the plant flutter in
%! % mode 3 near 100 m/s, far below the plant's own 540 m/s: the modal expansion's Qem has
%! % large entries (pinv) that cancel only on the design's modes
%! kf = [0, logspace(-2, log10 (3), 60)];
%! Qr = gfst_rfa_eval (rfa, kf);
%! Pe = mdl1.Phi(exc, :); Pm = mdl1.Phi(meas, :);
%! Qp = zeros (4, 4, numel (kf));
%! for j = 1:numel (kf)
%!   Qp(:, :, j) = Pe' * Qr(:, :, j) * Pm;
%! end
%! pp = gfst_flutter_pk (mdl1.Mq, mdl1.Cq, mdl1.Kq, kf, Qp, 50:2:900, rho, b);
%! rp = gfst_loop_flutter (lp, pp.Vf * [0.8 1.2], 'method', 'eig');
%! assert (abs (rp.Vf / pp.Vf - 1) < 5e-3);
%! assert (abs (rp.ff / pp.ff - 1) < 5e-3);
%! me = gfst_model_error (struct ('fe', fe0, 'xy_meas', xm, 'xy_exc', xe, 'Qem', Qem, 'k', k, 'b', b, ...
%!                        'aero', aero, 'V', 50:2:900, 'rho', rho, 'sym', 'symmetric', 'nmodes', 4), ...
%!                        struct ('mass_exc', [0.1 0]), 1, 1, 'parallel', false);
%! assert (me.Vf_plant > 4 * me.Vf);
%! assert (abs (me.Vf / rp.Vf - 1) < 0.15);      % tabulated forces against the RFA's
