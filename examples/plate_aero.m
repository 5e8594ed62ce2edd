% Unsteady aerodynamics of the paper's trapezoidal plate (section 4.1, Eq. 31, Figures 14
% and 15): doublet-lattice mesh, plate modes from the FE module, generalised aerodynamic
% forces Q(k), and the condensed force matrix Qem(k) from measured displacements to
% shaker forces.  Run from examples/:  octave-cli --no-history plate_aero.m
warning ('off', 'Octave:gnuplot-graphics');  % headless octave-cli plots through gnuplot
example_path ();   % ../octave, or the installed package

% ---- Assumed values: all in paper_plate.m (the paper's mesh, Mach number and point
% positions are not given) ---------------------------------------------------------------
P = paper_plate ();
root_chord = P.root_chord; tip_chord = P.tip_chord; span = P.span; corners = P.corners;
thick = P.thick; E = P.E; nu = P.nu; rho = P.rho;
nx = 16; ny = 8; nmodes = 4;                              % a coarser FE mesh is enough here
nspan = P.panel.nspan; nchord = P.panel.nchord;           % DLM boxes
mach = P.mach; b = P.b;
k = [0 0.05 0.1 0.2 0.4 0.7 1.0 1.5];                     % reduced frequencies k = omega b / V
xy_meas = P.xy_meas;                                      % measurement points
xy_exc = P.xy_exc;                                        % shaker (excitation) points
% -----------------------------------------------------------------------------------------

% Structure: clamped plate, modes (w at every node; clamped root nodes have w = 0)
fe = gfst_fe_plate (corners, thick, E, nu, rho, nx, ny);
fe = gfst_fe_clamp (fe, 'edge', 1);
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, nmodes, 0.01);
xy_struct = fe.nodes;
W = gfst_fe_interp (fe, mdl.Phi, xy_struct);
Phi_struct = W(1:3:end, :);                                % deflections w at the nodes

% Aerodynamic mesh: one CAERO1-like panel
aero = gfst_aero_mesh (P.panel);
fprintf ('Plate: %d x %d MITC4 elements; DLM: %d boxes (%d x %d), area %.4f m^2, b = %.3f m\n', ...
         nx, ny, aero.nbox, nspan, nchord, sum (aero.area), b);
fprintf ('Modes (Hz):'); fprintf (' %.2f', mdl.freq_hz); fprintf ('\n\n');

% Generalised aerodynamic forces (q_inf * Q * eta is the modal force)
Q = gfst_gaf (aero, mach, k, b, xy_struct, Phi_struct, 'sym', P.sym);   % wall image at y = 0
% Check the spline route against the FE shape functions at the boxes (exact mode shapes)
Wc = gfst_fe_interp (fe, mdl.Phi, aero.control_points(:, 1:2));
Wl = gfst_fe_interp (fe, mdl.Phi, aero.load_points(:, 1:2));
A = gfst_dlm (aero, mach, k, b, 'sym', P.sym);
Qfe = zeros (size (Q));
for j = 1:numel (k)
  Qfe(:, :, j) = (Wl(1:3:end, :))' * (aero.area .* (A(:, :, j) * (Wc(2:3:end, :) + 1i * k(j) / b * Wc(1:3:end, :))));
end
fprintf ('Generalised aerodynamic forces Q(k) (mass-normalised modes; force = q_inf Q eta)\n');
fprintf ('    k      Q11               Q12               Q21               Q22\n');
for j = 1:numel (k)
  q = Q(:, :, j);
  fprintf ('  %4.2f  %7.3f%+8.3fi  %7.3f%+8.3fi  %7.3f%+8.3fi  %7.3f%+8.3fi\n', k(j), ...
           real (q(1,1)), imag (q(1,1)), real (q(1,2)), imag (q(1,2)), ...
           real (q(2,1)), imag (q(2,1)), real (q(2,2)), imag (q(2,2)));
end
fprintf ('Spline (IPS from %d nodes) vs FE shape functions at the boxes: max |dQ| / max |Q| = %.2e\n\n', ...
         size (xy_struct, 1), max (abs (Q(:) - Qfe(:))) / max (abs (Q(:))));

