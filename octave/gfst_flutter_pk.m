% -*- texinfo -*-
% @deftypefn  {} {@var{fl} =} gfst_flutter_pk (@var{Mhh}, @var{Chh}, @var{Khh}, @var{k}, @var{Qhh}, @var{V}, @var{rho}, @var{b})
% @deftypefnx {} {@var{fl} =} gfst_flutter_pk (@var{mdl}, @var{aero}, @var{V}, @var{rho})
% @deftypefnx {} {@var{fl} =} gfst_flutter_pk (@dots{}, @var{name}, @var{value}, @dots{})
% Flutter by the p-k method on aerodynamic matrices tabulated over reduced frequency.
%
% The aeroelastic equations are
% @code{Mhh q'' + Chh q' + Khh q = qinf Qhh(k) q}, @code{qinf = rho V^2 / 2},
% @code{k = w b / V}.  @var{Qhh} (n x n x nk) is interpolated in @var{k} by a
% not-a-knot cubic spline per element (as @code{interp1 (..., 'spline')}).  For
% each velocity and mode the root s solves
% @example
% det (s^2 Mhh + s (Chh - qinf (b/V) imag(Qhh(k))/k) + Khh - qinf real(Qhh(k))) = 0,
% k = imag(s) b / V
% @end example
% (on the imaginary axis this is the flutter matrix
% @code{-w^2 Mhh + i w Chh + Khh - qinf Qhh(k)}; near k = 0, imag(Qhh)/k is taken at
% k = 1e-4 max(k)).
%
% The second form takes the modal model @var{mdl} of @code{gfst_modal} (fields
% @code{Mq}, @code{Kq} and, if present, @code{Cq}) and the aerodynamic result
% @var{aero} of @code{gfst_gaf}, @code{gfst_dlm} or @code{gfst_condensed_aero}
% (fields @code{Q}, @code{k}, @code{b}), so that b is not passed again.
%
% Options (name-value pairs):
% @table @code
% @item method
% @code{'track'} (default): every mode starts from the eigenproblem at the lowest
% speed; its root is then followed over V by a predictor (quadratic extrapolation
% of the last speeds taken) and Newton iteration on the determinant above, whose
% derivative @code{det(F) tr(F^-1 dF)} comes from one LU per iteration (dQ/dk from
% the splines).  The speed step is halved while Newton fails or a root would come
% nearer another than a quarter (from its prediction) or a half (from its last
% value) of their distance to the nearest other root (the other modes' roots, every
% root's conjugate and the real roots, untracked ones included), so roots do not swap
% where frequencies come close nor reach the real axis within a step.
% The roots are those of @code{'eig'} (to about 1e-10).
% @code{'eig'}: at every speed and mode the eigenvalues of
% @code{[0, I; -Mhh\(Khh - qinf real(Qhh)), -Mhh\(Chh - qinf (b/V) imag(Qhh)/k)]} are
% iterated until k converges, each mode taking the root nearest a linear prediction
% in V (on a coarse V grid roots can switch between modes).
% @item progress
% true: print one updating progress line over the speeds, with the time left
% (@code{'track'} only; default: @code{gfst_options ('progress')})
% @end table
% The heavy loop runs in C (LAPACK zgetrf or dgeev).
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
% the lowest velocity at which a mode's damping leaves the neutral band
% @code{|g| <= 1e-9} to positive with a non-zero frequency, refined between grid
% points by the Illinois method (by bisection where the mode is neutral below, e.g.
% undamped before a coalescence: no decision on the sign of a rounding-size g), its
% frequency (Hz) and mode index; NaN (0) if none in the range
% @item divergence
% struct with @code{V} (lowest positive divergence speed, from
% @code{det(Khh - qinf real(Qhh(0))) = 0}; NaN if none), @code{qinf} and @code{shape}
% @item nfail
% number of (mode, V) points whose k iteration did not converge
% @item solver
% the method used, @code{'track'} or @code{'eig'}
% @item steps
% the speeds actually taken (row, at most the first 64 numel(V); with @code{'eig'}
% the grid @var{V})
% @item followed
% n x 1 logical: the mode never crossed a branch point, a double root where which
% root it continues on is a choice and not continuity: a complex pair meeting on the
% real axis, or two roots coalescing (or, rarely, Newton failing at the smallest
% step).  There the step shrinks to 1e-6 of the grid step and the mode continues by
% the k iteration, by one rule: of the roots as near its last root, it takes the
% least stable (largest real part), so past a pair meeting on the real axis a mode
% follows the real root that shows divergence (the other real root is not tracked;
% @code{'eig'} applies the same rule).  All true with @code{'eig'}
% @end table
%
% Example (FE modes @var{mdl}, DLM mesh @var{mesh}, mode shapes @var{Phi} at points @var{xy}):
% @example
% [~, aero] = gfst_gaf (mesh, 0, [0, logspace(-2, 0.7, 30)], 0.375, xy, Phi);
% fl = gfst_flutter_pk (mdl, aero, 100:2:900, 1.225, 'progress', true);
% gfst_plot_vg (fl);
% @end example
% @seealso{gfst_flutter_ss, gfst_plot_vg, gfst_theodorsen, gfst_modal, gfst_gaf}
% @end deftypefn

function fl = gfst_flutter_pk (varargin)
  fn = 'gfst_flutter_pk';
  if nargin >= 1 && isstruct (varargin{1})
    if nargin < 4
      gfst_usage (fn);
    end
    [Mhh, Chh, Khh] = gfst_mdl_mck (fn, varargin{1});
    [k, Qhh, b] = gfst_aero_result ('unpack', fn, 'aero', varargin{2});
    [V, rho] = varargin{3:4};
    args = varargin(5:end);
  else
    if nargin < 8
      gfst_usage (fn);
    end
    [Mhh, Chh, Khh, k, Qhh, V, rho, b] = varargin{1:8};
    args = varargin(9:end);
  end
  o = gfst_opts (fn, struct ('method', 'track', 'progress', []), args);
  if ~ischar (o.method) || ~any (strcmpi (o.method, {'track', 'eig'}))
    error ('gfst:badValue', '%s: method must be ''track'' or ''eig''', fn);
  end
  track = strcmpi (o.method, 'track');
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
  if isempty (o.progress)
    o.progress = gfst_options ('progress');   % the session default
  end
  gfst_check (fn, 'progress', o.progress, 'logical');
  h = gfst_progress ('start', fn, numel (V), track && o.progress, 'speeds');
  cb = [];
  if h.on
    cb = @(i) gfst_progress ('update', h, i);
  end
  [sr, si, Vf, ff, mode, nfail, followed, steps] = gfst_flutter_pk_mex (full (Mhh), full (Chh), ...
      full (Khh), k, complex (Qhh), V(:), rho, b, struct ('track', track, 'progress', cb));
  gfst_progress ('done', h);
  s = complex (sr, si);
  Q0 = real (reshape (interp1 (k, reshape (permute (Qhh, [3 1 2]), nk, []), 0, 'spline', 'extrap'), n, n));
  fl = gfst_flutter_result ('pk', s, V, Vf, ff, mode, Khh, Q0, rho);
  fl.nfail = nfail;
  fl.solver = lower (o.method);
  fl.steps = steps;
  fl.followed = followed ~= 0;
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

%!test
%! % 'track' (default) and 'eig' solve the same equation: equal roots on the typical
%! % section, also where the plunge pair meets on the real axis (V = 2.26)
%! ft = gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V, rho, b);
%! fe = gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V, rho, b, 'method', 'eig');
%! assert (ft.solver, 'track');
%! assert (fe.solver, 'eig');
%! assert (ft.s, fe.s, 1e-8 * max (abs (fe.s(:))));
%! assert (ft.Vf, fe.Vf, 1e-10 * fe.Vf);
%! assert (ft.ff, fe.ff, 1e-10 * fe.ff);
%! assert (fe.steps, V);
%! assert (ft.steps(1), V(1));
%! assert (ft.steps(end), V(end));
%! assert (all (ismember (V, ft.steps)) && all (diff (ft.steps) > 0));
%! assert (ft.followed, [false; true]);   % the plunge root passed the branch point
%! assert (fe.followed, [true; true]);

