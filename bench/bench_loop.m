function bench_loop ()
% One 2 s GFST loop simulation (RK4, dt = 1e-4, algebraic loop solved in C):
% gfst_simulate on gfst_loop_diagram against the same loop stepped in plain
% Octave (the same block equations, the same held noise, the loop's linear
% system factorised once and solved at every RK4 stage).  The paper's plate as
% in Table 4: 4 modes, 3 shakers with amplifier corners, 6 measurement points,
% 6 aerodynamic lag states, an 8-state controller (33 states; target: ratio
% >= 100); then a larger one: 8 modes, 8 lags, a 12-state controller.
  [loop, ratio1, val1] = run_case (4, 6, 8);
  [~, ratio2] = run_case (8, 8, 12);
  bench_row ('bench_loop: GFST loop, 4 modes / plain Octave RK4 (x)', ratio1, 100, '>=');
  bench_row ('bench_loop: GFST loop, 8 modes / plain Octave RK4 (x)', ratio2, 50, '>=');   % 113 here
  % DEVELOPING.md: checks at most 10 % of a call on the largest inputs the examples use
  bench_row ('bench_loop: diagram checks in gfst_simulate, 4-mode loop (%)', 100 * val1, 10, '<=');
  plate_eig_rows ();
  % one flutter search of the first case by each method (Table 4 runs one per row and method)
  for m = {'eig', 'time'}
    t0 = tic;
    r = gfst_loop_flutter (loop, [300 1500], 'method', m{1});
    fprintf ('gfst_loop_flutter (''%s'') in [300 1500] m/s: %.2f s, %d trials (Vf %.2f m/s, %.2f Hz)\n', ...
             m{1}, toc (t0), numel (r.V), r.Vf, r.ff);
  end
end

