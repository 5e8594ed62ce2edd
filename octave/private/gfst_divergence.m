function d = gfst_divergence (Khh, Q0, rho)
% d = gfst_divergence (Khh, Q0, rho): static divergence of (Khh - qinf Q0) x = 0, the
% lowest positive qinf; fields V, qinf, shape (NaN and [] when there is none).
% qinf must exceed 1e-10 of norm(Khh, 1) / norm(Q0, 1): a zero-stiffness (rigid-body)
% mode gives qinf = 0, whose rounding sign must not make a divergence at V ~ 1e-7.
% The shape is scaled to 1 at its largest component (of components equal in magnitude
% to 1e-8, the first).
  [X, L] = eig (full (Khh), full (Q0));
  q = diag (L);
  qtol = 1e-10 * norm (full (Khh), 1) / max (norm (full (Q0), 1), realmin);
  ok = isfinite (q) & abs (imag (q)) <= 1e-9 * abs (q) & real (q) > qtol;
  d = struct ('V', NaN, 'qinf', NaN, 'shape', []);
  if any (ok)
    qs = real (q);
    qs(~ok) = Inf;
    [qd, i] = min (qs);
    d.qinf = qd;
    d.V = sqrt (2 * qd / rho);
    x = real (X(:,i));
    [~, j] = max (abs (x) >= (1 - 1e-8) * max (abs (x)));
    d.shape = x / x(j);
  end
end

%!test
%! % a free-free pair (a rigid-body mode, qinf = 0) under 1e-15 noise: the divergence
%! % is the elastic mode's, qinf = 2 / 0.1 = 20, its shape [1; -1]
%! K = [1 -1; -1 1];
%! st = rand ('twister');
%! for seed = 1:10
%!   rand ('twister', seed);
%!   Kp = K .* (1 + 1e-15 * (2 * rand (2) - 1));
%!   d = gfst_divergence ((Kp + Kp') / 2, 0.1 * eye (2), 1.2);
%!   assert (d.qinf, 20, 1e-12);
%!   assert (d.V, sqrt (2 * 20 / 1.2), 1e-12);
%!   assert (d.shape, [1; -1], 1e-12);
%! end
%! rand ('twister', st);

%!test
%! % no destabilising stiffness: no divergence
%! d = gfst_divergence (diag ([1 2]), -eye (2), 1);
%! assert (isnan (d.V) && isempty (d.shape));
