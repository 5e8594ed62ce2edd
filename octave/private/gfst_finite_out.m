function gfst_finite_out (fn, name, x)
% gfst_finite_out (fn, name, x): raise gfst:notFinite when a result computed from
% finite inputs overflowed to Inf or NaN (inputs of extreme scale), naming it.
  % a finite sum means finite entries (NaN and Inf propagate), with no temporary the
  % size of x (isfinite of a sparse x would be full); an overflowing sum of finite
  % entries falls back to the entrywise test (of a sparse x's nonzeros)
  if issparse (x)
    ok = isfinite (full (sum (sum (x)))) || all (isfinite (nonzeros (x)));
  else
    ok = isfinite (sum (x(:))) || all (isfinite (x(:)));
  end
  if ~ok
    error ('gfst:notFinite', '%s: %s is not finite (NaN or Inf): the inputs are of too large a scale', fn, name);
  end
end

%!test
%! gfst_finite_out ('f', 'K', sparse ([1 0; 0 2]));
%! gfst_finite_out ('f', 'K', [1e308 1e308]);   % the sum overflows, the entries do not
%!error <K is not finite> gfst_finite_out ('f', 'K', sparse ([1 0; 0 Inf]))
%!error <K is not finite> gfst_finite_out ('f', 'K', [1 NaN])
