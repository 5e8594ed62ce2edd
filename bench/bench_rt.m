function bench_rt ()
% One step of the sampled force path (condensed RFA + controller, 6 measurement points,
% 3 shakers, 8 lag states, 20 controller states): plain Octave stepping the matrices of
% gfst_rt_discretise against the C real-time step (build/bench/bench_rt, its median over
% 1e6 steps), in the same run.
  here = fileparts (mfilename ('fullpath'));
  exe = fullfile (here, '..', 'build', 'bench', 'bench_rt');
  ne = 3; nm = 6; ns = 8; nc = 20;
  rand ('seed', 3);
  rfa = struct ('A0', rand (ne, nm) - 0.5, 'A1', 0.3 * (rand (ne, nm) - 0.5), ...
                'A2', 0.05 * (rand (ne, nm) - 0.5), 'D', rand (ne, ns) - 0.5, ...
                'E', rand (ns, nm) - 0.5, 'R', diag (-0.05 * 1.6.^(0:ns-1)));
  w = 2*pi * (10 + 50 * (0:nc/2-1));
  Ac = zeros (nc);
  for q = 1:nc/2
    i = 2*q - 1;
    Ac(i:i+1, i:i+1) = [0 1; -w(q)^2, -0.6 * w(q)];
  end
  ctrl = struct ('A', Ac, 'B', rand (nc, ne) - 0.5, 'C', 100 * (rand (ne, nc) - 0.5), ...
                 'D', 0.01 * (rand (ne) - 0.5));
  sd = gfst_rt_discretise (rfa, 100, 0.25, 1.225, ctrl, 1e4);
  n = 20000;
  u = [1e-3 * sin((1:n)' * 0.025 + (1:nm)), 0.25 * cos((1:n)' * 0.025 + (1:nm)), ...
       -63 * sin((1:n)' * 0.025 + (1:nm))]';
  x = zeros (size (sd.A, 1), 1);
  tic;
  for k = 1:n
    y = sd.C * x + sd.D * u(:,k);
    x = sd.A * x + sd.B * u(:,k);
  end
  t_oct = toc / n;
  fprintf ('plain Octave step: %.2f us\n', 1e6 * t_oct);
  if ~exist (exe, 'file')
    fprintf ('%s not built (make): no C figure\n', exe);
    return;
  end
  [st, out] = system (['OPENBLAS_NUM_THREADS=1 ' exe]);
  tok = regexp (out, 'delay 0 [^:]*: median ([0-9.]+) us, 99.9% ([0-9.]+) us', 'tokens', 'once');
  if st ~= 0 || isempty (tok)
    fprintf ('bench_rt did not run: %s\n', out);
    return;
  end
  t_c = str2double (tok{1}) * 1e-6;
  fprintf ('C gfst_rt_step: median %.3f us, 99.9%% %.3f us (1e6 steps)\n', 1e6 * t_c, str2double (tok{2}));
  fprintf ('ratio plain Octave / C step: %.0f\n', t_oct / t_c);
  bench_row ('bench_rt: plain Octave step / C gfst_rt_step median (x)', t_oct / t_c, 20, '>=');   % 69 here
end
