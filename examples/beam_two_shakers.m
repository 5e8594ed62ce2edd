% The paper's cantilever beam with two TIRA shakers (section 3.1; Tables 1-2, Figs 8-9).
% Prints the first two mode frequencies of the beam alone, with shaker 1, with shaker 2
% and with both (the paper's Table 2) and plots the single- and double-shaker force FRFs
% f_er / u_c (Figures 8 and 9) to ../out/.  Run from examples/: octave-cli --no-history beam_two_shakers.m

warning ('off', 'Octave:gnuplot-graphics');  % headless octave-cli plots through gnuplot
example_path ();   % ../octave, or the installed package
outdir = fullfile (fileparts (fileparts (mfilename ('fullpath'))), 'out');

% ---- assumed values (the paper gives no positions; these are ours) ---------------
L = 0.550; b = 0.030; h = 0.0048;          % beam [m] (paper)
E = 70e9; rho = 2700;                      % aluminium [Pa, kg/m^3] (assumed)
ne = 40;                                   % beam elements
x_acc = [0.150 0.300 0.450 0.540];         % four 5.0 g accelerometers [m] (assumed)
m_acc = 0.005;
x_exc = [0.500 0.200];                     % shaker 1 (outer), shaker 2 (inner) [m] (assumed)
m_fs = 0.023;                              % Kistler force sensor on each shaker [kg]
zeta = 0.01;                               % modal damping of the beam (assumed)
nmodes = 10;                               % modes kept
shaker_m = [0.153 0.238];                  % TIRA S511-M, TIRA TV 51110-M (Table 1)
shaker_k = [6340.5 8439.8];
shaker_c = [2.056 3.048];
gain_dB = [28.4 26.7];                     % amplifier gains (paper)
fa = [5 5];                                % amplifier corner [Hz]: TIRA flat above ~5 Hz
f = linspace (1, 100, 1981);               % FRF band [Hz]
% -----------------------------------------------------------------------------------

% 40-element Euler-Bernoulli cantilever from the FE module (gfst_fe_beam, planar).
sec = struct ('A', b * h, 'Iy', b * h^3 / 12);
mat = struct ('E', E, 'rho', rho);
fe = gfst_fe_beam ([0 0 0], [L 0 0], sec, mat, ne, 'planar');
fe = gfst_fe_clamp (fe, 1);                % clamped at x = 0
% sensors at the nodes nearest to their positions (gfst_fe_mass also takes
% points between nodes); force sensors stay on the beam in every configuration
[~, node_acc] = gfst_fe_dof (fe, x_acc');
[exc, node_exc] = gfst_fe_dof (fe, x_exc');   % w DOF rows of the shaker points
fe = gfst_fe_mass (fe, fe.nodes(node_acc, :), m_acc);
fe = gfst_fe_mass (fe, fe.nodes(node_exc, :), m_fs);
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, nmodes, zeta);
sh = gfst_shaker (shaker_m, shaker_k, shaker_c, gfst_db2gain (gain_dB), 'fa', fa);

cases = {'beam alone', 'with shaker 1', 'with shaker 2', 'with shakers 1 and 2'};
sel = {[], 1, 2, [1 2]};
F = zeros (numel (cases), 2);
for i = 1:numel (cases)
  if isempty (sel{i})
    F(i, :) = mdl.freq_hz(1:2)';
  else
    sys = gfst_sscs (mdl, sh(sel{i}), exc(sel{i}));
    fc = gfst_coupled_modes (sys);
    F(i, :) = fc(1:2)';
  end
end
fprintf ('\nMode frequencies of the shaker-structure coupling system (cf. paper Table 2)\n');
fprintf ('%-24s %10s %10s\n', 'configuration', 'mode 1/Hz', 'mode 2/Hz');
for i = 1:numel (cases)
  fprintf ('%-24s %10.2f %10.2f\n', cases{i}, F(i, 1), F(i, 2));
end

% ---- Figure 8: single-shaker FRFs; Figure 9: both shakers --------------------------
G1 = gfst_force_frf (gfst_sscs (mdl, sh(1), exc(1)), f);
G2 = gfst_force_frf (gfst_sscs (mdl, sh(2), exc(2)), f);
G12 = gfst_force_frf (gfst_sscs (mdl, sh, exc), f);

h8 = figure ('visible', 'off');
subplot (2, 1, 1);
semilogy (f, abs (squeeze (G1)), f, abs (squeeze (G2)));
grid on; ylabel ('|f_{er}/u_c| (N/V)'); xlabel ('frequency (Hz)');
legend ('shaker 1 alone', 'shaker 2 alone', 'location', 'southeast');
title ('Single-shaker force FRFs (cf. paper Fig. 8)');
subplot (2, 1, 2);
plot (f, phase_deg (G1), f, phase_deg (G2));
grid on; xlabel ('frequency (Hz)'); ylabel ('phase (deg)');
title ('phase, unwrapped');
gfst_save_plot (h8, fullfile (outdir, 'beam_fig8_single_shaker_frf.png'));

h9 = figure ('visible', 'off');
% magnitude (rows 1 and 3) and phase (rows 2 and 4) of each entry; all magnitude panels
% on one y range, all phase panels on another, so that the entries compare at a glance
mag = abs (G12(:));
ph = zeros (2, 2, numel (f));
for k = 1:4
  [i, j] = ind2sub ([2 2], k);
  ph(i, j, :) = phase_deg (G12(i, j, :));
end
ylm = 10 .^ [floor(log10 (min (mag))), ceil(log10 (max (mag)))];
ylp = [floor((min (ph(:)) - 10) / 90) * 90, ceil((max (ph(:)) + 10) / 90) * 90];
for k = 1:4
  [i, j] = ind2sub ([2 2], k);
  subplot (4, 2, (2*i - 2) * 2 + j);
  semilogy (f, abs (squeeze (G12(i, j, :))));
  grid on; ylim (ylm);
  title (sprintf ('|G_{%d%d}| = |f_{er%d}/u_{c%d}|', i, j, i, j));
  if j == 1, ylabel ('(N/V)'); end
  subplot (4, 2, (2*i - 1) * 2 + j);
  plot (f, squeeze (ph(i, j, :)));
  grid on; ylim (ylp);
  title (sprintf ('phase of G_{%d%d}', i, j));
  if j == 1, ylabel ('(deg)'); end
  if i == 2, xlabel ('frequency (Hz)'); end
end
gfst_save_plot (h9, fullfile (outdir, 'beam_fig9_double_shaker_frf.png'), [900 900]);
close all;
fprintf ('\nPlots written to %s\n', outdir);
