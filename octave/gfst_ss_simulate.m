% -*- texinfo -*-
% @deftypefn {} {@var{y} =} gfst_ss_simulate (@var{sys}, @var{u}, @var{fs})
% @deftypefnx {} {[@var{y}, @var{xend}] =} gfst_ss_simulate (@var{sys}, @var{u}, @var{fs}, @var{name}, @var{value}, @dots{})
% Time response of a continuous state space to sampled inputs, discretised exactly.
%
% @var{sys} has fields @code{A}, @code{B}, @code{C}, @code{D} (e.g. from
% @code{gfst_sscs_ss}), or is a continuous @code{ss} or @code{tf} object of the control
% package: @code{xdot = A x + B u}, @code{y = C x + D u}.  @var{u} is
% n x nu (one column per input) sampled at @var{fs} [Hz]; @var{y} (n x ny) are the outputs
% at the same instants.  The discretisation is exact for the chosen input hold, by the
% matrix exponential of an augmented matrix (Van Loan 1978), computed in C (the
% zero-order hold of @code{gfst_lsim_zoh}; the first-order hold as the zero-order hold of
% the system augmented by the input and its slope):
% @table @code
% @item 'zoh'
% zero-order hold (default): the input is a staircase, as a DAC writes it.  Seen from the
% samples, the dynamics (not the feedthrough @code{D}) then lag by about half a sample
% (@code{exp(-i w / (2 fs))}), 5 degrees at 60 Hz for 2048 Hz sampling: compare such a
% test with the discrete model, or use @code{'foh'} to compare with the continuous one.
% @item 'foh'
% first-order (triangle) hold: the input is linear between samples, the usual model of a
% smooth band-limited signal; the sampled response matches the continuous FRF up to
% @code{(w/fs)^2/12}.
% @end table
% Options: @code{'hold'}, @code{'x0'} (initial state, default zeros).  The recursion runs in
% C (CBLAS), allocation-free per step; @var{xend} is the state after the last sample
% (with @code{'foh'}, for the input held at its last value).
%
% Example (a virtual test of the coupled system):
% @example
% G = gfst_sscs_ss (sys);
% f_er = gfst_ss_simulate (G, u_c, 2048, 'hold', 'foh');
% @end example
% @seealso{gfst_sscs_ss, gfst_frf_estimate}
% @end deftypefn

function [y, xend] = gfst_ss_simulate (sys, u, fs, varargin)
  fn = 'gfst_ss_simulate';
  if nargin < 3
    gfst_usage ('gfst_ss_simulate');
  end
  [A, B, C, D] = gfst_ss_arg (fn, 'sys', sys, 'continuous');
  nx = size (A, 1);
  nu = size (B, 2);
  ny = size (C, 1);
  u = gfst_check (fn, 'u', u, 'real', 'finite');
  if isvector (u) && nu == 1
    u = u(:);
  end
  gfst_check (fn, 'u', u, 'size', [NaN nu]);
  fs = gfst_check (fn, 'fs', fs, 'real', 'finite', 'scalar', 'positive');
  gfst_mem_check (fn, sprintf ('y (%d x %d samples)', rows (u), ny), 8 * rows (u) * ny);
  o = gfst_opts (fn, struct ('hold', 'zoh', 'x0', []), varargin);
  gfst_check (fn, 'hold', o.hold, 'string');
  if ~any (strcmpi (o.hold, {'zoh', 'foh'}))
    error ('gfst:badValue', '%s: hold must be ''zoh'' or ''foh''', fn);
  end
  hold_type = lower (o.hold);
  x0 = [];
  if ~isempty (o.x0)
    gfst_check (fn, 'x0', o.x0, 'real', 'finite', 'numel', nx);
    x0 = o.x0(:);
  end
  T = 1 / fs;
  if strcmp (hold_type, 'zoh')
    [Ad, B0] = gfst_zoh (A, B, T);   % C's gfst_lsim_zoh
    B1 = [];
  else
    % input u_k + (u_{k+1} - u_k) tau / T: the zero-order hold of the system augmented by
    % the input and its slope, exp ([A B 0; 0 0 I/T; 0 0 0] T) = [Ad G1 G2; ...]
    [Ea, Ga] = gfst_zoh ([A, B; zeros(nu, nx + nu)], [zeros(nx, nu); eye(nu) / T], T);
    Ad = Ea(1:nx, 1:nx);
    G1 = Ea(1:nx, nx+1:nx+nu);
    G2 = Ga(1:nx, :);
    B0 = G1 - G2;
    B1 = G2;
  end
  [y, xend] = gfst_dlsim_mex (Ad, B0, B1, C, D, full (double (u)), x0);
end

%!test
%! % first-order lag under a zero-order hold: the step response is exact at the samples
%! G = struct ('A', -3, 'B', 2, 'C', 1, 'D', 0);
%! fs = 50; t = (0:99)' / fs;
%! y = gfst_ss_simulate (G, ones (100, 1), fs);
%! assert (y, 2/3 * (1 - exp (-3 * t)), 1e-13);

