function o = gfst_loop_rt_opts (loop)
% o = gfst_loop_rt_opts (loop): the options of the C design (gfst_rt_create's
% gfst_rt_opts, by field name for gfst_rt_mex) that build the sampled force path of
% LOOP with its sensors, estimators and delay compensation, the system of
% gfst_loop_sensed (tested equal to rounding there).
  kinds = {'ideal', 'displacement', 'acceleration'};
  o = struct ('compute_delay', true, 'sensors', 0, 'transport_delay', loop.delay);
  if ~isfield (loop, 'sensors')   % a loop struct of before the sensors
    return;
  end
  o.sensors = find (strcmp (loop.sensors, kinds)) - 1;
  o.sensor_bandwidth = loop.sensor_bandwidth;
  o.sensor_order = loop.sensor_order;
  o.sensor_highpass = loop.sensor_highpass;
  o.compensate = loop.compensate ~= 0;
  if ~islogical (loop.compensate)
    o.tau = loop.compensate;   % a given delay (s)
  end
  if isfield (loop, 'sensor_feedthrough')
    o.feedthrough = loop.sensor_feedthrough;
  end
end
