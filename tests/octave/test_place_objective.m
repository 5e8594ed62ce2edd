function test_place_objective ()
% gfst_place_objective against the same formula in plain Octave (place_plain.m: the
% splines of gfst_spline_ips, the mode shapes of gfst_fe_interp), issue 12's 1e-10 target.
end

%!shared fe, mdl, aero, prob
%! % a swept plate with a straight trailing edge, 5 modes, non-uniform boxes
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1.2 0; 1.2 0.6; 0.7 0.6], 0.006, 70e9, 0.3, 2800, 10, 5), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 5, 0.02);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1.2, 'p4', [0.7 0.6 0], 'c4', 0.5, 'nspan', 6, ...
%!                                'nchord', 4, 'span_div', sin (pi / 2 * linspace (0, 1, 7))));
%! prob = gfst_place_problem (fe, mdl, aero);

%!test
%! % modes from gfst_fe_interp at the boxes and candidates, splines from the chosen points
%! im = [4 12 19 27 38 51]; ie = [7 22 45];
%! J = gfst_place_objective (prob, im, ie);
%! W = gfst_fe_interp (fe, mdl.Phi, aero.control_points(:, 1:2));
%! Wl = gfst_fe_interp (fe, mdl.Phi, aero.load_points(:, 1:2));
%! Wn = gfst_fe_interp (fe, mdl.Phi, prob.cand);
%! shapes = {Wn(1:3:end, :), W(1:3:end, :), W(2:3:end, :), Wl(1:3:end, :)};
%! Jp = place_plain (prob.cand, aero.control_points, aero.load_points, shapes{:}, 1, im, ie);
%! assert (isfinite (Jp) && Jp > 1e-3);
%! assert (J, Jp, 1e-10 * Jp);
%! % the weight w_s of the slope term, and several subsets in one call
%! p2 = prob; p2.w_s = 0;
%! J2 = gfst_place_objective (p2, [im; im([2:end 1])], [ie; ie]);
%! Jp2 = place_plain (prob.cand, aero.control_points, aero.load_points, shapes{:}, 0, [im; im([2:end 1])], [ie; ie]);
%! assert (J2, Jp2, 1e-10 * max (Jp2));
%! assert (Jp2(1) < Jp);

