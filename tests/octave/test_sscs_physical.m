function test_sscs_physical ()
% Integration tests of the coupling core against the same physics in physical
% coordinates: each shaker an extra mass, spring and damper on its DOF.
end

%!test
%! % all modes kept: force FRF equals the physical-coordinate computation to round-off
%! [M, K, C, exc, sh] = sscs_test_chain ();
%! f = linspace (0.2, 12, 150);
%! sys = gfst_sscs (sscs_test_modal (M, K, C, 8), sh, exc);
%! G = gfst_force_frf (sys, f);
%! Gp = sscs_test_physical_frf (M, K, C, exc, sh, f);
%! assert (max (abs (G(:) - Gp(:))) / max (abs (Gp(:))) < 1e-11);

%!test
%! % truncated modal models converge to it as modes are added
%! [M, K, C, exc, sh] = sscs_test_chain ();
%! f = linspace (0.2, 3, 30);
%! Gp = sscs_test_physical_frf (M, K, C, exc, sh, f);
%! e = zeros (1, 8);
%! for nm = 1:8
%!   G = gfst_force_frf (gfst_sscs (sscs_test_modal (M, K, C, nm), sh, exc), f);
%!   e(nm) = max (abs (G(:) - Gp(:))) / max (abs (Gp(:)));
%! end
%! assert (e(8) < 1e-11);
%! assert (all (e(4:8) < e(1:5) + 1e-12));
%! assert (e(2) > 1e-4);

%!test
%! % coupled modes: undamped frequencies and damping against the physical model
%! [M, K, C, exc, sh] = sscs_test_chain ();
%! sys = gfst_sscs (sscs_test_modal (M, K, C, 8), sh, exc);
%! [f, z, Pc] = gfst_coupled_modes (sys);
%! Mp = M; Kp = K; Cp = C;
%! for i = 1:3
%!   Mp(exc(i), exc(i)) = Mp(exc(i), exc(i)) + sh(i).m; Kp(exc(i), exc(i)) = Kp(exc(i), exc(i)) + sh(i).k; Cp(exc(i), exc(i)) = Cp(exc(i), exc(i)) + sh(i).c;
%! end
%! assert (f, sqrt (sort (eig (Kp, Mp))) / (2*pi), 1e-10);
%! lam = eig ([zeros(8) eye(8); -(Mp\Kp) -(Mp\Cp)]);
%! lam = lam(imag (lam) > 0);
%! [~, i] = sort (abs (lam));
%! assert (z, -real (lam(i)) ./ abs (lam(i)), 1e-9);
%! % Phi_c are the physical coupled mode shapes, mass-normalised with the shakers
%! assert (Pc' * Mp * Pc, eye (8), 1e-9);

%!test
%! % state space: displacement outputs equal the physical response to a sine in steady state
%! [M, K, C, exc, sh] = sscs_test_chain ();
%! sys = gfst_sscs (sscs_test_modal (M, K, C, 8), sh, exc);
%! S = gfst_sscs_ss (sys, [2 8]);
%! fq = 1.7; s = 2i*pi*fq;
%! H = S.C * ((s*eye (S.nx) - S.A) \ S.B) + S.D;
%! Zp = M*s^2 + C*s + K; Zc = [sh.m]*s^2 + [sh.c]*s + [sh.k];
%! for i = 1:3, Zp(exc(i), exc(i)) = Zp(exc(i), exc(i)) + Zc(i); end
%! a = [sh.gain] .* [1, s/(s + 2*pi*3), s/(s + 2*pi*1)];
%! E = zeros (8, 3); E(sub2ind ([8 3], exc, 1:3)) = 1;
%! z = Zp \ (E * diag (a));
%! assert (H(4:5, :), z([2 8], :), 1e-10 * max (abs (z(:))));
