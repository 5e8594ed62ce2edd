function gfst_validate_fit (fn, argname, s)
% gfst_validate_fit (fn, argname, s): raise a gfst: error naming ARGNAME.field of
% function FN unless S is a transfer-function fit as gfst_tf_fit returns it: fields
% poles (order x 1), residues (no x ni x order) and D (no x ni), finite.
  if ~(isstruct (s) && isscalar (s))
    error ('gfst:badType', '%s: %s must be a fit struct from gfst_tf_fit', fn, argname);
  end
  for f = {'poles', 'residues', 'D'}
    if ~isfield (s, f{1})
      error ('gfst:badValue', '%s: %s has no field ''%s'' (make it with gfst_tf_fit)', fn, argname, f{1});
    end
    if ~(isnumeric (s.(f{1})) && all (isfinite (s.(f{1})(:))))
      error ('gfst:badValue', '%s: %s.%s must be numeric and finite', fn, argname, f{1});
    end
  end
  if ~isreal (s.D) || ndims (s.D) > 2 || isempty (s.D)
    error ('gfst:badValue', '%s: %s.D must be a real no x ni matrix', fn, argname);
  end
  n = numel (s.poles);
  if ~isvector (s.poles) && n > 0
    error ('gfst:badValue', '%s: %s.poles must be a vector', fn, argname);
  end
  [no, ni] = size (s.D);
  if numel (s.residues) ~= no * ni * n || size (s.residues, 1) ~= no || size (s.residues, 2) ~= ni
    error ('gfst:badValue', '%s: %s.residues must be %d x %d x %d (outputs x inputs x poles)', ...
           fn, argname, no, ni, n);
  end
end
