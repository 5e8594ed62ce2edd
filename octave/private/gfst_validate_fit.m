function s = gfst_validate_fit (fn, argname, s)
% s = gfst_validate_fit (fn, argname, s): raise a gfst: error naming ARGNAME.field of
% function FN unless S is a transfer-function fit as gfst_tf_fit returns it: fields
% poles (order x 1), residues (ny x nu x order) and D (ny x nu), finite; its summary
% fields (band, rms, max_err, iterations, normal_steps, order, stable, converged, proper), when
% present, finite.  Returns S with D full and its state space A, B, C recomputed from
% the poles and residues (never trusted stale).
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
  s.D = full (double (s.D));
  if ~isreal (s.D) || ndims (s.D) > 2 || isempty (s.D)
    error ('gfst:badValue', '%s: %s.D must be a real ny x nu matrix', fn, argname);
  end
  n = numel (s.poles);
  if ~isvector (s.poles) && n > 0
    error ('gfst:badValue', '%s: %s.poles must be a vector', fn, argname);
  end
  [ny, nu] = size (s.D);
  if numel (s.residues) ~= ny * nu * n || size (s.residues, 1) ~= ny || size (s.residues, 2) ~= nu
    error ('gfst:badValue', '%s: %s.residues must be %d x %d x %d (outputs x inputs x poles)', ...
           fn, argname, ny, nu, n);
  end
  for f = {'band', 'rms', 'max_err', 'iterations', 'normal_steps', 'order', 'stable', 'converged'}
    if isfield (s, f{1}) && ~((isnumeric (s.(f{1})) || islogical (s.(f{1}))) && ...
                              ~isempty (s.(f{1})) && all (isfinite (double (s.(f{1})(:)))))
      error ('gfst:badValue', '%s: %s.%s must be numeric and finite (make the fit with gfst_tf_fit)', ...
             fn, argname, f{1});
    end
  end
  if isfield (s, 'band') && ~(numel (s.band) == 2 && s.band(1) < s.band(2))
    error ('gfst:badValue', '%s: %s.band must be [fmin fmax] with fmin < fmax', fn, argname);
  end
  if isfield (s, 'proper') && ~(ischar (s.proper) && any (strcmp (s.proper, {'biproper', 'strict'})))
    error ('gfst:badValue', '%s: %s.proper must be ''biproper'' or ''strict''', fn, argname);
  end
  [s.A, s.B, s.C] = gfst_ctrl_mex ('ss', fn, double (s.poles(:)), double (s.residues), s.D);
end
