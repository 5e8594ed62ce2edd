function [params, changed] = gfst_block_params(fn, name, type, params)
% Normalise parameter values for the C engine: logical/integer -> double,
% MIMO transfer-function cells -> one padded row per channel plus dims; a state space
% 'sys' (a struct with A, B, C, D or a control ss/tf object) -> A, B, C, D.
% changed: false when params came in the engine's form already (returned as it was).
  changed = false;
  if any(strcmp(type, {'state_space', 'discrete_state_space'})) && isfield(params, 'sys')
    params = expand_sys(fn, name, type, params);
    changed = true;
  end
  names = fieldnames(params);
  % a NUL would cut a name at the C boundary (other bad names the engine itself refuses)
  bad = [];
  if any([names{:}] == 0)
    bad = find(cellfun(@(s) any(s == 0), names), 1);
  end
  if ~isempty(bad)
    error('gfst:badValue', '%s: parameter names of block ''%s'' must be identifiers (got ''%s'')', ...
          fn, name, strrep(names{bad}, char(0), '\0'));
  end
  for i = 1:numel(names)
    v = params.(names{i});
    if ischar(v) || (isa(v, 'double') && isreal(v) && ~issparse(v))
      continue;   % the engine's form already: no copy
    end
    if iscell(v) && any(strcmp(names{i}, {'num', 'den'}))
      continue;
    end
    if islogical(v) || (isnumeric(v) && ~isa(v, 'double'))
      v = double(v);
    end
    if ~(ischar(v) || (isnumeric(v) && isreal(v)))
      error('gfst:badType', '%s: parameter ''%s'' of block ''%s'' must be a real matrix or a string', ...
            fn, names{i}, name);
    end
    params.(names{i}) = full(v);
    changed = true;
  end
  istf = any(strcmp(type, {'transfer_function', 'discrete_transfer_function'}));
  if ~istf
    return;
  end
  changed = true;
  % a SISO polynomial may come as a column
  for f = {'num', 'den'}
    if isfield(params, f{1}) && isnumeric(params.(f{1})) && isvector(params.(f{1}))
      params.(f{1}) = params.(f{1})(:).';
    end
  end
  if isfield(params, 'num') && (iscell(params.num) || (isfield(params, 'den') && iscell(params.den)))
    discrete = strcmp(type, 'discrete_transfer_function');
    num = params.num;
    if ~iscell(num)
      num = {num};
    end
    den = params.den;
    [ny, nu] = size(num);
    if iscell(den) && ~(isequal(size(den), [ny nu]) || numel(den) == 1)
      error('gfst:badSize', '%s: den of block ''%s'' must be one polynomial or a %d x %d cell', fn, name, ny, nu);
    end
    if ~iscell(den)
      den = {den};
    end
    params.num = pad_rows(num(:), discrete);
    params.den = pad_rows(den(:), discrete);
    params.dims = [ny nu];
  end
end

function M = pad_rows(c, discrete)
  L = max(cellfun(@numel, c));
  M = zeros(numel(c), L);
  for i = 1:numel(c)
    p = double(c{i}(:).');
    if discrete
      M(i, 1:numel(p)) = p;
    else
      M(i, L - numel(p) + 1:L) = p;
    end
  end
end

function params = expand_sys(fn, name, type, params)
  sys = params.sys;
  [A, B, C, D, info] = gfst_ss_arg(fn, sprintf('sys of block ''%s''', name), sys);
  params = rmfield(params, 'sys');
  if strcmp(type, 'state_space') && info.Ts > 0
    error('gfst:unsupported', '%s: sys of block ''%s'' is discrete (Ts %g): use a discrete_state_space block', ...
          fn, name, info.Ts);
  end
  if strcmp(type, 'discrete_state_space')
    if info.Ts == 0 && isa(sys, 'lti')
      error('gfst:unsupported', '%s: sys of block ''%s'' is continuous: use a state_space block', fn, name);
    end
    if info.Ts > 0 && ~isfield(params, 'sample_time')
      params.sample_time = info.Ts;
    end
  end
  params.A = A; params.B = B; params.C = C; params.D = D;
end
