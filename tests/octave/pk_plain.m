function [s, nit, Vf, ff] = pk_plain (M, C, K, k, Q, V, rho, b)
% [s, nit, Vf, ff] = pk_plain (M, C, K, k, Q, V, rho, b): the p-k method written in
% plain Octave (eig per iteration, spline per element), the same algorithm as
% gfst_flutter_pk (..., 'method', 'eig'): an independent check in the tests and the
% reference of bench/bench_flutter.m.  s: n x nV roots; nit: total k iterations;
% Vf, ff: the lowest speed where a mode's g = 2 real(s)/abs(s) crosses to > 0 with a
% non-zero frequency, found by fzero between the grid speeds, and its frequency (Hz).
  n = size (M, 1);
  nk = numel (k);
  V = V(:).';
  Y = [reshape(real (Q), n*n, nk); reshape(imag (Q), n*n, nk)];
  pp = spline (k(:).', Y);
  kfloor = 1e-4 * max (k);
  MiK = M \ K;
  MiC = M \ C;
  ev = eig ([zeros(n), eye(n); -MiK, -MiC]);
  ev = ev(imag (ev) > 0);
  [~, i] = sort (imag (ev));
  s0 = ev(i);
  s = zeros (n, numel (V));
  nit = 0;
  for iv = 1:numel (V)
    for m = 1:n
      if iv == 1
        sp = s0(m);
      elseif iv == 2
        sp = s(m, 1);
      else
        sp = s(m, iv-1) + (V(iv) - V(iv-1)) / (V(iv-1) - V(iv-2)) * (s(m, iv-1) - s(m, iv-2));
      end
      [s(m, iv), it] = pk_root (M, K, C, pp, n, kfloor, rho, b, V(iv), sp);
      nit = nit + it;
    end
  end
  if nargout > 2
    [Vf, ff] = flutter_point (M, K, C, pp, n, kfloor, rho, b, V, s);
  end
end

function [sp, it] = pk_root (M, K, C, pp, n, kfloor, rho, b, V, sp)
  q = 0.5 * rho * V^2;
  for it = 1:100
    kk = abs (imag (sp)) * b / V;
    ke = max (kk, kfloor);
    y = ppval (pp, kk);
    QR = reshape (y(1:n*n), n, n);
    y = ppval (pp, ke);
    QI = reshape (y(n*n+1:end), n, n);
    A = [zeros(n), eye(n); -M \ (K - q * QR), -M \ (C - q * b / (V * ke) * QI)];
    ev = eig (A);
    ev = ev(imag (ev) >= 0);
    [~, i] = min (abs (ev - sp));
    sp = ev(i);
    knew = imag (sp) * b / V;
    if abs (knew - kk) <= 1e-12 + 1e-10 * kk
      break;
    end
  end
end

function [Vf, ff] = flutter_point (M, K, C, pp, n, kfloor, rho, b, V, s)
  g = 2 * real (s) ./ max (abs (s), realmin);
  Vf = NaN;
  ff = NaN;
  for m = 1:n
    j = find (g(m, 1:end-1) <= 1e-9 & g(m, 2:end) > 1e-9 & imag (s(m, 2:end)) > 1e-9 * abs (s(m, 2:end)), 1);
    if isempty (j) || V(j) >= Vf
      continue;
    end
    va = V(j); vb = V(j+1); sa = s(m, j); sb = s(m, j+1);
    root = @(v) pk_root (M, K, C, pp, n, kfloor, rho, b, v, sa + (v - va) / (vb - va) * (sb - sa));
    gof = @(z) 2 * real (z) / abs (z);
    v = fzero (@(v) gof (root (v)), [va vb], optimset ('TolX', 1e-13 * vb));
    Vf = v;
    ff = imag (root (v)) / (2*pi);
  end
end
