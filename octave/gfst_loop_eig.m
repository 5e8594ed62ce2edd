% -*- texinfo -*-
% @deftypefn {} {@var{lambda} =} gfst_loop_eig (@var{loop}, @var{V})
% @deftypefnx {} {@var{lambda} =} gfst_loop_eig (@var{loop}, @var{V}, 'pade', @var{N})
% @deftypefnx {} {[@var{lambda}, @var{lin}] =} gfst_loop_eig (@dots{})
% Eigenvalues (1/s, largest real part first) of the closed GFST loop
% @var{loop} (@code{gfst_loop}) at airspeed @var{V}.  A vector @var{V} gives
% one column per speed (a sampled loop's columns padded with NaN where roots
% at z = 0 are left out).
%
% The matrix is the one the simulation integrates: the loop's diagram
% (@code{gfst_loop_diagram}) linearised with its algebraic loop solved
% (@code{gfst_linearize (d, 'algebraic', 'solve')}).  With one output it is
% assembled from parts linearised once (the loop opened at the condensed force,
% the RFA's state space at each V: A = (V/b) R, B = [0 E 0], C = q_inf D,
% D = q_inf [A0, (b/V) A1, (b/V)^2 A2], the algebraic loop closed in
% closed form), equal to the diagram's to rounding; with @var{lin} asked for
% (one speed) the diagram is built and linearised.  A loop delay enters as the
% [N/N] Pade approximation of exp(-s delay) per force channel, order @var{N}
% [4] (the all-pass phase is exact to about (w delay)^(2N+1) / 10^(2N)).
% @var{lin} is the linearisation (@code{A}, @code{B}, @code{C}, @code{D}).
% With @code{loop.fs} > 0 the sampled loop is discretised exactly over one
% sample (the plant by the matrix exponential with the held u_c, the force
% path as it runs); @var{lin} then has the discrete closed-loop matrix @code{A}
% and @code{Ts}, and @var{lambda} = log (z) / Ts for its eigenvalues z (roots
% at z = 0, pure delays, are left out; frequencies alias above fs / 2).  A
% discrete controller (@code{ctrl.Ts}) is refused (@code{gfst:unsupported}).
% @seealso{gfst_loop, gfst_loop_flutter, gfst_linearize}
% @end deftypefn

function [lambda, lin] = gfst_loop_eig (loop, V, varargin)
  fn = 'gfst_loop_eig';
  if nargin < 2 || ~(numel (varargin) == 0 || (numel (varargin) == 2 && strcmp (varargin{1}, 'pade')))
    gfst_usage ('gfst_loop_eig');
  end
  N = 4;
  if numel (varargin) == 2
    N = varargin{2};
    gfst_check (fn, 'N', N, 'real', 'scalar', 'integer', 'range', [1 20]);
  end
  loop = gfst_validate_loop (fn, 'loop', loop);
  gfst_check (fn, 'V', V, 'real', 'vector', 'nonempty', 'finite', 'positive');
  if strcmp (loop.mode, 'ctrl') && loop.ctrl.Ts > 0
    error ('gfst:unsupported', '%s: a discrete controller (ctrl.Ts > 0) has no continuous-time eigenvalues; use fs, or simulate the loop', fn);
  end
  if nargout < 2
    % the parts that do not depend on V once, then A(V) per speed (gfst_loop_closed)
    P = gfst_loop_parts (loop, N);
    for j = 1:numel (V)
      l = gfst_loop_roots (P, V(j), fn);
      if j == 1
        lambda = NaN (numel (l), numel (V));
      end
      lambda(1:numel (l), j) = l;
    end
    return;
  end
  if ~isscalar (V)
    error ('gfst:badSize', '%s: V must be a scalar when lin is asked for', fn);
  end
  % lin: the diagram's own linearisation (the reference the parts are tested against)
  d = gfst_loop_diagram (loop, V);
  if loop.fs > 0
    [lambda, lin] = sampled_eig (loop, d, N);
    return;
  end
  if loop.delay > 0
    k = find (strcmp ({d.blocks.name}, 'delay'));
    [A, B, C, D] = gfst_pade_ss (loop.delay, N, numel (loop.sys.m));
    d.blocks(k).type = 'state_space';
    d.blocks(k).params = struct ('A', A, 'B', B, 'C', C, 'D', D);
  end
  lin = gfst_linearize (d, 'algebraic', 'solve');
  lambda = sorted (eig (lin.A));
end

