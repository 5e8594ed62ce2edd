% -*- texinfo -*-
% @deftypefn {} {@var{d} =} gfst_loop_diagram (@var{loop}, @var{V})
% The block diagram of GFST loop @var{loop} (@code{gfst_loop}) at airspeed @var{V}.
%
% Blocks: @code{plant} (@code{sscs}: u_c -> f_er, z_m, zdot_m, zddot_m; for the
% ideal loop the structure alone, f_er = u_c), @code{aero} (@code{rfa_aero} at
% @var{V}: z_m, zdot_m, zddot_m -> f_e), @code{noise} (white noise of standard
% deviation @code{loop.noise} per force, sampled at dt, switched off by the step
% @code{window} at its @code{time}, by default after the run), @code{fsum} (f_e
% plus noise), @code{delay} (a @code{transport_delay} when @code{loop.delay} > 0),
% @code{ctrl} (the controller, or a unit gain for the ideal and open loops), and
% the loggers @code{z1} (z at measurement point 1), @code{fe} (the commanded
% force f_e with noise) and @code{fer} (the shakers' forces f_er).  A discrete
% controller (@code{ctrl.Ts} > 0) runs at its sample time with a one-sample
% compute delay, as on a rig: the voltages computed at a sample are applied at
% the next one and held.  With @code{loop.fs} > 0 the force path is sampled as
% the C real-time step runs it: @code{aero} is then the
% @code{discrete_state_space} of @code{gfst_rt_discretise} (condensed force and
% controller in series at @var{V}, zero-order hold on [z_m; zdot_m; zddot_m] from
% the block @code{zmux}, one-sample compute delay), its output is u_c, the noise
% is added to it (for the ideal and open loops that is f_e) and @code{ctrl} is a
% unit gain.  The loop's sensors, estimators and delay compensation
% (@code{gfst_loop} options @code{'sensors'}, @code{'compensate'}, ...) are part of
% @code{aero} (its input stays [z_m; zdot_m; zddot_m], the unmeasured columns zero);
% sensor noise is the block @code{snoise} (white, held over 1/fs, on the measured
% signals) summed by @code{zsum} before it.
%
% The loop is algebraic (the SSCS, the RFA and a biproper controller have
% feedthrough), so simulate and linearise it with the loop solved:
% @example
% d = gfst_loop_diagram (loop, 400);
% r = gfst_simulate (d, loop.tf, loop.dt, 'algebraic', 'solve');
% d = gfst_set_param (d, 'aero', 'V', 420);   % another speed, same diagram
% @end example
% @seealso{gfst_loop, gfst_loop_flutter, gfst_simulate, gfst_set_param}
% @end deftypefn

function d = gfst_loop_diagram (loop, V, varargin)
  fn = 'gfst_loop_diagram';
  if nargin ~= 2
    gfst_usage ('gfst_loop_diagram');
  end
  loop = gfst_validate_loop (fn, 'loop', loop);
  gfst_check (fn, 'V', V, 'real', 'scalar', 'finite', 'positive');
  s = loop.sys;
  n = numel (s.m);
  nmeas = size (loop.Phi_m, 1);
  if strcmp (loop.mode, 'ideal')
    z = zeros (1, n);
    sh = {'m', z, 'c', z, 'k', z, 'gain', ones(1, n), 'fa', z};
  else
    sh = {'m', s.m, 'c', s.c, 'k', s.k, 'gain', s.gain, 'fa', s.fa};
  end
  r = loop.rfa;
  d = gfst_diagram ();
  d = gfst_block (d, 'plant', 'sscs', 'Mq', s.Mq, 'Cq', s.Cq, 'Kq', s.Kq, 'Phi_e', s.Phi_e, ...
                  sh{:}, 'Phi_m', loop.Phi_m);
  Ts = 0;
  if loop.fs > 0
    % the sampled force path as the C real-time step runs it: aero and controller
    % in series, zero-order hold on [z; zdot; zddot], one-sample compute delay
    Ts = 1 / loop.fs;
    c = eye (n);
    if strcmp (loop.mode, 'ctrl')
      c = loop.ctrl;
    end
    sd = gfst_rt_discretise (r, V, loop.b, loop.rho, c, loop.fs, 'delay', true);
    % sensors, estimators and delay compensation in front (octave/private)
    sd = gfst_loop_sensed (loop, sd, struct ('rfa', r, 'V', V, 'b', loop.b, 'rho', loop.rho, 'ctrl', c));
    d = gfst_block (d, 'aero', 'discrete_state_space', 'A', sd.A, 'B', sd.B, 'C', sd.C, ...
                    'D', sd.D, 'sample_time', Ts);
    d = gfst_block (d, 'zmux', 'mux', 'inputs', 3);
  else
    d = gfst_block (d, 'aero', 'rfa_aero', 'A0', r.A0, 'A1', r.A1, 'A2', r.A2, 'D', r.D, ...
                    'E', r.E, 'R', r.R, 'b', loop.b, 'rho', loop.rho, 'V', V);
  end
  d = gfst_block (d, 'noise', 'white_noise', 'variance', loop.noise^2 * ones(1, n), ...
                  'seed', loop.seed, 'sample_time', loop.dt);
  d = gfst_block (d, 'window', 'step', 'time', 2 * loop.tf, 'initial', ones(1, n), 'final', 0);
  d = gfst_block (d, 'nwin', 'product');
  d = gfst_block (d, 'fsum', 'sum');
  if strcmp (loop.mode, 'ctrl') && Ts == 0
    c = loop.ctrl;
    if c.Ts > 0
      % a rig's sampled controller: u_c computed at a sample is applied at the next
      % one (one-sample compute delay), states [x; u_c held]
      nx = size (c.A, 1);
      d = gfst_block (d, 'ctrl', 'discrete_state_space', 'A', [c.A, zeros(nx, n); c.C, zeros(n)], ...
                      'B', [c.B; c.D], 'C', [zeros(n, nx), eye(n)], 'D', zeros (n), ...
                      'sample_time', c.Ts);
    else
      d = gfst_block (d, 'ctrl', 'state_space', 'A', c.A, 'B', c.B, 'C', c.C, 'D', c.D);
    end
  else
    d = gfst_block (d, 'ctrl', 'gain', 'K', eye (n));   % (sampled: the controller is in 'aero')
  end
  d = gfst_block (d, 'pick1', 'gain', 'K', [1, zeros(1, nmeas - 1)]);
  d = gfst_block (d, 'z1', 'logger');
  d = gfst_block (d, 'fe', 'logger');
  d = gfst_block (d, 'fer', 'logger');
  if Ts
    links = {'plant.z_m', 'zmux.1'; 'plant.zdot_m', 'zmux.2'; 'plant.zddot_m', 'zmux.3'};
    [d, links] = gfst_loop_sensor_noise (loop, d, links);
  else
    links = {'plant.z_m', 'aero.z_m'; 'plant.zdot_m', 'aero.zdot_m'; 'plant.zddot_m', 'aero.zddot_m'};
  end
  links = [links; {'noise', 'nwin.1'; 'window', 'nwin.2'; ...
           'aero', 'fsum.1'; 'nwin', 'fsum.2'; 'ctrl', 'plant.u_c'; ...
           'plant.z_m', 'pick1'; 'pick1', 'z1'; 'fsum', 'fe'; 'plant.f_er', 'fer'}];
  if loop.delay > 0
    d = gfst_block (d, 'delay', 'transport_delay', 'delay', loop.delay);
    links = [links; {'fsum', 'delay'; 'delay', 'ctrl'}];
  else
    links = [links; {'fsum', 'ctrl'}];
  end
  for i = 1:size (links, 1)
    d = gfst_connect (d, links{i, 1}, links{i, 2});
  end
end

%!shared loop, sys
%! % two modes, two shakers, three points, RFA with one lag
%! mdl = gfst_modal_from_modes ([3 7], [0.02 0.01], [1 0.4; 0.5 -1; 0.2 0.9]);
%! sh = gfst_shaker ([0.1 0.2], [2000 3000], [1 2], [2 3], 'fa', [0.5 0]);
%! sys = gfst_sscs (mdl, sh, [1 2]);
%! rfa = struct ('A0', [-0.2 0.1 0; 0.05 -0.1 0.2], 'A1', [-0.1 0 0; 0 -0.05 0], ...
%!               'A2', -0.01 * [1 0 0; 0 1 0], 'D', [0.1; -0.2], 'E', [0.3 0 0.1], 'R', -0.5);
%! loop = gfst_loop (sys, [1 2 3], rfa, 'open', 'b', 0.2, 'noise', 0.1, 'dt', 1e-3, 'tf', 0.5);

%!test
%! % the loop's linearisation equals the loop closed by hand in state space
%! V = 3;
%! d = gfst_loop_diagram (loop, V);
%! assert (sort ({d.blocks.name}), sort ({'plant', 'aero', 'noise', 'window', 'nwin', 'fsum', 'ctrl', 'pick1', 'z1', 'fe', 'fer'}));
%! lin = gfst_linearize (d, 'algebraic', 'solve');
%! P = gfst_sscs_ss (sys, [1 2 3]);
%! a = gfst_rfa_ss (loop.rfa, V, loop.b, 0.5 * loop.rho * V^2);
%! % plant outputs [f_er; z; zdot; zddot], zdot/zddot from the q and qdot rows
%! nm = 2;
%! Pm = sys.Phi([1 2 3], :);
%! Cz = [P.C(3:5, :); Pm * P.A(1:nm, :); Pm * P.A(nm+1:2*nm, :)];
%! Dz = [P.D(3:5, :); Pm * P.B(1:nm, :); Pm * P.B(nm+1:2*nm, :)];
%! % u_c = f_e = Ca xa + Da (Cz xp + Dz u_c)  ->  u_c = (I - Da Dz) \ (Ca xa + Da Cz xp)
%! G = inv (eye (2) - a.D * Dz);
%! U = G * [a.D * Cz, a.C];
%! Z = [Cz, zeros(9, size (a.A, 1))] + Dz * U;
%! Acl = [P.A, zeros(size (P.A, 1), size (a.A, 1)); zeros(size (a.A, 1), size (P.A, 1)), a.A] + ...
%!       [P.B * U; a.B * Z];
%! e1 = sort (eig (lin.A));
%! e2 = sort (eig (Acl));
%! assert (e1, e2, 1e-9 * max (abs (e2)));
%! r = gfst_simulate (d, loop.tf, loop.dt, 'algebraic', 'solve');
%! assert (size (r.z1), [501 1]);
%! assert (size (r.fer), [501 2]);
%! assert (std (r.fe(:)) > 0.05);

%!test
%! % a sampled unit controller (u_c = f_e, Ts = dt) with the one-sample compute
%! % delay: u_c = 0 over the first step, so the structure is still at rest at
%! % t = dt, and then f_er = D u_c = D f_e(0) (D: the SSCS feedthrough)
%! c = struct ('A', zeros (0, 0), 'B', zeros (0, 2), 'C', zeros (2, 0), 'D', eye (2), 'Ts', 1e-3);
%! ls = gfst_loop (loop.sys, [1 2 3], loop.rfa, c, 'b', 0.2, 'dt', 1e-3, 'tf', 0.5);
%! d = gfst_loop_diagram (ls, 3);
%! assert (d.blocks(strcmp ({d.blocks.name}, 'ctrl')).type, 'discrete_state_space');
%! r = gfst_simulate (d, 0.5, 1e-3, 'algebraic', 'solve');
%! P = gfst_sscs_ss (loop.sys);
%! assert (r.fer(1, :), [0 0]);
%! assert (r.fer(2, :)', P.D(1:2, :) * r.fe(1, :)', 1e-12);
%! assert (abs (r.z1(2)) < 1e-15 && abs (r.z1(3)) > 0);

%!test
%! % the force path sampled at 1 kHz: the system of gfst_rt_discretise, and the
%! % structure driven only by the noise until the first computed force at 1 ms
%! ls = gfst_loop (loop.sys, [1 2 3], loop.rfa, 'open', 'b', 0.2, 'fs', 1000, 'tf', 0.05);
%! d = gfst_loop_diagram (ls, 3);
%! a = d.blocks(strcmp ({d.blocks.name}, 'aero'));
%! sd = gfst_rt_discretise (loop.rfa, 3, 0.2, 1.225, eye (2), 1000, 'delay', true);
%! assert (a.type, 'discrete_state_space');
%! assert ({a.params.A, a.params.B, a.params.C, a.params.D, a.params.sample_time}, ...
%!         {sd.A, sd.B, sd.C, sd.D, 1e-3});
%! r = gfst_simulate (d, 0.05, 1e-4, 'algebraic', 'solve');
%! d0 = d;
%! d0.blocks(strcmp ({d.blocks.name}, 'aero')).params.C(:) = 0;   % no force path
%! r0 = gfst_simulate (d0, 0.05, 1e-4, 'algebraic', 'solve');
%! assert (r.z1(1:11), r0.z1(1:11), 1e-15);
%! assert (abs (r.z1(12) - r0.z1(12)) > 1e-12 * abs (r0.z1(12)));

%!test
%! % sensor noise: white noise on the measured z only, before the force path; the
%! % force path is the sampled one with the displacement estimators in front
%! ls = gfst_loop (loop.sys, [1 2 3], loop.rfa, 'open', 'b', 0.2, 'fs', 1000, 'tf', 0.05, ...
%!                 'sensors', 'displacement', 'sensor_noise', 1e-3);
%! d = gfst_loop_diagram (ls, 3);
%! nb = d.blocks(strcmp ({d.blocks.name}, 'snoise'));
%! assert (nb.params.variance, [1e-6 * ones(1, 3), zeros(1, 6)]);
%! assert (nb.params.sample_time, 1e-3);
%! a = d.blocks(strcmp ({d.blocks.name}, 'aero')).params;
%! assert (a.B(:, 4:9), zeros (size (a.B, 1), 6));   % zdot, zddot unused
%! assert (a.D, zeros (2, 9));                        % the compute delay kept
%! r = gfst_simulate (d, 0.05, 1e-4, 'algebraic', 'solve');
%! assert (all (isfinite (r.z1)));

%!error <gfst_loop_diagram: V must be positive> gfst_loop_diagram (loop, 0)
%!error <loop must be a loop struct> gfst_loop_diagram (1, 2)
%!test
%! % Phi_m follows meas (a derived field is recomputed, never trusted)
%! l2 = loop;
%! l2.meas = [3 2 1];
%! l2.Phi_m = zeros (3, 2);
%! d = gfst_loop_diagram (l2, 3);
%! assert (d.blocks(strcmp ({d.blocks.name}, 'plant')).params.Phi_m, sys.Phi([3 2 1], :));
%!error <loop.meas must> gfst_loop_diagram (setfield (loop, 'meas', [1 7]), 3)
%!error <algebraic loop> gfst_simulate (gfst_loop_diagram (loop, 3), 0.01, 1e-3)
