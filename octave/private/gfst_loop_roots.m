function lambda = gfst_loop_roots(P, V, fn)
% lambda = gfst_loop_roots (P, V, fn): the closed-loop eigenvalues (1/s, largest real part
% first) of the GFST loop at airspeed V from its parts P = gfst_loop_parts (loop, N):
% eig of gfst_loop_closed (P, V), or for a sampled loop (P.fs > 0) log (z) / Ts of the
% one-sample map (roots at z = 0, pure delays, left out), as gfst_loop_eig documents.
% A matrix that overflows raises gfst:notFinite naming the caller fn.
  if P.fs == 0
    A = gfst_loop_closed(P, V);
  else
    Ts = 1 / P.fs;
    n = size(P.Dz, 2);
    c = P.ctrl;
    [fA, fB, fC, fD] = gfst_rt_mex(P.A0, P.A1, P.A2, P.Dlag, P.E, P.R, V, P.b, P.rho, ...
                                   full(c.A), full(c.B), full(c.C), full(c.D), P.fs, struct('compute_delay', true));
    % the sensors' estimators and the delay compensation in front, as gfst_loop_diagram
    sd = gfst_loop_sensed(P.loop, struct('A', fA, 'B', fB, 'C', fC, 'D', fD, 'Ts', Ts), ...
                          struct('rfa', struct('A0', P.A0, 'A1', P.A1, 'A2', P.A2, 'D', P.Dlag, ...
                                               'E', P.E, 'R', diag(P.R)), ...
                                 'V', V, 'b', P.b, 'rho', P.rho, 'ctrl', c));
    fA = sd.A;  fB = sd.B;  fC = sd.C;  fD = sd.D;
    % u_c = fC xf + fD (Cz xp + Dz u_c) at a sample
    G = inv(eye(n) - fD * P.Dz);
    Uxp = G * fD * P.Cz;
    Uxf = G * fC;
    A = [P.Phi + P.Gam * Uxp, P.Gam * Uxf; fB * (P.Cz + P.Dz * Uxp), fA + fB * P.Dz * Uxf];
  end
  if ~all(isfinite(A(:)))
    error('gfst:notFinite', '%s: the closed-loop matrix at V = %g overflows (a NaN or Inf value): scale the units', fn, V);
  end
  if P.fs == 0
    lambda = eig(A);
  else
    z = eig(A);
    lambda = log(z(abs(z) > 0)) / Ts;
  end
  [~, i] = sort(real(lambda), 'descend');
  lambda = lambda(i);
end
