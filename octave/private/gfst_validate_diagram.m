function d = gfst_validate_diagram (fn, argname, d, depth, idx)
% d = gfst_validate_diagram (fn, argname, d): raise a gfst: error naming the field
% unless D is a block diagram as gfst_diagram, gfst_block and gfst_connect build it:
% blocks with unique identifier names (no NUL or other characters the engine would cut),
% string types and parameters the block type accepts (a parameter edited by hand is
% caught: here when it needs normalising, otherwise by the engine when the diagram is
% built, with the same message); links an n x 2 cell of strings naming blocks.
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
  [sorted, order] = sort (names);
  same = strcmp (sorted(1:end-1), sorted(2:end));
  if any (same)
    [~, first] = unique (names, 'first');
    dup = setdiff (1:numel (names), first);
    k = dup(1);
    error ('gfst:badValue', '%s: %s.blocks(%d).name: duplicate block name ''%s''', fn, argname, k, names{k});
  end
  d = check_blocks (fn, argname, d, needs_check (B), names);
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
  known = lookup (sorted, blk, 'm') > 0;   % sorted: the names, all distinct here
  if ~all (known)
    i = find (~known, 1);
    error ('gfst:notFound', '%s: %s.links{%d} names no block (''%s'')', fn, argname, i, L{i});
  end
end

% The blocks that need the per-block pass, found for all blocks at once (one interpreted
% call per block costs as much as a short run): every block unless its type is a string,
% its params a scalar struct whose values are all in the engine's form (real full double
% or a string) with NUL-free names, and nothing gfst_block_params rewrites (transfer
% function cells, a state space given as 'sys').
% The engine checks each block's values again when the diagram runs.
function idx = needs_check (B)
  persistent names_of
  n = numel (B);
  types = {B.type};
  P = {B.params};
  ok = cellfun ('isclass', types, 'char') & cellfun ('size', types, 1) == 1 ...
       & cellfun ('isclass', P, 'struct') & cellfun ('numel', P) == 1;
  ok(ok) = ~(strcmp (types(ok), 'transfer_function') | strcmp (types(ok), 'discrete_transfer_function'));
  ss = find (ok & (strcmp (types, 'state_space') | strcmp (types, 'discrete_state_space')));
  for j = ss
    ok(j) = ~isfield (P{j}, 'sys');
  end
  k = find (ok);
  if ~isempty (k)
    if isempty (names_of)
      names_of = @fieldnames;
      if exist ('__fieldnames__', 'builtin') == 5   % Octave's builtin: no m-file call per block
        names_of = str2func ('__fieldnames__');
      end
    end
    vals = cellfun (@struct2cell, P(k), 'UniformOutput', false);
    keys = cellfun (names_of, P(k), 'UniformOutput', false);
    nv = cellfun ('numel', vals);
    v = vertcat (vals{:});
    good = (cellfun ('isclass', v, 'double') & cellfun ('isreal', v) & ~cellfun ('issparse', v)) ...
           | (cellfun ('isclass', v, 'char') & cellfun ('size', v, 1) <= 1);
    kv = vertcat (keys{:});
    good = good & cellfun ('isempty', strfind (kv, char (0)));
    if ~all (good)   % a block is good when all of its values are
      % the block each value belongs to: the running count of block starts (blocks with
      % no parameters own no value)
      kz = k(nv > 0);
      nvz = nv(nv > 0);
      start = zeros (numel (v), 1);
      start(cumsum ([1, nvz(1:end-1)])) = 1;
      owner = cumsum (start);
      ok(kz(unique (owner(~good)))) = false;
    end
  end
  idx = find (~ok);
  if n > 0 && isempty (idx)
    idx = zeros (1, 0);
  end
  idx = idx(:).';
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

%!test
%! % a block whose values need normalising is found among blocks without parameters and
%! % blocks already in the engine's form, and only that block is rewritten
%! d = gfst_diagram ();
%! d = gfst_block (d, 'src', 'step', 'final', 1);
%! d = gfst_block (d, 'log0', 'logger');
%! d = gfst_block (d, 'g', 'gain', 'K', 2);
%! d = gfst_block (d, 'h', 'gain', 'K', 3);
%! d.blocks(3).params.K = true;
%! d.blocks(4).params.K = int8 (4);
%! e = gfst_validate_diagram ('f', 'd', d);
%! assert (class (e.blocks(3).params.K), 'double');
%! assert (e.blocks(3).params.K, 1);
%! assert (e.blocks(4).params.K, 4);
%! assert (isequal (e.blocks(1:2), d.blocks(1:2)));
%!error <f: d.blocks\(2\).name: duplicate block name 'a'>
%! d = gfst_diagram ();
%! d = gfst_block (d, 'a', 'logger');
%! d = gfst_block (d, 'b', 'logger');
%! d.blocks(2).name = 'a';
%! gfst_validate_diagram ('f', 'd', d);
%!error <f: d.links\{2\} names no block \('x.u'\)>
%! d = gfst_diagram ();
%! d = gfst_block (d, 'a', 'step', 'final', 1);
%! d = gfst_block (d, 'b', 'logger');
%! d.links = {'a.y', 'x.u'};
%! gfst_validate_diagram ('f', 'd', d);
%!error <parameter names of block 'g' must be identifiers>
%! d = gfst_diagram ();
%! d = gfst_block (d, 'g', 'gain', 'K', 2);
%! d.blocks(1).params = struct (['K' char(0) 'x'], 2);
%! gfst_validate_diagram ('f', 'd', d);
