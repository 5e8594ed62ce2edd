function d = gfst_validate_diagram (fn, argname, d)
% d = gfst_validate_diagram (fn, argname, d): raise a gfst: error naming the field
% unless D is a block diagram as gfst_diagram, gfst_block and gfst_connect build it:
% blocks with unique identifier names (no NUL or other characters the engine would cut),
% string types and parameters the block type accepts (checked again, so a parameter
% edited by hand is caught here); links an n x 2 cell of strings naming blocks.
% Returns D with its parameters normalised as gfst_block stores them.
  if ~(isstruct (d) && isscalar (d) && isfield (d, 'blocks') && isfield (d, 'links'))
    error ('gfst:badType', '%s: %s must be a diagram from gfst_diagram', fn, argname);
  end
  B = d.blocks;
  if ~isstruct (B) || ~all (isfield (B, {'name', 'type', 'params'}))
    error ('gfst:badValue', '%s: %s.blocks must be a struct array with fields name, type, params', fn, argname);
  end
  names = cell (1, numel (B));
  for k = 1:numel (B)
    b = sprintf ('%s.blocks(%d)', argname, k);
    nm = B(k).name;
    if ~(ischar (nm) && isrow (nm)) || isempty (regexp (nm, '^[A-Za-z][A-Za-z0-9_]{0,30}$', 'once'))
      error ('gfst:badValue', '%s: %s.name must be an identifier of at most 31 characters', fn, b);
    end
    if any (strcmp (names(1:k-1), nm))
      error ('gfst:badValue', '%s: %s.name: duplicate block name ''%s''', fn, b, nm);
    end
    names{k} = nm;
    if ~(ischar (B(k).type) && isrow (B(k).type))
      error ('gfst:badType', '%s: %s.type must be a string', fn, b);
    end
    if ~(isstruct (B(k).params) && isscalar (B(k).params))
      error ('gfst:badType', '%s: %s.params must be a struct', fn, b);
    end
    p = gfst_block_params (fn, nm, B(k).type, B(k).params);
    gfst_blocks_mex ('check', B(k).type, p, fn, nm);
    d.blocks(k).params = p;
  end
  L = d.links;
  if ~iscell (L) || ~(isempty (L) || (ndims (L) == 2 && columns (L) == 2))
    error ('gfst:badValue', '%s: %s.links must be an n x 2 cell of strings', fn, argname);
  end
  for i = 1:numel (L)
    e = L{i};
    if ~(ischar (e) && isrow (e)) || any (e == 0)
      error ('gfst:badValue', '%s: %s.links{%d} must be a string', fn, argname, i);
    end
    if ~any (strcmp (names, strtok (e, '.')))
      error ('gfst:notFound', '%s: %s.links{%d} names no block (''%s'')', fn, argname, i, e);
    end
  end
  if isempty (L)
    d.links = cell (0, 2);
  end
end
