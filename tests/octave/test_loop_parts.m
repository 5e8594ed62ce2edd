% gfst_loop_eig and gfst_loop_flutter 'eig' assemble the closed-loop matrix A(V) from
% parts that do not depend on V (octave/private/gfst_loop_parts.m, gfst_loop_closed.m);
% here A(V) against the engine's linearisation of gfst_loop_diagram at several speeds,
% for the ideal, controller and no-control loops, with and without a delay, and the
% sampled loop's roots against the diagram route.
function test_loop_parts ()
end

%!shared sys, rfa, c
%! mdl = gfst_modal_from_modes ([20 30], [0.02 0.02], [1 0; 0 1; 0.6 0.4]);
%! sh = gfst_shaker ([0.15 0.24], [6340 8440], [2.1 3.0], [1 1], 'fa', [0.5 0]);
%! sys = gfst_sscs (mdl, sh, [1 2]);
%! rfa = struct ('A0', 1.6 * [0 1 0.1; -1 0 0.2] - 0.2 * [1 0 0; 0 1 0], 'A1', -0.1 * [1 0 0; 0 1 0], ...
%!               'A2', -0.002 * [1 0 0; 0 1 0], 'D', [0.05 0.01; -0.03 0.02], ...
%!               'E', [0.02 0.04 0; 0.1 0 0.3], 'R', diag ([-0.3 -1.1]));
%! c = struct ('A', [-200 0; 0 -300], 'B', eye (2), 'C', [50 0; 0 80], 'D', 0.9 * eye (2));

%!test
%! here = pwd ();
%! priv = fullfile (fileparts (which ('gfst_loop')), 'private');
%! for mode = {'ideal', 'open', c}
%!   for delay = [0 2e-3]
%!     loop = gfst_loop (sys, [1 2 3], rfa, mode{1}, 'b', 0.5, 'delay', delay);
%!     for V = [10 400]
%!       [~, lin] = gfst_loop_eig (loop, V, 'pade', 3);   % the diagram, linearised
%!       cd (priv);
%!       unwind_protect
%!         A = gfst_loop_closed (gfst_loop_parts (gfst_validate_loop ('t', 'loop', loop), 3), V);
%!       unwind_protect_cleanup
%!         cd (here);
%!       end_unwind_protect
%!       assert (size (A), size (lin.A));
%!       assert (norm (A - lin.A, 1) <= 1e-13 * norm (lin.A, 1));
%!     end
%!   end
%! end

%!test
%! % the sampled loop (plant by the matrix exponential once, force path at V) and the
%! % roots of a vector of speeds against the diagram route one speed at a time
%! for mode = {'ideal', c}
%!   loop = gfst_loop (sys, [1 2 3], rfa, mode{1}, 'b', 0.5, 'fs', 2000, 'delay', 1e-3);
%!   V = [30 200];
%!   L = gfst_loop_eig (loop, V);
%!   for j = 1:numel (V)
%!     [l, lin] = gfst_loop_eig (loop, V(j));
%!     assert (isfield (lin, 'Ts'));
%!     assert (L(1:numel (l), j), l, 1e-10 * max (abs (l)));
%!     assert (all (isnan (L(numel (l) + 1:end, j))));
%!   end
%! end

%!test
%! % sensors and delay compensation in the sampled loop: the parts route runs the same
%! % estimators as the diagram (gfst_loop_sensed)
%! for sens = {{'sensors', 'displacement', 'compensate', true}, ...
%!             {'sensors', 'acceleration', 'sensor_bandwidth', 300, 'compensate', 2e-4}}
%!   loop = gfst_loop (sys, [1 2 3], rfa, c, 'b', 0.5, 'fs', 2000, sens{1}{:});
%!   L = gfst_loop_eig (loop, 60);
%!   [l, lin] = gfst_loop_eig (loop, 60);
%!   assert (L(1:numel (l)), l, 1e-10 * max (abs (l)));
%! end
