function test_flutter_methods ()
% Integration tests: the C p-k against a plain Octave p-k, and p-k against the
% state-space (RFA) flutter solution on aerodynamics with a known rational form.
end

%!test
%! % the C p-k and the plain Octave p-k track the same roots
%! [Mh, Ch, Kh, k, Q] = synth_aero (4, 15, 0.5);
%! V = linspace (5, 60, 25);
%! fl = gfst_flutter_pk (Mh, Ch, Kh, k, Q, V, 1.225, 0.5);
%! s = pk_plain (Mh, Ch, Kh, k, Q, V, 1.225, 0.5);
%! assert (fl.s, s, 1e-8 * max (abs (s(:))));
%! assert (fl.nfail, 0);

%!test
%! % exact rational aerodynamics: p-k on the tabulated Q and the state space of
%! % the same function find the same flutter point
%! [Mh, Ch, Kh, k, Q, rfa] = synth_aero (3, 60, 0.5);
%! Kh(1,1) = Kh(1,1) * 4;          % bring modes 1 and 2 close: bending-torsion-like
%! rho = 1.225; b = 0.5;
%! V = linspace (2, 400, 200);
%! fp = gfst_flutter_pk (Mh, Ch, Kh, k, Q, V, rho, b);
%! fs = gfst_flutter_ss (Mh, Ch, Kh, rfa, V, rho, b);
%! assert (~isnan (fp.Vf));
%! assert (fs.Vf, fp.Vf, 2e-4 * fp.Vf);
%! assert (fs.ff, fp.ff, 2e-4 * fp.ff);
%! assert (fs.flutter_mode, fp.flutter_mode);
%! % the fitted minimum-state form with the true roots gives the same again
%! fit = gfst_rfa (k, Q, 'ms', diag (rfa.R));
%! assert (fit.err.total < 1e-9);
%! ff = gfst_flutter_ss (Mh, Ch, Kh, fit, V, rho, b);
%! assert (ff.Vf, fs.Vf, 1e-6 * fs.Vf);

%!test
%! % rectangular condensed forces (2 excitation x 3 measurement points): fit and
%! % state-space frequency response
%! k = linspace (0, 1.2, 13)';
%! G = zeros (2, 3, numel (k));
%! for j = 1:numel (k)
%!   p = 1i * k(j);
%!   G(:,:,j) = [1 0 2; -1 3 0.5] + p * [0.2 0.1 0; 0 -0.4 0.3] + [1; -2] * [0.3 0.1 -0.2] * p / (p + 0.25);
%! end
%! rfa = gfst_rfa (k, G, 'ms', -0.25);
%! assert (rfa.err.total < 1e-10);
%! S = gfst_rfa_ss (rfa, 30, 0.4, 800);
%! w = 2*pi*7; s = 1i * w;
%! H = (S.C * ((s*eye (size (S.A)) - S.A) \ S.B) + S.D) * [eye(3); s*eye(3); s^2*eye(3)];
%! assert (H, 800 * gfst_rfa_eval (rfa, w * 0.4 / 30), 1e-9 * 800);

%!test
%! % the C minimum-state iteration equals the plain Octave one, pass for pass
%! [~, ~, ~, k, Q] = synth_aero (4, 15, 0.5);
%! Q = Q + 0.002 * sin (reshape (1:numel (Q), size (Q)));   % no longer exactly rational
%! r = [-0.05; -0.5; -2];
%! for niter = [1 4]
%!   f = gfst_rfa (k, Q, 'ms', r, 'maxiter', niter, 'tol', 1e-300);
%!   g = ms_plain (k, Q, r, niter);
%!   assert (f.iters, niter);
%!   Qf = gfst_rfa_eval (f, k); Qg = gfst_rfa_eval (g, k);
%!   assert (Qf, Qg, 1e-9 * max (abs (Q(:))));
%!   assert (f.D, g.D, 1e-7 * max (abs (g.D(:))));
%! end
