function fl = gfst_flutter_result (method, s, V, Vf, ff, mode, Khh, Q0, rho)
% The result struct of gfst_flutter_pk and gfst_flutter_ss (their help lists the fields):
% roots s (n x nV), velocities V (row), the flutter point Vf, ff, mode of the C solver,
% the divergence from Khh and the aerodynamic stiffness Q0 = real (Q(0)) at density rho.
  fl.V = V;
  fl.s = s;
  fl.freq_hz = imag (s) / (2*pi);
  [fl.damping, fl.zeta] = gfst_root_damping (s);
  fl.Vf = Vf;
  fl.ff = ff;
  fl.flutter_mode = mode;
  fl.divergence = gfst_divergence (Khh, Q0, rho);
  fl.damping_convention = 'g = 2*real(s)/abs(s) = -2*zeta (positive: unstable)';
  fl.method = method;
end

%!test
%! s = [-1 + 10i; 0.5 + 20i];
%! fl = gfst_flutter_result ('ss', s, [1 2], 1.5, 3, 2, diag ([4 9]), zeros (2), 1.2);
%! assert (fl.freq_hz, [10; 20] / (2*pi));
%! assert (fl.damping, 2 * real (s) ./ abs (s));
%! assert (fl.zeta, -real (s) ./ abs (s));
%! assert ([fl.Vf, fl.ff, fl.flutter_mode], [1.5 3 2]);
%! assert (isnan (fl.divergence.V));
%! assert (fl.method, 'ss');
