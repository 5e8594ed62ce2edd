% -*- texinfo -*-
% @deftypefn {} {@var{fl} =} gfst_flutter_pk (@var{Mhh}, @var{Chh}, @var{Khh}, @var{k}, @var{Qhh}, @var{V}, @var{rho}, @var{b})
% Flutter by the p-k method on aerodynamic matrices tabulated over reduced frequency.
%
% The aeroelastic equations are
% @code{Mhh q'' + Chh q' + Khh q = qinf Qhh(k) q}, @code{qinf = rho V^2 / 2},
% @code{k = w b / V}.  @var{Qhh} (n x n x nk) is interpolated in @var{k} by a
% not-a-knot cubic spline per element (as @code{interp1 (..., 'spline')}).  For
% each velocity and mode the root s of
% @example
% s x = [0, I; -Mhh\(Khh - qinf real(Qhh(k))), -Mhh\(Chh - qinf (b/V) imag(Qhh(k))/k)] x
% @end example
% is iterated until @code{k = imag(s) b / V} converges (near k = 0, imag(Qhh)/k is
% taken at k = 1e-4 max(k)).  Modes are followed from their in-vacuo roots with a
% linear predictor in V and the nearest root, so that a branch does not jump.
% The heavy loop runs in C (LAPACK dgeev).
%
% @var{V} is a vector of increasing positive velocities.  Fields of @var{fl}:
% @table @code
% @item V
% the velocities (row)
% @item s
% roots (n x nV, rad/s), one row per mode
% @item freq_hz
% @code{imag(s) / (2 pi)}
% @item damping
% @code{g = 2 real(s) ./ abs(s)}: twice the negative damping ratio, positive when
% unstable; for light damping it equals the p-k method's g = 2 gamma.
% @item zeta
% damping ratio @code{-real(s) ./ abs(s)}
% @item Vf, ff, flutter_mode
% the lowest velocity at which a mode's damping crosses to positive with a non-zero
% frequency, refined between grid points by regula falsi, its frequency (Hz) and
% mode index; NaN (0) if none in the range
% @item divergence
% struct with @code{V} (lowest positive divergence speed, from
% @code{det(Khh - qinf real(Qhh(0))) = 0}; NaN if none), @code{qinf} and @code{shape}
% @item nfail
% number of (mode, V) points whose k iteration did not converge
% @end table
% @seealso{gfst_flutter_ss, gfst_plot_vg, gfst_theodorsen}
% @end deftypefn

function fl = gfst_flutter_pk (Mhh, Chh, Khh, k, Qhh, V, rho, b, varargin)
  fn = 'gfst_flutter_pk';
  if nargin ~= 8
    gfst_usage ('gfst_flutter_pk');
  end
  [n, V] = check_common (fn, Mhh, Chh, Khh, V, rho, b);
  gfst_check (fn, 'k', k, 'real', 'finite', 'vector', 'nonnegative', 'increasing');
  k = k(:);
  nk = numel (k);
  if nk < 2
    error ('gfst:badSize', '%s: k must hold at least two reduced frequencies', fn);
  end
  gfst_check (fn, 'Qhh', Qhh, 'numeric', 'finite');
  if size (Qhh, 1) ~= n || size (Qhh, 2) ~= n || size (Qhh, 3) ~= nk || ndims (Qhh) > 3
    error ('gfst:badSize', '%s: Qhh must be %d x %d x numel(k) (%d), it is %s', fn, n, n, nk, ...
           mat2str (size (Qhh)));
  end
  [sr, si, Vf, ff, mode, nfail] = gfst_flutter_pk_mex (full (Mhh), full (Chh), full (Khh), k, ...
                                                      complex (Qhh), V(:), rho, b);
  s = complex (sr, si);
  Q0 = real (reshape (interp1 (k, reshape (permute (Qhh, [3 1 2]), nk, []), 0, 'spline', 'extrap'), n, n));
  fl = result (s, V, Vf, ff, mode, Khh, Q0, rho);
  fl.method = 'pk';
  fl.nfail = nfail;
end

function [n, V] = check_common (fn, Mhh, Chh, Khh, V, rho, b)
  gfst_check (fn, 'Mhh', Mhh, 'real', 'finite', 'square', 'nonempty');
  n = size (Mhh, 1);
  gfst_check (fn, 'Chh', Chh, 'real', 'finite', 'size', [n n]);
  gfst_check (fn, 'Khh', Khh, 'real', 'finite', 'size', [n n]);
  gfst_check (fn, 'V', V, 'real', 'finite', 'vector', 'nonempty', 'positive', 'increasing');
  gfst_check (fn, 'rho', rho, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  V = V(:).';
end

function fl = result (s, V, Vf, ff, mode, Khh, Q0, rho)
  fl.V = V;
  fl.s = s;
  fl.freq_hz = imag (s) / (2*pi);
  a = abs (s);
  a(a == 0) = 1;
  fl.damping = 2 * real (s) ./ a;
  fl.zeta = -real (s) ./ a;
  fl.Vf = Vf;
  fl.ff = ff;
  fl.flutter_mode = mode;
  fl.divergence = gfst_divergence (Khh, Q0, rho);
  fl.damping_convention = 'g = 2*real(s)/abs(s) = -2*zeta (positive: unstable)';
end

%!shared Mh, Kh, Q, k, b, rho, V, a, mu, r2, sig, xt
%! % Hodges and Pierce's typical section (Introduction to Structural Dynamics and
%! % Aeroelasticity, sec. 5.5): a = -1/5, e = -1/10, mu = 20, r^2 = 6/25, sigma = 2/5
%! a = -1/5; e = -1/10; mu = 20; r2 = 6/25; sig = 2/5; xt = e - a;
%! b = 1; rho = 1; m = mu * pi * rho * b^2;      % w_theta = 1: V is U / (b w_theta)
%! Mh = m * [1 xt; xt r2];  Kh = m * diag ([sig^2, r2]);
%! k = [0, logspace(-3, log10 (3), 80)]';
%! Q = b^2 * gfst_theodorsen (k, a);
%! V = linspace (0.2, 3, 141);

%!test
%! % published flutter point: U/(b w_theta) = 2.184 and w/w_theta = 0.649 (given to
%! % these digits for p-k and k methods alike)
%! fl = gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V, rho, b);
%! assert (fl.Vf, 2.184, 6e-4);
%! assert (2*pi*fl.ff, 0.649, 6e-4);
%! assert (fl.flutter_mode, 2);
%! assert (fl.nfail, 0);
%! % at the flutter point the root is on the axis: the k-method determinant vanishes
%! kf = 2*pi*fl.ff * b / fl.Vf;
%! Qf = b^2 * gfst_theodorsen (kf, a);
%! wf = 2*pi*fl.ff;
%! dd = det (-wf^2 * Mh + Kh - 0.5*rho*fl.Vf^2 * Qf) / det (Kh);
%! assert (abs (dd) < 1e-6);
%! % divergence, analytic: U_D / (b w_theta) = sqrt (mu r^2 / (2 (a + 1/2)))
%! assert (fl.divergence.V, sqrt (mu * r2 / (2 * (a + 0.5))), 1e-9);

