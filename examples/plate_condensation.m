% plate_condensation.m: does the condensed aerodynamic force (gfst_condensed_aero) converge
% to the structure's own (the modal GAF) as points are added?  The ideal condensed system
% Phi_e' Qem Phi_m of the paper's plate (paper_plate) against the modal-GAF p-k flutter, for
% regular grids of points and each interpolation: the infinite-plate spline through the
% points alone ('ips'), with known zero points on the clamped root ('zero_points'), with
% zero slope there as well ('zero_slope'), and the modal expansion ('modal').
%
% The grids run chordwise from the leading to the trailing edge (plate_grid).  A grid that
% stops short of the edges (the second table: the outer points 0.05 + 0.9/(nu+1) of the
% chord in) leaves the leading edge, where the DLM loads peak, to the spline's
% extrapolation: the error then stalls near 0.5-3 % whatever the root condition, and the
% zero points alone look better than zero slope only because their root error (a spline
% with a free slope at the clamp) cancels part of the leading-edge error.
% Run from examples/: octave-cli --no-history plate_condensation.m
warning ('off', 'Octave:gnuplot-graphics');
addpath ('../octave');

P = paper_plate ();
k = [0, logspace(-2, log10 (5), 36)]';
V = 150:2:900;
fe = gfst_fe_clamp (gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny), 'edge', 1);
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, max (P.modes_kept), P.zeta);
m = P.modes_kept;
Mq = mdl.Mq(m, m); Cq = mdl.Cq(m, m); Kq = mdl.Kq(m, m);
aero = gfst_aero_mesh (P.panel);
dlm = {'sym', P.sym};
Qhh = gfst_gaf (aero, P.mach, k, P.b, [], mdl.Phi(:, m), 'fe', fe, dlm{:});
pk_modal = gfst_flutter_pk (Mq, Cq, Kq, k, Qhh, V, P.rho_air, P.b);
fprintf ('Modal-GAF flutter (modes %s, FE shapes at the boxes): %.1f m/s, %.2f Hz\n\n', ...
         mat2str (m), pk_modal.Vf, pk_modal.ff);

root = [linspace(0, P.root_chord, 9)', zeros(9, 1)];   % zero points on the clamped edge
cases = {'ips', {}; 'ips + zero points', {'zero_points', root}; ...
         'ips + zero slope', {'zero_points', root, 'zero_slope', true}; ...
         'modal', {'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes', m}};
% exc nu nv, meas nu nv (nu chordwise, nv spanwise)
grids = [2 2 4 4; 3 2 6 4; 5 2 9 4; 6 3 12 6; 8 4 16 8; 10 5 20 10];
function err = study (P, fe, mdl, m, aero, k, V, dlm, pk_modal, cases, grids, inset)
% inset (nu): the chord fraction between the edges and the outer points of a grid
  err = nan (rows (grids), rows (cases));
  for g = 1:rows (grids)
    xe = plate_grid (P, grids(g, 1), grids(g, 2), inset (grids(g, 1)));
    xm = plate_grid (P, grids(g, 3), grids(g, 4), inset (grids(g, 3)));
    We = gfst_fe_interp (fe, mdl.Phi(:, m), xe); pe = We(1:3:end, :);
    Wm = gfst_fe_interp (fe, mdl.Phi(:, m), xm); pm = Wm(1:3:end, :);
    for c = 1:rows (cases)
      Qem = gfst_condensed_aero (aero, P.mach, k, P.b, xm, xe, cases{c, 2}{:}, dlm{:});
      Qc = zeros (numel (m), numel (m), numel (k));
      for j = 1:numel (k)
        Qc(:, :, j) = pe' * Qem(:, :, j) * pm;
      end
      pk = gfst_flutter_pk (mdl.Mq(m, m), mdl.Cq(m, m), mdl.Kq(m, m), k, Qc, V, P.rho_air, P.b);
      err(g, c) = pk.Vf / pk_modal.Vf - 1;
    end
  end
end
function print_table (title, cases, grids, err)
  fprintf ('%s\n', title);
  fprintf ('%8s %8s', 'n_exc', 'n_meas');
  fprintf (' %18s', cases{:, 1});
  fprintf ('\n');
  for g = 1:rows (grids)
    fprintf ('%8d %8d', prod (grids(g, 1:2)), prod (grids(g, 3:4)));
    fprintf (' %17.2f%%', 100 * err(g, :));
    fprintf ('\n');
  end
  fprintf ('\n');
end
err = study (P, fe, mdl, m, aero, k, V, dlm, pk_modal, cases, grids, @(nu) 0);
print_table ('Ideal condensed flutter error (V_F / modal - 1), grids from the leading to the trailing edge', ...
             cases, grids, err);
legacy = @(nu) 0.05 + 0.9 / (nu + 1);   % the outer points of the earlier grid, chord fraction
err0 = study (P, fe, mdl, m, aero, k, V, dlm, pk_modal, cases(1:3, :), grids([3 5], :), legacy);
print_table ('The same with the earlier grids, which stop short of the edges', cases(1:3, :), grids([3 5], :), err0);
