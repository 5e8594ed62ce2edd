function loop = gfst_validate_loop(fn, argname, loop)
% Raise gfst:badType / gfst:badValue / gfst:badSize naming 'argname.field' unless
% LOOP is a GFST loop from gfst_loop with consistent sizes; return it with its
% derived field Phi_m recomputed from sys.Phi and meas (never trusted stale).
  if ~(isstruct(loop) && isscalar(loop))
    error('gfst:badType', '%s: %s must be a loop struct from gfst_loop', fn, argname);
  end
  need = {'sys', 'meas', 'Phi_m', 'rfa', 'ctrl', 'mode', 'b', 'rho', 'noise', 'seed', ...
          'delay', 'dt', 'tf', 'fs', 'compute_delay'};
  for i = 1:numel(need)
    if ~isfield(loop, need{i})
      error('gfst:badValue', '%s: %s has no field ''%s'' (make it with gfst_loop)', fn, argname, need{i});
    end
  end
  loop.sys = gfst_validate_sys(fn, [argname '.sys'], loop.sys);
  nexc = numel(loop.sys.m);
  gfst_check(fn, [argname '.meas'], loop.meas, 'real', 'vector', 'integer', 'range', ...
             [1 size(loop.sys.Phi, 1)]);
  loop.Phi_m = full(loop.sys.Phi(loop.meas(:), :));
  nmeas = numel(loop.meas);
  gfst_loop_rfa_arg(fn, [argname '.rfa'], loop.rfa, nexc, nmeas);
  if ~any(strcmp(loop.mode, {'ideal', 'open', 'ctrl'}))
    error('gfst:badValue', '%s: %s.mode must be ''ideal'', ''open'' or ''ctrl''', fn, argname);
  end
  if strcmp(loop.mode, 'ctrl')
    gfst_validate_ctrl(fn, [argname '.ctrl'], loop.ctrl, nexc);
  end
  for f = {'b', 'rho', 'dt', 'tf'}
    gfst_check(fn, [argname '.' f{1}], loop.(f{1}), 'real', 'scalar', 'finite', 'positive');
  end
  for f = {'noise', 'delay', 'seed', 'fs'}
    gfst_check(fn, [argname '.' f{1}], loop.(f{1}), 'real', 'scalar', 'finite', 'nonnegative');
  end
  if ~(isscalar(loop.compute_delay) && islogical(loop.compute_delay))
    error('gfst:badType', '%s: %s.compute_delay must be true or false', fn, argname);
  end
  if any(isfield(loop, {'sensors', 'sensor_noise', 'sensor_bandwidth', 'sensor_order', 'sensor_highpass', ...
                        'compensate'}))   % gfst_loop's sensor options (later loops)
    loop = gfst_loop_sensor_opts(fn, loop, [], [argname '.']);
  end
  if abs(loop.tf / loop.dt - round(loop.tf / loop.dt)) > 1e-6 * loop.tf / loop.dt
    error('gfst:badValue', '%s: %s.dt (%g) must divide %s.tf (%g)', fn, argname, loop.dt, argname, loop.tf);
  end
  if loop.delay > 0 && loop.delay < loop.dt * (1 - 1e-9)
    error('gfst:badValue', '%s: %s.delay (%g) must be 0 or at least dt (%g)', fn, argname, loop.delay, loop.dt);
  end
  if loop.delay >= loop.tf
    error('gfst:outOfRange', '%s: %s.delay (%g s) must be below the length of a run, %s.tf (%g s)', ...
          fn, argname, loop.delay, argname, loop.tf);
  end
end
