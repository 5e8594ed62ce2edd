% -*- texinfo -*-
% @deftypefn  {} {@var{sd} =} gfst_rt_discretise (@var{rfa}, @var{V}, @var{b}, @var{rho}, @var{ctrl}, @var{fs})
% @deftypefnx {} {@var{sd} =} gfst_rt_discretise (@dots{}, 'delay', @var{tf})
% The sampled force path of a ground flutter simulation test: the condensed
% aerodynamic force of @var{rfa} at speed @var{V} (paper Eq. 33, @code{f_e = qinf
% Q(s b/V) z_m}, @code{qinf = rho V^2/2}) in series with the force controller
% @var{ctrl} (f_e to u_c), discretised at @var{fs} samples per second by the matrix
% exponential with a zero-order hold on the inputs @code{[z_m; zdot_m; zddot_m]}.
%
% It is the system that the C real-time step (@code{gfst_rt_step}, include/gfst/rt.h)
% runs, so a block diagram can use it as a @code{discrete_state_space} block with
% @code{'sample_time', sd.Ts}:
% @example
% x[k+1] = A x[k] + B u[k],   u_c[k] = C x[k] + D u[k],   u = [z_m; zdot_m; zddot_m].
% @end example
%
% @var{rfa} is the condensed RFA of @code{gfst_rfa} (n_exc x n_meas), @var{b} its
% reference semi-chord, @var{rho} the air density.  @var{ctrl} is a struct with fields
% @code{A, B, C, D} (a continuous controller, n_exc inputs and outputs) or a numeric
% n_exc x n_exc gain (u_c = ctrl f_e).  With @code{'delay', true} the output is held one
% sample, as with a one-sample compute delay on a rig: @code{u_c[k]} is computed from the
% samples at @code{k - 1} (@code{u_c[0] = 0}); the held output adds n_exc states and
% @code{D} is zero.
%
% @var{sd} has fields @code{A, B, C, D, Ts} (= 1/fs), @code{delay}, @code{inputs}
% (@code{z1.., zdot1.., zddot1..}) and @code{outputs} (@code{u_c1..}).
% @seealso{gfst_rfa_ss, gfst_rfa}
% @end deftypefn