%!test
%! % undamped oscillator driven by a ramp (linear between samples): the first-order hold
%! % is exact; x'' + w^2 x = u, u = t gives x = (t - sin(w t)/w) / w^2
%! w = 7; G = struct ('A', [0 1; -w^2 0], 'B', [0; 1], 'C', [1 0], 'D', 0);
%! fs = 20; t = (0:199)' / fs;
%! y = gfst_ss_simulate (G, t, fs, 'hold', 'foh');
%! assert (y, (t - sin (w * t) / w) / w^2, 1e-12);
%! % under a zero-order hold, continuing from xend equals one long run
%! [y1, xe] = gfst_ss_simulate (G, t, fs);
%! y2 = gfst_ss_simulate (G, t + 10, fs, 'x0', xe);
%! ya = gfst_ss_simulate (G, [t; t + 10], fs);
%! assert ([y1; y2], ya, 1e-12);

%!test
%! % a 2-input 2-output system with feedthrough against lsim-free superposition
%! G = struct ('A', [-1 0; 0 -2], 'B', [1 0; 0 1], 'C', [1 1; 0 1], 'D', [0.5 0; 0 0]);
%! u = [ones(50, 1), zeros(50, 1)];
%! y = gfst_ss_simulate (G, u, 10);
%! t = (0:49)' / 10;
%! assert (y(:,1), (1 - exp (-t)) + 0.5, 1e-13);
%! assert (y(:,2), zeros (50, 1));

%!test
%! % a control tf object: 1/(s+3) under a zero-order hold, exact at the samples
%! if isempty (pkg ('list', 'control'))
%!   disp ('gfst_ss_simulate: control package not installed, its test is skipped');
%! else
%!   pkg load control
%!   fs = 50; t = (0:99)' / fs;
%!   y = gfst_ss_simulate (tf (2, [1 3]), ones (100, 1), fs);
%!   assert (y, 2/3 * (1 - exp (-3 * t)), 1e-13);
%!   y = gfst_ss_simulate (ss (-3, 1, 2, 0.5), ones (100, 1), fs);
%!   assert (y, 2/3 * (1 - exp (-3 * t)) + 0.5, 1e-13);
%! end
%!test
%! % both holds against the discretisation by Octave's expm, on a 3-state 2-input system
%! A = [-1 2 0; -2 -1 0; 0.5 0 -4]; B = [1 0; 0 1; 1 1]; C = [1 0 1; 0 1 0]; D = [0 0.2; 0 0];
%! fs = 40; T = 1 / fs; u = [sin(0.3 * (1:60)'), cos(0.17 * (1:60)')];
%! E = expm ([A, B; zeros(2, 5)] * T);
%! x = zeros (3, 1); yz = zeros (60, 2);
%! for k = 1:60
%!   yz(k,:) = (C * x + D * u(k,:)')';
%!   x = E(1:3, 1:3) * x + E(1:3, 4:5) * u(k,:)';
%! end
%! assert (gfst_ss_simulate (struct ('A', A, 'B', B, 'C', C, 'D', D), u, fs), yz, 1e-12);
%! M = expm ([A, B, zeros(3, 2); zeros(2, 5), eye(2) / T; zeros(2, 7)] * T);
%! G1 = M(1:3, 4:5); G2 = M(1:3, 6:7);
%! x = zeros (3, 1); yf = zeros (60, 2); uu = [u; u(end,:)];
%! for k = 1:60
%!   yf(k,:) = (C * x + D * u(k,:)')';
%!   x = M(1:3, 1:3) * x + (G1 - G2) * uu(k,:)' + G2 * uu(k+1,:)';
%! end
%! assert (gfst_ss_simulate (struct ('A', A, 'B', B, 'C', C, 'D', D), u, fs, 'hold', 'foh'), yf, 1e-12);

%!error <sys must be a continuous-time> gfst_ss_simulate (struct ('A', 0.5, 'B', 1, 'C', 1, 'D', 0, 'Ts', 0.1), ones (5, 1), 1)
%!error <hold must be> gfst_ss_simulate (struct ('A', -1, 'B', 1, 'C', 1, 'D', 0), ones (5, 1), 1, 'hold', 'cubic')
%!error <u must be n x 2 \(2 columns> gfst_ss_simulate (struct ('A', -1, 'B', [1 1], 'C', 1, 'D', [0 0]), ones (5, 1), 1)
%!error <sys has no field 'D'> gfst_ss_simulate (struct ('A', -1, 'B', 1, 'C', 1), ones (5, 1), 1)
%!error <fs must be positive> gfst_ss_simulate (struct ('A', -1, 'B', 1, 'C', 1, 'D', 0), ones (5, 1), -1)
%!error <x0 must have 1 elements> gfst_ss_simulate (struct ('A', -1, 'B', 1, 'C', 1, 'D', 0), ones (5, 1), 1, 'x0', [1 2])
%!error <option 'hold' needs a value> gfst_ss_simulate (struct ('A', -1, 'B', 1, 'C', 1, 'D', 0), ones (5, 1), 1, 'hold')
