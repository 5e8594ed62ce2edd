% Quick start: the GFST of a small clamped plate, from the FE model to the loop's flutter.
% Run from examples/: octave-cli --no-history quick_start.m  (about 10 s; README "A taste")
example_path ();   % ../octave, or the installed package
corners = [0 0; 1 0; 1 0.5; 0.5 0.5];                     % trapezoid [m], root edge y = 0
fe = gfst_fe_plate (corners, 0.008, 71e9, 0.33, 2700, 12, 6);   % 8 mm aluminium, MITC4
fe = gfst_fe_clamp (fe, 'edge', 1);                       % clamped root
xy_exc  = [0.84 0.12; 0.39 0.19; 0.61 0.44; 0.93 0.44];   % 4 shakers [m]
xy_meas = [0.36 0.06; 1 0.19; 0.40 0.31; 0.68 0.44; 1 0.44];   % 5 sensors [m]
[exc, node_e] = gfst_fe_dof (fe, xy_exc);                 % nearest FE nodes
[meas, node_m] = gfst_fe_dof (fe, xy_meas);
[M, K] = gfst_fe_matrices (fe);
mdl  = gfst_modal (M, K, 4, 0.01);                        % 4 modes, 1 % damping
sh   = gfst_shaker ([0.153 0.238 0.2 0.2], [6340 8440 7400 7400], [2.06 3.05 2.5 2.5], ...
                    [1 1 1 1], 'fa', 0.5);                % moving masses [kg], N/m, N s/m
sys  = gfst_sscs (mdl, sh, exc);                          % shaker-structure coupling
f    = 1:0.1:60;                                          % Hz
G    = gfst_force_frf (sys, f);                           % f_er / u_c, 4 x 4 x nf
fit  = gfst_tf_fit (f, G, [10 60], 5);                    % vector fitting over 10-60 Hz
ctrl = gfst_ctrl_decoupling (fit);                        % u_c = G~^-1 f_e (Eq. 34)
aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, ...
                               'nspan', 8, 'nchord', 6)); % DLM boxes on the planform
b    = 0.375;                                             % reference semichord [m]
k    = [0, logspace(-2, log10 (3), 12)];                  % reduced frequencies
[~, q] = gfst_condensed_aero (aero, 0, k, b, fe.nodes(node_m, 1:2), fe.nodes(node_e, 1:2));
rfa  = gfst_rfa (q, 'ms', 6, 'exact_k0', true);           % minimum-state RFA (Eq. 32)
ideal = gfst_loop (sys, meas, rfa, 'ideal', 'b', b);      % f_er = f_e exactly
loop = gfst_loop (sys, meas, rfa, ctrl, 'b', b);          % with the force controller
ri = gfst_loop_flutter (ideal, [200 900], 'method', 'eig');
rc = gfst_loop_flutter (loop, [200 900], 'method', 'eig');
fprintf ('flutter: ideal loop %.1f m/s, %.1f Hz; with the controller %.1f m/s, %.1f Hz\n', ...
         ri.Vf, ri.ff, rc.Vf, rc.ff);
