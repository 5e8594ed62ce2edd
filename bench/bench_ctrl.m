function bench_ctrl ()
% Transfer-function fitting of a 3 x 3 force FRF, 500 frequencies in the band, 20 poles:
% gfst_tf_fit (C) against a plain Octave vector fitting of the same algorithm (relaxed
% VF, QR per entry, the same starting poles, iterations and best-iteration rule) and
% against invfreqs (signal package) over the nine entries, in the same run.
% gfst_tf_fit is timed as called by default (the relocations by refined normal
% equations) and with 'sigma', 'qr' (the per-entry QRs, the reference route, which can
% share the entries over OpenMP threads: one, and the OpenMP default); the plain
% Octave VF runs with Octave's BLAS threads.  Times are the best of several
% interleaved runs, as wall clock (tic/toc: what the user waits for, and the only clock
% that shows threads) and as process CPU time (cputime: the work, less exposed to the
% other users of a shared machine but charged with every thread's spin-waiting).
  nf = 500; N = 20; niter = 10;
  % a 3-shaker system on a 12-mode structure: 24 structural poles in 5-100 Hz, so the
  % 20-pole fit is not exact
  rand ('seed', 2); randn ('seed', 2);
  mdl = gfst_modal_from_modes (sort (8 + 85 * rand (12, 1)), 0.01 + 0.01 * rand (12, 1), randn (20, 12));
  sh = gfst_shaker ([0.153 0.238 0.2], [6340.5 8439.8 7400], [2.056 3.048 2.5], [1 1 1], 'fa', 0.5);
  sys = gfst_sscs (mdl, sh, [3 9 15]);
  f = linspace (5, 100, nf)';
  H = gfst_force_frf (sys, f);
  band = [5 100];
  w = 2*pi*f;
  p0 = start_poles (N, w(1), w(end));
  nthr = nproc ();          % OpenMP's default count (nproc honours OMP_NUM_THREADS)
  nblas = blas_threads ();

  % Interleaved rounds, each variant after settle (): OpenBLAS's idle worker threads
  % spin for about 0.1 s after a threaded call, and that CPU time would be charged to
  % whatever is timed next (measured: 2x on gfst_tf_fit right after gfst_force_frf).
  % Each variant then runs back to back: the first call after the pause ("first", cold
  % caches and clocks) and the best of the following ones ("warm"), both reported.
  fitc = @(nt, sg) gfst_tf_fit (f, H, band, N, 'maxiter', niter, 'tol', 0, 'poles', p0, ...
                                'threads', nt, 'sigma', sg);
  % rows: the default route ('auto': refined normal equations, 1 thread), the entries' QRs on 1
  % thread and on nthr threads; columns: warm wall, warm cpu, first wall
  tc = Inf (3, 3); to = Inf (1, 3);
  routes = {'auto', 'qr', 'qr'};
  for r = 1:7
    for k = 1:3
      nt = 1 + (k == 3) * (nthr - 1);
      sg = routes{k};
      settle ();
      for c = 1:6
        [fit_k, tw, tu] = timed (@(~) fitc (nt, sg), 0);
        if c == 1
          tc(k, 3) = min (tc(k, 3), tw);
        else
          tc(k, 1:2) = min (tc(k, 1:2), [tw tu]);
        end
      end
      if k == 1
        fit = fit_k;
      elseif k == 2
        fitq = fit_k;
      end
    end
    if r <= 4
      settle ();
      for c = 1:3
        [out, tw, tu] = timed (@(~) vf_plain3 (2i*pi*f, H, p0, niter), 0);
        if c == 1
          to(3) = min (to(3), tw);
        else
          to(1:2) = min (to(1:2), [tw tu]);
        end
      end
      [po, Ro, Do] = out{:};
    end
  end
  Ho = reshape (Do(:) + reshape (Ro, 9, N) * (1 ./ (2i*pi*f.' - po)), 3, 3, []);
  Hc = gfst_tf_eval (fit, f);
  rms = @(X) sqrt (sum (abs (X(:) - H(:)).^2) / sum (abs (H(:)).^2));

  t_i = NaN; e_i = NaN; nunst = 0;
  if ~isempty (ver ('signal'))
    pkg load signal
    Hq = zeros (size (H));
    settle ();
    t0 = cputime ();
    for i = 1:3
      for j = 1:3
        [b, a] = invfreqs (squeeze (H(i, j, :)), w, N, N);
        Hq(i, j, :) = freqs (b, a, w);
        nunst = nunst + any (real (roots (a)) >= 0);
      end
    end
    t_i = cputime () - t0;
    e_i = rms (Hq);
  end

  fprintf ('vector fitting, 3 x 3 FRF, %d frequencies in %g-%g Hz, %d poles, %d iterations\n', ...
           nf, band, N, niter);
  fprintf ('  (interleaved rounds; warm: best of the calls after the first, wall clock and\n');
  fprintf ('  process CPU time; first: the first call after 0.25 s idle, wall clock)\n');
  pdiff = @(p) max (abs (sort_by_freq (p) - fit.poles) ./ abs (fit.poles));
  fprintf ('  gfst_tf_fit (C)                warm %7.2f ms  cpu %7.2f ms  first %7.2f ms  rms %.2e  (%d RHP poles)\n', ...
           1e3 * tc(1, :), rms (Hc), nnz (real (fit.poles) >= 0));
  fprintf ('  ... ''sigma'', ''qr'', 1 thread   warm %7.2f ms  cpu %7.2f ms  first %7.2f ms  (the entries'' QRs; max pole diff %.1e)\n', ...
           1e3 * tc(2, :), pdiff (fitq.poles));
  fprintf ('  ... ''sigma'', ''qr'', %d thread(s) warm %7.2f ms  cpu %7.2f ms  first %7.2f ms  (OpenMP default)\n', ...
           nthr, 1e3 * tc(3, :));
  fprintf ('  plain Octave VF, %d BLAS thr.   warm %7.2f ms  cpu %7.2f ms  first %7.2f ms  rms %.2e  (max pole diff %.1e)\n', ...
           nblas, 1e3 * to, rms (Ho), pdiff (po));
  fprintf ('  ratio plain Octave / gfst_tf_fit: warm wall %.1f x, cpu %.1f x, first call after idle %.1f x  (gate >= 10 x)\n', ...
           to(1) / tc(1, 1), to(2) / tc(1, 2), to(3) / tc(1, 3));
  fprintf ('  ratio plain Octave / gfst_tf_fit ''sigma'', ''qr'': warm wall %.1f x (1 thread), %.1f x (%d threads)\n', ...
           to(1) / tc(2, 1), to(1) / tc(3, 1), nthr);
  if isnan (t_i)
    fprintf ('  signal package not installed: invfreqs not measured\n');
  else
    fprintf ('  invfreqs, 9 SISO entries       cpu %7.2f ms   ratio to gfst_tf_fit (cpu) %.1f x   rms %.2e  (%d of 9 entries with RHP poles)\n', ...
             1e3 * t_i, t_i / tc(1, 2), e_i, nunst);
  end
  % Issue 22 retired the 20 x target (nobody waits for a 4-13 ms fit made once per
  % controller design).  The gate keeps the default route's reason to exist: measured
  % 30-60 x here (the 'qr' route 4-8 x), so 10 x holds on a loaded machine and fails if
  % the default fell back to the QRs.
  bench_row ('bench_ctrl: plain Octave VF / gfst_tf_fit (default route), warm wall (x)', to(1) / tc(1, 1), 10, '>=');
end

function [out, tw, tu] = timed (fn, arg)
  t0 = cputime ();
  tic ();
  out = fn (arg);
  tw = toc ();
  tu = cputime () - t0;
end

function out = vf_plain3 (s, H, p, niter)
  [po, R, D] = vf_plain (s, H, p, niter);
  out = {po, R, D};
end

function n = blas_threads ()
  % OpenBLAS's count: OPENBLAS_NUM_THREADS, GOTO_NUM_THREADS, OMP_NUM_THREADS, the cores
  n = nproc ('all');
  for v = {'OPENBLAS_NUM_THREADS', 'GOTO_NUM_THREADS', 'OMP_NUM_THREADS'}
    x = str2double (getenv (v{1}));
    if isfinite (x) && x > 0
      n = x;
      return;
    end
  end
end

function settle ()
  % let idle BLAS worker threads stop spinning (wall time, no CPU)
  pause (0.25);
end

function p = start_poles (N, wmin, wmax)
  % pairs -w/100 +- i w spread over the band (gfst_tf_fit's default), N even
  wk = wmin + (wmax - wmin) * ((1:N/2)' - 0.5) / (N/2);
  p = reshape ([-wk/100 + 1i*wk, -wk/100 - 1i*wk].', [], 1);
end

function p = sort_by_freq (p)
  [~, k] = sortrows ([abs(imag(p)), -real(p), -imag(p)]);
  p = p(k);
end

function [p, R, D] = vf_plain (s, H, p, niter)
  % Relaxed vector fitting (Gustavsen and Semlyen 1999; Gustavsen 2006) with a QR per
  % entry (Deschrijver et al. 2008), as gfst_tf_fit does it, in plain Octave.
  [no, ni, K] = size (H);
  Ne = no * ni; N = numel (p);
  F = reshape (H, Ne, K).';                  % K x Ne
  best = Inf; pbest = p;
  for it = 1:niter
    Phi = basis (s, p);
    AA = zeros (Ne * (N + 1) + 1, N + 1);
    for e = 1:Ne
      A = [Phi, ones(K, 1), -F(:, e) .* [Phi, ones(K, 1)]];
      [~, Rq] = qr ([real(A); imag(A)], 0);
      AA((e - 1) * (N + 1) + (1:N + 1), :) = Rq(N + 2:end, N + 2:end);
    end
    scl = norm (F(:)) / K;
    AA(end, :) = scl * real (sum ([Phi, ones(K, 1)], 1));
    bb = [zeros(Ne * (N + 1), 1); scl * K];
    cs = 1 ./ sqrt (sum (AA.^2, 1));
    x = (AA .* cs) \ bb;
    x = x(:) .* cs(:);
    if abs (x(end)) < 1e-8
      y = (AA(1:end-1, 1:N) .* cs(1:N)) \ (-AA(1:end-1, N + 1));
      x = [y(:) .* cs(1:N)'; 1];
    end
    [Ap, b] = pole_blocks (p);
    p = eig (Ap - b * x(1:N).' / x(end));
    p(real (p) > 0) = -real (p(real (p) > 0)) + 1i * imag (p(real (p) > 0));
    p = pair (p);
    [R, D, err] = residues (s, F, p, no, ni);
    if err < best
      best = err; pbest = p;
    end
  end
  p = pbest;
  [R, D] = residues (s, F, p, no, ni);
end

function [R, D, err] = residues (s, F, p, no, ni)
  [K, Ne] = size (F); N = numel (p);
  Phi = [basis(s, p), ones(K, 1)];
  M = [real(Phi); imag(Phi)];
  cs = 1 ./ sqrt (sum (M.^2, 1));
  X = (M .* cs) \ [real(F); imag(F)];
  X = X .* cs(:);
  C = X(1:N, :).';
  Rc = zeros (Ne, N);
  k = 1;
  while k <= N
    if imag (p(k)) == 0
      Rc(:, k) = C(:, k); k = k + 1;
    else
      Rc(:, k) = C(:, k) + 1i * C(:, k + 1); Rc(:, k + 1) = conj (Rc(:, k)); k = k + 2;
    end
  end
  R = reshape (Rc, no, ni, N);
  D = reshape (X(N + 1, :), no, ni);
  Hf = Phi * X;
  err = sum (abs (Hf(:) - F(:)).^2);
end

function Phi = basis (s, p)
  K = numel (s); N = numel (p);
  Phi = zeros (K, N);
  k = 1;
  while k <= N
    if imag (p(k)) == 0
      Phi(:, k) = 1 ./ (s - p(k)); k = k + 1;
    else
      a = 1 ./ (s - p(k)); b = 1 ./ (s - conj (p(k)));
      Phi(:, k) = a + b; Phi(:, k + 1) = 1i * (a - b); k = k + 2;
    end
  end
end

function [Ap, b] = pole_blocks (p)
  N = numel (p); Ap = zeros (N); b = zeros (N, 1);
  k = 1;
  while k <= N
    if imag (p(k)) == 0
      Ap(k, k) = real (p(k)); b(k) = 1; k = k + 1;
    else
      Ap(k:k+1, k:k+1) = [real(p(k)) imag(p(k)); -imag(p(k)) real(p(k))]; b(k:k+1) = [2; 0]; k = k + 2;
    end
  end
end

function p = pair (p)
  % real poles, then conjugate pairs with the positive imaginary part first
  r = p(imag (p) == 0);
  c = p(imag (p) > 0);
  p = [r(:); reshape([c(:).'; conj(c(:).')], [], 1)];
end
