% -*- texinfo -*-
% @deftypefn {} {@var{mdl} =} gfst_modal (@var{M}, @var{K}, @var{nmodes}, @var{zeta})
% Modal model of a structure from its finite-element mass and stiffness matrices.
% 
% @var{M} (n x n, kg) must be symmetric positive definite, @var{K} (n x n, N/m)
% symmetric positive semi-definite (rigid-body modes are allowed); mass first.  When
% every mode found is below 0.05 Hz (as with K and M swapped) a
% @code{gfst:massStiffnessSwapped} warning says so.  Dense matrices are solved
% in C with LAPACK (dsygvx); sparse ones larger than 400 DOFs go through
% @code{eigs} with a small negative shift.  @var{zeta} is the modal damping ratio,
% a fraction of critical (0.01 = 1 %), a scalar or one value per mode (default 0);
% zeta >= 0.5 gives a @code{gfst:zetaPercent} warning (1 % given as 1?).
% 
% The struct @var{mdl} has fields:
% @table @code
% @item freq_hz, omega
% natural frequencies in Hz and rad/s (column vectors, ascending)
% @item zeta
% damping ratio per mode (column)
% @item Phi
% mode shapes, one row per DOF, mass-normalised (@code{Phi'*M*Phi = I}); each
% column's largest component is positive (of components equal in magnitude to 1e-8,
% as in an antisymmetric mode of a symmetric structure, the first)
% @item Mq, Cq, Kq
% modal mass, damping and stiffness (paper Eq. 6): @code{I}, @code{diag(2*zeta.*omega)},
% @code{diag(omega.^2)}
% @end table
% 
% Example:
% @example
% mdl = gfst_modal (M, K, 6, 0.01);
% mdl.freq_hz
% @end example
% @seealso{gfst_modal_from_modes, gfst_sscs}
% @end deftypefn

function mdl = gfst_modal (M, K, nmodes, zeta, varargin)
  fn = 'gfst_modal';
  if nargin < 3 || nargin > 4
    gfst_usage ('gfst_modal');
  end
  if nargin < 4
    zeta = 0;
  end
  gfst_check (fn, 'M', M, 'real', 'square', 'nonempty');
  n = size (M, 1);
  gfst_check (fn, 'K', K, 'real', 'size', [n n]);
  gfst_check (fn, 'M', M, 'finite', 'symmetric');
  gfst_check (fn, 'K', K, 'finite', 'symmetric');
  gfst_check (fn, 'nmodes', nmodes, 'real', 'scalar', 'integer', 'range', [1 n]);
  gfst_check (fn, 'zeta', zeta, 'real', 'finite', 'nonnegative', 'vector');
  if ~(isscalar (zeta) || numel (zeta) == nmodes)
    error ('gfst:badSize', '%s: zeta must be a scalar or have nmodes (%d) entries', fn, nmodes);
  end
  gfst_warn_units (fn, 'zeta', 'zeta', zeta);

  if (issparse (M) || issparse (K)) && n > 400 && nmodes < n - 1
    [omega, Phi] = sparse_modes (M, K, nmodes, fn);
  else
    [omega, Phi] = gfst_modal_mex (full (M), full (K), nmodes);
  end
  % A deterministic sign: the largest component of each mode is positive; of components
  % equal in magnitude to 1e-8 (a symmetric structure's antisymmetric mode), the first.
  a = abs (Phi);
  [~, imax] = max (a >= (1 - 1e-8) * max (a, [], 1), [], 1);
  sgn = sign (Phi(sub2ind (size (Phi), imax, 1:nmodes)));
  sgn(sgn == 0) = 1;
  Phi = Phi .* sgn;

  if any (omega > 0) && all (omega / (2*pi) < 0.05)
    warning ('gfst:massStiffnessSwapped', ['%s: every mode is below 0.05 Hz (highest %.3g Hz): ' ...
             'are M and K swapped? gfst_modal takes (M, K, ...), M in kg and K in N/m'], ...
             fn, max (omega) / (2*pi));
  end
  mdl = gfst_modal_struct (omega / (2*pi), omega, zeta, Phi, ones (nmodes, 1));
end

function [omega, Phi] = sparse_modes (M, K, nmodes, fn)
  n = size (M, 1);
  if any (diag (M) <= 0)
    error ('gfst:notPositiveDefinite', '%s: M must be positive definite', fn);
  end
  % Shift below zero so that rigid-body modes (K singular) are found.
  sigma = -1e-6 * full (mean (abs (diag (K)))) / full (mean (diag (M)));
  if sigma == 0
    sigma = -1e-6;
  end
  opts.tol = 1e-12;
  opts.maxit = 1000;
  opts.disp = 0;
  [V, L, flag] = eigs (K, M, nmodes, sigma, opts);
  if flag ~= 0
    error ('gfst:noConvergence', '%s: eigs did not converge for %d modes', fn, nmodes);
  end
  [w2, idx] = sort (real (diag (L)));
  V = real (V(:, idx));
  if any (w2 < -1e-8 * max (abs (w2)))
    error ('gfst:notPositiveDefinite', '%s: K must be positive semi-definite', fn);
  end
  mm = sqrt (full (sum (V .* (M * V), 1)));
  Phi = V ./ mm;
  omega = sqrt (max (w2, 0));
  if n < 1
    Phi = [];
  end
end

%!shared M, K
%! % 3-DOF spring-mass chain fixed at one end
%! M = diag ([2 1 1]);
%! K = [3 -1 0; -1 2 -1; 0 -1 1] * 100;

%!test
%! mdl = gfst_modal (M, K, 3, 0.02);
%! % eigenvalues of the generalised problem, computed independently
%! w2 = sort (eig (M \ K));
%! assert (mdl.omega .^ 2, w2, 1e-10 * max (w2));
%! assert (mdl.Phi' * M * mdl.Phi, eye (3), 1e-12);
%! assert (mdl.Phi' * K * mdl.Phi, diag (w2), 1e-9 * max (w2));
%! assert (mdl.Cq, diag (2 * 0.02 * mdl.omega), 1e-12);
%! assert (mdl.freq_hz, mdl.omega / (2*pi), 1e-14);

%!test
%! % lowest two only, per-mode damping
%! mdl = gfst_modal (M, K, 2, [0.01 0.03]);
%! assert (size (mdl.Phi), [3 2]);
%! assert (mdl.zeta, [0.01; 0.03]);

%!test
%! % the sign convention does not flip on rounding: the antisymmetric mode of a
%! % symmetric pair has equal components, the first is positive under 1e-15 noise
%! K2 = [2 -1; -1 2];
%! st = rand ('twister');
%! for seed = 1:10
%!   rand ('twister', seed);
%!   Kp = K2 .* (1 + 1e-15 * (2 * rand (2) - 1));
%!   mdl = gfst_modal (eye (2), (Kp + Kp') / 2, 2);
%!   assert (mdl.Phi, [1 1; 1 -1] / sqrt (2), 1e-12);
%! end
%! rand ('twister', st);

%!test
%! % free-free: a rigid-body mode at zero frequency
%! Kf = [1 -1 0; -1 2 -1; 0 -1 1];
%! mdl = gfst_modal (eye (3), Kf, 3);
%! assert (mdl.omega(1), 0, 1e-7);
%! assert (abs (mdl.Phi(:,1)), ones (3,1) / sqrt (3), 1e-10);

%!test
%! % a sparse chain goes through eigs and agrees with the dense path
%! n = 600;
%! e = ones (n, 1);
%! Ks = spdiags ([-e 2*e -e], -1:1, n, n);
%! Ms = speye (n);
%! a = gfst_modal (Ms, Ks, 4);
%! w2 = 2 - 2 * cos ((1:4)' * pi / (n + 1));
%! assert (a.omega .^ 2, w2, 1e-9);

%!error <M must be symmetric> gfst_modal ([1 2; 0 1], eye (2), 1)
%!error <M must be positive definite> gfst_modal ([1 0; 0 -1], eye (2), 1)
%!error <K must be 2 x 2> gfst_modal (eye (2), eye (3), 1)
%!error <nmodes must lie> gfst_modal (eye (2), eye (2), 3)
%!error <M must be finite> gfst_modal ([NaN 0; 0 1], eye (2), 1)
%!error <K must be positive semi-definite> gfst_modal (eye (2), -eye (2), 1)
%!error <zeta must be a scalar or have> gfst_modal (eye (3), eye (3), 2, [0.1 0.1 0.1])
%!error <zeta must not be negative> gfst_modal (eye (2), eye (2), 1, -0.1)
%!error id=gfst:badType gfst_modal ({1}, eye (2), 1)
%!warning <are M and K swapped> gfst_modal (diag ([4e5 9e5]), diag ([2 3]), 2)
%!warning <zeta = 1 is a fraction of critical damping> gfst_modal (diag ([2 3]), diag ([4e5 9e5]), 2, 1)
%!test
%! lastwarn ('');
%! mdl = gfst_modal (diag ([2 3]), diag ([4e5 9e5]), 2, 0.02);
%! assert (mdl.freq_hz, sqrt ([2e5; 3e5]) / (2*pi), 1e-9);
%! assert (lastwarn (), '');
