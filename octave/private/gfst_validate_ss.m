function ss = gfst_validate_ss (fn, argname, ss)
% ss = gfst_validate_ss (fn, argname, ss): raise a gfst: error naming the field unless
% SS is a state space with real finite matrices A (nx x nx), B (nx x nu), C (ny x nx),
% D (ny x nu), as gfst_sscs_ss and gfst_rfa_ss return it.  Returns SS with full double
% matrices.
  if ~isstruct (ss) || ~isscalar (ss)
    error ('gfst:badType', '%s: %s must be a struct with fields A, B, C, D', fn, argname);
  end
  for f = {'A', 'B', 'C', 'D'}
    if ~isfield (ss, f{1})
      error ('gfst:badValue', '%s: %s has no field ''%s''', fn, argname, f{1});
    end
    nm = [argname '.' f{1}];
    ss.(f{1}) = gfst_numeric (fn, nm, ss.(f{1}));
    if ndims (ss.(f{1})) ~= 2
      error ('gfst:badSize', '%s: %s must be a matrix', fn, nm);
    end
  end
  nx = size (ss.A, 1);
  gfst_check (fn, [argname '.A'], ss.A, 'real', 'finite', 'size', [nx nx]);
  nu = size (ss.B, 2);
  gfst_check (fn, [argname '.B'], ss.B, 'real', 'finite', 'size', [nx nu]);
  ny = size (ss.C, 1);
  gfst_check (fn, [argname '.C'], ss.C, 'real', 'finite', 'size', [ny nx]);
  gfst_check (fn, [argname '.D'], ss.D, 'real', 'finite', 'size', [ny nu]);
end
