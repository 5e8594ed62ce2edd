function rfa = gfst_validate_rfa (fn, argname, rfa)
% rfa = gfst_validate_rfa (fn, argname, rfa): raise a gfst: error naming the field
% unless RFA is a rational function approximation as gfst_rfa returns it:
% Q(p) = A0 + A1 p + A2 p^2 + D (p I - R)^-1 E p with A0, A1, A2 nr x nc, D nr x ns,
% E ns x nc, R ns x ns diagonal with strictly negative lag roots, all real and finite;
% lags, when present, must be the roots on the diagonal of R.  Returns RFA with full
% double matrices.
  gfst_validate_fields (fn, argname, rfa, {'A0', 'A1', 'A2', 'D', 'E', 'R'}, 'gfst_rfa');
  for f = {'A0', 'A1', 'A2', 'D', 'E', 'R'}
    nm = [argname '.' f{1}];
    v = gfst_numeric (fn, nm, rfa.(f{1}));
    gfst_check (fn, nm, v, 'real', 'finite');
    if ndims (v) ~= 2
      error ('gfst:badSize', '%s: %s must be a matrix', fn, nm);
    end
    rfa.(f{1}) = v;
  end
  [nr, nc] = size (rfa.A0);
  ns = size (rfa.R, 1);
  want = {'A1', [nr nc]; 'A2', [nr nc]; 'D', [nr ns]; 'E', [ns nc]; 'R', [ns ns]};
  for i = 1:rows (want)
    if ~isequal (size (rfa.(want{i, 1})), want{i, 2})
      error ('gfst:badSize', '%s: %s has inconsistent sizes: %s.%s must be %d x %d (it is %s)', fn, ...
             argname, argname, want{i, 1}, want{i, 2}, mat2str (size (rfa.(want{i, 1}))));
    end
  end
  if nr == 0 || nc == 0
    error ('gfst:badSize', '%s: %s.A0 must not be empty', fn, argname);
  end
  r = diag (rfa.R);
  if any (any (rfa.R - diag (r)))
    error ('gfst:badValue', '%s: %s.R must be diagonal', fn, argname);
  end
  if any (r >= 0)
    error ('gfst:badValue', '%s: the lag roots (diagonal of %s.R) must be strictly negative', fn, argname);
  end
  if isfield (rfa, 'lags') && ~isempty (rfa.lags)
    l = rfa.lags;
    if ~isnumeric (l) || ~isequal (unique (double (l(:))), unique (r))
      error ('gfst:badValue', '%s: %s.lags must be the roots on the diagonal of %s.R (one of them was changed)', ...
             fn, argname, argname);
    end
  end
end
