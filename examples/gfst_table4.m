% The ground flutter simulation test of the paper's plate, end to end (sections 4.2-4.5,
% Table 4, Figures 16-18): sensors -> condensed aerodynamic force (minimum-state RFA at
% V, Eq. 31-33) + white noise -> force controller -> shakers -> plate, closed in the
% block engine.  Each row is found twice: 'time', RK4 at 1e-4 s over 2 s at trial speeds,
% the growth rate of z at measurement point 1 (as on the rig), and 'eig', the closed
% loop's eigenvalues; and each row is compared with the ideal loop of the same model
% (f_er = f_e exactly).  Then: heavier shakers, controller orders, a loop delay, and the
% force path sampled at 1-10 kHz with a one-sample compute delay, as on a rig.
% Run from examples/:  octave-cli --no-history gfst_table4.m     (make demo)
%
% The model (assumed values in paper_plate.m):
% - Points from the genetic algorithm of section 4.2 (plate_placement.m): with the
%   paper's 3 shakers no count of sensors makes the ideal condensed loop flutter like the
%   plate (it flutters in mode 3, shown below); 4 shakers and 5 sensors are the smallest
%   counts within 2 %, so the table uses paper_plate ('four') (shaker 4 as shaker 3).
% - Modes 1-4 (P.modes_kept): the test is about the bending-torsion flutter of modes 1-2;
%   modes 3-4 load them (the 4-mode modal flutter is within 0.1 % of the 8-mode one).
%   Modes the points cannot see are left out, as a rig band-limits them: with 8 modes
%   the condensed force drives them and the ideal loop goes unstable far below flutter
%   at a high frequency, an artefact of the points (printed below).
% - DLM mesh converged to ~1 %, root as a wall (image at y = 0); Mach 0, sea-level air.
% - Amplifier gains 1 (the paper's simulation), corners 0.5 Hz; the controllers are fitted
%   to FRFs of a virtual stepped-sine test of the same plant with 1 % sensor noise.
%
% The paper's numbers (516.7 m/s, 40.1 Hz; controllers 512.7 and 515.8 m/s) come from a
% plate updated to tests the paper does not print: its plate data give a second mode of
% 66-67 Hz and a flutter near 50 Hz, not 40.1 Hz.  gfst does not tune to them.  So the
% paper's controller 2 band (35-45 Hz, "around the flutter frequency") is here centred on
% this plate's flutter frequency, and the literal 35-45 Hz band is a row of its own.
warning ('off', 'Octave:gnuplot-graphics');   % headless octave-cli plots through gnuplot
addpath ('../octave');
set (0, 'defaultaxesfontsize', 8, 'defaulttextfontsize', 8);
outdir = '../out';
t_all = tic;
c_all = cputime ();

% ---- This example's own choices ----------------------------------------------------------
% the plant, its aerodynamics, the ideal loop and the virtual test: paper_plate_loop.m
% (points paper_plate ('four'), modes 1-4, DLM with the wall image, condensed RFA 6 lags,
% speed bracket 300-800 m/s, 1 N of noise on each force, stepped sine 1-60 Hz)
heavy = [5 10];                          % heavier shakers: moving masses times these
band1 = [10 60];                         % controller 1 (paper)
orders1 = 5:10;                          % controller 1: the lowest of these orders (from two
rms1 = 0.01;                             % poles per coupled mode and one for the corners) that
                                         % fits the FRF to 1 % RMS in band, stable (test data only)
order2 = 2;                              % controller 2: one mode's worth in its 10 Hz band
orders = 1:10;                           % controller 1 fitted with these orders
delays = [0 0.1 0.2 0.5 1 2] * 1e-3;     % loop delays [s]
rates = [1 2 5 10] * 1e3;                % sample rates of the force path [Hz]
paper = [516.7 40.1; 512.7 40.0; 515.8 40.0];   % Table 4: theoretical, controller 1, 2
% -------------------------------------------------------------------------------------------

L = paper_plate_loop ();
P = L.P; fe = L.fe; M = L.M; K = L.K; mdl = L.mdl; aero = L.aero; k = L.k; nlag = L.nlag;
exc = L.exc; meas = L.meas; pk = L.pk; pkc = L.pkc; kF = L.kF; rfa = L.rfa; opts = L.opts;
shakers = L.shakers; sys = L.sys; ideal = L.ideal; Vb = L.Vb; test = L.test; noise = L.noise;
t_model = toc (t_all);

fprintf ('Plate: %d x %d MITC4, modes %s (%s Hz); DLM %d boxes with the wall image\n', P.nx, P.ny, ...
         mat2str (P.modes_kept), strtrim (sprintf ('%.1f ', mdl.freq_hz)), aero.nbox);
fprintf ('Points (GA, paper_plate(''four'')): %d measurement, %d excitation; condensed RFA: %d lags, error %.2g,\n', ...
         numel (meas), numel (exc), nlag, rfa.err.total);
fprintf ('exact at k = 0 and at the condensed forces'' p-k flutter, k_F = %.3f\n', kF);
fprintf ('Air %.3f kg/m^3, Mach %g; gains 1, amplifier corners %s Hz; noise %g N on each force\n\n', ...
         P.rho_air, P.mach, mat2str (P.fa), noise);

% ---- Controllers from a virtual stepped-sine test of each plant --------------------------
r_ideal = table4_flutter (ideal, Vb);
ff = r_ideal.e.ff;
band2 = round (ff) + [-5 5];             % controller 2: 10 Hz around this plate's flutter
band2p = [35 45];                        % the paper's band (around its 40.1 Hz)
mults = [1 heavy];
plant = cell (size (mults));
ctrl = cell (size (mults));
for i = 1:numel (mults)
  s = gfst_sscs (mdl, shakers (mults(i)), exc);
  [H, f, idn] = plate_identify_frf (s, test);
  Hi = zeros (size (H));
  for j = 1:numel (f)
    Hi(:, :, j) = inv (H(:, :, j));
  end
  c = struct ();
  [fit1, order1(i)] = table4_fit_order (f, H, band1, orders1, rms1);
  c.c1 = gfst_ctrl_decoupling (fit1);
  c.c2 = gfst_ctrl_decoupling (gfst_tf_fit (f, H, band2, order2));
  c.c2p = gfst_ctrl_decoupling (gfst_tf_fit (f, H, band2p, order2));
  c.inv = gfst_ctrl_inverse_fit (f, Hi, band1, order1(i));
  c.model = gfst_ctrl_model_inverse (s);
  plant{i} = s;
  ctrl{i} = c;
  [em1, ep1] = table4_effect (f, H, c.c1, band1);
  [em2, ep2] = table4_effect (f, H, c.c2, band2);
  [em3, ep3] = table4_effect (f, H, c.c2p, band2p);
  dsg(i, :) = [em1 ep1 c.c1.stable, em2 ep2 c.c2.stable, em3 ep3 c.c2p.stable];
  if i == 1
    fH = f; H1 = H; idn1 = idn;
  end
  fHs{i} = f; Hs{i} = H;
end
fprintf ('Stepped sine per plant: %d steps of 1-60 Hz, %.0f s per shaker run, %g %% noise (FRF error %.2g %%)\n', ...
         numel (fH), idn1.seconds, 100 * test.noise, 100 * idn1.rel_err);
fprintf ('Controllers (decoupling, corrected Eq. 34): 1 over %d-%d Hz, order %s (shakers x%s: the lowest\n', ...
         band1, mat2str (order1), mat2str (mults));
fprintf ('order that fits the measured FRF to %g %% RMS in band with a stable controller); 2 over %d-%d Hz (around this\n', ...
         100 * rms1, band2);
fprintf ('plate''s %.1f Hz flutter), order %d, and the same over the paper''s 35-45 Hz; inverse fit: %d-%d Hz,\n', ...
         ff, order2, band1);
fprintf ('order as controller 1; model-based: Eq. 25 with a high-pass at %.2g Hz for the amplifier corner.\n', ...
         ctrl{1}.model.corner);
fprintf ('Their control effect on the measured FRF in band (worst | |E_ii| - 1 |, |E_ij|; worst arg E_ii):\n');
fprintf ('%-10s %-26s %-26s %-26s\n', 'shakers', sprintf ('controller 1 (%d-%d Hz)', band1), ...
         sprintf ('controller 2 (%d-%d Hz)', band2), 'controller 2 (35-45 Hz)');
for i = 1:numel (mults)
  row = sprintf ('%-10s', sprintf ('x%g', mults(i)));
  for j = 1:3
    row = [row, sprintf(' %6.2f %% %5.2f deg %-8s', 100 * dsg(i, 3 * j - 2), dsg(i, 3 * j - 1), ...
                        ifelse_str (dsg(i, 3 * j), '', 'UNSTABLE'))];
  end
  fprintf ('%s\n', row);
end
fprintf ('\n');
t_ctrl = toc (t_all) - t_model;

% ---- Table 4 ------------------------------------------------------------------------------
names = {'controller 1', 'controller 2', 'controller 2, paper band', 'inverse fit', 'model-based', 'no control'};
fields = {'c1', 'c2', 'c2p', 'inv', 'model', ''};
fprintf ('Table 4 (V m/s, f Hz; %% = difference from the ideal loop of the same plant)\n');
fprintf ('%-36s %17s %18s %17s %18s\n', '', 'time: V, f', 'vs ideal', 'eig: V, f', 'vs ideal');
fprintf ('%-36s %17s %18s %8.1f %8.1f\n', 'paper: theoretical', '', '', paper(1, :));
fprintf ('%-36s %17s %18s %8.1f %8.1f\n', 'paper: controller 1 (10-60 Hz)', '', '', paper(2, :));
fprintf ('%-36s %17s %18s %8.1f %8.1f\n', 'paper: controller 2 (35-45 Hz)', '', '', paper(3, :));
pkres = struct ('Vf', pk.Vf, 'ff', pk.ff, 'growth', []);
fprintf ('%-36s %17s %18s %s\n', sprintf ('theoretical: modal forces, p-k'), '-', '', table4_vf (pkres, r_ideal.e));
fprintf ('%-36s %17s %18s %s\n', sprintf ('condensed forces, p-k'), '-', '', ...
         table4_vf (struct ('Vf', pkc.Vf, 'ff', pkc.ff, 'growth', []), r_ideal.e));
fprintf ('%-36s %s %s\n', 'ideal loop (condensed forces)', table4_vf (r_ideal.t, r_ideal.t), table4_vf (r_ideal.e, r_ideal.e));
R = cell (numel (mults), numel (names));
for i = 1:numel (mults)
  if i > 1
    fprintf ('shakers %g times heavier (%s kg):\n', mults(i), mat2str (mults(i) * P.m_c, 3));
  end
  for j = 1:numel (names)
    if i > 1 && any (strcmp (fields{j}, {'c2p', 'inv'}))
      continue;
    end
    if isempty (fields{j})
      lp = gfst_loop (plant{i}, meas, rfa, 'open', opts{:});
    else
      lp = gfst_loop (plant{i}, meas, rfa, ctrl{i}.(fields{j}), opts{:});
    end
    R{i, j} = table4_flutter (lp, Vb);
    fprintf ('%-36s %s %s\n', ['  ' names{j}], table4_vf (R{i, j}.t, r_ideal.t), table4_vf (R{i, j}.e, r_ideal.e));
  end
end
t_table = toc (t_all) - t_model - t_ctrl;
% how much of the uncontrolled loop's error each controller removes (eig)
fprintf ('\nShare of the no-control loop''s speed error that the controller removes (eig):\n');
fprintf ('%-12s %12s %14s %14s %14s\n', 'shakers', 'no control', 'controller 1', 'controller 2', 'model-based');
for i = 1:numel (mults)
  e0 = R{i, 6}.e.Vf - r_ideal.e.Vf;
  fr = @(j) 100 * (1 - abs (R{i, j}.e.Vf - r_ideal.e.Vf) / abs (e0));
  fprintf ('%-12s %+11.3f%% %13.1f%% %13.1f%% %13.1f%%\n', sprintf ('x%g', mults(i)), 100 * e0 / r_ideal.e.Vf, ...
           fr (1), fr (2), fr (5));
end
dt_all = [];
for i = 1:numel (R)
  if ~isempty (R{i}) && ~isnan (R{i}.e.Vf)
    dt_all(end + 1, :) = [R{i}.t.Vf / R{i}.e.Vf - 1, R{i}.t.ff / R{i}.e.ff - 1];
  end
end
dt_all(end + 1, :) = [r_ideal.t.Vf / r_ideal.e.Vf - 1, r_ideal.t.ff / r_ideal.e.ff - 1];
fprintf ('time vs eig over the rows: at most %.2g %% in speed, %.2g %% in frequency\n', ...
         100 * max (abs (dt_all(:, 1))), 100 * max (abs (dt_all(:, 2))));

% model-based inverse without amplifier corners: exactly the ideal loop (the controller's
% poles cancel the shaker-structure zeros)
s0 = gfst_sscs (mdl, gfst_shaker (P.m_c, P.k_c, P.c_c, ones (size (P.m_c))), exc);
r0 = table4_flutter (gfst_loop (s0, meas, rfa, gfst_ctrl_model_inverse (s0), opts{:}), Vb, false);
fprintf ('model-based controller, amplifiers without corner: V %.4f m/s vs ideal %.4f (%.1e)\n', ...
         r0.e.Vf, r_ideal.e.Vf, abs (r0.e.Vf / r_ideal.e.Vf - 1));
% with the corners, the exact inverse has a pole at s = 0; its high-pass at fc costs
% a phase of fc / f at the flutter frequency, so the row converges linearly in fc
fcs = ctrl{1}.model.corner * [1 0.1 0.01];
dv = zeros (size (fcs));
for j = 1:numel (fcs)
  rj = gfst_loop_flutter (gfst_loop (plant{1}, meas, rfa, gfst_ctrl_model_inverse (plant{1}, 'corner', fcs(j)), ...
                                     opts{:}), Vb, 'method', 'eig');
  dv(j) = rj.Vf / r_ideal.e.Vf - 1;
end
fprintf ('model-based controller, amplifier corners on, high-pass at %s Hz: %s vs the ideal loop\n', ...
         mat2str (fcs, 2), mat2str (dv, 3));

% ---- Why these points and modes ----------------------------------------------------------
P3 = paper_plate ();
[exc3, n3] = gfst_fe_dof (fe, P3.xy_exc);
[meas3, m3] = gfst_fe_dof (fe, P3.xy_meas);
[~, c3] = gfst_condensed_aero (aero, P.mach, k, P.b, fe.nodes(m3, 1:2), fe.nodes(n3, 1:2), 'sym', P.sym);
rfa3 = gfst_rfa (c3, 'ms', nlag, 'exact_k0', true);
sh3 = gfst_shaker (P3.m_c, P3.k_c, P3.c_c, ones (1, 3), 'fa', P3.fa);
r3 = table4_flutter (gfst_loop (gfst_sscs (mdl, sh3, exc3), meas3, rfa3, 'ideal', opts{:}), [100 Vb(2)], false);
mdl8 = gfst_modal (M, K, 8, P.zeta);
r8 = table4_flutter (gfst_loop (gfst_sscs (mdl8, shakers (1), exc), meas, rfa, 'ideal', opts{:}), [50 Vb(2)], false);
fprintf ('\nIdeal loop, the paper''s 3 shakers with 6 sensors (GA): %s (modal p-k: %.2f m/s, %.2f Hz)\n', ...
         table4_vf (r3.e), pk.Vf, pk.ff);
fprintf ('Ideal loop on the 4 + 5 points with 8 modes: %s: the points cannot see modes 5-8\n', table4_vf (r8.e));

% ---- Controller order: below the plant's, too low, and higher ---------------------------------
plant_ss = gfst_sscs_ss (sys);
fprintf ('\nController 1 (decoupling, %d-%d Hz) of several orders (the plant has %d states); eig:\n', band1, ...
         size (plant_ss.A, 1));
fprintf ('%6s   %-44s', 'order', 'paper''s shakers: stable, in-band effect, V, f');
fprintf ('   %-44s', sprintf ('shakers x%g', mults(2)), sprintf ('shakers x%g', mults(3)));
fprintf ('\n');
w = warning ('off', 'gfst:unstableController');
for q = orders
  row = sprintf ('%6d', q);
  for i = 1:numel (mults)
    fq = fHs{i}; Hq = Hs{i};
    cq = gfst_ctrl_decoupling (gfst_tf_fit (fq, Hq, band1, q));
    em = table4_effect (fq, Hq, cq, band1);
    rq = table4_flutter (gfst_loop (plant{i}, meas, rfa, cq, opts{:}), Vb, false);
    row = [row, sprintf('   %-3s %6.1f %% %s', ifelse_str (cq.stable, 'yes', 'NO'), 100 * em, table4_vf (rq.e, r_ideal.e))];
  end
  fprintf ('%s\n', row);
end
warning (w);
fprintf ('A fit closer in band is no better loop: its gain beyond the band (modes 3-4, 100-190 Hz, which\n');
fprintf ('the 1-60 Hz test never sees) can destabilise the loop; too low an order misses the band itself.\n');

% ---- Loop delay ----------------------------------------------------------------------------
fprintf ('\nA transport delay in the force path (eig: Pade order 4), ideal loop and controller 1:\n');
fprintf ('%10s %35s %35s\n', 'delay (ms)', 'ideal: V, f, vs no delay', 'controller 1: V, f, vs no delay');
for d = delays
  li = gfst_loop (sys, meas, rfa, 'ideal', opts{:}, 'delay', d);
  l1 = gfst_loop (sys, meas, rfa, ctrl{1}.c1, opts{:}, 'delay', d);
  ri = table4_flutter (li, [50 Vb(2)], false);
  r1 = table4_flutter (l1, [50 Vb(2)], false);
  fprintf ('%10.2f %s %s\n', 1e3 * d, table4_vf (ri.e, r_ideal.e), table4_vf (r1.e, r_ideal.e));
end

% ---- Sampled force path --------------------------------------------------------------------
% each sensor kind, uncompensated and compensated, against the continuous ideal loop
t_sampled = table4_sampled (sys, meas, rfa, opts, rates, r_ideal.e, Vb);

% ---- Figures --------------------------------------------------------------------------------
% Figure 16: z at measurement point 1 just below flutter (controller 1) and its spectrum
r = R{1, 1}.t;
h = figure ('visible', 'off');
subplot (2, 1, 1);
plot (r.t, 1e6 * r.z1);
xlabel ('t (s)'); ylabel ('z_1 (\mum)'); grid on;
title (sprintf ('Figure 16: controller 1 at %.1f m/s (flutter %.1f m/s): noise burst, then free response', ...
                max (r.V(r.growth < 0)), r.Vf));
subplot (2, 1, 2);
plot (r.spectrum.f, 1e6 * r.spectrum.amp);
xlim ([0 150]); xlabel ('f (Hz)'); ylabel ('|Z_1| (\mum)'); grid on;
gfst_save_plot (h, fullfile (outdir, 'gfst_table4_fig16.png'));
close (h);
% growth rate of the least-damped oscillation against V
Vs = linspace (Vb(1), Vb(2), 51);
lps = {ideal, gfst_loop(sys, meas, rfa, ctrl{1}.c1, opts{:}), gfst_loop(sys, meas, rfa, ctrl{1}.c2p, opts{:}), ...
       gfst_loop(plant{3}, meas, rfa, 'open', opts{:})};
g = zeros (numel (Vs), numel (lps));
for i = 1:numel (lps)
  lam = gfst_loop_eig (lps{i}, Vs);   % one column per speed
  gr = real (lam);
  gr(~(abs (imag (lam)) > 1)) = -Inf;
  g(:, i) = max (gr, [], 1)';
end
h = figure ('visible', 'off');
plot (Vs, g(:, 1), 'k-', Vs, g(:, 2), 'b--', Vs, g(:, 3), 'r-.', Vs, g(:, 4), 'm:', ...
      r_ideal.t.V, r_ideal.t.growth, 'ko', R{1, 1}.t.V, R{1, 1}.t.growth, 'bs', 'linewidth', 1.5);
hold on; plot (Vb, [0 0], 'k:');
xlabel ('V (m/s)'); ylabel ('growth rate (1/s)'); grid on;
legend ('ideal loop', 'controller 1', 'controller 2, paper band 35-45 Hz', ...
        sprintf ('no control, shakers x%g', mults(3)), 'ideal, time trials', 'controller 1, time trials', ...
        'location', 'northwest');
title ('Growth rate of the least-damped root (lines: eig; markers: time-domain trials)');
gfst_save_plot (h, fullfile (outdir, 'gfst_table4_growth.png'));
close (h);
fprintf ('\nPlots: out/gfst_table4_fig16.png, out/gfst_table4_growth.png\n');
fprintf ('Time: model %.1f s, identification and controllers %.1f s, Table 4 rows (both methods) %.1f s,\n', ...
         t_model, t_ctrl, t_table);
fprintf ('sampled study %.1f s, all %.1f s, CPU %.1f s\n', t_sampled, toc (t_all), cputime () - c_all);
