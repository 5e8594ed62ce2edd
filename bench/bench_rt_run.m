function bench_rt_run (T)
% The real-time runner gfst-rt-run (gfst_rt_run) at 10 kHz for the plate loop of
% gfst_table4 (paper_plate_loop: 4 shakers, 5 displacement sensors, compensated,
% the ideal loop at 0.9 of its flutter speed) for T seconds [10]: the step latency,
% the period jitter and the deadline misses as the runner measures them (under
% SCHED_FIFO with mlockall when permitted; on a shared machine the jitter is the
% machine's).  Then the same steps as fast as possible, against the plain Octave
% recursion of the same two systems (force path + simulated plant) per step.
% The gated row: the step's p99.9 latency under real-time scheduling, at most 5 us
% (issue 21's target; the jitter and the misses are the machine's and only printed).
% The force path is designed by the runner itself (gfst_rt_run 'design' 'c').
  if nargin < 1
    T = 10;
  end
  here = fileparts (mfilename ('fullpath'));
  addpath (fullfile (here, '..', 'examples'));
  L = paper_plate_loop ();
  loop = gfst_loop (L.sys, L.meas, L.rfa, 'ideal', L.opts{:}, 'fs', 1e4, ...
                    'sensors', 'displacement', 'compensate', true);
  V = 0.9 * 562;
  r = gfst_rt_run (loop, V, 1e4, T, 'decimate', 100, 'plot', false);
  fprintf ('runner: %s\n', r.text);
  fprintf ('SCHED_FIFO: %s; mlockall: %s\n', r.sched_fifo, r.mlockall);
  fprintf (['rt_run 10 kHz plate (%d states force path, %d plant, %d s): latency median %.3f us, ', ...
            'p99 %.3f, p99.9 %.3f, max %.1f; jitter median %.2f us, p99 %.2f, p99.9 %.2f, max %.1f; ', ...
            'misses %d of %d\n'], size (r.F.A, 1), size (r.P.A, 1), T, ...
           r.latency.median, r.latency.p99, r.latency.p999, r.latency.max, r.jitter.median, ...
           r.jitter.p99, r.jitter.p999, r.jitter.max, r.misses, r.steps);
  % as fast as possible against plain Octave stepping the same systems
  n = 20000;
  F = r.F; P = r.P;
  tic;
  rf = gfst_rt_run (loop, V, 1e4, n / 1e4, 'realtime', false, 'decimate', 1000, 'plot', false);
  t_run = toc;
  x = zeros (size (F.A, 1), 1); xp = P.x0; u = zeros (size (F.C, 1), 1);
  tic;
  for k = 1:n
    y = P.C * xp + P.D * u;
    un = F.C * (F.A * x + F.B * y);
    x = F.A * x + F.B * y;
    xp = P.A * xp + P.B * u;
    u = un;
  end
  t_oct = toc / n;
  fprintf ('as fast as possible: runner step median %.3f us (whole call %.2f s for %d steps); plain Octave %.2f us per step; ratio %.0f\n', ...
           rf.latency.median, t_run, n, 1e6 * t_oct, 1e6 * t_oct / rf.latency.median);
  bench_row (sprintf ('bench_rt_run: gfst-rt-run 10 kHz plate, step p99.9 latency, %g s (us)', T), ...
             r.latency.p999, 5, '<=');
end

