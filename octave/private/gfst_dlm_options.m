function opt = gfst_dlm_options (fn, args)
% opt = gfst_dlm_options (fn, args): parse the name/value options of gfst_dlm and of the
% functions built on it ('spline' too) into the codes of the C library.
  opt = struct ('sym', 0, 'scheme', 0, 'approx', 0, 'threads', 0, 'output', 0, 'spline', 'ips', ...
                'progress', []);
  if mod (numel (args), 2) ~= 0
    error ('gfst:badArgCount', '%s: options must come in name, value pairs', fn);
  end
  for i = 1:2:numel (args)
    name = args{i};
    val = args{i+1};
    gfst_check (fn, 'option name', name, 'string');
    switch lower (name)
      case 'sym'
        opt.sym = pick (fn, 'sym', val, {'none', 'symmetric', 'antisymmetric'}, [0 1 -1]);
      case 'scheme'
        opt.scheme = pick (fn, 'scheme', val, {'quartic', 'parabolic'}, [0 1]);
      case 'approx'
        opt.approx = pick (fn, 'approx', val, {'desmarais', 'laschka'}, [0 1]);
      case 'threads'
        gfst_check (fn, 'threads', val, 'real', 'scalar', 'integer', 'range', [0 64]);
        opt.threads = val;
      case 'output'
        opt.output = pick (fn, 'output', val, {'dcp', 'aic', 'lu'}, [0 1 2]);
      case 'progress'
        gfst_check (fn, 'progress', val, 'logical');
        opt.progress = logical (val);
      case 'spline'
        if ~ischar (val) || ~isrow (val) || ~any (strcmpi (val, {'ips', 'beam'}))
          error ('gfst:badValue', '%s: spline must be ''ips'' or ''beam''', fn);
        end
        opt.spline = lower (val);
      otherwise
        error ('gfst:badValue', '%s: unknown option ''%s''', fn, name);
    end
  end
  if isempty (opt.progress)
    opt.progress = gfst_options ('progress');   % the session default
  end
end

function v = pick (fn, name, val, names, codes)
  if ischar (val) && isrow (val)
    j = find (strcmpi (val, names));
    if isempty (j)
      error ('gfst:badValue', '%s: %s must be one of: %s', fn, name, strjoin (names, ', '));
    end
    v = codes(j);
  elseif isnumeric (val) && isscalar (val) && any (val == codes)
    v = val;
  else
    error ('gfst:badValue', '%s: %s must be one of: %s', fn, name, strjoin (names, ', '));
  end
end
