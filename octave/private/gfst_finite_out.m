function gfst_finite_out (fn, name, x)
% gfst_finite_out (fn, name, x): raise gfst:notFinite when a result computed from
% finite inputs overflowed to Inf or NaN (inputs of extreme scale), naming it.
  if ~all (isfinite (x(:)))
    error ('gfst:notFinite', '%s: %s is not finite (NaN or Inf): the inputs are of too large a scale', fn, name);
  end
end
