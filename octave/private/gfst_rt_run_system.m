function [F, P] = gfst_rt_run_system (loop, V, fs, z0)
% [F, P] = gfst_rt_run_system (loop, V, fs, z0): the systems gfst-rt-run runs for
% gfst_rt_run: F (A, B, C, D = 0) the sampled force path from the measured signals to
% u_c, as gfst_loop_diagram samples it at fs (sensors, estimators, compensation, one-
% sample compute delay); P (A, B, C, D, x0) the diagram's plant over one sample with
% u_c held (matrix exponential), its outputs the measured signals, x0 the least-norm
% state with z = z0 at every measurement point and no velocity.
  loop.fs = fs;
  n = numel (loop.sys.m);
  nm = size (loop.Phi_m, 1);
  c = eye (n);
  if strcmp (loop.mode, 'ctrl')
    c = loop.ctrl;
  end
  sd = gfst_rt_discretise (loop.rfa, V, loop.b, loop.rho, c, fs, 'delay', true);
  sd = gfst_loop_sensed (loop, sd, struct ('rfa', loop.rfa, 'V', V, 'b', loop.b, 'rho', loop.rho, 'ctrl', c));
  kind = 'ideal';
  if isfield (loop, 'sensors')
    kind = loop.sensors;
  end
  switch kind
    case 'ideal'
      sel = 1:3*nm;
    case 'displacement'
      sel = 1:nm;
    case 'acceleration'
      sel = 2*nm+1:3*nm;
  end
  F = struct ('A', sd.A, 'B', sd.B(:, sel), 'C', sd.C, 'D', sd.D(:, sel));
  % the plant block of the diagram alone, linearised (as gfst_loop_eig samples it)
  d = gfst_loop_diagram (loop, V);
  dp = gfst_block (gfst_diagram (), 'u', 'constant', 'value', zeros (1, n));
  dp.blocks(2) = d.blocks(strcmp ({d.blocks.name}, 'plant'));
  dp = gfst_connect (dp, 'u', 'plant.u_c');
  lp = gfst_linearize (dp, {'u.y'}, {'plant.z_m', 'plant.zdot_m', 'plant.zddot_m'});
  [Ad, Bd] = gfst_zoh (lp.A, lp.B, 1 / fs);
  x0 = pinv ([lp.C(1:nm, :); lp.C(nm+1:2*nm, :)]) * [z0 * ones(nm, 1); zeros(nm, 1)];
  P = struct ('A', Ad, 'B', Bd, 'C', lp.C(sel, :), 'D', lp.D(sel, :), 'x0', x0);
end
