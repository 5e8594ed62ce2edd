function bench_flutter ()
% p-k flutter sweep: 20 modes, 60 velocities, 20 tabulated reduced frequencies (200
% before the gate: the plain Octave loop took 80 s of make bench's 5 minutes):
% gfst_flutter_pk by root tracking (default 'track': Newton on det F, one complex LU
% per iteration) and by the k iteration ('eig': LAPACK dgeev per iteration) against
% the k iteration in plain Octave (tests/octave/pk_plain.m, eig per iteration), all
% with the flutter point refined between the grid speeds, in the same run.  Also times
% the state-space sweep and a minimum-state RFA fit against the plain Octave
% alternating least squares (tests/octave/ms_plain.m).
  here = fileparts (mfilename ('fullpath'));
  addpath (fullfile (here, '..', 'octave'));
  addpath (fullfile (here, '..', 'tests', 'octave'));
  n = 20; nk = 20; nv = 60; rho = 1.225; b = 0.5;
  [Mh, Ch, Kh, k, Q, rfa] = synth_aero (n, nk, b);
  V = linspace (2, 300, nv);

  gfst_flutter_pk (Mh, Ch, Kh, k, Q, V(1:3), rho, b);   % warm up (load the MEX)
  t0 = tic;
  fl = gfst_flutter_pk (Mh, Ch, Kh, k, Q, V, rho, b);
  tt = toc (t0);
  t0 = tic;
  fe = gfst_flutter_pk (Mh, Ch, Kh, k, Q, V, rho, b, 'method', 'eig');
  te = toc (t0);
  t0 = tic;
  [s, nit, Vfo, ffo] = pk_plain (Mh, Ch, Kh, k, Q, V, rho, b);
  to = toc (t0);
  devt = max (abs (fl.s(:) - s(:))) / max (abs (s(:)));
  deve = max (abs (fe.s(:) - s(:))) / max (abs (s(:)));
  t0 = tic;
  fs = gfst_flutter_ss (Mh, Ch, Kh, rfa, V, rho, b);
  ts = toc (t0);

  fprintf ('p-k, %d modes x %d velocities, %d tabulated k (%d k iterations in Octave)\n', n, nv, nk, nit);
  fprintf ('  gfst_flutter_pk track (C)  %8.3f s  (%d speeds taken, %d of %d modes followed)\n', ...
           tt, numel (fl.steps), sum (fl.followed), n);
  fprintf ('  gfst_flutter_pk eig (C)    %8.3f s\n', te);
  fprintf ('  plain Octave p-k loop      %8.3f s\n', to);
  fprintf ('  ratio Octave / track       %8.1f\n', to / tt);
  fprintf ('  ratio Octave / eig         %8.1f\n', to / te);
  fprintf ('  max relative root difference to Octave: track %.2e, eig %.2e\n', devt, deve);
  fprintf ('  flutter V: track %.9f, eig %.9f, Octave %.9f (relative difference %.1e, %.1e); f = %.4f Hz\n', ...
           fl.Vf, fe.Vf, Vfo, abs (fl.Vf - Vfo) / Vfo, abs (fe.Vf - Vfo) / Vfo, fl.ff);
  fprintf ('state-space sweep (gfst_flutter_ss, %d states) %8.3f s; flutter V = %.3f, f = %.3f Hz\n', ...
           2*n + size (rfa.R, 1), ts, fs.Vf, fs.ff);
  % measured on 60 speeds, loaded machine: 90 x and 6.1 x (408 x and 15.6 x on 200)
  bench_row ('bench_flutter: plain Octave p-k / gfst_flutter_pk track (x)', to / tt, 30, '>=');
  bench_row ('bench_flutter: plain Octave p-k / gfst_flutter_pk eig (x)', to / te, 3, '>=');

  % minimum-state fit: 10 x 10 matrices, 30 k, 6 lag roots, 30 alternating passes
  [~, ~, ~, k2, Q2] = synth_aero (10, 30, b);
  Q2 = Q2 + 0.002 * sin (reshape (1:numel (Q2), size (Q2)));
  r = -[0.02; 0.08; 0.2; 0.5; 1.2; 3];
  niter = 30;
  t0 = tic;
  f = gfst_rfa (k2, Q2, 'ms', r, 'maxiter', niter, 'tol', 1e-300);
  tc = toc (t0);
  t0 = tic;
  g = ms_plain (k2, Q2, r, niter);
  to = toc (t0);
  Qf = gfst_rfa_eval (f, k2);
  Qg = gfst_rfa_eval (g, k2);
  fprintf ('minimum-state RFA, 10 x 10 x %d k, %d lags, %d passes\n', numel (k2), numel (r), niter);
  fprintf ('  gfst_rfa (C, dgels)     %8.3f s\n', tc);
  fprintf ('  plain Octave backslash  %8.3f s\n', to);
  fprintf ('  ratio Octave / C        %8.1f\n', to / tc);
  bench_row ('bench_flutter: minimum-state RFA plain Octave / gfst_rfa (x)', to / tc, 4, '>=');   % 12 here
  fprintf ('  max fit difference %.2e (fit error %.2e)\n', max (abs (Qf(:) - Qg(:))) / max (abs (Q2(:))), f.err.total);
end
