function bench_dlm ()
% Doublet-lattice benchmark: AIC build + LU factorisation for one (Mach, k) at 1000 and
% 2000 boxes on ONE core (targets 0.4 s and 1.6 s; measured in a child Octave started with
% OPENBLAS_NUM_THREADS=1 so that zgetrf is single-threaded too), several k sharing the
% geometry work on one and two cores, and the time per kernel evaluation in C against the
% plain Octave evaluation of the same kernel (gfst_dlm_kernel).
  mach = 0.5; b = 0.5;
  if ~isempty (getenv ('GFST_BENCH_DLM_ONE_CORE'))
    dlm_rows (single_k_table (mach, b));   % the child: one core for everything (its rows
    return;                                % reach run_benchmarks through GFST_BENCH_ROWS)
  end
  fprintf ('DLM: trapezoidal wing, 10 boxes per strip, Mach %.1f, quartic kernel, Desmarais\n', mach);
  here = fileparts (mfilename ('fullpath'));
  octave = fullfile (OCTAVE_HOME (), 'bin', 'octave-cli');
  cmd = sprintf (['cd "%s" && GFST_BENCH_DLM_ONE_CORE=1 OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 ' ...
                  '"%s" --no-gui --norc --no-history --eval "addpath (''../octave''); bench_dlm"'], here, octave);
  [status, out] = system (cmd);
  if status == 0
    fprintf ('%s', out);
  else
    fprintf ('(could not start a one-core child Octave; in-process, zgetrf may use several BLAS threads)\n');
    dlm_rows (single_k_table (mach, b));
  end

  % several reduced frequencies: geometry shared, then both cores
  a = wing (1000);
  k = linspace (0.05, 2, 8);
  t1 = 0;
  for j = 1:numel (k)
    [~, inf1] = gfst_dlm (a, mach, k(j), b, 'output', 'aic', 'threads', 1);
    t1 = t1 + inf1.t_aic;
  end
  best1 = inf; best2 = inf;
  for rep = 1:2
    [~, infk] = gfst_dlm (a, mach, k, b, 'output', 'aic', 'threads', 1);
    [~, infk2] = gfst_dlm (a, mach, k, b, 'output', 'aic');          % default: all cores
    best1 = min (best1, infk.t_aic);
    best2 = min (best2, infk2.t_aic);
  end
  fprintf ('\n  %d k values, 1000 boxes, AIC build: one call per k %.3f s; one call, 1 thread %.3f s (x%.2f);\n', ...
           numel (k), t1, best1, t1 / best1);
  fprintf ('  one call, default threads (%d cores here) %.3f s (x%.2f vs one call per k, x%.2f vs 1 thread)\n', ...
           nproc (), best2, t1 / best2, best1 / best2);

  % kernel evaluation: C (through the MEX, vector of points) vs plain Octave, same points
  n = 2e5;
  x0 = 2 * randn (n, 1); y0 = 2 * randn (n, 1); z0 = 0.2 * randn (n, 1);
  gfst_dlm_kernel (x0(1:10), y0(1:10), z0(1:10), 0, 0.1, mach, 0.6 / b, 'c');   % load the MEX
  tic; [c1, c2] = gfst_dlm_kernel (x0, y0, z0, 0, 0.1, mach, 0.6 / b, 'c'); tc = toc;
  tic; [o1, o2] = gfst_dlm_kernel (x0, y0, z0, 0, 0.1, mach, 0.6 / b); to = toc;
  err = max (abs ([c1 - o1; c2 - o2])) / max (abs ([o1; o2]));
  fprintf ('\n  kernel, %d points: gfst_dlm_kernel ''c'' (Octave input checks + MEX) %.1f ns/eval, plain Octave %.1f ns/eval: x%.1f (max rel. difference %.1e)\n', ...
           n, 1e9 * tc / n, 1e9 * to / n, to / tc, err);
  bench_row ('bench_dlm: kernel plain Octave / gfst_dlm_kernel (x)', to / tc, 20, '>=');   % 70 here
end

% targets 0.4 s and 1.6 s on an idle core; 0.18 s and 1.4 s measured on this shared
% machine: the gate allows 1.5x for the load
function dlm_rows (tot)
  bench_row ('bench_dlm: 1000 boxes AIC + LU, one core (s)', tot(1), 0.6, '<=');
  bench_row ('bench_dlm: 2000 boxes AIC + LU, one core (s)', tot(2), 2.4, '<=');
end

function tot = single_k_table (mach, b)
  fprintf ('one core (AIC build 1 thread, OPENBLAS_NUM_THREADS=%s), best of 3:\n', getenv ('OPENBLAS_NUM_THREADS'));
  fprintf ('  boxes   build (s)   LU zgetrf (s)   total (s)   target (s)   margin   kernel evals   ns/eval   plain Octave ns/eval\n');
  targets = [0.4 1.6];
  nb = [1000 2000];
  % the plain Octave kernel on points of the same kind, for the per-evaluation ratio
  np = 1e5;
  x0 = 2 * randn (np, 1); y0 = 2 * randn (np, 1); z0 = 0.2 * randn (np, 1);
  tic; gfst_dlm_kernel (x0, y0, z0, 0, 0.1, mach, 0.3 / b); to = 1e9 * toc / np;
  for i = 1:2
    a = wing (nb(i));
    best = [inf inf];
    for rep = 1:3
      [~, info] = gfst_dlm (a, mach, 0.3, b, 'output', 'lu', 'threads', 1);
      if sum ([info.t_aic info.t_solve]) < sum (best)
        best = [info.t_aic info.t_solve];
      end
    end
    t0 = inf;
    for rep = 1:2
      [~, i0] = gfst_dlm (a, mach, 0, b, 'output', 'aic', 'threads', 1);   % steady part only
      t0 = min (t0, i0.t_aic);
    end
    nev = 4 * nb(i) * nb(i);        % quartic: 4 new kernel points per (receiver, box)
    ns = 1e9 * (best(1) - t0) / nev;
    fprintf ('  %5d   %9.3f   %13.3f   %9.3f   %10.1f   x%5.1f   %12.2e   %7.1f   %7.0f (x%.0f)\n', nb(i), best(1), ...
             best(2), sum (best), targets(i), targets(i) / sum (best), nev, ns, to, to / ns);
    tot(i) = sum (best);
  end
end

function a = wing (nbox)
  nc = 10;
  a = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 5 0], 'c4', 0.5, ...
                              'nspan', nbox / nc, 'nchord', nc));
end
