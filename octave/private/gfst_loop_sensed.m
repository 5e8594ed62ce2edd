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
    E = expm ([A, Bc, zeros(n0, nu); zeros(nu, n0 + nu), eye(nu); zeros(nu, n0 + 2 * nu)] * sd.Ts);
    G1 = E(1:n0, n0+nu+1:end);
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
