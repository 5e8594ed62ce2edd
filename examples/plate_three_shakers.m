% Trapezoidal aluminium plate with three shakers (paper section 3.2, Table 3,
% Figure 12): FE model with this module, modes alone and coupled to the shakers,
% and the force FRFs G11, G22, G33, G32 from amplifier voltage to measured force.
% Run from examples/:  octave-cli --no-history plate_three_shakers.m
warning ('off', 'Octave:gnuplot-graphics');  % headless octave-cli plots through gnuplot
example_path ();   % ../octave, or the installed package

% ---- Assumed values: all in paper_plate.m (the paper's Figure 10/11 and Table 3 are
% not available) ---------------------------------------------------------------------
P = paper_plate ();
corners = P.corners; thick = P.thick; E = P.E; nu = P.nu; rho = P.rho;
nx = P.nx; ny = P.ny; nmodes = P.nmodes; zeta = P.zeta;
shaker_name = P.shaker_name; m_c = P.m_c; k_c = P.k_c; c_c = P.c_c; gain_db = P.gain_db;
shaker_xy = P.xy_exc;                         % snapped to the nearest FE node
m_sensor = P.m_sensor;
f_hz = (1:0.1:60)';                           % the paper's stepped-sine band
% ---------------------------------------------------------------------------------

fe = gfst_fe_plate (corners, thick, E, nu, rho, nx, ny);
fe = gfst_fe_clamp (fe, 'edge', 1);
[exc, node] = gfst_fe_dof (fe, shaker_xy);
at = fe.nodes(node, :);
fe = gfst_fe_mass (fe, at, m_sensor);
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, nmodes, zeta);

sh = gfst_shaker (m_c, k_c, c_c, gfst_db2gain (gain_db));
sys = gfst_sscs (mdl, sh, exc);
[fc, zc, Phic] = gfst_coupled_modes (sys);

fprintf ('Plate %g x %g mm trapezoid, t = %g mm, %d x %d MITC4 elements, %d DOFs\n', ...
         1000 * corners(2, 1), 1000 * corners(3, 2), 1000 * thick, nx, ny, size (M, 1));
fprintf ('Shakers (force sensor %.0f g each as FE point masses):\n', 1000 * m_sensor);
for i = 1:3
  fprintf ('  %d  %-26s m_c %.3f kg  k_c %7.1f N/m  c_c %.3f N s/m  gain %.1f dB  at (%.3f, %.3f) m\n', ...
           i, shaker_name{i}, m_c(i), k_c(i), c_c(i), gain_db(i), at(i, 1), at(i, 2));
end
fprintf ('\nModes of the plate alone and coupled with the three shakers (cf. paper Table 3)\n');
fprintf ('  mode   plate alone (Hz)   coupled (Hz)   shift (%%)   coupled zeta (%%)\n');
for k = 1:min (nmodes, numel (fc))
  fprintf ('  %3d   %12.2f   %14.2f   %9.2f   %12.2f\n', k, mdl.freq_hz(k), fc(k), ...
           100 * (fc(k) / mdl.freq_hz(k) - 1), 100 * zc(k));
end

% Mode shapes
h = figure ('visible', 'off');
for k = 1:4
  ax = subplot (2, 2, k);
  set (ax, 'fontsize', 9);
  gfst_fe_plot (fe, mdl.Phi(:, k), ax);
  hold (ax, 'on');
  plot (ax, at(:, 1), at(:, 2), 'rv', 'markersize', 8, 'linewidth', 2);   % the shakers
  set (ax, 'fontsize', 9);
  title (ax, sprintf ('mode %d: %.1f Hz (alone)', k, mdl.freq_hz(k)));
end
gfst_save_plot (h, '../out/plate_modes.png', [1000 800]);
close (h);

% Force FRFs (paper Figure 12)
G = gfst_force_frf (sys, f_hz);
pairs = [1 1; 2 2; 3 3; 3 2];
h = figure ('visible', 'off');
for k = 1:4
  g = squeeze (G(pairs(k, 1), pairs(k, 2), :));
  name = sprintf ('G%d%d', pairs(k, 1), pairs(k, 2));
  ax = subplot (4, 2, 2 * k - 1);
  plot (f_hz, 20 * log10 (abs (g)));
  grid on;
  set (ax, 'fontsize', 9);
  title (sprintf ('|%s|', name));
  ylabel ('dB re 1 N/V');
  ax = subplot (4, 2, 2 * k);
  plot (f_hz, phase_deg (g));
  grid on;
  set (ax, 'fontsize', 9);
  title (sprintf ('phase of %s', name));
  ylabel ('deg');
end
subplot (4, 2, 7); xlabel ('frequency (Hz)');
subplot (4, 2, 8); xlabel ('frequency (Hz)');
gfst_save_plot (h, '../out/plate_force_frf.png', [1000 900]);
close (h);
fprintf ('\nPlots: ../out/plate_modes.png, ../out/plate_force_frf.png\n');
