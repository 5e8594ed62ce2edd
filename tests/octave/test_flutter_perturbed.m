function test_flutter_perturbed ()
% Integration tests: p-k flutter results do not depend on rounding.  1e-15 relative
% noise on the inputs (10 seeds) leaves the roots (to 1e-9), the followed flags and the
% flutter speed of both methods unchanged, on the typical section (its plunge pair meets
% the real axis) and on a coarse clamped plate whose first modes reach the real axis.
end

%!function x = noisy (x)
%! % 1e-15 relative noise, on the real and imaginary parts apart
%! e = 1e-15;
%! if isreal (x)
%!   x = x .* (1 + e * (2 * rand (size (x)) - 1));
%! else
%!   x = complex (real (x) .* (1 + e * (2 * rand (size (x)) - 1)), imag (x) .* (1 + e * (2 * rand (size (x)) - 1)));
%! end
%!endfunction

%!function check_perturbed (Mh, Ch, Kh, k, Q, V, rho, b)
%! % the unperturbed sweep against 10 perturbed ones, by both p-k methods
%! st = rand ('twister');
%! for method = {'track', 'eig'}
%!   f0 = gfst_flutter_pk (Mh, Ch, Kh, k, Q, V, rho, b, 'method', method{1});
%!   for seed = 1:10
%!     rand ('twister', seed);
%!     f = gfst_flutter_pk (noisy (Mh), noisy (Ch), noisy (Kh), k, noisy (Q), V, rho, b, 'method', method{1});
%!     assert (f.s, f0.s, 1e-9 * max (abs (f0.s(:))));
%!     assert (f.followed, f0.followed);
%!     assert (f.flutter_mode, f0.flutter_mode);
%!     assert (isnan (f.Vf), isnan (f0.Vf));
%!     if ~isnan (f0.Vf)
%!       assert (f.Vf, f0.Vf, 1e-9 * f0.Vf);
%!     end
%!   end
%! end
%! rand ('twister', st);
%!endfunction

%!test
%! % Hodges and Pierce's typical section (as in gfst_flutter_pk): the plunge pair
%! % meets the real axis at V = 2.26, past the flutter point 2.184
%! a = -1/5; e = -1/10; mu = 20; r2 = 6/25; sig = 2/5; xt = e - a; b = 1; rho = 1;
%! m = mu * pi * rho * b^2;
%! Mh = m * [1 xt; xt r2];  Kh = m * diag ([sig^2, r2]);
%! k = [0, logspace(-3, log10 (3), 80)]';
%! Q = b^2 * gfst_theodorsen (k, a);
%! V = linspace (0.2, 3, 141);
%! f = gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V, rho, b);
%! assert (f.followed, [false; true]);
%! assert (f.Vf, 2.184, 6e-4);
%! check_perturbed (Mh, zeros (2), Kh, k, Q, V, rho, b);

%!test
%! % a coarse clamped trapezoidal plate (8 x 4 elements, 8 modes, 4 x 4 boxes) over a
%! % speed range where its first modes become real
%! fe = gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4);
%! fe = gfst_fe_clamp (fe, 'edge', 1);
%! [Mp, Kp] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (Mp, Kp, 8, 0.01);
%! W = gfst_fe_interp (fe, mdl.Phi, fe.nodes);
%! panel = struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 4, 'nchord', 4);
%! kp = [0, logspace(-2, log10 (5), 16)]';
%! [~, aero] = gfst_gaf (gfst_aero_mesh (panel), 0, kp, 0.375, fe.nodes, W(1:3:end, :));
%! V = linspace (50, 1500, 12);
%! f = gfst_flutter_pk (mdl, aero, V, 1.225);
%! assert (~all (f.followed) && any (f.followed));
%! assert (~isnan (f.Vf));
%! check_perturbed (mdl.Mq, mdl.Cq, mdl.Kq, aero.k, aero.Q, V, 1.225, aero.b);

%!test
%! % three uncoupled modes with aerodynamic damping, the second with a destabilising
%! % stiffness (as in gfst_flutter_pk): all pairs become real, mode 2 diverges
%! n = 3; kk = linspace (0, 2, 12)';
%! Qd = zeros (n, n, numel (kk));
%! for j = 1:numel (kk)
%!   Qd(:,:,j) = diag (-1i * kk(j) * [0.5 1 2] - 0.1 * kk(j)^2 + [0 0.02 0]);
%! end
%! V = linspace (1, 200, 60);
%! f = gfst_flutter_pk (diag ([1 2 1]), zeros (n), diag ([4 50 300]), kk, Qd, V, 1.2, 0.3);
%! assert (f.followed, false (3, 1));
%! assert (imag (f.s(:, end)), zeros (3, 1));
%! assert (real (f.s(2, end)) > 0);
%! check_perturbed (diag ([1 2 1]), zeros (n), diag ([4 50 300]), kk, Qd, V, 1.2, 0.3);
