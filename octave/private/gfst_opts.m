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
    error ('gfst:badArgCount', '%s: options must be a struct or name-value pairs', fn);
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
