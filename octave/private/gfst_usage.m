function gfst_usage (fn, opts)
% gfst_usage (fn): the wrong number of arguments was passed to FN.  (print_usage is
% Octave-only; this works in MATLAB too.)  gfst_usage (fn, opts): with OPTS the caller's
% name-value options, an odd count names the option left without a value.
  if nargin > 1 && mod (numel (opts), 2) ~= 0 && ischar (opts{end}) && isrow (opts{end})
    error ('gfst:badArgCount', ['%s: option ''%s'' needs a value (options are name-value ' ...
           'pairs; see ''help %s'')'], fn, opts{end}, fn);
  end
  error ('gfst:badArgCount', '%s: wrong number of arguments (see ''help %s'')', fn, fn);
end

%!error <f: wrong number of arguments> gfst_usage ('f')
%!error <f: wrong number of arguments> gfst_usage ('f', {})
%!error <f: option 'tol' needs a value> gfst_usage ('f', {'n', 1, 'tol'})
%!error <f: wrong number of arguments> gfst_usage ('f', {'n', 1, 3})
