% -*- texinfo -*-
% @deftypefn {} {@var{d} =} gfst_set_param (@var{d}, @var{block}, @var{param}, @var{value}, @dots{})
% Change parameters of @var{block} between runs, without rebuilding the
% diagram (e.g. the flow velocity V of an aerodynamic block in a sweep).  A
% @code{state_space} block takes new matrices as @code{'sys'} (see @code{gfst_block}): a
% struct with A, B, C, D or a control @code{ss} or @code{tf} object.
% @seealso{gfst_block, gfst_simulate}
% @end deftypefn

function d = gfst_set_param (d, block, varargin)
  fn = 'gfst_set_param';
  if nargin < 4 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_set_param', varargin);
  end
  d = gfst_validate_diagram (fn, 'd', d, 'shallow');   % the edited block: below
  gfst_check (fn, 'block', block, 'string', 'nonempty');
  k = find (strcmp ({d.blocks.name}, block));
  if isempty (k)
    error ('gfst:notFound', '%s: no block named ''%s''', fn, block);
  end
  if ~isscalar (k)
    error ('gfst:badValue', '%s: d.blocks(%d).name: duplicate block name ''%s''', fn, k(2), block);
  end
  d = gfst_validate_diagram (fn, 'd', d, 'blocks', k);   % the block it edits
  params = d.blocks(k).params;
  for i = 1:2:numel (varargin)
    if ~(ischar (varargin{i}) && isrow (varargin{i}) && isvarname (varargin{i}))
      error ('gfst:badType', '%s: parameter names must be strings (argument %d)', fn, i + 2);
    end
    params.(varargin{i}) = varargin{i + 1};
  end
  params = gfst_block_params (fn, block, d.blocks(k).type, params);
  gfst_blocks_mex ('check', d.blocks(k).type, params, fn, block);
  d.blocks(k).params = params;
end

%!test
%! d = gfst_block (gfst_diagram (), 'k', 'gain', 'K', 2);
%! d = gfst_set_param (d, 'k', 'K', 5);
%! assert (d.blocks(1).params.K, 5);

%!test
%! % new matrices for a state-space block as one 'sys' struct; its DC gain -C A^-1 B + D
%! d = gfst_block (gfst_diagram (), 'p', 'state_space', 'A', -1, 'B', 1, 'C', 1, 'D', 0);
%! d = gfst_set_param (d, 'p', 'sys', struct ('A', -4, 'B', 1, 'C', 2, 'D', 0.25));
%! p = d.blocks(1).params;
%! assert (-p.C / p.A * p.B + p.D, 0.75);
%! assert (isfield (p, 'sys'), false);
%!error <sys of block 'p' has no field 'D'> gfst_set_param (gfst_block (gfst_diagram (), 'p', 'state_space', 'A', -1, 'B', 1, 'C', 1), 'p', 'sys', struct ('A', 1, 'B', 1, 'C', 1))
%!error <no block named 'z'> gfst_set_param (gfst_diagram (), 'z', 'K', 1)
%!error <unknown parameter 'Q'> gfst_set_param (gfst_block (gfst_diagram (), 'k', 'gain', 'K', 2), 'k', 'Q', 1)
