% The shaker-structure coupling system as a block in a diagram: voltages from
% signal blocks drive the SSCS state space (gfst_sscs_ss), the forces on the
% structure are logged.  Checks the time-domain engine against the force FRF
% (steady sine amplitude and phase vs gfst_force_frf), reads the coupled poles
% from gfst_linearize, and plots a chirp response to ../out/blocks_shaker_chirp.png.
example_path ();   % ../octave, or the installed package

% ---- assumed values (one place)
freq_hz = [6.1 14.3 25.7];            % structural modes
zeta = 0.02;
Phi = [0.8 -0.5 0.3; 0.4 0.7 -0.6];   % mode shapes at the two shaker points
sh = gfst_shaker ([0.153 0.238], [6340.5 8439.8], [2.056 3.048], ...
                  gfst_db2gain ([28.4 26.7]), 'fa', 5);   % the paper's Table 1 shakers
dt = 1e-4;                            % the paper's step
f_test = [4 10 20];                   % sine test frequencies [Hz]
t_sine = 12;                          % long enough for the transients to die out

mdl = gfst_modal_from_modes (freq_hz, zeta, Phi);
sys = gfst_sscs (mdl, sh, [1 2]);
S = gfst_sscs_ss (sys);

% ---- steady sine into amplifier 1, forces at both shakers, vs the FRF
fprintf ('sine into amplifier 1: force amplitude per volt, simulation vs gfst_force_frf\n');
fprintf ('%8s %6s %14s %14s %12s %12s\n', 'f (Hz)', 'shaker', '|G| sim', '|G| FRF', 'rel. error', 'phase err');
for f = f_test
  d = gfst_diagram ();
  d = gfst_block (d, 'u', 'sine', 'amplitude', [1; 0], 'frequency', f);
  d = gfst_block (d, 'sscs', 'state_space', 'A', S.A, 'B', S.B, 'C', S.C, 'D', S.D);
  d = gfst_block (d, 'force', 'logger');
  d = gfst_connect (d, 'u', 'sscs');
  d = gfst_connect (d, 'sscs', 'force');
  r = gfst_simulate (d, t_sine, dt);
  keep = r.t > t_sine - 1;            % the last second, whole periods
  t = r.t(keep);
  X = [sin(2*pi*f*t), cos(2*pi*f*t)];
  G = gfst_force_frf (sys, f);
  for i = 1:2
    ab = X \ r.force(keep, i);        % y = a sin + b cos = |G| sin (w t + phase)
    g_sim = ab(1) + 1i * ab(2);
    g_frf = G(i, 1);
    fprintf ('%8.1f %6d %14.6g %14.6g %12.2e %12.2e\n', f, i, abs (g_sim), abs (g_frf), ...
             abs (g_sim - g_frf) / abs (g_frf), abs (angle (g_sim / g_frf)));
  end
end

% ---- coupled poles from the linearised diagram
lin = gfst_linearize (d);
p = eig (lin.A);
p = p(imag (p) > 0);
[~, k] = sort (abs (p));
fprintf ('\ncoupled modes from gfst_linearize: f (Hz) and damping\n');
fprintf ('%10.3f Hz  zeta %.4f\n', [abs(p(k)) / (2*pi), -real(p(k)) ./ abs(p(k))].');

% ---- chirp 1-40 Hz into both amplifiers
d = gfst_diagram ();
d = gfst_block (d, 'u', 'chirp', 'amplitude', [1; 1], 'f0', 1, 'f1', 40, 't1', 4);
d = gfst_block (d, 'sscs', 'state_space', 'A', S.A, 'B', S.B, 'C', S.C, 'D', S.D);
d = gfst_block (d, 'force', 'logger', 'decimation', 10);
d = gfst_connect (d, 'u', 'sscs');
d = gfst_connect (d, 'sscs', 'force');
tic;
r = gfst_simulate (d, 4, dt);
fprintf ('\nchirp, 4 s at dt = %g: %.3f s\n', dt, toc);
h = figure ('visible', 'off');
plot (r.t(1:10:end), r.force);
xlabel ('t (s)');  ylabel ('force on the structure (N)');
legend ('shaker 1', 'shaker 2');
title ('SSCS block, 1-40 Hz chirp, 1 V per amplifier');
gfst_save_plot (h, '../out/blocks_shaker_chirp.png');
