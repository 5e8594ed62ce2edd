function P = gfst_loop_parts(loop, N)
% P = gfst_loop_parts (loop, N): the GFST loop (a validated loop struct) opened at the
% condensed force f_e, in parts that do not depend on the airspeed, so that
% gfst_loop_closed (P, V) assembles the closed-loop matrix at any V without a diagram.
% The open path f_e -> delay (Pade [N/N], when loop.delay > 0) -> controller -> shakers
% and structure -> Z = [z_m; zdot_m; zddot_m]:
%   x' = A x + B f_e,  Z = C x + D f_e,
% with x the states of gfst_loop_diagram's blocks in its order [plant; aero; ctrl; delay]
% (the aero rows and columns zero here; P.ia indexes them), as gfst_linearize orders them.
% Also the plant alone (Ap, Bp, Cz, Dz, delay in series before it) for the sampled loop.
% The blocks' equations: 'sscs' (src/sscs.c, Eq. 16-18; zdot_m, zddot_m from the q and
% qdot rows, as blocks/lib_gfst.c), 'state_space' (controller), Pade (gfst_pade_ss).
  s = loop.sys;
  n = numel(s.m);
  nm = size(s.Mq, 1);
  Pm = loop.Phi_m;
  nz = size(Pm, 1);
  sp = gfst_loop_sscs(s, loop.mode);
  [Ap, Bp, Cs, Ds] = gfst_sscs_mex('ss', sp, Pm);
  Cz = [Cs(n + 1:end, :); Pm * Ap(1:nm, :); Pm * Ap(nm + 1:2 * nm, :)];
  Dz = [Ds(n + 1:end, :); Pm * Bp(1:nm, :); Pm * Bp(nm + 1:2 * nm, :)];
  np = size(Ap, 1);
  % the delay (f_e -> f_d) and the controller (f_d -> u_c)
  if loop.delay > 0
    [Ad, Bd, Cd, Dd] = gfst_pade_ss(loop.delay, N, n);
  else
    Ad = zeros(0);  Bd = zeros(0, n);  Cd = zeros(n, 0);  Dd = eye(n);
  end
  if strcmp(loop.mode, 'ctrl') && loop.fs == 0
    c = loop.ctrl;
    Ac = c.A;  Bc = c.B;  Cc = c.C;  Dc = c.D;
  else
    Ac = zeros(0);  Bc = zeros(0, n);  Cc = zeros(n, 0);  Dc = eye(n);
  end
  nc = size(Ac, 1);
  nd = size(Ad, 1);
  R = diag(loop.rfa.R);
  na = numel(R);
  % u_c = Cc xc + Dc (Cd xd + Dd f_e)
  Uc = Cc;  Ud = Dc * Cd;  Uf = Dc * Dd;
  ip = 1:np;  ia = np + (1:na);  ic = np + na + (1:nc);  id = np + na + nc + (1:nd);
  nx = np + na + nc + nd;
  A = zeros(nx);
  A(ip, ip) = Ap;  A(ip, ic) = Bp * Uc;  A(ip, id) = Bp * Ud;
  A(ic, ic) = Ac;  A(ic, id) = Bc * Cd;
  A(id, id) = Ad;
  B = zeros(nx, n);
  B(ip, :) = Bp * Uf;  B(ic, :) = Bc * Dd;  B(id, :) = Bd;
  C = zeros(3 * nz, nx);
  C(:, ip) = Cz;  C(:, ic) = Dz * Uc;  C(:, id) = Dz * Ud;
  D = Dz * Uf;
  r = loop.rfa;
  P = struct('A', A, 'B', B, 'C', C, 'D', D, 'ia', ia, 'R', R, 'E', r.E, 'Dlag', r.D, ...
             'A0', r.A0, 'A1', r.A1, 'A2', r.A2, 'b', loop.b, 'rho', loop.rho, 'nz', nz, ...
             'Ap', Ap, 'Bp', Bp, 'Cz', Cz, 'Dz', Dz);
  if loop.delay > 0   % the plant with the delay before it, for the sampled loop
    P.Ap = [Ap, Bp * Cd; zeros(nd, np), Ad];
    P.Bp = [Bp * Dd; Bd];
    P.Cz = [Cz, Dz * Cd];
    P.Dz = Dz * Dd;
  end
  P.fs = loop.fs;
  if loop.fs > 0
    % the plant over one sample with u_c held (zero-order hold): [Phi, Gam] by the
    % matrix exponential of [Ap, Bp; 0, 0] Ts; the force path at V is gfst_rt_discretise's
    [P.Phi, P.Gam] = gfst_zoh (P.Ap, P.Bp, 1 / loop.fs);
    P.ctrl = struct('A', zeros(0, 0), 'B', zeros(0, n), 'C', zeros(n, 0), 'D', eye(n));
    if strcmp(loop.mode, 'ctrl')
      P.ctrl = loop.ctrl;
    end
    P.loop = loop;   % its sensors and delay compensation (gfst_loop_sensed), as the diagram's
  end
end
