function test_reliability ()
% Bad input ends in a gfst: error naming the argument or field; derived fields never
% go stale; simulations stop on NaN/Inf; requests that cannot fit are refused first.
end

%!shared mdl, sh, sys, fe, aero, rfa
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sh = gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7]);
%! sys = gfst_sscs (mdl, sh, [3 1]);
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), 'edge', 1);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 2, 'nchord', 2));
%! rfa = struct ('A0', 2, 'A1', 0.5, 'A2', -0.1, 'D', 3, 'E', 0.25, 'R', -0.4);

%!test
%! % sys: an edited source field is used, the coupled matrices recomputed (Eq. 10/11)
%! s2 = sys; s2.k = [500 800];
%! G = gfst_force_frf (s2, 1.5);
%! G0 = gfst_force_frf (gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [500 800], [0.5 0.7]), [3 1]), 1.5);
%! assert (G, G0, 1e-12 * max (abs (G0(:))));
%! % stale Kc from a hand edit is ignored: recomputed from Kq, Phi_e and k
%! s3 = sys; s3.Kc = zeros (3);
%! assert (gfst_force_frf (s3, 1.5), gfst_force_frf (sys, 1.5));

%!test
%! % fe: dof is recomputed from fixed, prop from t, E, nu, rho
%! f2 = fe; f2.dof = f2.dof(1:3, :);
%! [M1, K1] = gfst_fe_matrices (f2);
%! [M0, K0] = gfst_fe_matrices (fe);
%! assert (isequal (M1, M0) && isequal (K1, K0));
%! % editing t gives the model made with that t (prop is not left stale)
%! f3 = fe; f3.t = 2 * fe.t;
%! [M3, K3] = gfst_fe_matrices (f3);
%! [M4, K4] = gfst_fe_matrices (gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.02, 70e9, 0.3, 2700, 2, 2), 'edge', 1));
%! assert (isequal (M3, M4) && isequal (K3, K4));
%! assert (max (abs (M3(:) - M0(:))) > 0);

%!test
%! % integer, single and sparse numbers are converted where a number is natural
%! fb = gfst_fe_beam (int32 ([0 0 0]), single ([1 0 0]), struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 4, 'planar');
%! assert (fb.nodes(end, :), [1 0 0]);
%! assert (class (fb.nodes), 'double');
%! m2 = mdl; m2.Phi = sparse (m2.Phi);
%! assert (gfst_sscs (m2, sh, [3 1]).Kc, sys.Kc, 1e-12);

