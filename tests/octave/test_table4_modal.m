% The Table 4 controllers on the paper's configuration (examples/plate_table4_modal.m), on
% a coarse plate: 3 shakers with the modal expansion (modes 1-4 at 4 sensors, modes 1-3 at
% the shakers), the loop's structure with 8 modes (twice the kept ones).  Controller 1
% (decoupling, fitted over 10-60 Hz to the force FRF) and the model-based inverse each
% flutter within 1 % of the ideal loop of the same plant, while no control is further off.
% The FRF here is the model's own (gfst_force_frf), not the example's virtual stepped
% sine, to keep the test short.
function test_table4_modal ()
end

%!test
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 6, 'nchord', 4));
%! [exc, ne] = gfst_fe_dof (fe, [0.375 0.25; 0.875 0.375; 0.625 0.5]);
%! [meas, nm] = gfst_fe_dof (fe, [0.875 0.125; 0.375 0.25; 0.875 0.25; 0.75 0.5]);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 8, 0.01);
%! k = [0, logspace(-2, log10 (3), 16)]; b = 0.375; rho = 1.225;
%! [~, cond] = gfst_condensed_aero (aero, 0, k, b, fe.nodes(nm, :), fe.nodes(ne, :), 'interp', 'modal', ...
%!                                  'fe', fe, 'mdl', mdl, 'modes', 1:4, 'sym', 'symmetric');
%! rfa = gfst_rfa (cond, 'ms', 4, 'exact_k0', true);
%! sh = gfst_shaker ([0.153 0.238 0.2], [6340.5 8439.8 7400], [2.056 3.048 2.5], [1 1 1], 'fa', [0.5 0.5 0.5]);
%! sys = gfst_sscs (mdl, sh, exc);
%! opts = {'b', b, 'rho', rho, 'noise', 1};
%! Vb = [150 900];
%! w = warning ('off', 'gfst:noSignChange');
%! ri = gfst_loop_flutter (gfst_loop (sys, meas, rfa, 'ideal', opts{:}), Vb, 'method', 'eig');
%! assert (isfinite (ri.Vf));
%! f = (1:0.5:60)';
%! H = gfst_force_frf (sys, f);
%! c1 = gfst_ctrl_decoupling (gfst_tf_fit (f, H, [10 60], 5));   % order 5: two poles per mode of
%! assert (c1.stable);                                             % 1-2, one for the corners
%! r1 = gfst_loop_flutter (gfst_loop (sys, meas, rfa, c1, opts{:}), Vb, 'method', 'eig');
%! rm = gfst_loop_flutter (gfst_loop (sys, meas, rfa, gfst_ctrl_model_inverse (sys), opts{:}), Vb, 'method', 'eig');
%! r0 = gfst_loop_flutter (gfst_loop (sys, meas, rfa, 'open', opts{:}), Vb, 'method', 'eig');
%! warning (w);
%! e = [r1.Vf rm.Vf r0.Vf] / ri.Vf - 1;
%! assert (abs (e(1:2)) < 0.01);
%! assert (abs (e(3)) > max (abs (e(1:2))));
%! assert (abs (e(1)) < 1e-3);   % measured +0.021 % (the model-based: the high-pass at its corner)

%!test
%! % the sensor side: 8 sensors expanding all 8 modes of the structure are exact for it
%! % (Phi_e' Qem Phi_m = Ye' Q(1:3, :), the shaker side alone), and the 8-mode condensed
%! % flutter is nearer the modal one than with 4 sensors for modes 1-4, whose modes 5-8
%! % alias onto 1-4 (measured -1.148 % against -1.220 %; the shaker side's truncation to
%! % modes 1-3 alone costs -0.78 % on this coarse plate).  (A structure with more modes
%! % than 8 would see them amplified by the exact inverse: see gfst_condensed_aero.)
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 6, 'nchord', 4));
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 8, 0.01);
%! k = [0, logspace(-2, log10 (3), 16)]; b = 0.375; rho = 1.225; V = 50:5:900;
%! Q = gfst_gaf (aero, 0, k, b, [], mdl.Phi, 'fe', fe, 'sym', 'symmetric');
%! pk = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, k, Q, V, rho, b);
%! xe = [0.375 0.25; 0.875 0.375; 0.625 0.5];
%! xm4 = [0.875 0.125; 0.375 0.25; 0.875 0.25; 0.75 0.5];
%! xm8 = [xm4; 0.25 0.125; 0.625 0.125; 0.5 0.375; 1 0.5];
%! ph = @(xy) gfst_fe_interp (fe, mdl.Phi, xy)(1:3:end, :);
%! pe = ph (xe);
%! Ye = pinv (pe(:, 1:3)) * pe;
%! err = [];
%! for c = {{xm4, 1:4}, {xm8, 1:8}}
%!   xm = c{1}{1};
%!   Qem = gfst_condensed_aero (aero, 0, k, b, xm, xe, 'interp', 'modal', 'fe', fe, 'mdl', mdl, ...
%!                              'modes', c{1}{2}, 'modes_exc', 1:3, 'sym', 'symmetric');
%!   pm = ph (xm);
%!   Qc = zeros (8, 8, numel (k));
%!   for j = 1:numel (k)
%!     Qc(:, :, j) = pe' * Qem(:, :, j) * pm;
%!   end
%!   pkc = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, k, Qc, V, rho, b);
%!   err(end+1) = pkc.Vf / pk.Vf - 1;
%! end
%! Qs = zeros (8, 8, numel (k));
%! for j = 1:numel (k)
%!   Qs(:, :, j) = Ye' * Q(1:3, :, j);
%! end
%! assert (norm (Qc(:) - Qs(:)) / norm (Qs(:)) < 1e-10);
%! assert (abs (err(2)) < abs (err(1)) - 5e-4);