%!test
%! % in vacuo limit: at low speed the roots tend to the uncoupled-structure ones
%! fl = gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, [1e-4 2e-4], 1e-9, b);
%! w = sort (sqrt (eig (Kh, Mh)));
%! assert (fl.freq_hz(:,1) * 2*pi, w, 1e-6);
%! assert (all (abs (fl.damping(:)) < 1e-6));

%!test
%! % no aerodynamic coupling: diagonal structure and purely damping aerodynamics
%! % (each mode gets -c k imag force) never flutters
%! n = 3; kk = linspace (0, 2, 12)';
%! Qd = zeros (n, n, numel (kk));
%! for j = 1:numel (kk)
%!   Qd(:,:,j) = diag (-1i * kk(j) * [0.5 1 2] - 0.1 * kk(j)^2);
%! end
%! fl = gfst_flutter_pk (diag ([1 2 1]), zeros (n), diag ([4 50 300]), kk, Qd, linspace (1, 200, 60), 1.2, 0.3);
%! assert (isnan (fl.Vf) && isnan (fl.ff));
%! assert (all (fl.damping(:) < 0));
%! assert (isnan (fl.divergence.V));
%! % with a destabilising aerodynamic stiffness on mode 2 it diverges, still no flutter
%! for j = 1:numel (kk)
%!   Qd(2,2,j) = Qd(2,2,j) + 0.02;
%! end
%! V = linspace (1, 200, 60);
%! fl = gfst_flutter_pk (diag ([1 2 1]), zeros (n), diag ([4 50 300]), kk, Qd, V, 1.2, 0.3);
%! assert (isnan (fl.Vf));
%! assert (fl.divergence.V, sqrt (2 * 50 / (0.02 * 1.2)), 1e-9);
%! assert (fl.divergence.shape, [0; 1; 0]);
%! % beyond it mode 2 has a real positive root
%! assert (abs (fl.s(2,end)) > 0 && abs (imag (fl.s(2,end))) < 1e-12 && real (fl.s(2,end)) > 0);

%!test
%! % mode tracking through a frequency crossing: uncoupled modes whose aerodynamic
%! % stiffness moves them through each other keep their own branches
%! kk = linspace (0, 3, 16)';
%! Qx = zeros (2, 2, numel (kk));
%! for j = 1:numel (kk)
%!   Qx(:,:,j) = diag ([-1, 1]);      % stiffens mode 1, softens mode 2
%! end
%! V = linspace (0.1, 2.4, 47); rho = 1; q = 0.5 * rho * V.^2;
%! fl = gfst_flutter_pk (eye (2), diag ([0.02 0.04]), diag ([1 4]), kk, Qx, V, rho, 1);
%! w1 = sqrt (1 + q - 0.01^2); w2 = sqrt (4 - q - 0.02^2);
%! assert (any (w1 > w2) && any (w1 < w2));   % the branches do cross
%! assert (2*pi*fl.freq_hz(1,:), w1, 1e-10);
%! assert (2*pi*fl.freq_hz(2,:), w2, 1e-10);
%! f = struct ('A0', diag ([-1 1]), 'A1', zeros (2), 'A2', zeros (2), 'D', zeros (2, 0), ...
%!             'E', zeros (0, 2), 'R', zeros (0));
%! fs = gfst_flutter_ss (eye (2), diag ([0.02 0.04]), diag ([1 4]), f, V, rho, 1);
%! assert (2*pi*fs.freq_hz, [w1; w2], 1e-10);

%!error <k must be strictly increasing> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.2 0.1], zeros (2,2,3), 1, 1, 1)
%!error <Qhh must be 2 x 2 x numel> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1 0.2], zeros (2,2,2), 1, 1, 1)
%!error <rho must be positive> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, -1.2, 1)
%!error <Khh must be 2 x 2> gfst_flutter_pk (eye (2), zeros (2), eye (3), [0 0.1], zeros (2,2,2), 1, 1, 1)
%!error <V must be strictly increasing> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), [2 1], 1, 1)
%!error <Mhh must be positive definite> gfst_flutter_pk (zeros (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, 1, 1)
%!error <Mhh must be positive definite> gfst_flutter_pk (-eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, 1, 1)
%!error <dynamic pressure> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, 1e308, 1)
