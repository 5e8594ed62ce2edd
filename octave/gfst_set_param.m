% -*- texinfo -*-
% @deftypefn {} {@var{d} =} gfst_set_param (@var{d}, @var{block}, @var{param}, @var{value}, @dots{})
% Change parameters of @var{block} between runs, without rebuilding the
% diagram (e.g. the flow velocity V of an aerodynamic block in a sweep).
% @seealso{gfst_block, gfst_simulate}
% @end deftypefn

function d = gfst_set_param (d, block, varargin)
  fn = 'gfst_set_param';
  if nargin < 4 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_set_param');
  end
  d = gfst_validate_diagram (fn, 'd', d);
  gfst_check (fn, 'block', block, 'string', 'nonempty');
  k = find (strcmp ({d.blocks.name}, block));
  if isempty (k)
    error ('gfst:notFound', '%s: no block named ''%s''', fn, block);
  end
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

%!error <no block named 'z'> gfst_set_param (gfst_diagram (), 'z', 'K', 1)
%!error <unknown parameter 'Q'> gfst_set_param (gfst_block (gfst_diagram (), 'k', 'gain', 'K', 2), 'k', 'Q', 1)
