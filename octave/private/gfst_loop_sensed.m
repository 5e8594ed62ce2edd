function sd = gfst_loop_sensed (loop, sd, fp)
% sd = gfst_loop_sensed (loop, sd, fp): the sampled force path SD (gfst_rt_discretise
% with the compute delay, input u = [z; zdot; zddot]) with the loop's sensors,
% estimators and delay compensation (gfst_loop_sensing) in front, as one discrete
% system of the same input; SD itself for ideal sensors without compensation.
% FP (fields rfa, V, b, rho, ctrl) is the continuous force path SD was made from.
%
% The sensing's feedthrough inputs w = F u_c (F = loop.sensor_feedthrough, u_c the
% path's held output, sd.C x with the compute delay) close inside the path.
% Compensated, the path's own states (RFA lags, controller) are also given the
% first-order hold of their predicted input: x[k+1] = Phi x + G0 u + G1 udot with
% G0 = int_0^T e^(A(T-s)) B ds (the ZOH matrix of SD), G1 = int_0^T e^(A(T-s)) B s ds
% and udot = [zdot; zddot; 0] predicted (a held input alone reaches them T/2 late).
  if ~needs_sensing (loop)
    return;
  end
  S = gfst_loop_sensing (loop);
  nf = size (sd.A, 1);
  ne = size (sd.C, 1);
  n0 = nf - ne;                % the states before the held output
  B = sd.B;
  if loop.compensate ~= 0 && n0 > 0
    [A, Bc] = series_ct (fp, ne);
    nu = size (Bc, 2);
    [~, G1] = gfst_zoh ([A, Bc; zeros(nu, n0 + nu)], [zeros(n0, nu); eye(nu)], sd.Ts);
    G1 = G1(1:n0, :);
    nm = nu / 3;
    shift = [zeros(2 * nm, nm), eye(2 * nm); zeros(nm, 3 * nm)];   % u -> udot, zddot' = 0
    B(1:n0, :) = B(1:n0, :) + G1 * shift;
  end
  nz = size (S.C, 1);
  F = zeros (nz / 3, ne);
  if isfield (loop, 'sensor_feedthrough')
    F = loop.sensor_feedthrough;
  end
  Bz = S.B(:, 1:nz);  Dz = S.D(:, 1:nz);
  Bw = S.B(:, nz+1:end) * F * sd.C;   % w[k] = F u_c[k] = F sd.C x[k] (sd.D = 0)
  Dw = S.D(:, nz+1:end) * F * sd.C;
  sd.A = [S.A, Bw; B * S.C, sd.A + B * Dw];
  sd.B = [Bz; B * Dz];
  sd.C = [sd.D * S.C, sd.C + sd.D * Dw];
  sd.D = sd.D * Dz;
end

function y = needs_sensing (loop)
  y = isfield (loop, 'sensors') && (~strcmp (loop.sensors, 'ideal') || ~isinf (loop.sensor_bandwidth) ...
                                    || loop.compensate ~= 0);
end

% the continuous condensed force and controller in series (gfst_rt_discretise's states)
function [A, B] = series_ct (fp, ne)
  a = gfst_rfa_ss (fp.rfa, fp.V, fp.b, fp.rho * fp.V^2 / 2);
  c = fp.ctrl;
  if isnumeric (c)
    c = struct ('A', zeros (0), 'B', zeros (0, ne), 'C', zeros (ne, 0), 'D', c);
  end
  na = size (a.A, 1);
  nc = size (c.A, 1);
  A = [a.A, zeros(na, nc); c.B * a.C, c.A];
  B = [a.B; c.B * a.D];
end

%!test
%! % the C design (gfst_rt_create with the sensing options, by gfst_rt_mex) is this one:
%! % every sensor kind, uncompensated and compensated (known and given delay), with a
%! % low-pass, a controller and a feedthrough; nu = 2 shakers, nm = 3 sensors
%! mdl = gfst_modal_from_modes ([3 7], [0.02 0.01], [1 0.4; 0.5 -1; 0.2 0.9]);
%! sys = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [2000 3000], [1 2], [2 3]), [1 2]);
%! rfa = struct ('A0', [-0.2 0.1 0; 0.05 -0.1 0.2], 'A1', [-0.1 0 0; 0 -0.05 0], ...
%!               'A2', -0.01 * [1 0 0; 0 1 0], 'D', [0.1; -0.2], 'E', [0.3 0 0.1], 'R', -0.5);
%! ctrl = struct ('A', [-30 20; -20 -30], 'B', [1 0; 0.5 1], 'C', [10 0; 3 8], 'D', [0.01 0; 0 0.02]);
%! kinds = {'ideal', 'displacement', 'acceleration'};
%! V = 4; fs = 2000; b = 0.2; rho = 1.225;
%! for i = 1:3
%!   for comp = {false, true, 6e-4}
%!     for fb = [Inf 300]
%!       l = gfst_loop (sys, [1 2 3], rfa, ctrl, 'b', b, 'fs', fs, 'dt', 5e-4, 'tf', 0.5, ...
%!                      'sensors', kinds{i}, 'compensate', comp{1}, 'sensor_bandwidth', fb, ...
%!                      'sensor_highpass', 0.5);
%!       sd = gfst_rt_discretise (rfa, V, b, rho, ctrl, fs, 'delay', true);
%!       so = gfst_loop_sensed (l, sd, struct ('rfa', rfa, 'V', V, 'b', b, 'rho', rho, 'ctrl', ctrl));
%!       o = struct ('sensors', i - 1, 'sensor_bandwidth', fb, 'sensor_highpass', 0.5, ...
%!                   'compensate', comp{1} ~= 0, 'feedthrough', l.sensor_feedthrough);
%!       if ~islogical (comp{1})
%!         o.tau = comp{1};
%!       end
%!       [A, B, C, D] = gfst_rt_mex (rfa.A0, rfa.A1, rfa.A2, rfa.D, rfa.E, diag (rfa.R), V, b, rho, ...
%!                                   ctrl.A, ctrl.B, ctrl.C, ctrl.D, fs, o);
%!       sc = norm ([so.A, so.B; so.C, so.D], 1);
%!       assert (size (A), size (so.A));
%!       assert ([A, B; C, D], [so.A, so.B; so.C, so.D], 1e-12 * sc);
%!     end
%!   end
%! end
%! assert (norm (l.sensor_feedthrough) > 0);
