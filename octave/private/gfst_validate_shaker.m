function sh = gfst_validate_shaker (fn, argname, sh)
% sh = gfst_validate_shaker (fn, argname, sh): raise a gfst: error naming the field
% unless SH is a shaker struct array as gfst_shaker returns it: m, k, c, fa real
% finite non-negative scalars, gain positive.  f_hz and zeta are recomputed from m, k, c.
  if ~isstruct (sh) || isempty (sh)
    error ('gfst:badType', '%s: %s must be the struct array gfst_shaker returns', fn, argname);
  end
  need = {'m', 'k', 'c', 'gain', 'fa'};
  for i = 1:numel (need)
    if ~isfield (sh, need{i})
      error ('gfst:badValue', '%s: %s has no field ''%s'' (make it with gfst_shaker)', fn, argname, need{i});
    end
  end
  for j = 1:numel (sh)
    a = argname;
    if numel (sh) > 1
      a = sprintf ('%s(%d)', argname, j);
    end
    for i = 1:numel (need)
      v = gfst_numeric (fn, [a '.' need{i}], sh(j).(need{i}));
      gfst_check (fn, [a '.' need{i}], v, 'real', 'finite', 'scalar');
      sh(j).(need{i}) = v;
    end
    gfst_shaker_values (fn, a, sh(j).m, sh(j).k, sh(j).c, sh(j).gain, sh(j).fa);
  end
  sh = gfst_shaker_modes (sh);
end