%!test
%! % close frequencies: two modes whose frequencies would cross, weakly coupled
%! % (veering, the nearest gap 0.01 rad/s).  On a coarse grid the tracked roots equal
%! % those tracked on a 20 times finer one (continuous curves); the 'eig' roots of
%! % the two modes switch where the frequencies meet.
%! kk = linspace (0, 3, 16)';
%! Qx = repmat ([-1 0.002; 0.002 1], [1 1 numel(kk)]);
%! Cx = diag ([0.03 0.03]); Kx = diag ([1 4]);
%! Vc = linspace (0.1, 2.4, 24); Vfine = linspace (0.1, 2.4, 461);
%! tf = gfst_flutter_pk (eye (2), Cx, Kx, kk, Qx, Vfine, 1, 1);
%! tc = gfst_flutter_pk (eye (2), Cx, Kx, kk, Qx, Vc, 1, 1);
%! ec = gfst_flutter_pk (eye (2), Cx, Kx, kk, Qx, Vc, 1, 1, 'method', 'eig');
%! sf = tf.s(:, 1:20:end);
%! assert (tc.s, sf, 1e-9);
%! assert (all (tc.followed));
%! assert (numel (tc.steps) > numel (Vc));   % the step was shrunk near the veering
%! % tracked: mode 1 stays the lower frequency (veering); 'eig': mode 1 takes the root of mode 2 beyond
%! assert (all (tc.freq_hz(1,:) < tc.freq_hz(2,:)));
%! j = find (ec.freq_hz(1,:) > ec.freq_hz(2,:));
%! assert (~isempty (j) && j(1) > 1);
%! assert (ec.s(:, 1:j(1)-1), sf(:, 1:j(1)-1), 1e-9);
%! assert (ec.s(:, j), sf([2 1], j), 1e-9);
%! % 'eig' crosses over on the fine grid as well
%! ef = gfst_flutter_pk (eye (2), Cx, Kx, kk, Qx, Vfine, 1, 1, 'method', 'eig');
%! assert (ef.s(:, end), tf.s([2 1], end), 1e-9);

