function cases = gfst_badinput_cases (args)
% cases = gfst_badinput_cases (args): bad variants of the valid argument list ARGS,
% as an n x 2 cell {label, argument cell}.  Labels: 'nargin-k' (the last k
% arguments left out), 'extra' (one more), 'argI:kind' (argument I replaced) and
% 'argI.field:kind' (a field of a struct argument removed or corrupted, down to
% fields of fields of fields: 'arg1.blocks.params.K:NaN' changes d.blocks(1).params.K).
  cases = cell (0, 2);
  n = numel (args);
  for k = 1:n
    cases(end+1, :) = {sprintf('nargin-%d', k), args(1:n-k)};
  end
  cases(end+1, :) = {'extra', [args, {1}]};
  for i = 1:n
    x = args{i};
    vs = variants (x);
    for j = 1:rows (vs)
      a = args; a{i} = vs{j, 2};
      cases(end+1, :) = {sprintf('arg%d:%s', i, vs{j, 1}), a};
    end
    if isstruct (x) && ~isempty (x)
      sc = field_cases (x, sprintf ('arg%d', i), 1);
    elseif iscell (x) && ~isempty (x) && isstruct (x{1}) && ~isempty (x{1})
      % a cell of structs (e.g. UFF datasets): the fields of the first one
      sc = field_cases (x{1}, sprintf ('arg%d{1}', i), 1);
      for j = 1:rows (sc)
        c = x; c{1} = sc{j, 2}; sc{j, 2} = c;
      end
    else
      sc = cell (0, 2);
    end
    for j = 1:rows (sc)
      a = args; a{i} = sc{j, 2};
      cases(end+1, :) = {sc{j, 1}, a};
    end
  end
end

function sc = field_cases (x, name, depth)
% struct X with each field removed or replaced, and (two levels further down) the
% fields of struct fields (e.g. a diagram's blocks(1).params.K), as {label, struct}
  sc = cell (0, 2);
  f = fieldnames (x);
  for q = 1:numel (f)
    sc(end+1, :) = {sprintf('%s.%s:removed', name, f{q}), rmfield(x, f{q})};
    v = x(1).(f{q});
    vs = variants (v);
    if depth > 1
      vs = vs(ismember (vs(:, 1), {'empty', 'string', 'cell', 'NaN', 'NaN-elem', 'negative', ...
                                   'int32', 'shortened', 'nul', 'number'}), :);
    end
    for j = 1:rows (vs)
      s = x;
      s(1).(f{q}) = vs{j, 2};
      sc(end+1, :) = {sprintf('%s.%s:%s', name, f{q}, vs{j, 1}), s};
    end
    if isstruct (v) && ~isempty (v) && depth < 3
      sub = field_cases (v, sprintf ('%s.%s', name, f{q}), depth + 1);
      for j = 1:rows (sub)
        s = x;
        s(1).(f{q}) = sub{j, 2};
        sc(end+1, :) = {sub{j, 1}, s};
      end
    end
  end
end

function v = variants (x)
% replacements for one value, by kind
  v = {'empty', []; 'string', 'abc'; 'cell', {x}; 'struct', struct('a', 1); ...
       'handle', @sin; 'NaN', NaN; 'huge', 1e9};
  if isnumeric (x) || islogical (x)
    xd = double (x);
    if ~isempty (x)
      y = xd; y(end) = NaN;
      v(end+1, :) = {'NaN-elem', y};
      y = xd; y(1) = Inf;
      v(end+1, :) = {'Inf-elem', y};
      v(end+1, :) = {'negative', -xd};
      v(end+1, :) = {'zero', 0 * xd};
      v(end+1, :) = {'complex', xd + 1i};
      v(end+1, :) = {'int32', int32(real(xd))};
      v(end+1, :) = {'single', single(xd)};
      v(end+1, :) = {'logical', xd ~= 0};
      v(end+1, :) = {'times1e300', xd * 1e300 + 1e300};
      v(end+1, :) = {'fraction', xd + 0.5};
      if ndims (xd) == 2 && isreal (xd)
        v(end+1, :) = {'sparse', sparse(xd)};
      end
      if ~isvector (xd) || numel (xd) > 1
        v(end+1, :) = {'transposed', permute(xd, [2 1 3:ndims(xd)])};
        v(end+1, :) = {'shortened', xd(1:end-1)};
        v(end+1, :) = {'first-row', xd(1, :)};
        v(end+1, :) = {'3d', cat(3, xd, xd)};
      else
        v(end+1, :) = {'vector', [xd xd]};
      end
    end
  elseif ischar (x)
    v(end+1, :) = {'number', 1};
    v(end+1, :) = {'unknown', 'zzz'};
    v(end+1, :) = {'upper', upper(x)};
    v(end+1, :) = {'nul', [x char(0) 'q']};
    v(end+1, :) = {'column', x(:)};
    v(end+1, :) = {'cellstr', {x}};
  elseif iscell (x)
    v(end+1, :) = {'emptycell', {}};
    v(end+1, :) = {'cellnum', {1}};
    if ~isempty (x)
      v(end+1, :) = {'cellNaN', repmat({NaN}, size(x))};
    end
  elseif isstruct (x)
    v(end+1, :) = {'nofields', struct()};
    if numel (x) > 1
      v(end+1, :) = {'first', x(1)};
    else
      v(end+1, :) = {'array', [x x]};
    end
  end
end