%!error <sys.Phi must be n x 3> gfst_force_frf (setfield (sys, 'Phi', ones (3, 2)), 1)
%!error <sys has no field 'Mq'> gfst_force_frf (rmfield (sys, 'Mq'), 1)
%!error <sys.Mq must be positive definite> gfst_coupled_modes (setfield (sys, 'Mq', -eye (3)))
%!error <sys.m must have 2 elements> gfst_inverse_frf (setfield (sys, 'm', 1), 1)
%!error <sys.k must not be negative> gfst_sscs_ss (setfield (sys, 'k', [-1 1]))
%!error <mdl.Cq must be finite> gfst_sscs (setfield (mdl, 'Cq', NaN (3)), sh, [3 1])
%!error <sh\(2\).gain must be positive> gfst_sscs (mdl, setfield (sh, {2}, 'gain', 0), [3 1])
%!error <fe.fixed must be a logical vector with one entry per DOF \(27\)> gfst_fe_matrices (setfield (fe, 'fixed', fe.fixed(1:9)))
%!error <fe.nodes must be finite> gfst_fe_dof (setfield (fe, 'nodes', NaN), [0 0], 'ry')
%!error <fe.elems must lie in> gfst_fe_matrices (setfield (fe, 'elems', fe.elems + 20))
%!error <fe.masses must be n x 7> gfst_fe_matrices (setfield (fe, 'masses', ones (1, 3)))
%!error <fe.kind must be 'plate'> gfst_fe_matrices (setfield (fe, 'kind', 'frame'))
%!error <aero.panels must have a field 'p1'> gfst_dlm (setfield (aero, 'panels', struct ('c1', 1)), 0.5, 0, 1)
%!error <aero.load_points does not match aero.panels> gfst_condensed_aero (setfield (aero, 'load_points', zeros (4, 3)), 0.2, 0.1, 0.5, [0 0; 1 0; 0 1], [0.5 0.5])
%!error <aero must be a mesh> gfst_condensed_aero (rmfield (aero, 'panels'), 0.2, 0.1, 0.5, [0 0; 1 0; 0 1], [0.5 0.5])
%!error <rfa.E must be numeric> gfst_rfa_ss (setfield (rfa, 'E', {0.25}), 80, 0.5, 1500)
%!error <rfa.A1 must be finite> gfst_rfa_eval (setfield (rfa, 'A1', NaN), 0.1)
%!error <rfa.D must be 1 x 1> gfst_rfa_eval (setfield (rfa, 'D', [1 2]), 0.1)
%!error <diagonal of rfa.R\) must be strictly negative> gfst_rfa_eval (setfield (rfa, 'R', 0.4), 0.1)
%!error <rfa.lags must be the roots> gfst_rfa_eval (setfield (rfa, 'lags', -3), 0.1)
%!error <freq_hz must be double \(it is int32> gfst_modal_from_modes (int32 ([1 2]), 0.01, eye (2))
%!error <sys.B must be 1 x 1 \(it is 2 x 1\)> gfst_ss_simulate (struct ('A', -1, 'B', [1; 1], 'C', 1, 'D', 0), ones (4, 1), 10)
%!error <wrong number of arguments> gfst_aero_mesh (1, 2)

%!error <block 'p' became NaN or Inf>
%! % a discrete block that diverges stops the run, naming it
%! d = gfst_block (gfst_diagram (), 'u', 'step');
%! d = gfst_block (d, 'p', 'discrete_state_space', 'A', 3, 'B', 1, 'C', 1, 'D', 0, 'sample_time', 0.1);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (gfst_connect (d, 'u', 'p'), 'p', 'y');
%! gfst_simulate (d, 100, 0.1);

%!error <dp45: 200 steps \(maxsteps\) reached>
%! d = gfst_block (gfst_diagram (), 'u', 'step');
%! d = gfst_block (d, 'p', 'state_space', 'A', -1e7, 'B', 1, 'C', 1, 'D', 0);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (gfst_connect (d, 'u', 'p'), 'p', 'y');
%! gfst_simulate (d, 1, 0.1, 'solver', 'dp45', 'maxsteps', 200);

%!error <state 1 became NaN or Inf at sample>
%! gfst_ss_simulate (struct ('A', 50, 'B', 1, 'C', 1, 'D', 0), ones (2000, 1), 1);

%!error <d.blocks\(1\).name must be an identifier>
%! d = gfst_block (gfst_diagram (), 'k', 'gain', 'K', 2);
%! d.blocks(1).name = ['k' char(0) 'x'];
%! gfst_simulate (d, 1, 0.1);

%!error <d.links\{1\} must be a string>
%! d = gfst_block (gfst_block (gfst_diagram (), 'c', 'constant'), 'k', 'gain', 'K', 2);
%! d = gfst_connect (d, 'c', 'k');
%! d.links{1} = ['c' char(0) '.x'];
%! gfst_simulate (d, 1, 0.1);

%!error <parameter 'K' of block 'k'>
%! % a parameter edited by hand is checked again
%! d = gfst_block (gfst_diagram (), 'k', 'gain', 'K', 2);
%! d.blocks(1).params.K = {1};
%! gfst_simulate (d, 1, 0.1);

%!error <gfst_signal_burst_random: u and t \(1e\+12 samples x 1 channels\) needs 1.6e\+13 B|needs 16 TB>
%! gfst_signal_burst_random (1e6, 1e3, 1e3);
%!error <outOfMemory|needs .* more than> gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 1e15, 'planar')
%!error <steps.f_hz must lie below the Nyquist frequency>
%! [u, t, st] = gfst_signal_stepped_sine (200, [3 4 5]);
%! gfst_frf_stepped_sine (u, u, 9, st);
%!error <Mhh must be positive definite> gfst_flutter_ss (-eye (2), zeros (2), eye (2), struct ('A0', zeros (2), 'A1', zeros (2), 'A2', zeros (2), 'D', zeros (2, 0), 'E', zeros (0, 2), 'R', zeros (0)), 1, 1, 1)
%!error <V / b must lie between> gfst_flutter_ss (eye (2), zeros (2), eye (2), struct ('A0', zeros (2), 'A1', zeros (2), 'A2', zeros (2), 'D', zeros (2, 0), 'E', zeros (0, 2), 'R', zeros (0)), 1, 1, 1e308)