%!test
%! % 20-mode clamped trapezoidal plate (12 x 6 plate elements, 6 x 6 doublet-lattice
%! % boxes), modes 18 and 19 (1476 and 1486 Hz) close: the tracked roots on 12 speeds
%! % equal those on a 16 times finer grid; the 'eig' roots of 18 and 19 switch
%! fe = gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 12, 6);
%! fe = gfst_fe_clamp (fe, 'edge', 1);
%! [Mp, Kp] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (Mp, Kp, 20, 0.01);
%! W = gfst_fe_interp (fe, mdl.Phi, fe.nodes);
%! panel = struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 6, 'nchord', 6);
%! kp = [0, logspace(-2, log10 (5), 20)]';
%! [~, aero] = gfst_gaf (gfst_aero_mesh (panel), 0, kp, 0.375, fe.nodes, W(1:3:end, :));
%! Vc = linspace (50, 1500, 12); Vfine = linspace (50, 1500, 177);
%! tf = gfst_flutter_pk (mdl, aero, Vfine, 1.225);
%! tc = gfst_flutter_pk (mdl, aero, Vc, 1.225);
%! ec = gfst_flutter_pk (mdl, aero, Vc, 1.225, 'method', 'eig');
%! sf = tf.s(:, 1:16:end);
%! assert (tc.s, sf, 1e-9 * max (abs (sf(:))));
%! assert (tc.Vf, tf.Vf, 1e-9 * tf.Vf);
%! assert (ec.Vf, tf.Vf, 1e-9 * tf.Vf);
%! % followed: never crossed a branch point.  Modes 1 and 2 reach the real axis (mode 1
%! % between 1030.8 and 1031 m/s, from the k = 0 eigenvalues; mode 2 diverges), the
%! % others stay oscillatory
%! assert (tc.followed, all (abs (imag (tc.s)) > 1e-9 * abs (tc.s), 2));
%! assert (tc.followed, [false; false; true(18, 1)]);
%! assert (imag (tc.s(1, 8)) > 1 && all (imag (tc.s(1, 9:end)) == 0));
%! % past it mode 1 follows the less stable real root of its pair: the larger of the two
%! % real eigenvalues of the k = 0 matrix near it (QI/k at k = 1e-4 max(k))
%! n = 20; q = 0.5 * 1.225 * Vc(9)^2; nk = numel (kp);
%! Qt = reshape (permute (aero.Q, [3 1 2]), nk, []);
%! QR = real (reshape (interp1 (kp, Qt, 0, 'spline'), n, n));
%! QI = imag (reshape (interp1 (kp, Qt, 1e-4 * kp(end), 'spline'), n, n)) / (1e-4 * kp(end));
%! A = [zeros(n), eye(n); -mdl.Mq \ (mdl.Kq - q * QR), -mdl.Mq \ (mdl.Cq - q * (aero.b / Vc(9)) * QI)];
%! e = eig (A); e = sort (real (e(imag (e) == 0 & abs (e - tc.s(1, 9)) < 300)));
%! assert (numel (e), 2);
%! assert (tc.s(1, 9), e(2), 1e-9 * abs (e(2)));
%! assert (ec.s(18:19, 1:2), sf(18:19, 1:2), 1e-8 * abs (sf(19,1)));
%! assert (ec.s(18:19, 3:end), sf([19 18], 3:end), 1e-8 * abs (sf(19,1)));
%! assert (abs (ec.s(18,3) - ec.s(18,2)) > 10 * abs (tc.s(18,3) - tc.s(18,2)));

