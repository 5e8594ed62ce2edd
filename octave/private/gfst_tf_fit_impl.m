function fit = gfst_tf_fit_impl (fn, hname, f, H, band, order, args)
% fit = gfst_tf_fit_impl (fn, hname, f, H, band, order, args): the body of gfst_tf_fit
% (see its help), with errors naming function FN and the FRF argument HNAME.
  % Valid arguments pass one cheap test each; anything else goes through gfst_check for
  % its error message (its general loop would be a tenth of a small fit's time).
  if ~(isa (f, 'double') && isreal (f) && isvector (f) && ~issparse (f) && f(1) >= 0 ...
       && all (diff (f(:)) > 0) && isfinite (f(end)))
    gfst_check (fn, 'f', f, 'real', 'finite', 'vector', 'nonempty', 'nonnegative', 'increasing');
  end
  f = f(:);
  gfst_warn_units (fn, 'hz', 'f', f);
  nf = numel (f);
  if ~isnumeric (H)
    error ('gfst:badType', '%s: %s must be numeric', fn, hname);
  end
  if isvector (H) && numel (H) == nf && ndims (H) == 2
    H = reshape (H, 1, 1, nf);
  end
  if size (H, 3) ~= nf || ndims (H) > 3
    error ('gfst:badSize', '%s: %s must be ny x nu x %d (one page per frequency of f)', fn, hname, nf);
  end
  if ~all (isfinite (H(:)))
    gfst_check (fn, hname, H, 'finite');
  end
  if ~(isa (band, 'double') && isreal (band) && numel (band) == 2 && band(1) >= 0 ...
       && band(2) > band(1) && isfinite (band(2)))
    gfst_check (fn, 'band', band, 'real', 'finite', 'numel', 2, 'nonnegative', 'increasing');
  end
  if band(1) < f(1) || band(2) > f(end)
    error ('gfst:outOfRange', '%s: band [%g %g] Hz must lie within the data, [%g %g] Hz', ...
           fn, band(1), band(2), f(1), f(end));
  end
  if ~is_count (order, 1)
    gfst_check (fn, 'order', order, 'real', 'scalar', 'integer', 'positive');
  end
  o = gfst_opts (fn, struct ('proper', 'biproper', 'stable', true, 'maxiter', 30, ...
                             'tol', 1e-10, 'weights', 'uniform', 'poles', [], 'threads', 0, ...
                             'sigma', 'auto', 'progress', []), args, {'iterations', 'maxiter'});
  if ~(ischar (o.proper) && any (strcmpi (o.proper, {'biproper', 'strict'})))
    gfst_check (fn, 'proper', o.proper, 'string');
    error ('gfst:badValue', '%s: proper must be ''biproper'' or ''strict'' (got ''%s'')', fn, o.proper);
  end
  if ~isscalar (o.stable)
    gfst_check (fn, 'stable', o.stable, 'scalar');
  end
  if ~is_count (o.maxiter, 0)
    gfst_check (fn, 'maxiter', o.maxiter, 'real', 'scalar', 'integer', 'nonnegative');
  end
  if ~(isa (o.tol, 'double') && isreal (o.tol) && isscalar (o.tol) && o.tol >= 0 && o.tol < Inf)
    gfst_check (fn, 'tol', o.tol, 'real', 'scalar', 'finite', 'nonnegative');
  end
  if ~is_count (o.threads, 0)
    gfst_check (fn, 'threads', o.threads, 'real', 'scalar', 'integer', 'nonnegative');
  end
  if o.threads > 64
    error ('gfst:badValue', '%s: threads must lie in [0, 64] (got %d)', fn, o.threads);
  end
  if ~(ischar (o.sigma) && any (strcmpi (o.sigma, {'auto', 'normal', 'qr'})))
    gfst_check (fn, 'sigma', o.sigma, 'string');
    error ('gfst:badValue', '%s: sigma must be ''auto'', ''normal'' or ''qr'' (got ''%s'')', fn, o.sigma);
  end
  sel = f >= band(1) & f <= band(2);
  K = nnz (sel);
  if K < order + 1
    error ('gfst:badValue', '%s: order %d needs at least %d frequencies in the band (there are %d)', ...
           fn, order, order + 1, K);
  end
  [no, ni, ~] = size (H);
  Hb = double (H(:, :, sel));
  W = weights (fn, o.weights, Hb, sel, size (H));
  W = reshape (W, [], K);
  p0 = [];
  if ~isempty (o.poles)
    gfst_check (fn, 'poles', o.poles, 'finite', 'numel', order);
    p0 = double (o.poles(:));
  end
  copt = struct ('strict', strcmpi (o.proper, 'strict'), 'stable', logical (o.stable(1)), ...
                 'maxiter', o.maxiter, 'tol', o.tol, 'threads', o.threads, ...
                 'sigma', lower (o.sigma), 'progress', []);
  h = gfst_progress ('start', fn, o.maxiter, o.progress, 'iterations');
  if h.on
    copt.progress = @(i) gfst_progress ('update', h, i);
  end
  [fit.poles, fit.residues, fit.D, st, fit.A, fit.B, fit.C] = gfst_ctrl_mex ('fit', fn, f(sel), ...
      Hb, W, order, p0, copt);
  gfst_progress ('done', h);
  fit.residues = reshape (fit.residues, no, ni, order);
  fit.rms = st(1);
  fit.max_err = st(2);
  fit.band = band(:)';
  fit.iterations = st(3);
  fit.normal_steps = st(5);
  fit.converged = logical (st(4));
  fit.stable = all (real (fit.poles) < 0);
  fit.proper = lower (o.proper);
  fit.order = order;
end

function t = is_count (x, lo)
  % a real double integer scalar >= lo (the fast test of gfst_check's 'integer')
  t = isa (x, 'double') && isreal (x) && isscalar (x) && x >= lo && x == fix (x) && x < Inf;
end

function W = weights (fn, w, Hb, sel, szH)
  if ischar (w)
    switch lower (w)
      case 'uniform'
        W = [];
      case 'inverse'
        a = abs (Hb);
        floor_ = 1e-12 * max (a, [], 3);
        W = 1 ./ max (a, repmat (floor_, [1 1 size(a, 3)]));
      otherwise
        error ('gfst:badValue', '%s: weights must be ''uniform'', ''inverse'' or numeric (got ''%s'')', fn, w);
    end
    return;
  end
  gfst_check (fn, 'weights', w, 'real', 'finite', 'positive');
  nf = numel (sel);
  if isvector (w) && numel (w) == nf
    w = w(:);
    W = repmat (reshape (w(sel), 1, 1, []), [size(Hb, 1) size(Hb, 2) 1]);
  elseif isequal (size (w), szH) || (numel (w) == prod (szH) && size (w, 3) == nf)
    w = reshape (w, szH);
    W = w(:, :, sel);
  else
    error ('gfst:badSize', '%s: weights must have numel(f) values or the size of the FRF', fn);
  end
  W = double (W);
end


%!test
%! % the gateway reads the fit's options struct by field name: an empty struct is the C
%! % defaults, fields in any order, an unknown field refused
%! f = linspace (1, 20, 60)';
%! H = reshape (1 ./ (2i*pi*f - (-2 + 2i*pi*8)) + 1 ./ (2i*pi*f - (-2 - 2i*pi*8)) + 0.5, 1, 1, []);
%! [p0, r0, d0, s0] = gfst_ctrl_mex ('fit', 'f', f, H, [], 2, [], struct ());
%! [p1, r1, d1, s1] = gfst_ctrl_mex ('fit', 'f', f, H, [], 2, [], ...
%!                                   struct ('tol', 1e-10, 'sigma', 'auto', 'maxiter', 30, 'threads', 0));
%! assert (isequal (p0, p1) && isequal (r0, r1) && isequal (d0, d1));
%! assert (sort (p0), sort ([-2 + 2i*pi*8; -2 - 2i*pi*8]), 1e-8);
%! [~, ~, ~, s2] = gfst_ctrl_mex ('fit', 'f', f, H, [], 2, [], struct ('maxiter', 2, 'tol', 0, 'sigma', 'qr'));
%! assert (s2(3:5), [2 0 0]);
%! fail ('gfst_ctrl_mex (''fit'', ''f'', f, H, [], 2, [], struct (''iterations'', 2))', 'unknown option ''iterations''');
%! fail ('gfst_ctrl_mex (''fit'', ''f'', f, H, [], 2, [], struct (''sigma'', ''lu''))', 'sigma must be');
