function A = gfst_loop_closed(P, V)
% A = gfst_loop_closed (P, V): the closed-loop matrix of the continuous GFST loop at
% airspeed V from its parts P = gfst_loop_parts (loop, N), in the state order of
% gfst_linearize on gfst_loop_diagram.  The aerodynamics at V (Eq. 33, gfst_rfa_ss):
% xa' = (V/b) R xa + [0 E 0] Z, f_e = qinf Dlag xa + qinf [A0, (b/V) A1, (b/V)^2 A2] Z;
% with the open path Z = C x + D f_e, the algebraic loop gives
% f_e = G (Ca xa + Da C x), G = (I - Da D)^-1.
  qinf = 0.5 * P.rho * V^2;
  bv = P.b / V;
  nz = P.nz;
  Da = qinf * [P.A0, bv * P.A1, (bv * bv) * P.A2];
  Ca = qinf * P.Dlag;
  ia = P.ia;
  % f_e = F x: the columns of the open path's states, then those of the lag states
  F = (eye(size(Da, 1)) - Da * P.D) \ [Da * P.C, Ca];
  F(:, ia) = F(:, end - numel(ia) + 1:end);
  F = F(:, 1:size(P.C, 2));
  A = P.A + P.B * F;
  Z = P.C + P.D * F;   % Z = [z; zdot; zddot] as rows over x
  A(ia, :) = P.E * Z(nz + 1:2 * nz, :);
  A(ia, ia) = A(ia, ia) + diag(P.R / bv);
end
