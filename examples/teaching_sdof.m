% Teaching example: one shaker on a single-DOF structure.
% Shows (1) the force the shaker actually applies drops at the structure's own resonance
% (where the structure offers no impedance: f_er/F_c = Z_s/(Z_s + Z_c)) and peaks at the
% coupled resonance, because the structure's motion feeds back through the shaker's moving
% mass, spring and damper (paper Eq. 15/19), and (2) how the shaker's mass and stiffness shift
% the coupled natural frequency, sqrt((k_s + k_c) / (m_s + m_c)) / (2 pi).
% Run from examples/: octave-cli --no-history teaching_sdof.m  (plots to ../out/)

warning ('off', 'Octave:gnuplot-graphics');  % headless octave-cli plots through gnuplot
example_path ();   % ../octave, or the installed package
outdir = fullfile (fileparts (fileparts (mfilename ('fullpath'))), 'out');

% ---- values ------------------------------------------------------------------------
m_s = 1.0;  f_s = 20;  zeta_s = 0.01;       % structure: 1 kg at 20 Hz, 1 % damping
m_c = 0.153; k_c = 6340.5; c_c = 2.056;     % TIRA S511-M (paper Table 1)
f = linspace (1, 60, 2000);
% -----------------------------------------------------------------------------------

k_s = m_s * (2*pi*f_s)^2;
mdl = gfst_modal_from_modes (f_s, zeta_s, 1 / sqrt (m_s));   % one mass-normalised mode
sys = gfst_sscs (mdl, gfst_shaker (m_c, k_c, c_c), 1);
ideal = gfst_sscs (mdl, gfst_shaker (0, 0, 0), 1);
G = squeeze (gfst_force_frf (sys, f));
fc = gfst_coupled_modes (sys);
fprintf ('structure alone: %.2f Hz;  with the shaker: %.2f Hz (formula %.2f Hz)\n', f_s, fc, ...
         sqrt ((k_s + k_c) / (m_s + m_c)) / (2*pi));
[gmin, imin] = min (abs (G));
fprintf ('the applied force per volt falls to %.3f N/V at %.2f Hz (1 N/V for an ideal shaker)\n', ...
         gmin, f(imin));

h = figure ('visible', 'off');
subplot (2, 1, 1);
semilogy (f, abs (G), f, abs (squeeze (gfst_force_frf (ideal, f))), '--');
grid on; ylabel ('|f_{er}/u_c| [N/V]');
legend ('TIRA S511-M on the structure', 'massless ideal shaker', 'location', 'southeast');
title (sprintf ('Force drops at the structure''s resonance (%.1f Hz), peaks at the coupled one (%.1f Hz)', f_s, fc), 'fontsize', 9);

% coupled frequency against shaker mass and stiffness
mc = linspace (0, 0.5, 60);
kc = [0 2000 6340.5 15000];
fcoup = zeros (numel (kc), numel (mc));
for i = 1:numel (kc)
  for j = 1:numel (mc)
    fcoup(i, j) = gfst_coupled_modes (gfst_sscs (mdl, gfst_shaker (mc(j), kc(i), c_c), 1));
  end
end
subplot (2, 1, 2);
plot (mc, fcoup);
grid on; xlabel ('shaker moving mass m_c [kg]'); ylabel ('coupled frequency [Hz]');
legend (arrayfun (@(k) sprintf ('k_c = %g N/m', k), kc, 'UniformOutput', false), ...
        'location', 'northeast');
gfst_save_plot (h, fullfile (outdir, 'teaching_sdof.png'));
close all;
fprintf ('Plot written to %s\n', fullfile (outdir, 'teaching_sdof.png'));
