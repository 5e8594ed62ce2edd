function bench_fe ()
% Benchmark of the FE module: assembly of a 60 x 30 MITC4 plate and its lowest 20
% modes, against the same matrices built by a plain Octave element loop (same
% element formulation, vectorised over nothing), in the same run.
  here = fileparts (mfilename ('fullpath'));
  addpath (fullfile (here, '..', 'octave'));
  corners = [0 0; 1 0; 0.75 0.5; 0.25 0.5];   % the paper's trapezoidal plate (m)
  t = 0.008; E = 70e9; nu = 0.33; rho = 2700;
  nx = 60; ny = 30; nmodes = 20; nrep = 3;

  fe = gfst_fe_plate (corners, t, E, nu, rho, nx, ny);
  fe = gfst_fe_clamp (fe, 'edge', 1);
  fprintf ('plate %d x %d elements, %d free DOFs, lowest %d modes\n', nx, ny, size (fe.dof, 1), nmodes);

  tc = inf;
  for r = 1:nrep
    t0 = tic;
    [M, K] = gfst_fe_matrices (fe);
    tc = min (tc, toc (t0));
  end
  to = inf;
  for r = 1:nrep
    t0 = tic;
    [Mo, Ko] = plain_octave_matrices (fe, t, E, nu, rho);
    to = min (to, toc (t0));
  end
  dK = full (max (abs (K(:) - Ko(:)))) / full (max (abs (K(:))));
  dM = full (max (abs (M(:) - Mo(:)))) / full (max (abs (M(:))));
  fprintf ('assembly  gfst (C kernels + sparse): %8.4f s\n', tc);
  fprintf ('assembly  plain Octave element loop: %8.4f s\n', to);
  fprintf ('assembly  speed-up: %.1f x   (max relative difference K %.1e, M %.1e)\n', to / tc, dK, dM);

  tm = inf;
  for r = 1:2
    t0 = tic;
    mdl = gfst_modal (M, K, nmodes);
    tm = min (tm, toc (t0));
  end
  fprintf ('modes     gfst_modal (eigs, shift-invert): %8.4f s   f1 = %.3f Hz, f20 = %.2f Hz\n', ...
           tm, mdl.freq_hz(1), mdl.freq_hz(end));
  fprintf ('total     gfst %.3f s vs plain Octave assembly + same modes %.3f s: ratio %.2f x\n', ...
           tc + tm, to + tm, (to + tm) / (tc + tm));
  % the checks of the two calls on the largest plate the examples use (DEVELOPING.md:
  % at most 10 %), timed apart: gfst_fe_matrices validates fe and checks M, K finite;
  % gfst_modal checks M and K (real, square, finite, symmetric)
  t_vfe = time_checks (@() fe_checks (fe, M, K), 5);
  t_vm = time_checks (@() modal_checks (M, K), 5);
  fprintf ('checks    gfst_fe_matrices %.4f s (%.1f %%), gfst_modal %.4f s (%.1f %%)\n', ...
           t_vfe, 100 * t_vfe / tc, t_vm, 100 * t_vm / tm);
  bench_row ('bench_fe: assembly / plain Octave element loop (x)', to / tc, 20, '>=');
  bench_row ('bench_fe: checks in gfst_fe_matrices, 60 x 30 plate (%)', 100 * t_vfe / tc, 10, '<=');
  bench_row ('bench_fe: checks in gfst_modal, 60 x 30 plate (%)', 100 * t_vm / tm, 10, '<=');
end

function fe_checks (fe, M, K)   % those of gfst_fe_matrices
  gfst_validate_fe ('gfst_fe_matrices', 'fe', fe);
  gfst_finite_out ('gfst_fe_matrices', 'M', M);
  gfst_finite_out ('gfst_fe_matrices', 'K', K);
end