% The sampled loop over one sample Ts, exactly: the plant (the diagram's block,
% linearised) driven by the held u_c, discretised by the matrix exponential; the
% force path (the diagram's discrete block) sees [z; zdot; zddot] at the samples.
function [lambda, lin] = sampled_eig (loop, d, N)
  Ts = 1 / loop.fs;
  n = numel (loop.sys.m);
  dp = gfst_block (gfst_diagram (), 'u', 'constant', 'value', zeros(1, n));
  dp.blocks(2) = d.blocks(strcmp ({d.blocks.name}, 'plant'));
  dp = gfst_connect (dp, 'u', 'plant.u_c');
  lp = gfst_linearize (dp, {'u.y'}, {'plant.z_m', 'plant.zdot_m', 'plant.zddot_m'});
  Ap = lp.A;  Bp = lp.B;  Cz = lp.C;  Dz = lp.D;
  if loop.delay > 0   % the force path's transport delay, before the plant
    [Ad, Bd, Cd, Dd] = gfst_pade_ss (loop.delay, N, n);
    Ap = [Ap, Bp * Cd; zeros(size (Ad, 1), size (Ap, 2)), Ad];
    Bp = [Bp * Dd; Bd];
    Cz = [Cz, Dz * Cd];
    Dz = Dz * Dd;
  end
  np = size (Ap, 1);
  [Phi, Gam] = gfst_zoh (Ap, Bp, Ts);
  f = d.blocks(strcmp ({d.blocks.name}, 'aero')).params;
  % u_c = C xf + D (Cz xp + Dz u_c) at a sample
  G = inv (eye (n) - f.D * Dz);
  Uxp = G * f.D * Cz;
  Uxf = G * f.C;
  lin.A = [Phi + Gam * Uxp, Gam * Uxf; f.B * (Cz + Dz * Uxp), f.A + f.B * Dz * Uxf];
  lin.Ts = Ts;
  z = eig (lin.A);
  lambda = sorted (log (z(abs (z) > 0)) / Ts);   % roots at z = 0 (pure delays) left out
end

function lambda = sorted (lambda)
  [~, i] = sort (real (lambda), 'descend');
  lambda = lambda(i);
end

%!shared loop, sys, rfa
%! mdl = gfst_modal_from_modes ([3 7], [0.02 0.01], [1 0.4; 0.5 -1; 0.2 0.9]);
%! sh = gfst_shaker ([0.1 0.2], [2000 3000], [1 2], [2 3]);
%! sys = gfst_sscs (mdl, sh, [1 2]);
%! rfa = struct ('A0', [-0.2 0.1 0; 0.05 -0.1 0.2], 'A1', [-0.1 0 0; 0 -0.05 0], ...
%!               'A2', -0.01 * [1 0 0; 0 1 0], 'D', [0.1; -0.2], 'E', [0.3 0 0.1], 'R', -0.5);
%! loop = gfst_loop (sys, [1 2 3], rfa, 'ideal', 'b', 0.2);

%!test
%! % the ideal loop: the structure alone (Mq, Cq, Kq) under f = Phi_e' f_e,
%! % f_e of Eq. 33 from z = Phi_m q, assembled by hand
%! V = 4;
%! qinf = 0.5 * loop.rho * V^2;
%! a = gfst_rfa_ss (rfa, V, loop.b, qinf);
%! Pm = sys.Phi([1 2 3], :);
%! Pe = sys.Phi_e;
%! nm = 2;
%! D0 = a.D(:, 1:3); D1 = a.D(:, 4:6); D2 = a.D(:, 7:9);
%! % Mq q'' + Cq q' + Kq q = Pe' (Ca xa + D0 Pm q + D1 Pm q' + D2 Pm q'')
%! M = sys.Mq - Pe' * D2 * Pm;
%! K = sys.Kq - Pe' * D0 * Pm;
%! Cd = sys.Cq - Pe' * D1 * Pm;
%! na = size (a.A, 1);
%! % xa' = Aa xa + Ba [z; z'; z''] with z'' = Pm q''
%! Bz = a.B(:, 4:6) * Pm;   % the lag states see zdot only (B = [0 E 0])
%! Acl = [zeros(nm), eye(nm), zeros(nm, na); -M \ K, -M \ Cd, M \ (Pe' * a.C); ...
%!        zeros(na, nm), Bz, a.A];
%! lambda = gfst_loop_eig (loop, V);
%! e2 = eig (Acl);
%! [~, i] = sort (real (e2), 'descend');
%! assert (lambda, e2(i), 1e-10 * max (abs (e2)));

%!test
%! % a delay of 1 ms by Pade: the eigenvalues tend to those without delay as it shrinks
%! l0 = gfst_loop_eig (loop, 4);
%! l1 = gfst_loop_eig (gfst_loop (sys, [1 2 3], rfa, 'ideal', 'b', 0.2, 'delay', 1e-4, 'dt', 1e-4), 4, 'pade', 2);
%! osc0 = l0(abs (imag (l0)) > 1);
%! osc1 = l1(abs (imag (l1)) > 1 & abs (l1) < 1e3);
%! assert (sort (imag (osc1)), sort (imag (osc0)), 1e-3 * max (abs (osc0)));

%!error <V must be positive> gfst_loop_eig (loop, -1)
%!error <V must not be empty|V must be non-empty|V must be a vector> gfst_loop_eig (loop, [])
%!error <overflows> gfst_loop_eig (loop, 1e300)
%!error <V must be a scalar when lin is asked for> [l, lin] = gfst_loop_eig (loop, [1 2]);
%!error <N must lie in> gfst_loop_eig (loop, 1, 'pade', 0)
%!error <discrete controller> gfst_loop_eig (gfst_loop (sys, [1 2 3], rfa, struct ('A', 0.5 * eye (2), 'B', eye (2), 'C', eye (2), 'D', zeros (2), 'Ts', 1e-3)), 1)
