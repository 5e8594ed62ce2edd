function bench_place ()
% Point placement on the paper's plate (examples/paper_plate.m: 288 DLM boxes, modes 1-4):
% (1) objective evaluations per second, gfst_place_objective (C, on the factored Gram
%     data) against the same formula in plain Octave (tests/octave/place_plain.m, splines
%     by gfst_spline_ips), same random 3 + 6 subsets, same run;
% (2) the full plate GA, 3 excitation + 6 measurement points among every free FE node,
%     problem set-up included (target: under 10 s);
% (3) Octave's ga package (octave-ga) on the same problem and evaluation budget: 9 real
%     variables rounded to candidate indices, a subset with a repeated index scored as
%     infeasible (J = 1e3); vectorised, so that it calls the same C objective once per
%     generation.  J reached and time.
  here = fileparts (mfilename ('fullpath'));
  addpath (fullfile (here, '..', 'octave'));
  addpath (fullfile (here, '..', 'tests', 'octave'));
  addpath (fullfile (here, '..', 'examples'));
  P = paper_plate ();
  fe = gfst_fe_clamp (gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny), 'edge', 1);
  [M, K] = gfst_fe_matrices (fe);
  mdl = gfst_modal (M, K, max (P.modes_kept), P.zeta);
  aero = gfst_aero_mesh (P.panel);

  % (1) objective evaluations per second
  t0 = tic;
  prob = gfst_place_problem (fe, mdl, aero, [], 'modes', P.modes_kept);
  t_prob = toc (t0);
  nc = rows (prob.cand);
  rand ('state', 7);
  N = 20000; No = 300;
  Im = zeros (N, 6); Ie = zeros (N, 3);
  for i = 1:N
    p = randperm (nc); Im(i, :) = p(1:6);
    p = randperm (nc); Ie(i, :) = p(1:3);
  end
  gfst_place_objective (prob, Im(1:10, :), Ie(1:10, :));   % warm up (load the MEX)
  t0 = tic;
  J = gfst_place_objective (prob, Im, Ie);
  tc = toc (t0) / N;
  t0 = tic;
  Jo = place_plain (prob.cand, prob.xy_cp, prob.xy_lp, prob.phi_cand, prob.phi_cp, prob.phi_cpx, ...
                    prob.phi_lp, prob.w_s, Im(1:No, :), Ie(1:No, :));
  to = toc (t0) / No;
  fin = isfinite (Jo);
  dev = max (abs (J(fin) - Jo(fin)) ./ Jo(fin));
  fprintf ('objective, 3 + 6 points among %d candidates, %d boxes, %d modes\n', nc, aero.nbox, ...
           numel (P.modes_kept));
  fprintf ('  problem set-up (gfst_place_problem)   %8.3f s\n', t_prob);
  fprintf ('  C (gfst_place_objective, %d subsets) %8.0f evaluations/s\n', N, 1 / tc);
  fprintf ('  plain Octave (%d subsets)           %8.0f evaluations/s\n', No, 1 / to);
  fprintf ('  ratio C / Octave                      %8.1f   (target >= 20)\n', to / tc);
  fprintf ('  max relative difference %.1e (%d of %d subsets with J = Inf in both: %d)\n', dev, ...
           sum (~fin), No, isequal (isinf (J(1:No)), ~fin));

  % (2) the full plate GA
  no_shaker = struct ('exc', find (prob.cand(:, 2) <= 0.05));   % the clamp fixture
  ga_opts = {'population', 60, 'generations', 150, 'seed', 1, 'min_distance', 0.12, 'exclude', no_shaker};
  t0 = tic;
  prob = gfst_place_problem (fe, mdl, aero, [], 'modes', P.modes_kept);
  [sel, info] = gfst_place_points (prob, 6, 3, ga_opts{:});
  t_ga = toc (t0);
  fprintf ('full plate GA, 3 + 6 points among %d candidates (population 60, 150 generations)\n', nc);
  fprintf ('  set-up + GA %8.3f s (target < 10 s): J = %.4f, %d evaluations\n', t_ga, sel.J, ...
           info.evaluations);
  % 28 x here on a loaded machine (target 20 on an idle one); 1.2 x before issue 23's fixes
  bench_row ('bench_place: objective C / plain Octave (x)', to / tc, 15, '>=');
  bench_row ('bench_place: plate set-up + GA (s)', t_ga, 10, '<=');
  % one-subset call on the paper plate: 5.9 ms before issue 23 (its checks rebuilt the mesh)
  t1 = best_time (@() gfst_place_objective (prob, Im(1, :), Ie(1, :)), 20);
  fprintf ('  one-subset gfst_place_objective call %.3f ms\n', 1e3 * t1);
  bench_row ('bench_place: one-subset gfst_place_objective call (ms)', 1e3 * t1, 1.5, '<=');

  % (3) Octave's ga package, same budget
  if isempty (ver ('ga'))
    try
      pkg load ga;
    catch
      fprintf ('Octave''s ga package (octave-ga) is not installed: skipped\n');
      return;
    end
  else
    pkg load ga;
  end
  budget = info.evaluations;
  pop = 60;
  gens = max (1, round (budget / pop) - 1);
  ok = true (nc, 1);
  ok(prob.cand(:, 2) <= 0.05) = false;
  exc_ok = find (ok);
  f = @(X) ga_fitness (prob, X, nc, exc_ok);
  o = gaoptimset ('PopulationSize', pop, 'Generations', gens, 'Vectorized', 'on', ...
                  'PopInitRange', [0.5 * ones(1, 9); [nc * ones(1, 6), numel(exc_ok) * ones(1, 3)] + 0.5], ...
                  'EliteCount', 2);
  rand ('state', 1); randn ('state', 1);
  t0 = tic;
  [x, fval] = ga (f, 9, [], [], [], [], [], [], [], o);
  t_oga = toc (t0);
  fprintf ('Octave ga package, %d individuals x %d generations (%d evaluations, the budget of gfst_place_points)\n', ...
           pop, gens + 1, pop * (gens + 1));
  fprintf ('  J = %.4f in %.3f s; gfst_place_points J = %.4f (ratio %.2f)\n', fval, t_oga, sel.J, fval / sel.J);
end

function J = ga_fitness (prob, X, nc, exc_ok)
% round the real variables to candidate indices; repeated indices are infeasible; the
% shakers' distance constraint scored as infeasible as well
  im = min (max (round (X(:, 1:6)), 1), nc);
  ie = exc_ok(min (max (round (X(:, 7:9)), 1), numel (exc_ok)));
  if columns (ie) ~= 3
    ie = reshape (ie, [], 3);
  end
  J = 1e3 * ones (rows (X), 1);
  sm = sort (im, 2);
  se = sort (ie, 2);
  good = all (diff (sm, 1, 2) > 0, 2) & all (diff (se, 1, 2) > 0, 2);
  xy = prob.cand;
  for a = 1:2
    for b = a + 1:3
      d = hypot (xy(ie(:, a), 1) - xy(ie(:, b), 1), xy(ie(:, a), 2) - xy(ie(:, b), 2));
      good = good & d >= 0.12;
    end
  end
  if any (good)
    J(good) = min (gfst_place_objective (prob, im(good, :), ie(good, :)), 1e3);
  end
end
