function o = gfst_opts (fn, o, args, aliases)
% o = gfst_opts(fn, defaults, args): name-value pairs (or one struct) in ARGS
% overriding the fields of the struct DEFAULTS; unknown names raise gfst:badValue.
% o = gfst_opts(fn, defaults, args, aliases): ALIASES is an n x 2 cell of
% {old_name, new_name}; an old name sets the new field with a gfst:deprecated warning
% (old names stay accepted for one release).
  if nargin < 4
    aliases = cell (0, 2);
  end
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
    if ~(ischar (key) && isrow (key)) || any (key == 0)
      error ('gfst:badType', '%s: option names must be strings (a row of characters), got %s', fn, argdesc (key));
    end
    v = args{i+1};
    if ischar (v) && ~(isrow (v) || isempty (v))
      error ('gfst:badType', '%s: option ''%s'' must be a string (a row of characters), not a %d x %d char matrix', ...
             fn, key, rows (v), columns (v));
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
      a = find (strcmpi (key, aliases(:, 1)), 1);
      if isempty (a)
        error ('gfst:badValue', '%s: unknown option ''%s''', fn, key);
      end
      warning ('gfst:deprecated', '%s: option ''%s'' is deprecated; use ''%s''', ...
               fn, aliases{a, 1}, aliases{a, 2});
      j = find (strcmp (aliases{a, 2}, known), 1);
    end
    o.(known{j}) = args{i+1};
  end
end

function s = argdesc (x)
  if ischar (x)
    s = sprintf ('a %d x %d char matrix', rows (x), columns (x));
  else
    s = sprintf ('a %s', class (x));
  end
end

%!test
%! o = gfst_opts ('f', struct ('a', 1, 'Bb', 'x'), {'a', 2, 'bb', 'y'});
%! assert (o, struct ('a', 2, 'Bb', 'y'));
%! o = gfst_opts ('f', struct ('a', 1), {struct('a', 3)});
%! assert (o.a, 3);
%!error <f: unknown option 'c'> gfst_opts ('f', struct ('a', 1), {'c', 2})
%!error <f: option names must be strings> gfst_opts ('f', struct ('a', 1), {['a'; 'a'], 2})
%!error <f: option names must be strings> gfst_opts ('f', struct ('a', 1), {['a' char(0)], 2})
%!error <f: option 'a' must be a string> gfst_opts ('f', struct ('a', 'x'), {'a', ['fa'; 'fa']})

%!test
%! o = gfst_opts ('f', struct ('tol', 1, 'n', 2), {'TOL', 3});
%! assert ([o.tol o.n], [3 2]);
%! o = gfst_opts ('f', struct ('tol', 1, 'n', 2), {struct('n', 5)});
%! assert ([o.tol o.n], [1 5]);
%!error <f: option 'tol' needs a value> gfst_opts ('f', struct ('tol', 1), {'tol'})
%!error <f: option 'tol' needs a value> gfst_opts ('f', struct ('tol', 1, 'n', 2), {'n', 3, 'tol'})
%!error <f: options must be a struct or name-value pairs \(1 values> gfst_opts ('f', struct ('tol', 1), {3})
%!error <f: unknown option 'x'> gfst_opts ('f', struct ('tol', 1), {'x', 3})

%!test
%! % an old option name sets the new field and warns once per use
%! al = {'iterations', 'maxiter'};
%! lastwarn ('');
%! o = gfst_opts ('f', struct ('maxiter', 10), {'iterations', 4}, al);
%! [msg, id] = lastwarn ();
%! assert (o.maxiter, 4);
%! assert (id, 'gfst:deprecated');
%! assert (~isempty (strfind (msg, 'use ''maxiter''')));
%! o = gfst_opts ('f', struct ('maxiter', 10), {'Maxiter', 5}, al);
%! assert (o.maxiter, 5);
%!warning <deprecated; use 'maxiter'> gfst_opts ('f', struct ('maxiter', 1), {'iterations', 2}, {'iterations', 'maxiter'});
%!error <f: unknown option 'iters'> gfst_opts ('f', struct ('maxiter', 1), {'iters', 2}, {'iterations', 'maxiter'})