%!test
%! % the modal-model form with an aerodynamic result struct equals the matrix form
%! mdl = struct ('Mq', Mh, 'Kq', Kh);
%! aero = struct ('Q', Q, 'k', k, 'b', b, 'mach', 0);
%! f1 = gfst_flutter_pk (mdl, aero, V, rho);
%! f2 = gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V, rho, b);
%! assert (f1.s, f2.s, 0);
%! assert (f1.Vf, f2.Vf, 0);
%! mdl.Cq = 0.01 * Kh;
%! f3 = gfst_flutter_pk (mdl, aero, V, rho, 'method', 'eig');
%! f4 = gfst_flutter_pk (Mh, 0.01 * Kh, Kh, k, Q, V, rho, b, 'method', 'eig');
%! assert (f3.s, f4.s, 0);

%!test
%! % 'progress': one line rewritten per speed, ending with the total time
%! out = evalc ('fl = gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V(1:5), rho, b, ''progress'', true);');
%! lines = strtrim (strsplit (out, char (13)));
%! assert (lines{2}, 'gfst_flutter_pk: speeds 0/5 (0%)');
%! assert (~isempty (regexp (lines{4}, '^gfst_flutter_pk: speeds 2/5 \(40%\), about [0-9.]+ s left$', 'once')));
%! assert (~isempty (regexp (lines{end}, '^gfst_flutter_pk: speeds 5/5 \(100%\), done in [0-9.]+ s$', 'once')));
%! assert (fl.s, gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V(1:5), rho, b).s);
%! assert (evalc ('gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V(1:5), rho, b);'), '');

%!error <method must be 'track' or 'eig'> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, 1, 1, 'method', 'k')
%!error <unknown option 'metod'> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, 1, 1, 'metod', 'eig')
%!error <mdl must be a modal model> gfst_flutter_pk (struct ('M', 1), struct ('Q', 0, 'k', 0, 'b', 1), 1, 1)
%!error <aero must be an aerodynamic result with fields Q, k and b> gfst_flutter_pk (struct ('Mq', 1, 'Kq', 1), struct ('Q', 0, 'k', 0), 1, 1)
%!error <wrong number of arguments> gfst_flutter_pk (struct ('Mq', 1, 'Kq', 1), struct ('Q', 0, 'k', 0, 'b', 1), 1)

%!error <k must be strictly increasing> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.2 0.1], zeros (2,2,3), 1, 1, 1)
%!error <Qhh must be 2 x 2 x numel> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1 0.2], zeros (2,2,2), 1, 1, 1)
%!error <rho must be positive> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, -1.2, 1)
%!error <Khh must be 2 x 2> gfst_flutter_pk (eye (2), zeros (2), eye (3), [0 0.1], zeros (2,2,2), 1, 1, 1)
%!error <V must be strictly increasing> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), [2 1], 1, 1)
%!error <Mhh must be positive definite> gfst_flutter_pk (zeros (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, 1, 1)
%!error <Mhh must be positive definite> gfst_flutter_pk (-eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, 1, 1)
%!error <dynamic pressure> gfst_flutter_pk (eye (2), zeros (2), eye (2), [0 0.1], zeros (2,2,2), 1, 1e308, 1)

%!test
%! % a k table that starts above the roots' k (Q extrapolated below it): a mode past its
%! % branch point stays on the k iteration instead of halving every later grid step down
%! % to 1e-6 of it (704 steps and ~60 s before; 49 steps now)
%! a = -1/5; xt = 0.1; mu = 20; r2 = 6/25; sig = 2/5; m = mu * pi;
%! Mh = m * [1 xt; xt r2];  Kh = m * diag ([sig^2, r2]);
%! k0 = [0, logspace(-2, log10 (2), 12)]';
%! k = k0 + 0.5;
%! fl = gfst_flutter_pk (Mh, zeros (2), Kh, k, gfst_theodorsen (k0, a), linspace (0.5, 3, 11), 1, 1);
%! assert (numel (fl.steps) < 100);
%! assert (~all (fl.followed));
%! assert (all (isfinite (fl.s(:))));
