% -*- texinfo -*-
% @deftypefn {} {@var{d} =} gfst_connect (@var{d}, @var{from}, @var{to})
% Connect output port @var{from} to input port @var{to}, each
% @code{'block.port'} with the port given by name (@code{'y'}, @code{'in2'})
% or number (@code{'sum.2'}); @code{'block'} alone means port 1.
%
% Ports and widths are checked when the diagram is simulated or linearised:
% a width mismatch, an unconnected input, two sources on one input or an
% algebraic loop is then reported with the blocks and ports concerned.
% @seealso{gfst_diagram, gfst_block, gfst_simulate}
% @end deftypefn

function d = gfst_connect (d, from, to, varargin)
  fn = 'gfst_connect';
  if nargin ~= 3
    gfst_usage ('gfst_connect');
  end
  d = gfst_validate_diagram (fn, 'd', d, 'shallow');   % the link and its blocks: below
  if ~(ischar (from) && isrow (from) && ischar (to) && isrow (to) && all (from) && all (to))   % one cheap test; the message:
    gfst_check (fn, 'from', from, 'string', 'nonempty');
    gfst_check (fn, 'to', to, 'string', 'nonempty');
  end
  names = {d.blocks.name};
  ends = {from, to};
  args = {'from', 'to'};
  ib = zeros (1, 2);
  for i = 1:2
    blk = strtok (ends{i}, '.');
    k = find (strcmp (names, blk), 1);
    if isempty (k)
      error ('gfst:notFound', '%s: %s names no block ''%s'' (in ''%s'')', fn, args{i}, blk, ends{i});
    end
    ib(i) = k;
  end
  d = gfst_validate_diagram (fn, 'd', d, 'blocks', ib(1:1 + (ib(2) ~= ib(1))));   % the blocks it joins
  d.links(end + 1, :) = {from, to};
end

%!test
%! d = gfst_block (gfst_diagram (), 'c', 'constant');
%! d = gfst_block (d, 'k', 'gain', 'K', 2);
%! d = gfst_connect (d, 'c', 'k.u');
%! assert (d.links, {'c', 'k.u'});

%!error <to names no block 'q'> gfst_connect (gfst_block (gfst_diagram (), 'c', 'constant'), 'c', 'q.1')
%!error <from must be a string> gfst_connect (gfst_diagram (), 3, 'a')
%!error <from must not contain a NUL> gfst_connect (gfst_block (gfst_diagram (), 'c', 'constant'), ['c.y' char(0) 'z'], 'c.u')
%!error <d must be a diagram> gfst_connect (1, 'a', 'b')
