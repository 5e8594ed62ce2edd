function loop = gfst_loop_sensor_opts (fn, loop, o, pre)
% loop = gfst_loop_sensor_opts (fn, loop, o, pre): check gfst_loop's sensor and
% compensation options in O and store them in LOOP (fields sensors, sensor_noise,
% sensor_bandwidth, sensor_order, sensor_highpass, compensate, sensor_feedthrough:
% true becomes the loop's own, gfst_loop_feedthrough); PRE ('' or 'loop.')
% prefixes the names in the messages.  With O empty, LOOP's own fields are checked
% (those missing take their defaults).
  if nargin < 4
    pre = '';
  end
  if isempty (o)
    o = struct ('sensors', 'ideal', 'sensor_noise', 0, 'sensor_bandwidth', Inf, 'sensor_order', 2, ...
                'sensor_highpass', 0.1, 'compensate', false, 'sensor_feedthrough', true);
    for f = fieldnames (o)'
      if isfield (loop, f{1})
        o.(f{1}) = loop.(f{1});
      end
    end
  end
  if ~(ischar (o.sensors) && any (strcmp (o.sensors, {'ideal', 'displacement', 'acceleration'})))
    error ('gfst:badValue', '%s: %ssensors must be ''ideal'', ''displacement'' or ''acceleration''', fn, pre);
  end
  gfst_check (fn, [pre 'sensor_noise'], o.sensor_noise, 'real', 'scalar', 'finite', 'nonnegative');
  gfst_check (fn, [pre 'sensor_bandwidth'], o.sensor_bandwidth, 'real', 'scalar', 'positive');
  if isnan (o.sensor_bandwidth)
    error ('gfst:notFinite', '%s: %ssensor_bandwidth must be positive (Inf: no low-pass), not NaN', fn, pre);
  end
  gfst_check (fn, [pre 'sensor_order'], o.sensor_order, 'real', 'scalar', 'integer', 'range', [1 8]);
  gfst_check (fn, [pre 'sensor_highpass'], o.sensor_highpass, 'real', 'scalar', 'finite', 'positive');
  c = o.compensate;
  if isempty (c)
    error ('gfst:badValue', '%s: %scompensate must be true, false or a delay in seconds (>= 0)', fn, pre);
  elseif islogical (c) && isscalar (c)
    % the loop's own delay
  elseif isnumeric (c) && isscalar (c) && isreal (c) && isfinite (c) && c >= 0
    c = double (c);
  else
    error ('gfst:badValue', '%s: %scompensate must be true, false or a delay in seconds (>= 0)', fn, pre);
  end
  sampled_only = ~strcmp (o.sensors, 'ideal') || o.sensor_noise > 0 || ~isinf (o.sensor_bandwidth) || c ~= 0;
  if sampled_only && ~(loop.fs > 0)
    error ('gfst:unsupported', '%s: %ssensors, sensor_noise, sensor_bandwidth and compensate need the sampled force path (fs > 0)', fn, pre);
  end
  if ~isinf (o.sensor_bandwidth) && loop.fs > 0 && o.sensor_bandwidth >= loop.fs / 2
    error ('gfst:badValue', '%s: %ssensor_bandwidth (%g Hz) must be below fs/2 (%g Hz)', fn, pre, o.sensor_bandwidth, loop.fs / 2);
  end
  F = o.sensor_feedthrough;
  nm = size (loop.Phi_m, 1);
  ne = numel (loop.sys.m);
  if (islogical (F) || isnumeric (F)) && isscalar (F) && any (F == [0 1]) && ~(isnumeric (F) && nm * ne == 1)
    if F
      F = gfst_loop_feedthrough (loop);
    else
      F = zeros (nm, ne);
    end
  elseif ~(isnumeric (F) && isreal (F) && isequal (size (F), [nm ne]) && all (isfinite (F(:))))
    error ('gfst:badValue', '%s: %ssensor_feedthrough must be true, false or a real %d x %d matrix (sensors x shakers)', fn, pre, nm, ne);
  end
  loop.sensor_feedthrough = double (F);
  loop.sensors = o.sensors;
  loop.sensor_noise = double (o.sensor_noise);
  loop.sensor_bandwidth = double (o.sensor_bandwidth);
  loop.sensor_order = double (o.sensor_order);
  loop.sensor_highpass = double (o.sensor_highpass);
  loop.compensate = c;
end
