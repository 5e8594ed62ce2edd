function x = gfst_numeric (fn, name, x)
% x = gfst_numeric (fn, name, x): X as a full double matrix.  Integer, single,
% logical and sparse values are converted; anything else that is not numeric raises
% gfst:badType naming NAME.
  if ~(isnumeric (x) || islogical (x))
    error ('gfst:badType', '%s: %s must be numeric (it is a %s)', fn, name, class (x));
  end
  x = double (full (x));
end
