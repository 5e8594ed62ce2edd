function bench_sscs ()
% Force FRF of a 100-mode structure with 3 shakers at 10,000 frequencies:
% gfst_force_frf against control's freqresp of the same state space and a
% plain Octave loop over Eq. (19), in the same run.  The two references run on every
% 20th frequency (their time per frequency is constant) and are scaled to all nf.
  nm = 100; nsh = 3; nf = 10000;
  rand ('seed', 1); randn ('seed', 1);
  f_n = sort (2 + 300 * rand (nm, 1));
  mdl = gfst_modal_from_modes (f_n, 0.01 + 0.01 * rand (nm, 1), randn (40, nm));
  sh = gfst_shaker ([0.153 0.238 0.2], [6340.5 8439.8 7000], [2.056 3.048 2.5], ...
                    gfst_db2gain ([16.3 28.2 25.6]));
  sys = gfst_sscs (mdl, sh, [5 17 33]);
  f = linspace (0.5, 400, nf);

  t_gfst = timeit (@() gfst_force_frf (sys, f));
  G = gfst_force_frf (sys, f);

  % plain Octave: Eq. (19) per frequency
  sub = 1:20:nf;
  Gs = G(:, :, sub);
  tic;
  Gl = zeros (nsh, nsh, numel (sub));
  Zm = diag (sys.m); Zc = diag (sys.c); Zk = diag (sys.k); g = diag (sys.gain);
  for j = 1:numel (sub)
    s = 2i*pi*f(sub(j));
    H = (sys.Mc*s^2 + sys.Cc*s + sys.Kc) \ sys.Phi_e';
    Gl(:,:,j) = (eye (nsh) - (Zm*s^2 + Zc*s + Zk) * sys.Phi_e * H) * g;
  end
  t_loop = toc * nf / numel (sub);
  err_loop = max (abs (Gs(:) - Gl(:))) / max (abs (Gl(:)));

  t_fr = NaN; err_fr = NaN;
  have_control = ~isempty (ver ('control'));
  if have_control
    pkg load control
    sm = gfst_sscs_ss (sys);
    sysc = ss (sm.A, sm.B, sm.C, sm.D);
    w = 2*pi*f(sub);
    tic;
    Hfr = freqresp (sysc, w);
    t_fr = toc * nf / numel (sub);
    err_fr = max (abs (Gs(:) - Hfr(:))) / max (abs (Hfr(:)));
  end
  fprintf ('force FRF, %d modes, %d shakers, %d frequencies\n', nm, nsh, nf);
  fprintf ('  gfst_force_frf      %8.4f s\n', t_gfst);
  fprintf ('  Octave loop Eq.19   %8.4f s   ratio %6.1f x   (max rel diff %.1e; %d frequencies, scaled)\n', ...
           t_loop, t_loop / t_gfst, err_loop, numel (sub));
  bench_row ('bench_sscs: Octave loop Eq. 19 / gfst_force_frf (x)', t_loop / t_gfst, 100, '>=');   % 1500 here
  if have_control
    fprintf ('  control freqresp    %8.4f s   ratio %6.1f x   (max rel diff %.1e)  target >= 50 x\n', ...
             t_fr, t_fr / t_gfst, err_fr);
    bench_row ('bench_sscs: control freqresp / gfst_force_frf (x)', t_fr / t_gfst, 50, '>=');
  else
    fprintf ('  control package not installed: freqresp ratio not measured\n');
  end
end

function t = timeit (fh)
  % best of several runs of a fast call
  t = Inf;
  for i = 1:5
    t0 = tic; fh (); t = min (t, toc (t0));
  end
end
