function d = gfst_validate_diagram (fn, argname, d, depth, idx)
% d = gfst_validate_diagram (fn, argname, d): raise a gfst: error naming the field
% unless D is a block diagram as gfst_diagram, gfst_block and gfst_connect build it:
% blocks with unique identifier names (no NUL or other characters the engine would cut),
% string types and parameters the block type accepts (checked again, so a parameter
% edited by hand is caught here); links an n x 2 cell of strings naming blocks.
% Returns D with its parameters normalised as gfst_block stores them.  The full
% pass is O(n) in blocks and links (the name tests on whole cell arrays).
%
% d = gfst_validate_diagram (fn, argname, d, 'shallow'): only the shape (a struct
% with blocks name/type/params and an n x 2 cell of links), in constant time: for
% gfst_block, gfst_connect and gfst_set_param, which check what they add or change
% (so building a diagram of n blocks is O(n)); the full pass runs where a diagram
% is run (gfst_simulate, gfst_linearize).
% d = gfst_validate_diagram (fn, argname, d, 'blocks', idx): the shape and blocks idx
% in full (the blocks a link joins, the block whose parameters change).
  if ~(isstruct (d) && isscalar (d) && isfield (d, 'blocks') && isfield (d, 'links'))
    error ('gfst:badType', '%s: %s must be a diagram from gfst_diagram', fn, argname);
  end
  B = d.blocks;
  if ~isstruct (B) || ~all (isfield (B, {'name', 'type', 'params'}))
    error ('gfst:badValue', '%s: %s.blocks must be a struct array with fields name, type, params', fn, argname);
  end
  L = d.links;
  if ~iscell (L) || ~(isempty (L) || (ndims (L) == 2 && columns (L) == 2))
    error ('gfst:badValue', '%s: %s.links must be an n x 2 cell of strings', fn, argname);
  end
  if isempty (L)
    d.links = cell (0, 2);
  end
  if nargin > 3 && strcmp (depth, 'shallow')
    return;
  end
  if nargin > 4 && strcmp (depth, 'blocks')
    d = check_blocks (fn, argname, d, idx(:).');
    return;
  end
  names = {B.name};
  isname = cellfun ('isclass', names, 'char') & cellfun ('size', names, 1) == 1;
  isname(isname) = ~cellfun ('isempty', regexp (names(isname), '^[A-Za-z][A-Za-z0-9_]{0,30}$', 'once'));
  if ~all (isname)
    k = find (~isname, 1);
    error ('gfst:badValue', '%s: %s.blocks(%d).name must be an identifier of at most 31 characters', ...
           fn, argname, k);
  end
  [~, first] = unique (names, 'first');
  if numel (first) < numel (names)
    dup = setdiff (1:numel (names), first);
    k = dup(1);
    error ('gfst:badValue', '%s: %s.blocks(%d).name: duplicate block name ''%s''', fn, argname, k, names{k});
  end
  d = check_blocks (fn, argname, d, 1:numel (B), names);
  if isempty (L)
    return;
  end
  L = L(:);
  isstr = cellfun ('isclass', L, 'char') & cellfun ('size', L, 1) == 1;
  isstr(isstr) = cellfun ('isempty', strfind (L(isstr), char (0)));
  if ~all (isstr)
    i = find (~isstr, 1);
    error ('gfst:badValue', '%s: %s.links{%d} must be a string', fn, argname, i);
  end
  blk = regexprep (L, '\..*$', '');   % the block before the first '.'
  known = ismember (blk, names);
  if ~all (known)
    i = find (~known, 1);
    error ('gfst:notFound', '%s: %s.links{%d} names no block (''%s'')', fn, argname, i, L{i});
  end
end

% Blocks idx: type a string, params a struct the type accepts (normalised); their
% names too when not already checked for all blocks (names given).
function d = check_blocks (fn, argname, d, idx, names)
  B = d.blocks;
  b = @(k) sprintf ('%s.blocks(%d)', argname, k);   % for the messages only
  for k = idx
    nm = B(k).name;
    if nargin < 5 && (~(ischar (nm) && isrow (nm)) || isempty (regexp (nm, '^[A-Za-z][A-Za-z0-9_]{0,30}$', 'once')))
      error ('gfst:badValue', '%s: %s.name must be an identifier of at most 31 characters', fn, b (k));
    end
    if ~(ischar (B(k).type) && isrow (B(k).type))
      error ('gfst:badType', '%s: %s.type must be a string', fn, b (k));
    end
    if ~(isstruct (B(k).params) && isscalar (B(k).params))
      error ('gfst:badType', '%s: %s.params must be a struct', fn, b (k));
    end
    [p, changed] = gfst_block_params (fn, nm, B(k).type, B(k).params);
    gfst_blocks_mex ('check', B(k).type, p, fn, nm);
    if changed   % the struct array copied only for a block whose parameters changed
      d.blocks(k).params = p;
    end
  end
end
