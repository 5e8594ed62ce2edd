% -*- texinfo -*-
% @deftypefn {} {@var{rfa} =} gfst_rfa (@var{k}, @var{Q}, 'roger', @var{lags})
% @deftypefnx {} {@var{rfa} =} gfst_rfa (@var{k}, @var{Q}, 'ms', @var{lags}, @var{name}, @var{value}, ...)
% @deftypefnx {} {@var{rfa} =} gfst_rfa (@var{res}, @var{method}, @var{lags}, @dots{})
% Rational function approximation of an aerodynamic matrix tabulated over
% reduced frequency (paper Eq. 32):
% @example
% Q(p) = A0 + A1 p + A2 p^2 + D (I p - R)^-1 E p,    p = s b / V  (= i k on the axis)
% @end example
%
% @var{k} (nk >= 2, >= 0, strictly increasing) and @var{Q} (nr x nc x nk, complex):
% square modal matrices or rectangular condensed ones (excitation x measurement).
% Instead of @var{k} and @var{Q}, an aerodynamic result @var{res} of @code{gfst_gaf},
% @code{gfst_dlm} or @code{gfst_condensed_aero} (fields @code{Q}, @code{k}, @code{b},
% @code{mach}) may be given; its @code{b} and @code{mach} are then kept in @var{rfa},
% so that @code{gfst_flutter_ss (mdl, rfa, V, rho)} needs no b.
% @var{lags} is the vector of lag roots (strictly negative, units of p) or their
% number; then the roots are spread over the k range as
% @code{r_l = -1.7 max(k) (l/(n+1))^2} (Karpel and Tiffany's rule).  With
% @code{'optimise', true} the roots (given or chosen) are adjusted by @code{fminsearch}
% within @code{min(k(k > 0)) <= -r <= 1.5 max(k)} to minimise the total error, root sets
% that would be ill-conditioned being penalised (minimum-state trials with at most 30
% passes, then the final fit with all of them).
%
% @table @asis
% @item @code{'roger'}
% Roger's form: one full nr x nc matrix per root, fitted by linear least squares
% (LAPACK dgels).  In the common fields, @code{D = [I I ...]}, @code{R = blkdiag(r_l I)}
% and @code{E} stacks the lag matrices: @code{nr*numel(lags)} states.
% @item @code{'ms'}
% Karpel's minimum-state form: @code{numel(lags)} states, D (nr x nlag) and
% E (nlag x nc) fitted by alternating least squares (D with E fixed, then E with D
% fixed), started from rank-one approximations of Roger's lag matrices; the
% weighted error never increases from one iteration to the next.
% @end table
%
% Options (name, value):
% @table @code
% @item 'exact_k0'
% true: the fit is exact at k = 0 (@code{A0 = real(Q(:,:,1))}; needs @code{k(1) = 0}).
% @item 'exact_at'
% a reduced frequency kc > 0 at which the fit is exact (Q there by spline in k when kc
% is not tabulated).
% @item 'weights'
% nr x nc (per element) or nr x nc x nk non-negative weights of the least squares.
% @item 'optimise'
% true to optimise the lag roots (default false).
% @item 'progress'
% with @code{'optimise'}: a progress line over the simplex iterations (at most the
% count shown; default: @code{gfst_options ('progress')}).
% @item 'maxiter', 'tol'
% minimum-state iteration limit (200) and relative error decrease to stop (1e-10).
% @code{'iterations'} is a deprecated alias of @code{'maxiter'}, @code{'optimize'} of
% @code{'optimise'} (a @code{gfst:deprecated} warning).
% @end table
%
% Fields of @var{rfa}: @code{A0, A1, A2} (nr x nc), @code{D} (nr x ns), @code{E}
% (ns x nc), @code{R} (ns x ns diagonal), @code{lags}, @code{method}, @code{k},
% @code{b} and @code{mach} (from @var{res}; NaN when fitted from @var{k}, @var{Q}),
% @code{rcond} (smallest reciprocal condition number, columns equilibrated, of
% the least-squares problems: a warning @code{gfst:illConditioned} is given below
% 1e-8), @code{iterations} (the minimum-state iterations done; @code{iters}, the same,
% is deprecated), and @code{err}, a struct with
% @code{element} (nr x nc weighted RMS error of each element relative to the RMS of
% that element's data), @code{max_abs} (nr x nc largest absolute error over k) and
% @code{total} (Frobenius norm of the weighted error over that of the weighted data).
% @seealso{gfst_rfa_eval, gfst_rfa_ss, gfst_flutter_ss}
% @end deftypefn

function rfa = gfst_rfa (k, Q, method, lags, varargin)
  fn = 'gfst_rfa';
  b = NaN;
  mach = NaN;
  if nargin >= 1 && isstruct (k)   % gfst_rfa (res, method, lags, ...)
    if nargin < 3
      gfst_usage ('gfst_rfa');
    end
    if nargin >= 4
      varargin = [{lags}, varargin];
    end
    lags = method;
    method = Q;
    res = k;
    [k, Q, b, mach] = gfst_aero_result ('unpack', fn, 'res', res);
    if ~isfield (res, 'mach')
      error ('gfst:badValue', '%s: res has no field ''mach'' (the RFA keeps it; make res with gfst_gaf, gfst_dlm or gfst_condensed_aero)', fn);
    end
  elseif nargin < 4
    gfst_usage ('gfst_rfa');
  end
  gfst_check (fn, 'k', k, 'real', 'finite', 'vector', 'nonnegative', 'increasing');
  k = k(:);
  nk = numel (k);
  if nk < 2
    error ('gfst:badSize', '%s: k must hold at least two reduced frequencies', fn);
  end
  gfst_check (fn, 'Q', Q, 'numeric', 'finite', 'nonempty');
  [nr, nc, nq] = size (Q);
  if ndims (Q) > 3 || nq ~= nk
    error ('gfst:badSize', '%s: Q must be nr x nc x numel(k) (%d), it is %s', fn, nk, ...
           mat2str (size (Q)));
  end
  gfst_check (fn, 'method', method, 'string');
  switch lower (method)
    case 'roger'
      imethod = 0;
    case {'ms', 'minimum-state', 'minstate'}
      imethod = 1;
    otherwise
      error ('gfst:badValue', '%s: method must be ''roger'' or ''ms''', fn);
  end
  opt = parse_options (fn, varargin, nr, nc, nk);
  gfst_check (fn, 'lags', lags, 'real', 'finite', 'vector');
  if isscalar (lags) && lags >= 0
    if lags ~= round (lags)
      error ('gfst:badValue', '%s: lags must be a count (integer >= 0) or strictly negative roots', fn);
    end
    nl = lags;
    % the least-squares matrix: 2 nk rows per element, 3 + nl columns (Roger: x nr states)
    gfst_mem_check (fn, sprintf ('the fit with %g lag states', nl), 16 * numel (Q) * (3 + nl) * size (Q, 1));
    roots = -1.7 * max (k) * ((1:nl)' / (nl + 1)).^2;
    optimise = opt.optimise;
  else
    if any (lags >= 0)
      error ('gfst:badValue', '%s: lags must be strictly negative lag roots (or their number)', fn);
    end
    roots = lags(:);
    % equal given roots make equal least-squares columns (the optimiser's own
    % search may still meet at a bound: rcond and gfst:illConditioned tell)
    rs = sort (roots);
    j = find (diff (rs) <= 1e-12 * abs (rs(2:end)), 1);
    if ~isempty (j)
      error ('gfst:badValue', '%s: lag roots must be distinct (two are %g)', fn, rs(j));
    end
    optimise = opt.optimise;
  end

  Q0 = [];
  if opt.exact_k0
    if k(1) ~= 0
      error ('gfst:badValue', '%s: exact_k0 needs k(1) = 0', fn);
    end
    Q0 = real (Q(:,:,1));
  end
  Qc = [];
  kc = 0;
  if ~isempty (opt.exact_at)
    kc = opt.exact_at;
    [dk, iq] = min (abs (k - kc));
    if dk <= 1e-12 * max (k)
      Qc = Q(:,:,iq);
    else
      Qc = reshape (interp1 (k, reshape (permute (Q, [3 1 2]), nk, []), kc, 'spline'), nr, nc);
    end
  end
  W = [];
  if ~isempty (opt.weights)
    W = reshape (opt.weights .* ones (nr, nc, nk), nr, nc * nk);
  end

  if optimise && ~isempty (roots)
    % Nelder-Mead on log|r|, kept in the k range by clipping plus a penalty; minimum-state
    % trials run at most 30 passes; ill-conditioned root sets are penalised.
    oe = opt;
    oe.maxiter = min (opt.maxiter, 30);
    kpos = k(k > 0);
    bnd = log ([kpos(1), 1.5 * max(k)]);
    obj = @(x) fit_error (k, Q, imethod, x, bnd, Q0, kc, Qc, W, oe, nr, nc);
    x0 = min (max (log (-roots(:)), bnd(1)), bnd(2));
    o = optimset ('TolX', 1e-3, 'TolFun', 1e-6 * obj (x0), 'MaxFunEvals', 60 * numel (roots) + 60, ...
                  'MaxIter', 60 * numel (roots) + 60, 'Display', 'off');
    h = gfst_progress ('start', fn, o.MaxIter, opt.progress, 'iterations (at most)');
    if h.on
      o = optimset (o, 'OutputFcn', @(x, ov, state) progress_out (h, ov, state));
    end
    x = fminsearch (obj, x0, o);
    gfst_progress ('done', h);
    roots = -sort (exp (min (max (x(:), bnd(1)), bnd(2))), 'descend');
  end
  rfa = fit_once (k, Q, imethod, roots, Q0, kc, Qc, W, opt, nr, nc);
  rfa.b = b;
  rfa.mach = mach;
  if rfa.rcond < 1e-8
    warning ('gfst:illConditioned', ...
             '%s: the lag roots make the least squares ill-conditioned (rcond %.2g); use fewer or better separated roots', ...
             fn, rfa.rcond);
  end
end

function e = fit_error (k, Q, imethod, x, bnd, Q0, kc, Qc, W, opt, nr, nc)
  xc = min (max (x(:), bnd(1)), bnd(2));
  r = fit_once (k, Q, imethod, -sort (exp (xc), 'descend'), Q0, kc, Qc, W, opt, nr, nc);
  e = r.err.total * max (1, 1e-8 / max (r.rcond, realmin)) * (1 + sum (abs (x(:) - xc)));
end

function rfa = fit_once (k, Q, imethod, roots, Q0, kc, Qc, W, opt, nr, nc)
  copt = struct ('method', imethod, 'Q0', Q0, 'kc', kc, 'Qc', Qc, 'weights', W, ...
                 'maxiter', opt.maxiter, 'tol', opt.tol);
  [A0, A1, A2, D, E, Rd, rc, it] = gfst_rfa_mex (k, Q, roots, copt);
  methods = {'roger', 'ms'};
  rfa.method = methods{imethod + 1};
  rfa.A0 = A0;
  rfa.A1 = A1;
  rfa.A2 = A2;
  rfa.D = D;
  rfa.E = E;
  rfa.R = diag (Rd);
  rfa.lags = roots(:);
  rfa.k = k;
  rfa.rcond = rc;
  rfa.iterations = it;
  rfa.iters = it;   % deprecated: the same as rfa.iterations
  Qf = gfst_rfa_eval (rfa, k);
  if isempty (W)
    w = ones (size (Q));
  else
    w = reshape (W, size (Q));
  end
  dif = w .* (Qf - Q);
  dat = w .* Q;
  se = sqrt (sum (abs (dif).^2, 3));
  sd = sqrt (sum (abs (dat).^2, 3));
  rfa.err.element = se ./ max (sd, 1e-6 * max (sd(:)) + realmin);
  rfa.err.max_abs = max (abs (Qf - Q), [], 3);
  rfa.err.total = norm (dif(:)) / max (norm (dat(:)), realmin);
  for f = {'A0', 'A1', 'A2', 'D', 'E'}
    gfst_finite_out ('gfst_rfa', ['rfa.' f{1}], rfa.(f{1}));
  end
  gfst_finite_out ('gfst_rfa', 'rfa.err', [rfa.err.element(:); rfa.err.total]);
end

function opt = parse_options (fn, args, nr, nc, nk)
  % 'optimize' and 'iterations' are deprecated names of 'optimise' and 'maxiter'
  opt = gfst_opts (fn, struct ('exact_k0', false, 'exact_at', [], 'weights', [], 'optimise', false, ...
                               'maxiter', 200, 'tol', 1e-10, 'progress', []), args, ...
                   {'optimize', 'optimise'; 'iterations', 'maxiter'});
  gfst_check (fn, 'exact_k0', opt.exact_k0, 'logical');
  opt.exact_k0 = logical (opt.exact_k0);
  if ~isempty (opt.exact_at)
    gfst_check (fn, 'exact_at', opt.exact_at, 'real', 'finite', 'scalar', 'positive');
  end
  v = opt.weights;
  if ~isempty (v)
    gfst_check (fn, 'weights', v, 'real', 'finite', 'nonnegative');
    if ~(isequal (size (v), [nr nc]) || isequal (size (v), [nr nc nk]) || (nk == 1 && isequal (size (v), [nr nc])))
      error ('gfst:badSize', '%s: weights must be nr x nc or nr x nc x numel(k)', fn);
    end
  end
  gfst_check (fn, 'optimise', opt.optimise, 'logical');
  opt.optimise = logical (opt.optimise);
  gfst_check (fn, 'maxiter', opt.maxiter, 'real', 'scalar', 'integer', 'range', [1 1e6]);
  gfst_check (fn, 'tol', opt.tol, 'real', 'scalar', 'finite', 'positive');
end

function stop = progress_out (h, ov, state)
  stop = false;
  if strcmp (state, 'iter')
    gfst_progress ('update', h, ov.iteration);
  end
end

%!shared k, Qex, A0, A1, A2, D, E, r
%! % data from a known minimum-state function, 3 x 2, two lag states
%! k = linspace (0, 1.5, 16)';
%! A0 = [1 -2; 0.5 3; -1 0.2]; A1 = [0.3 0.1; -0.2 0.4; 0.05 -0.6]; A2 = [-0.1 0.02; 0.03 -0.2; 0.1 0.05];
%! D = [1 0.5; -0.3 2; 0.7 -1]; E = [0.4 -1.1; 2 0.3]; r = [-0.2; -0.9];
%! Qex = zeros (3, 2, numel (k));
%! for j = 1:numel (k)
%!   p = 1i * k(j);
%!   Qex(:,:,j) = A0 + A1*p + A2*p^2 + D * ((p*eye (2) - diag (r)) \ E) * p;
%! end

%!test
%! % Roger with the true roots reproduces a minimum-state function exactly
%! f = gfst_rfa (k, Qex, 'roger', r);
%! assert (f.err.total < 1e-12);
%! assert (f.A0, A0, 1e-10); assert (f.A1, A1, 1e-10); assert (f.A2, A2, 1e-10);
%! assert (size (f.D), [3 6]); assert (size (f.E), [6 2]);
%! assert (f.D(:,1:3) * f.E(1:3,:), D(:,1) * E(1,:), 1e-10);
%! Qf = gfst_rfa_eval (f, k);
%! assert (max (abs (Qf(:) - Qex(:))) < 1e-10);

%!test
%! % minimum state with the true roots: exact, and D E rank-one terms recovered
%! f = gfst_rfa (k, Qex, 'ms', r);
%! assert (f.err.total < 1e-10);
%! assert (f.A0, A0, 1e-8); assert (f.A2, A2, 1e-8);
%! assert (f.D(:,2) * f.E(2,:), D(:,2) * E(2,:), 1e-8);
%! assert (size (f.R), [2 2]);

%!test
%! % .iterations counts the minimum-state iterations ('maxiter' limits them); .iters is
%! % its deprecated copy; 'iterations' is the deprecated name of 'maxiter'
%! f = gfst_rfa (k, Qex, 'ms', [-0.5], 'maxiter', 1);
%! assert (f.iterations, 1);
%! assert (f.iters, f.iterations);
%! g = gfst_rfa (k, Qex, 'roger', [-0.5]);
%! assert (g.iterations, 0);
%! lastwarn ('');
%! evalc ('h = gfst_rfa (k, Qex, ''ms'', [-0.5], ''iterations'', 1);');
%! [~, id] = lastwarn ();
%! assert (id, 'gfst:deprecated');
%! assert (h.D, f.D, 0);

%!test
%! % constraints: exact at k = 0 and at kc, even with roots that do not fit exactly
%! f = gfst_rfa (k, Qex, 'ms', [-0.5], 'exact_k0', true, 'exact_at', 0.7);
%! assert (f.A0, real (Qex(:,:,1)), 1e-12);
%! p = 1i * 0.7; Qc = A0 + A1*p + A2*p^2 + D * ((p*eye (2) - diag (r)) \ E) * p;
%! assert (gfst_rfa_eval (f, 0.7), Qc, 1e-10);
%! assert (f.err.total > 1e-6);   % one lag state cannot be exact
%! g = gfst_rfa (k, Qex, 'roger', [-0.5], 'exact_at', 0.8);
%! assert (gfst_rfa_eval (g, k(9)), Qex(:,:,9), 1e-10);
%! % between table points the target is the not-a-knot spline of the data
%! g = gfst_rfa (k, Qex, 'ms', [-0.5], 'exact_at', 0.75);
%! Qs = zeros (3, 2);
%! for i = 1:6
%!   Qs(i) = interp1 (k, squeeze (Qex(mod (i-1, 3) + 1, ceil (i/3), :)), 0.75, 'spline');
%! end
%! assert (gfst_rfa_eval (g, 0.75), Qs, 1e-10);

%!test
%! % both constraints at once (the quadratic part is then fixed by the lag terms)
%! for m = {'roger', 'ms'}
%!   f = gfst_rfa (k, Qex, m{1}, [-0.35; -1.4], 'exact_k0', true, 'exact_at', 1.1);
%!   assert (f.A0, real (Qex(:,:,1)), 1e-12);
%!   assert (gfst_rfa_eval (f, 1.1), Qex(:,:,12), 1e-10);
%!   assert (f.err.total < 0.05);
%! end
%! % no lag roots: the quadratic least-squares fit, checked against Octave's backslash
%! f = gfst_rfa (k, Qex, 'ms', 0);
%! B = [ones(16,1), zeros(16,1), -k.^2; zeros(16,1), k, zeros(16,1)];
%! y = squeeze (Qex(2,1,:));
%! x = B \ [real(y); imag(y)];
%! assert ([f.A0(2,1); f.A1(2,1); f.A2(2,1)], x, 1e-10);
%! assert (size (f.D), [3 0]);

%!test
%! % more minimum-state iterations never increase the error; weights steer the fit
%! f1 = gfst_rfa (k, Qex, 'ms', [-0.3; -1.5], 'maxiter', 1);
%! f5 = gfst_rfa (k, Qex, 'ms', [-0.3; -1.5], 'maxiter', 5);
%! fx = gfst_rfa (k, Qex, 'ms', [-0.3; -1.5]);
%! assert (f5.err.total <= f1.err.total * (1 + 1e-12));
%! assert (fx.err.total <= f5.err.total * (1 + 1e-12));
%! w = ones (3, 2); w(2,1) = 100;
%! fw = gfst_rfa (k, Qex, 'ms', [-0.3; -1.5], 'weights', w);
%! assert (fw.err.element(2,1) < fx.err.element(2,1));

%!test
%! % a lag count: roots chosen (and optimised) over the k range
%! f = gfst_rfa (k, Qex, 'ms', 2);
%! assert (all (f.lags < 0) && numel (f.lags) == 2);
%! g = gfst_rfa (k, Qex, 'ms', 2, 'optimise', true);
%! assert (g.err.total < f.err.total);
%! assert (g.err.total < 1e-3);
%! % 'progress': the same roots, one line over the simplex iterations
%! out = evalc ('gp = gfst_rfa (k, Qex, ''ms'', 2, ''optimise'', true, ''progress'', true);');
%! assert (gp.lags, g.lags);
%! assert (~isempty (regexp (out, 'gfst_rfa: iterations \(at most\) [0-9]+/[0-9]+ \(100%\), done in', 'once')));

%!test
%! % nearly coincident roots: warning, and the fit is still reported
%! warning ('off', 'gfst:illConditioned', 'local');
%! f = gfst_rfa (k, Qex, 'roger', [-0.4; -0.4*(1 + 1e-10)]);
%! assert (f.rcond < 1e-8);
%! g = gfst_rfa (k, Qex, 'roger', [-0.4; -1.2]);
%! assert (g.rcond > 1e-6);
%! warning ('error', 'gfst:illConditioned', 'local');
%! id = '';
%! try
%!   gfst_rfa (k, Qex, 'roger', [-0.4; -0.4*(1 + 1e-10)]);
%! catch e
%!   id = e.identifier;
%! end
%! assert (id, 'gfst:illConditioned');

%!error <res must be an aerodynamic result with fields Q, k and b> gfst_rfa (struct ('Q', ones (2,2,3)), 'roger', -0.1)
%!error <k must be strictly increasing> gfst_rfa ([0 0.2 0.1], ones (2,2,3), 'roger', -0.1)
%!error <Q must be nr x nc x numel> gfst_rfa ([0 0.1 0.2], ones (2,2,2), 'roger', -0.1)
%!error <strictly negative> gfst_rfa ([0 0.1 0.2], ones (2,2,3), 'roger', [-0.1 0.2])
%!error <strictly negative> gfst_rfa ([0 0.1 0.2], ones (2,2,3), 'ms', 0.5)
%!error <method must be> gfst_rfa ([0 0.1 0.2], ones (2,2,3), 'pade', -0.1)
%!error <exact_k0 needs k\(1\) = 0> gfst_rfa ([0.1 0.2 0.3], ones (2,2,3), 'ms', -0.1, 'exact_k0', true)
%!error <weights must be> gfst_rfa ([0 0.1 0.2], ones (2,2,3), 'ms', -0.1, 'weights', ones (3,3))
%!error <need at least> gfst_rfa ([0 0.1], ones (2,2,2), 'roger', [-0.1 -0.2 -0.3])
%!error <res.b must be positive> gfst_rfa (struct ('Q', ones (2,2,3), 'k', [0 0.1 0.2], 'b', -1, 'mach', 0), 'roger', -0.1)
%!error <res.b must be real> gfst_rfa (struct ('Q', ones (2,2,3), 'k', [0 0.1 0.2], 'b', 'x', 'mach', 0), 'roger', -0.1)
%!error <res.mach must be finite> gfst_rfa (struct ('Q', ones (2,2,3), 'k', [0 0.1 0.2], 'b', 1, 'mach', NaN), 'roger', -0.1)
%!error <res.mach must be real> gfst_rfa (struct ('Q', ones (2,2,3), 'k', [0 0.1 0.2], 'b', 1, 'mach', {{0}}), 'roger', -0.1)
%!error <res has no field 'mach'> gfst_rfa (struct ('Q', ones (2,2,3), 'k', [0 0.1 0.2], 'b', 1), 'roger', -0.1)
%!error <lag roots must be distinct> gfst_rfa ([0 0.1 0.2 0.3], ones (2,2,4), 'roger', [-0.2; -0.2])
%!error <lag roots must be distinct> gfst_rfa ([0 0.1 0.2 0.3], ones (2,2,4), 'roger', [-0.2; -0.2 * (1 + 1e-14)])
%!error <underdetermined> gfst_rfa ([0 0.1], ones (2,2,2), 'ms', [-0.1 -0.2 -0.3 -0.4])
%!error <exact_k0 must be true or false> gfst_rfa ([0 0.1 0.2], ones (2,2,3), 'roger', -0.1, 'exact_k0', Inf)
%!error <exact_k0 must be true or false> gfst_rfa ([0 0.1 0.2], ones (2,2,3), 'roger', -0.1, 'exact_k0', 1 + 0.5i)
%!error <maxiter must lie in> gfst_rfa ([0 0.1 0.2], ones (2,2,3), 'roger', -0.1, 'maxiter', 1e308)
%!test
%! % two distinct lag roots 1e-6 apart are a legal (if ill-conditioned) choice
%! r = gfst_rfa ([0 0.1 0.2 0.3 0.5], ones (2,2,5), 'roger', [-0.2; -0.2 * (1 + 1e-6)]);
%! assert (numel (r.lags), 2);