function sd = gfst_rt_discretise (rfa, V, b, rho, ctrl, fs, varargin)
  fn = 'gfst_rt_discretise';
  if nargin < 6
    gfst_usage ('gfst_rt_discretise');
  end
  o = gfst_opts (fn, struct ('delay', false), varargin);
  gfst_check (fn, 'V', V, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'rho', rho, 'real', 'finite', 'scalar', 'nonnegative');
  aero = gfst_rfa_ss (rfa, V, b, rho * V^2 / 2);   % checks rfa, V, b; names the inputs
  gfst_check (fn, 'fs', fs, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'delay', o.delay, 'logical');
  ne = size (rfa.A0, 1);
  if isnumeric (ctrl)
    gfst_check (fn, 'ctrl', ctrl, 'real', 'finite', 'size', [ne ne]);
    ctrl = struct ('A', zeros (0, 0), 'B', zeros (0, ne), 'C', zeros (ne, 0), 'D', ctrl);
  end
  ctrl = gfst_validate_ctrl (fn, 'ctrl', ctrl, ne);
  if isfield (ctrl, 'Ts') && ~isempty (ctrl.Ts) && ctrl.Ts > 0
    error ('gfst:unsupported', '%s: ctrl must be a continuous controller (it is discrete, Ts = %g)', fn, ctrl.Ts);
  end
  [sd.A, sd.B, sd.C, sd.D] = gfst_rt_mex (rfa.A0, rfa.A1, rfa.A2, rfa.D, rfa.E, diag (rfa.R), ...
                                          V, b, rho, full (ctrl.A), full (ctrl.B), full (ctrl.C), ...
                                          full (ctrl.D), fs, struct ('compute_delay', logical (o.delay)));
  sd.Ts = 1 / fs;
  sd.delay = logical (o.delay);
  sd.inputs = aero.inputs;
  sd.outputs = arrayfun (@(i) sprintf ('u_c%d', i), (1:ne)', 'UniformOutput', false);
end

%!shared rfa, ctrl, V, b, rho, fs
%! rfa = struct ('A0', [1 2 0; -1 0.5 3], 'A1', [0.1 0 0.2; 0.3 -0.1 0], ...
%!               'A2', [0 0.01 0; 0.005 0 0], 'D', [1 0.4; 2 -1], ...
%!               'E', [0.5 -1 0.3; 1 1 -2], 'R', diag ([-0.3 -1.1]));
%! ctrl = struct ('A', [-30 20; -20 -30], 'B', [1 0; 0.5 1], 'C', [10 0; 3 8], 'D', [0.01 0; 0 0.02]);
%! V = 80; b = 0.5; rho = 1.2; fs = 2000;

%!test
%! % the same as the series system built in plain Octave, discretised by expm
%! sd = gfst_rt_discretise (rfa, V, b, rho, ctrl, fs);
%! q = rho * V^2 / 2;
%! Aa = (V/b) * rfa.R; Ba = [zeros(2,3), rfa.E, zeros(2,3)];
%! Ca = q * rfa.D; Da = q * [rfa.A0, (b/V) * rfa.A1, (b/V)^2 * rfa.A2];
%! A = [Aa, zeros(2,2); ctrl.B * Ca, ctrl.A];
%! B = [Ba; ctrl.B * Da];
%! C = [ctrl.D * Ca, ctrl.C];
%! D = ctrl.D * Da;
%! M = expm ([A, B; zeros(9, 13)] / fs);
%! assert (sd.A, M(1:4, 1:4), 1e-12);
%! assert (sd.B, M(1:4, 5:13), 1e-12 * norm (M(1:4, 5:13), 1));
%! assert (sd.C, C, 1e-12 * norm (C, 1));
%! assert (sd.D, D, 1e-12 * norm (D, 1));
%! assert (sd.Ts, 1 / fs);
%! assert (numel (sd.inputs), 9);
%! assert (sd.inputs{4}, 'zdot1');
%! assert (sd.outputs{2}, 'u_c2');

%!test
%! % one-sample compute delay: the same output sequence one sample later
%! s0 = gfst_rt_discretise (rfa, V, b, rho, ctrl, fs);
%! s1 = gfst_rt_discretise (rfa, V, b, rho, ctrl, fs, 'delay', true);
%! assert (size (s1.A), [6 6]);
%! assert (s1.D, zeros (2, 9));
%! n = 60;
%! u = sin ((1:n)' * (1:9) * 0.3);
%! x0 = zeros (4, 1); x1 = zeros (6, 1); y0 = zeros (n, 2); y1 = zeros (n, 2);
%! for k = 1:n
%!   y0(k,:) = (s0.C * x0 + s0.D * u(k,:)')';
%!   y1(k,:) = (s1.C * x1 + s1.D * u(k,:)')';
%!   x0 = s0.A * x0 + s0.B * u(k,:)';
%!   x1 = s1.A * x1 + s1.B * u(k,:)';
%! end
%! assert (y1(1,:), [0 0]);
%! assert (y1(2:end,:), y0(1:end-1,:), 1e-12 * max (abs (y0(:))));

%!test
%! % a static gain controller: u_c = K f_e, no controller states
%! K = [2 0; 0 -1];
%! sd = gfst_rt_discretise (rfa, V, b, rho, K, fs);
%! q = rho * V^2 / 2;
%! assert (size (sd.A), [2 2]);
%! assert (sd.A, diag (exp ((V/b) * diag (rfa.R) / fs)), 1e-14);
%! assert (sd.D, K * q * [rfa.A0, (b/V) * rfa.A1, (b/V)^2 * rfa.A2], 1e-10);

%!test
%! % as a discrete_state_space block of a diagram: the plain recursion at the samples
%! sd = gfst_rt_discretise (rfa, V, b, rho, ctrl, fs, 'delay', true);
%! u = [1e-3; -2e-3; 5e-4; 0.1; 0; -0.2; 3; 1; 0];
%! d = gfst_diagram ();
%! d = gfst_block (d, 'z', 'constant', 'value', u);
%! d = gfst_block (d, 'fp', 'discrete_state_space', 'A', sd.A, 'B', sd.B, 'C', sd.C, 'D', sd.D, ...
%!                 'sample_time', sd.Ts);
%! d = gfst_block (d, 'uc', 'logger', 'decimation', 5);
%! d = gfst_connect (d, 'z', 'fp');
%! d = gfst_connect (d, 'fp', 'uc');
%! r = gfst_simulate (d, 0.02, sd.Ts / 5);
%! x = zeros (6, 1); y = zeros (40, 2);
%! for k = 1:40
%!   y(k,:) = (sd.C * x + sd.D * u)';
%!   x = sd.A * x + sd.B * u;
%! end
%! assert (r.uc(1:40,:), y, 1e-12 * max (abs (y(:))));

%!error <gfst_rt_discretise: V must be positive> gfst_rt_discretise (rfa, -1, b, rho, ctrl, fs)
%!error <fs must be positive> gfst_rt_discretise (rfa, V, b, rho, ctrl, 0)
%!error <ctrl.B must be> gfst_rt_discretise (rfa, V, b, rho, setfield (ctrl, 'B', ones (2, 3)), fs)
%!error <ctrl must be> gfst_rt_discretise (rfa, V, b, rho, ones (3), fs)
%!error <delay must be true or false> gfst_rt_discretise (rfa, V, b, rho, ctrl, fs, 'delay', 2)
%!error <unknown option> gfst_rt_discretise (rfa, V, b, rho, ctrl, fs, 'dleay', 1)
%!error <strictly negative> gfst_rt_discretise (setfield (rfa, 'R', diag ([-0.3 0.2])), V, b, rho, ctrl, fs)
