function [d, links] = gfst_loop_sensor_noise (loop, d, links)
% [d, links] = gfst_loop_sensor_noise (loop, d, links): the link from the sampled
% [z; zdot; zddot] (block zmux) to the force path (aero), through a sum with the
% sensor noise (block snoise: white, standard deviation loop.sensor_noise on the
% measured quantities, held over 1/fs) when there is some.
  nm = size (loop.Phi_m, 1);
  sn = 0;
  if isfield (loop, 'sensor_noise')
    sn = loop.sensor_noise;
  end
  if sn > 0
    on = strcmp (loop.sensors, {'displacement'; 'ideal'; 'acceleration'}) | [0; strcmp(loop.sensors, 'ideal'); 0];
    v = sn^2 * kron (double (on), ones (nm, 1));
    d = gfst_block (d, 'snoise', 'white_noise', 'variance', v', 'seed', loop.seed + 1, ...
                    'sample_time', 1 / loop.fs);
    d = gfst_block (d, 'zsum', 'sum');
    links = [links; {'zmux', 'zsum.1'; 'snoise', 'zsum.2'; 'zsum', 'aero'}];
  else
    links = [links; {'zmux', 'aero'}];
  end
end
