% plate_model_error.m: how much of the GFST's flutter error comes from the model?  The
% condensed forces of the paper's plate (paper_plate ('four'): 4 shakers, 5 sensors) are
% built from the bare FE model by the modal expansion (gfst_condensed_aero, 'modal',
% modes 1-4); the structure under test differs (gfst_model_error): shaker armature masses
% and unmodelled sensors, a flexible clamp, scattered stiffness.  Each sample's error is
% the ideal condensed flutter of that plant (8 modes) against the plant's own modal-GAF
% flutter.  Run from examples/: octave-cli --no-history plate_model_error.m
warning ('off', 'Octave:gnuplot-graphics');
addpath ('../octave');
P = paper_plate ('four');
k = [0, logspace(-2, log10 (5), 36)]';
fe = gfst_fe_clamp (gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny), 'edge', 1);
[M, K] = gfst_fe_matrices (fe);
mdl = gfst_modal (M, K, 4, P.zeta);
aero = gfst_aero_mesh (P.panel);
Qem = gfst_condensed_aero (aero, P.mach, k, P.b, P.xy_meas, P.xy_exc, 'interp', 'modal', 'fe', fe, ...
                           'mdl', mdl, 'sym', P.sym);
design = struct ('fe', fe, 'xy_meas', P.xy_meas, 'xy_exc', P.xy_exc, 'Qem', Qem, 'k', k, 'b', P.b, ...
                 'aero', aero, 'V', 20:2:900, 'rho', P.rho_air, 'sym', P.sym, 'nmodes', 8, 'zeta', P.zeta);
nsamples = 200;
names = {'shaker masses 0.2 +- 0.02 kg, sensors 0.023 kg unmodelled', ...
         'flexible clamp 10^(4 +- 0.3) N m/rad per node', 'stiffness +- 3 %'};
perts = {struct('mass_exc', [0.2 0.02], 'mass_meas', [P.m_sensor 0]), struct('clamp', [4 0.3]), ...
         struct('stiffness', [0 0.03])};
cases = [names(:), perts(:)];
for c = 1:rows (cases)
  [res, h] = gfst_model_error (design, cases{c, 2}, nsamples, c);
  fprintf ('%s: %d samples in %.1f s (parallel: %d)\n', cases{c, 1}, nsamples, res.time, res.parallel);
  fprintf ('  design alone %+.2f %% (8 modes); f1 ratio %.3f-%.3f; |err| median %.2f %%, 95th percentile %.2f %%\n', ...
           100 * res.nominal, min (res.f1_ratio), max (res.f1_ratio), 100 * res.median, 100 * res.p95);
  gfst_save_plot (h, sprintf ('../out/plate_model_error_%d.png', c), [700 450]);
  close (h);
end