function modal_checks (M, K)   % those of gfst_modal on M and K
  fn = 'gfst_modal';
  gfst_check (fn, 'M', M, 'real', 'square', 'nonempty');
  gfst_check (fn, 'K', K, 'real', 'size', size (M));
  gfst_check (fn, 'M', M, 'finite', 'symmetric');
  gfst_check (fn, 'K', K, 'finite', 'symmetric');
end

function [M, K] = plain_octave_matrices (fe, t, E, nu, rho)
% The MITC4 element (Bathe & Dvorkin 1985) written element by element in Octave.
  nn = size (fe.nodes, 1);
  ne = size (fe.elems, 1);
  D = E * t^3 / (12 * (1 - nu^2));
  Db = D * [1 nu 0; nu 1 0; 0 0 (1 - nu) / 2];
  kGt = 5 / 6 * E / (2 * (1 + nu)) * t;
  mt = rho * t;
  mr = rho * t^3 / 12;
  xin = [-1 1 1 -1];
  etn = [-1 -1 1 1];
  g = 1 / sqrt (3);
  I = zeros (144, ne); J = I; Kv = I; Mv = I;
  for e = 1:ne
    nd = fe.elems(e, :);
    xy = fe.nodes(nd, :);
    eA = cov_shear (xy, 0, -1, 1, xin, etn);
    eC = cov_shear (xy, 0, 1, 1, xin, etn);
    eB = cov_shear (xy, -1, 0, 2, xin, etn);
    eD = cov_shear (xy, 1, 0, 2, xin, etn);
    ke = zeros (12);
    me = zeros (12);
    for q = 1:4
      xi = g * xin(q); eta = g * etn(q);
      N = 0.25 * (1 + xi * xin) .* (1 + eta * etn);
      dN = 0.25 * [xin .* (1 + eta * etn); etn .* (1 + xi * xin)];
      Jm = dN * xy;
      dj = det (Jm);
      dxy = Jm \ dN;
      Bb = zeros (3, 12);
      Bb(1, 3:3:12) = -dxy(1, :);
      Bb(2, 2:3:12) = dxy(2, :);
      Bb(3, 2:3:12) = dxy(1, :);
      Bb(3, 3:3:12) = -dxy(2, :);
      gx = 0.5 * (1 - eta) * eA + 0.5 * (1 + eta) * eC;
      ge = 0.5 * (1 - xi) * eB + 0.5 * (1 + xi) * eD;
      Bs = Jm \ [gx; ge];
      ke = ke + dj * (Bb' * Db * Bb + kGt * (Bs' * Bs));
      NN = dj * (N' * N);
      me(1:3:12, 1:3:12) = me(1:3:12, 1:3:12) + mt * NN;
      me(2:3:12, 2:3:12) = me(2:3:12, 2:3:12) + mr * NN;
      me(3:3:12, 3:3:12) = me(3:3:12, 3:3:12) + mr * NN;
    end
    dof = reshape ([3 * nd - 2; 3 * nd - 1; 3 * nd], [], 1);
    [jj, ii] = meshgrid (dof, dof);
    I(:, e) = ii(:); J(:, e) = jj(:);
    Kv(:, e) = ke(:); Mv(:, e) = me(:);
  end
  nd = 3 * nn;
  K = sparse (I(:), J(:), Kv(:), nd, nd);
  M = sparse (I(:), J(:), Mv(:), nd, nd);
  K = (K + K') / 2;
  M = (M + M') / 2;
  keep = ~fe.fixed;
  K = K(keep, keep);
  M = M(keep, keep);
end

function row = cov_shear (xy, xi, eta, dir, xin, etn)
  N = 0.25 * (1 + xi * xin) .* (1 + eta * etn);
  dN = 0.25 * [xin .* (1 + eta * etn); etn .* (1 + xi * xin)];
  Jm = dN * xy;
  row = zeros (1, 12);
  row(1:3:12) = dN(dir, :);
  row(2:3:12) = -N * Jm(dir, 2);
  row(3:3:12) = N * Jm(dir, 1);
end