% ---- gate rows (issue 23): gfst_loop_flutter 'eig' on the plate's ideal loop ----------------
% (examples/paper_plate_loop.m, as make demo's Table 4): the matrix A(V) from parts linearised
% once, against the diagram route it replaced (build and linearise gfst_loop_diagram at each of
% the same trial speeds, gfst_loop_eig with two outputs).
function plate_eig_rows ()
  here = fileparts (mfilename ('fullpath'));
  addpath (fullfile (here, '..', 'examples'));
  L = paper_plate_loop ();
  r = gfst_loop_flutter (L.ideal, L.Vb, 'method', 'eig');   % warm up
  pause (0.2);   % let OpenBLAS's workers settle (DEVELOPING.md)
  te = inf;
  c0 = cputime ();
  nrep = 15;
  for k = 1:nrep
    t0 = tic;
    r = gfst_loop_flutter (L.ideal, L.Vb, 'method', 'eig');
    te = min (te, toc (t0));
  end
  ce = (cputime () - c0) / nrep;   % CPU time per call: less sensitive to other jobs
  td = inf;
  for k = 1:2
    t0 = tic;
    for j = 1:numel (r.V)
      [lam, lin] = gfst_loop_eig (L.ideal, r.V(j));
    end
    td = min (td, toc (t0));
  end
  fprintf ('gfst_loop_flutter (''eig'') on the plate''s ideal loop: %.1f ms, %d trials of %d states (Vf %.4f m/s);\n', ...
           1e3 * te, numel (r.V), numel (lam), r.Vf);
  fprintf ('the diagram route at the same speeds: %.0f ms (ratio %.0f)\n', 1e3 * td, td / te);
  fprintf ('CPU time per search: %.1f ms\n', 1e3 * ce);
  bench_row ('bench_loop: gfst_loop_flutter eig, plate ideal loop, best of 15 (ms)', 1e3 * te, 20, '<=');
  bench_row ('bench_loop: gfst_loop_flutter eig / the diagram route per speed (x)', td / te, 10, '>=');
end

function [loop, ratio, val_share] = run_case (nm, ns, nc)
  tf = 2;  dt = 1e-4;
  t_oct = 0.2;   % the Octave loop runs this long, then is scaled to tf
  [loop, V] = bench_case (dt, tf, nm, ns, nc);
  d = gfst_loop_diagram (loop, V);
  d = gfst_block (d, 'wlog', 'logger');
  d = gfst_connect (d, 'nwin', 'wlog');
  tc = inf;  cc = inf;
  for k = 1:5
    t0 = tic;  c0 = cputime ();
    [r, st] = gfst_simulate (d, tf, dt, 'algebraic', 'solve');
    tc = min (tc, toc (t0));
    cc = min (cc, cputime () - c0);
  end
  nsteps = round (t_oct / dt);
  to = inf;  co = inf;
  for k = 1:3   % best of 3, as for the engine (the machine is shared)
    t0 = tic;  c0 = cputime ();
    z1 = octave_loop (loop, V, r.wlog, dt, nsteps, false);
    to = min (to, toc (t0) * tf / t_oct);
    co = min (co, (cputime () - c0) * tf / t_oct);
  end
  err = max (abs (z1 - r.z1(1:nsteps + 1))) / max (abs (r.z1(1:nsteps + 1)));
  tfz = inf;
  for k = 1:3
    t0 = tic;
    z1f = octave_loop (loop, V, r.wlog, dt, nsteps, true);
    tfz = min (tfz, toc (t0) * tf / t_oct);
  end
  errf = max (abs (z1f - r.z1(1:nsteps + 1))) / max (abs (r.z1(1:nsteps + 1)));
  lam = gfst_loop_eig (loop, V);
  fprintf ('GFST loop: %d states, %d steps of %g s, at V = %g m/s (max real part of the roots %.3f 1/s)\n', ...
           numel (lam), round (tf / dt), dt, V, max (real (lam)));
  fprintf ('gfst_simulate: %.3f s for %g s simulated (real-time factor %.0f)\n', tc, tf, tf / tc);
  fprintf ('plain Octave RK4 stepping: %.2f s for %g s, scaled to %.1f s: ratio %.0f (target >= 100)\n', ...
           to * t_oct / tf, t_oct, to, to / tc);
  fprintf ('CPU time (less sensitive to other jobs on the machine): %.3f s vs %.1f s: ratio %.0f\n', ...
           cc, co, co / cc);
  fprintf ('relative difference of z1 over %g s: %.1e\n', t_oct, err);
  fprintf ('gfst_simulate fused its stages: %d (x'' = A x + B w, assembled at the start)\n', st.fused);
  fprintf ('for comparison, the same fused algorithm in Octave (closed loop assembled once, then\n');
  fprintf ('RK4 on it): %.2f s for %g s: ratio %.0f (difference %.1e)\n', tfz, tf, tfz / tc, errf);
  fprintf ('fuse ''auto'': cost model (multiply-adds per stage) block by block %d, fused %d\n', ...
           st.cost_blocks, st.cost_fused);
  ratio = to / tc;
  tv = time_checks (@() gfst_validate_diagram ('gfst_simulate', 'd', d), 5);
  val_share = tv / tc;
  fprintf ('gfst_simulate''s full check of the diagram (%d blocks): %.2f ms, %.1f %% of the call\n', ...
           numel (d.blocks), 1e3 * tv, 100 * val_share);
end

function [loop, V] = bench_case (dt, tf, nm, ns, nc)
  s = rand ('state');
  rand ('state', 3);
  n = 3;  nz = 6;
  f = [12 40 66 95 130 170 210 260](1:nm);
  Phi = rand (20, nm) - 0.5;
  mdl = gfst_modal_from_modes (f, 0.02 * ones (1, nm), Phi);
  sh = gfst_shaker ([0.15 0.24 0.2], [6340 8440 7000], [2.1 3.0 2.5], [6.5 25.7 19.1], 'fa', [0.5 0.5 0.1]);
  sys = gfst_sscs (mdl, sh, [1 2 3]);
  rfa = struct ('A0', 0.3 * (rand (n, nz) - 0.5), 'A1', -0.05 * rand (n, nz), ...
                'A2', -0.002 * rand (n, nz), 'D', 0.1 * (rand (n, ns) - 0.5), ...
                'E', 0.1 * (rand (ns, nz) - 0.5), 'R', diag (-linspace (0.05, 2, ns)));
  Ac = -diag (2*pi*linspace (5, 80, nc)) + 5 * (rand (nc) - 0.5);
  ctrl = struct ('A', Ac, 'B', rand (nc, n) - 0.5, 'C', 0.1 * (rand (n, nc) - 0.5), ...
                 'D', diag (1 ./ sys.gain));
  rand ('state', s);
  loop = gfst_loop (sys, 4:9, rfa, ctrl, 'b', 0.3, 'noise', 1, 'dt', dt, 'tf', tf);
  V = 30;
end

% The loop stepped in plain Octave: plant x' = Ap xp + Bp u, [fer; z; zd; zdd] =
% Cp xp + Dp u; aero xa' = Aa xa + Ba Z, fe = Ca xa + Da Z (Z = [z; zd; zdd]);
% controller xc' = Ac xc + Bc (fe + w), u = Cc xc + Dc (fe + w).  The signals
% (u, fe) solve [I, -Dc; -Da Dz, I] [u; fe] = [Cc xc + Dc w; Ca xa + Da Cz xp].
function z1 = octave_loop (loop, V, w, dt, nsteps, fused)
  P = gfst_sscs_ss (loop.sys, loop.meas);
  s = loop.sys;
  n = numel (s.m);
  nm = size (s.Mq, 1);
  Pm = loop.Phi_m;
  nz = size (Pm, 1);
  Cz = [P.C(n + 1:end, :); Pm * P.A(1:nm, :); Pm * P.A(nm + 1:2 * nm, :)];
  Dz = [P.D(n + 1:end, :); Pm * P.B(1:nm, :); Pm * P.B(nm + 1:2 * nm, :)];
  a = gfst_rfa_ss (loop.rfa, V, loop.b, 0.5 * loop.rho * V^2);
  c = loop.ctrl;
  [L, U, pp] = lu ([eye(n), -c.D; -a.D * Dz, eye(n)], 'vector');
  np = size (P.A, 1);  na = size (a.A, 1);  nc = size (c.A, 1);
  ip = 1:np;  ia = np + (1:na);  ic = np + na + (1:nc);
  x = zeros (np + na + nc, 1);
  z1 = zeros (nsteps + 1, 1);
  if nargin > 5 && fused
    % x' = Acl x + Bcl w, columns by the same right-hand side
    nx = numel (x);
    Acl = zeros (nx);  Bcl = zeros (nx, n);
    wk = zeros (n, 1);
    for j = 1:nx
      e = zeros (nx, 1);  e(j) = 1;
      Acl(:, j) = rhs (e);
    end
    for j = 1:n
      wk = zeros (n, 1);  wk(j) = 1;
      Bcl(:, j) = rhs (x);
    end
    for k = 1:nsteps + 1
      z1(k) = Pm(1, :) * x(1:nm);
      if k > nsteps
        break;
      end
      bw = Bcl * w(k, :).';
      k1 = Acl * x + bw;  k2 = Acl * (x + 0.5 * dt * k1) + bw;
      k3 = Acl * (x + 0.5 * dt * k2) + bw;  k4 = Acl * (x + dt * k3) + bw;
      x = x + dt / 6 * (k1 + 2 * (k2 + k3) + k4);
    end
    return;
  end
  for k = 1:nsteps + 1
    wk = w(k, :).';
    z1(k) = Pm(1, :) * x(1:nm);
    if k > nsteps
      break;
    end
    k1 = rhs (x);  k2 = rhs (x + 0.5 * dt * k1);
    k3 = rhs (x + 0.5 * dt * k2);  k4 = rhs (x + dt * k3);
    x = x + dt / 6 * (k1 + 2 * (k2 + k3) + k4);
  end
  function dx = rhs (x)
    xp = x(ip);  xa = x(ia);  xc = x(ic);
    b = [c.C * xc + c.D * wk; a.C * xa + a.D * (Cz * xp)];
    sg = U \ (L \ b(pp));
    u = sg(1:n);  fe = sg(n + 1:end);
    Z = Cz * xp + Dz * u;
    dx = [P.A * xp + P.B * u; a.A * xa + a.B * Z; c.A * xc + c.B * (fe + wk)];
  end
end
