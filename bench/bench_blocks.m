function bench_blocks ()
% A GFST-sized closed loop: 20-state structure, 8-state aerodynamic block, a
% 3 x 3 controller of nine order-10 transfer functions, sums, gains and a noise
% source (118 states, 21 blocks), 2 s at dt = 1e-4 with RK4.  Prints (a) the
% real-time factor, (b) the ratio against the same diagram written block by
% block as a plain Octave RK4 loop, (c) the ratio against control's lsim on the
% assembled closed loop; all in one run, with the agreement of the answers.
% 'fuse' is left to the cost model ('auto'; its two estimates are printed).  Then
% the build time of chains of 40, 80 and 160 gains (gfst_block + gfst_connect check
% only what they add: O(n)).  Gate rows (bench_row): (a) real-time factor on CPU time
% >= 20 (about 40 here; wall time on the shared machine varies 4x), (b) >= 200 (issue
% 23), (c) >= 5 (11-19 here), build 160 / 40 gains <= 8 (O(n): 4; 11 before issue 23).
  pkg load control
  tfinal = 2;  dt = 1e-4;
  t_oct = 0.1;              % the plain Octave loop runs this long, then is scaled
  [d, P] = gfst_like_loop (dt);

  % (a) the engine, one MEX call per run; best of 5 (the machine is shared)
  tc = inf;  tcpu = inf;
  for k = 1:5
    t0 = tic;  c0 = cputime ();
    [r, st] = gfst_simulate (d, tfinal, dt);
    tc = min (tc, toc (t0));
    tcpu = min (tcpu, cputime () - c0);
  end
  nx = sum (cellfun (@(p) size (p.A, 1), [{P.struct, P.aero}, P.ctl(:)']));
  fprintf ('diagram: %d blocks, %d states, %d steps of %g s\n', numel (d.blocks), nx, ...
           round (tfinal / dt), dt);
  fprintf ('(a) gfst_simulate: %.3f s for %g s simulated: real-time factor %.0f\n', ...
           tc, tfinal, tfinal / tc);
  fprintf ('    (CPU time %.3f s: real-time factor %.0f on an unloaded core; target >= 20)\n', tcpu, tfinal / tcpu);
  fprintf ('    fuse ''auto'': cost model (multiply-adds per stage) block by block %d, fused %d: fused %d\n', ...
           st.cost_blocks, st.cost_fused, st.fused);

  % (b) the same blocks, evaluated one by one in an Octave RK4 loop
  nsteps = round (t_oct / dt);
  t0 = tic;
  y_oct = octave_rk4 (P, r.noise_log(1:nsteps + 1, :), dt, nsteps);
  to = toc (t0) * tfinal / t_oct;
  err_b = max (max (abs (y_oct - r.y(1:nsteps + 1, :)))) / max (max (abs (r.y(1:nsteps + 1, :))));
  fprintf ('(b) Octave block-by-block RK4 loop: %.2f s for %g s, scaled to %.1f s for %g s: ratio %.0f (target >= 200)\n', ...
           to * t_oct / tfinal, t_oct, to, tfinal, to / tc);
  fprintf ('    relative difference of the outputs over %g s: %.1e\n', t_oct, err_b);

  % (c) control's lsim on the assembled closed loop (linearised by gfst; the
  % hand assembly is checked in tests/octave/test_blocks.m)
  lin = gfst_linearize (d, {'noise.y'}, {'structure.y'});
  n = size (lin.A, 1);
  re = max (real (eig (lin.A)));
  fprintf ('    closed loop: %d states, max real part of the eigenvalues %.3f 1/s (%s)\n', ...
           n, re, ifelse_str (re < 0, 'stable', 'unstable'));
  sys = ss (lin.A, lin.B, lin.C, lin.D);
  tl = inf;
  for k = 1:2
    t0 = tic;
    y_ls = lsim (sys, r.noise_log, r.t);
    tl = min (tl, toc (t0));
  end
  fprintf ('(c) lsim on the %d-state closed loop: %.3f s: ratio %.1f (target >= 5)\n', n, tl, tl / tc);
  % exact solution for the held (zero-order-hold) noise, by the matrix exponential
  M = expm ([lin.A, lin.B; zeros(3, n + 3)] * dt);
  Ad = M(1:n, 1:n);  Bd = M(1:n, n+1:end);
  x = zeros (n, 1);  y_ex = zeros (numel (r.t), 3);
  for k = 1:numel (r.t)
    y_ex(k, :) = (lin.C * x).';
    x = Ad * x + Bd * r.noise_log(k, :).';
  end
  scale = max (max (abs (y_ex)));
  fprintf ('    relative difference over %g s: gfst RK4 vs exact zoh solution %.1e; lsim vs exact %.1e\n', ...
           tfinal, max (max (abs (r.y - y_ex))) / scale, max (max (abs (y_ls - y_ex))) / scale);
  fprintf ('    (lsim interpolates the input linearly (foh) while the noise block holds it)\n');

  % building chains of gains: each gfst_block / gfst_connect checks what it adds
  ng = [40 80 160];  tb = zeros (size (ng));  ts = tb;
  for i = 1:numel (ng)
    tb(i) = best_time (@() gain_chain (ng(i)), 3);
    dg = gain_chain (ng(i));
    ts(i) = best_time (@() gfst_simulate (dg, 1, 1e-3), 3);
  end
  fprintf ('build a chain of %d / %d / %d gains: %.3f / %.3f / %.3f s (simulate 1000 steps: %.3f / %.3f / %.3f s)\n', ...
           ng, tb, ts);
  bench_row ('bench_blocks: (a) real-time factor (CPU time), 118 states', tfinal / tcpu, 20, '>=');
  bench_row ('bench_blocks: (b) diagram / Octave block loop (x)', to / tc, 200, '>=');
  bench_row ('bench_blocks: (c) diagram / lsim (x)', tl / tc, 5, '>=');
  bench_row ('bench_blocks: build 160 / 40 gains (time ratio)', tb(3) / tb(1), 8, '<=');   % linear 4, was 11
end

function d = gain_chain (n)
  d = gfst_block (gfst_diagram (), 'u', 'step');
  prev = 'u';
  for k = 1:n
    nm = sprintf ('g%d', k);
    d = gfst_block (d, nm, 'gain', 'K', 1 + 1e-3 * k);
    d = gfst_connect (d, prev, nm);
    prev = nm;
  end
  d = gfst_connect (gfst_block (d, 'y', 'logger'), prev, 'y');
end


function [d, P] = gfst_like_loop (dt)
  % structure: 10 modes, 3 shaker/sensor points (modal state space, 20 states)
  f = [3 5 8 11 14 18 23 29 36 45];  zeta = 0.02;  w = 2*pi*f;
  pts = [0.2; 0.5; 0.8];
  Phi = sin (pi * pts * (1:10)) ./ sqrt (1:10);
  A = zeros (20);  B = zeros (20, 3);  C = zeros (3, 20);
  for m = 1:10
    i = 2*m - 1;
    A(i:i+1, i:i+1) = [0 1; -w(m)^2, -2*zeta*w(m)];
    B(i+1, :) = Phi(:, m).';
    C(:, i) = Phi(:, m);
  end
  P.struct = struct ('A', A, 'B', B, 'C', C, 'D', zeros (3));
  % aerodynamics: RFA-like lags (8 states) from displacements to forces
  lag = [5 10 20 40 60 80 100 150];
  Ea = 0.1 * cos ((1:8)' * (1:3));
  Ca = 0.5 * sin ((1:3)' * (1:8));
  Da = -20 * [1 0.2 0; 0.2 1 0.2; 0 0.2 1];
  P.aero = struct ('A', -diag (lag), 'B', Ea, 'C', Ca, 'D', Da);
  % controller: 3 x 3, each channel k_ij times five second-order low-pass sections
  wc = 2*pi*[15 25 35 45 55];
  den = 1;
  for m = 1:5
    den = conv (den, [1, 2*0.5*wc(m), wc(m)^2]);
  end
  Kc = 0.05 * [1 0.3 0.1; 0.3 1 0.3; 0.1 0.3 1];
  shaker = diag ([1.0 0.9 1.1]);

  d = gfst_diagram ();
  d = gfst_block (d, 'noise', 'white_noise', 'variance', [1 1 1], 'seed', 3);
  d = gfst_block (d, 'force', 'sum', 'signs', '++');
  d = gfst_block (d, 'structure', 'state_space', 'A', A, 'B', B, 'C', C);
  d = gfst_block (d, 'aero', 'state_space', 'A', P.aero.A, 'B', Ea, 'C', Ca, 'D', Da);
  d = gfst_block (d, 'split', 'demux', 'widths', [1 1 1]);
  P.ctl = cell (3, 3);
  for i = 1:3
    d = gfst_block (d, sprintf ('row%d', i), 'sum', 'signs', '+++');
    for j = 1:3
      num = Kc(i, j) * prod (wc .^ 2);
      name = sprintf ('c%d%d', i, j);
      d = gfst_block (d, name, 'transfer_function', 'num', num, 'den', den);
      d = gfst_connect (d, sprintf ('split.%d', j), name);
      d = gfst_connect (d, name, sprintf ('row%d.%d', i, j));
      s = ss (tf (num, den));
      P.ctl{i, j} = struct ('A', s.a, 'B', s.b, 'C', s.c, 'D', s.d);
    end
  end
  d = gfst_block (d, 'cmd', 'mux', 'inputs', 3);
  d = gfst_block (d, 'shakers', 'gain', 'K', shaker);
  d = gfst_block (d, 'y', 'logger');
  d = gfst_block (d, 'noise_log', 'logger');
  for i = 1:3
    d = gfst_connect (d, sprintf ('row%d', i), sprintf ('cmd.%d', i));
  end
  d = gfst_connect (d, 'structure', 'aero');
  d = gfst_connect (d, 'aero', 'split');
  d = gfst_connect (d, 'cmd', 'shakers');
  d = gfst_connect (d, 'shakers', 'force.1');
  d = gfst_connect (d, 'noise', 'force.2');
  d = gfst_connect (d, 'force', 'structure');
  d = gfst_connect (d, 'structure', 'y');
  d = gfst_connect (d, 'noise', 'noise_log');
  P.shaker = shaker;
end

function Y = octave_rk4 (P, u, dt, nsteps)
  % the diagram as plain Octave: outputs in execution order, then derivatives
  nc = 10;
  xs = zeros (20, 1);  xa = zeros (8, 1);  xc = zeros (nc, 9);
  Y = zeros (nsteps + 1, 3);
  Y(1, :) = (P.struct.C * xs).';
  for k = 1:nsteps
    w = u(k, :).';
    [k1s, k1a, k1c] = rhs (P, xs, xa, xc, w);
    [k2s, k2a, k2c] = rhs (P, xs + dt/2*k1s, xa + dt/2*k1a, xc + dt/2*k1c, w);
    [k3s, k3a, k3c] = rhs (P, xs + dt/2*k2s, xa + dt/2*k2a, xc + dt/2*k2c, w);
    [k4s, k4a, k4c] = rhs (P, xs + dt*k3s, xa + dt*k3a, xc + dt*k3c, w);
    xs = xs + dt/6 * (k1s + 2*k2s + 2*k3s + k4s);
    xa = xa + dt/6 * (k1a + 2*k2a + 2*k3a + k4a);
    xc = xc + dt/6 * (k1c + 2*k2c + 2*k3c + k4c);
    Y(k + 1, :) = (P.struct.C * xs).';
  end
end

function [dxs, dxa, dxc] = rhs (P, xs, xa, xc, w)
  ys = P.struct.C * xs;                       % structure
  ya = P.aero.C * xa + P.aero.D * ys;         % aerodynamics
  cmd = zeros (3, 1);
  dxc = zeros (size (xc));
  for i = 1:3                                 % nine controller channels
    for j = 1:3
      c = P.ctl{i, j};
      q = 3 * (j - 1) + i;
      cmd(i) = cmd(i) + c.C * xc(:, q) + c.D * ya(j);
      dxc(:, q) = c.A * xc(:, q) + c.B * ya(j);
    end
  end
  f = P.shaker * cmd + w;                     % shakers and noise
  dxs = P.struct.A * xs + P.struct.B * f;
  dxa = P.aero.A * xa + P.aero.B * ys;
end
