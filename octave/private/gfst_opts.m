function o = gfst_opts (fn, o, args)
% o = gfst_opts(fn, defaults, args): name-value pairs (or one struct) in ARGS
% overriding the fields of the struct DEFAULTS; unknown names raise gfst:badValue.
  if numel (args) == 1 && isstruct (args{1})
    s = args{1};
    names = fieldnames (s);
    args = cell (1, 2 * numel (names));
    for i = 1:numel (names)
      args{2*i-1} = names{i};
      args{2*i} = s.(names{i});
    end
  end
  if mod (numel (args), 2) ~= 0
    last = args{end};
    if ischar (last) && isrow (last) && (isfield (o, last) || any (strcmpi (last, fieldnames (o))))
      error ('gfst:badArgCount', '%s: option ''%s'' needs a value (options are name-value pairs)', fn, last);
    end
    error ('gfst:badArgCount', '%s: options must be a struct or name-value pairs (%d values given)', ...
           fn, numel (args));
  end
  known = [];
  for i = 1:2:numel (args)
    key = args{i};
    if ~ischar (key)
      error ('gfst:badType', '%s: option names must be strings', fn);
    end
    if isrow (key) && isfield (o, key)   % the usual spelling: no search
      o.(key) = args{i+1};
      continue;
    end
    if isempty (known)
      known = fieldnames (o);
    end
    j = find (strcmpi (key, known), 1);
    if isempty (j)
      error ('gfst:badValue', '%s: unknown option ''%s''', fn, key);
    end
    o.(known{j}) = args{i+1};
  end
end

%!test
%! o = gfst_opts ('f', struct ('tol', 1, 'n', 2), {'TOL', 3});
%! assert ([o.tol o.n], [3 2]);
%! o = gfst_opts ('f', struct ('tol', 1, 'n', 2), {struct('n', 5)});
%! assert ([o.tol o.n], [1 5]);
%!error <f: option 'tol' needs a value> gfst_opts ('f', struct ('tol', 1), {'tol'})
%!error <f: option 'tol' needs a value> gfst_opts ('f', struct ('tol', 1, 'n', 2), {'n', 3, 'tol'})
%!error <f: options must be a struct or name-value pairs \(1 values> gfst_opts ('f', struct ('tol', 1), {3})
%!error <f: unknown option 'x'> gfst_opts ('f', struct ('tol', 1), {'x', 3})