% Condensed force matrix of Eq. (31): f_e = q_inf * Qem(k) * z_m
Qem = gfst_condensed_aero (aero, mach, k, b, xy_meas, xy_exc, 'sym', P.sym);
jk = find (k == 0.2);
fprintf ('Condensed matrix Qem at k = %.2f (shaker force / (q_inf * measured displacement), m)\n', k(jk));
for i = 1:size (xy_exc, 1)
  fprintf ('  exc %d:', i);
  fprintf ('  %8.4f%+8.4fi', [real(Qem(i, :, jk)); imag(Qem(i, :, jk))]);
  fprintf ('\n');
end
% Condensation keeps the modal forces for motions the measurement points see exactly:
% with modes interpolated from the measurement points, Phi_e' Qem Phi_m approximates Q.
Wm = gfst_fe_interp (fe, mdl.Phi, xy_meas); We = gfst_fe_interp (fe, mdl.Phi, xy_exc);
Pm = Wm(1:3:end, 1:2); Pe = We(1:3:end, 1:2);
Qc = Pe' * Qem(:, :, jk) * Pm;
fprintf ('Modes 1-2 through the %d measurement and %d excitation points: |Pe''*Qem*Pm - Q| / |Q| = %.2f\n', ...
         size (xy_meas, 1), size (xy_exc, 1), norm (Qc - Q(1:2, 1:2, jk)) / norm (Q(1:2, 1:2, jk)));
fprintf ('(few points: the splines only approximate the modes, the paper optimises the points)\n');

% Figure: mesh, control and load points, measurement and excitation points (Figs. 14, 15)
h = figure ('visible', 'off');
hold on;
for i = 1:aero.nbox
  % box outline from the doublet-line ends (1/4 chord) and the box chord
  a = aero.edge_a(i, 1:2); c = aero.edge_b(i, 1:2); dx = aero.chords(i);
  xq = [a(1) c(1) c(1) a(1) a(1)] + [-0.25 -0.25 0.75 0.75 -0.25] * dx;
  plot (xq, [a(2) c(2) c(2) a(2) a(2)], 'color', [0.6 0.6 0.6]);
end
plot (aero.control_points(:, 1), aero.control_points(:, 2), 'k.', 'markersize', 4);
plot (xy_meas(:, 1), xy_meas(:, 2), 'bo', 'markersize', 8, 'linewidth', 2);
plot (xy_exc(:, 1), xy_exc(:, 2), 'rs', 'markersize', 9, 'linewidth', 2);
plot ([corners(:, 1); 0], [corners(:, 2); 0], 'k-', 'linewidth', 1.5);
axis equal; xlabel ('x (m), flow \rightarrow'); ylabel ('y (m)');
title ('DLM boxes (3/4-chord control points), measurement (o) and excitation (s) points');
gfst_save_plot (h, '../out/plate_aero_mesh.png', [900 600]);
close (h);

h = figure ('visible', 'off');
subplot (1, 2, 1);
plot (k, squeeze (real (Q(1, 1, :))), 'o-', k, squeeze (imag (Q(1, 1, :))), 's-', ...
      k, squeeze (real (Q(2, 2, :))), 'o--', k, squeeze (imag (Q(2, 2, :))), 's--');
xlabel ('reduced frequency k = \omega b / V (-)'); ylabel ('Q (m^2/kg: mass-normalised modes)'); legend ('Re Q11', 'Im Q11', 'Re Q22', 'Im Q22', 'location', 'southwest');
title ('generalised forces');
subplot (1, 2, 2);
plot (k, squeeze (abs (Qem(1, :, :)))', 'o-');
xlabel ('reduced frequency k = \omega b / V (-)'); ylabel ('|Qem(1, m)| (m)'); legend (arrayfun (@(i) sprintf ('m%d', i), 1:size (xy_meas, 1), 'UniformOutput', false), 'location', 'northwest');
title ('condensed force on shaker 1');
gfst_save_plot (h, '../out/plate_aero_gaf.png', [1000 450]);
close (h);
fprintf ('Plots: ../out/plate_aero_mesh.png, ../out/plate_aero_gaf.png\n');
