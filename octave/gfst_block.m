% -*- texinfo -*-
% @deftypefn {} {@var{d} =} gfst_block (@var{d}, @var{name}, @var{type}, @var{param}, @var{value}, @dots{})
% Add a block @var{name} of type @var{type} with parameters to diagram @var{d}.
%
% @var{name} is an identifier, unique in the diagram; @var{type} and the
% parameter names are listed in @code{help gfst_diagram}.  The parameters are
% checked at once (in C), so a misspelt type or parameter, or a matrix of the
% wrong size, is reported here.  A MIMO @code{transfer_function} takes
% @code{num} as a cell array @{ny x nu@} of polynomials and @code{den} as one
% polynomial or a cell of the same size (a single-input, several-output one
% as a cell @{ny x 1@}; a numeric vector is one SISO polynomial).  A
% @code{state_space} or @code{discrete_state_space} block also takes its matrices as one
% parameter @code{'sys'}: a struct with fields A, B, C, D (@code{gfst_sscs_ss},
% @code{gfst_rfa_ss}, a controller) or an @code{ss} or @code{tf} object of the control
% package (a discrete one gives its Ts as the @code{sample_time}).
% @seealso{gfst_diagram, gfst_connect, gfst_set_param}
% @end deftypefn

function d = gfst_block (d, name, type, varargin)
  fn = 'gfst_block';
  if nargin < 3 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_block', varargin);
  end
  d = gfst_validate_diagram (fn, 'd', d, 'shallow');   % the new part is checked below
  if ~(ischar (name) && isrow (name) && ischar (type) && isrow (type) && all (type))   % one cheap test; the message:
    gfst_check (fn, 'name', name, 'string', 'nonempty');
    gfst_check (fn, 'type', type, 'string', 'nonempty');
  end
  if isempty (regexp (name, '^[A-Za-z][A-Za-z0-9_]{0,30}$', 'once'))
    error ('gfst:badValue', '%s: name ''%s'' must be an identifier of at most 31 characters', fn, name);
  end
  if any (strcmp ({d.blocks.name}, name))
    error ('gfst:badValue', '%s: duplicate block name ''%s''', fn, name);
  end
  if strcmp (type, 'logger') && strcmp (name, 't')
    error ('gfst:badValue', '%s: name ''t'' is reserved for the time vector of gfst_simulate', fn);
  end
  params = struct ();
  for i = 1:2:numel (varargin)
    pn = varargin{i};
    if ~(ischar (pn) && isrow (pn))
      error ('gfst:badType', '%s: parameter names must be strings (argument %d)', fn, i + 3);
    end
    params.(pn) = varargin{i + 1};
  end
  params = gfst_block_params (fn, name, type, params);
  gfst_blocks_mex ('check', type, params, fn, name);
  k = numel (d.blocks) + 1;
  d.blocks(k).name = name;
  d.blocks(k).type = type;
  d.blocks(k).params = params;
end

%!test
%! d = gfst_block (gfst_diagram (), 'k', 'gain', 'K', [1 2; 3 4]);
%! assert (d.blocks(1).name, 'k');
%! assert (d.blocks(1).params.K, [1 2; 3 4]);

%!test
%! % a MIMO transfer function: cells become rows of padded polynomials
%! d = gfst_block (gfst_diagram (), 'h', 'transfer_function', 'num', {1, [1 0]; 0, 2}, 'den', [1 3 2]);
%! assert (d.blocks(1).params.dims, [2 2]);
%! assert (d.blocks(1).params.num, [0 1; 0 0; 1 0; 0 2]);

%!test
%! % gfst_block checks only what it adds (building is O(n)); a diagram edited by
%! % hand is checked in full where it is run
%! d = gfst_block (gfst_diagram (), 'k', 'gain', 'K', 2);
%! d.blocks(1).name = 'k x';
%! d = gfst_block (d, 'c', 'constant');
%! assert ({d.blocks.name}, {'k x', 'c'});
%! try
%!   gfst_simulate (d, 1, 0.1);
%!   error ('no error');
%! catch err
%!   assert (err.message, 'gfst_simulate: d.blocks(1).name must be an identifier of at most 31 characters');
%! end
%! d.blocks(1).name = 'c';
%! try
%!   gfst_linearize (d, {}, {});
%!   error ('no error');
%! catch err
%!   assert (err.message, 'gfst_linearize: d.blocks(2).name: duplicate block name ''c''');
%! end
%!error <d.links\{2\} names no block \('q.1'\)>
%! d = gfst_block (gfst_block (gfst_block (gfst_diagram (), 'c', 'constant'), 'k', 'gain', 'K', 2), 'y', 'logger');
%! d = gfst_connect (gfst_connect (d, 'c', 'k'), 'k', 'y');
%! d.links{2, 1} = 'q.1';
%! gfst_simulate (d, 1, 0.1);
%!error <unknown block type 'flux'> gfst_block (gfst_diagram (), 'x', 'flux')
%!error <unknown parameter 'gain'> gfst_block (gfst_diagram (), 'k', 'gain', 'gain', 2)
%!test
%! % a state space given as a struct 'sys': the lag 2/(s + 4) under a unit step
%! d = gfst_block (gfst_diagram (), 'u', 'step');
%! d = gfst_block (d, 'p', 'state_space', 'sys', struct ('A', -4, 'B', 1, 'C', 2, 'D', 0));
%! assert (d.blocks(2).params, struct ('A', -4, 'B', 1, 'C', 2, 'D', 0));
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (gfst_connect (d, 'u', 'p'), 'p', 'y');
%! r = gfst_simulate (d, 1, 1e-3);
%! assert (r.y, 0.5 * (1 - exp (-4 * r.t)), 1e-10);
%!test
%! % control objects: a tf realised as a state space; a discrete ss gives its sample time
%! if isempty (pkg ('list', 'control'))
%!   disp ('gfst_block: control package not installed, its test is skipped');
%! else
%!   pkg load control
%!   d = gfst_block (gfst_diagram (), 'u', 'step');
%!   d = gfst_block (d, 'p', 'state_space', 'sys', tf (2, [1 4]));
%!   d = gfst_block (d, 'y', 'logger');
%!   d = gfst_connect (gfst_connect (d, 'u', 'p'), 'p', 'y');
%!   r = gfst_simulate (d, 1, 1e-3);
%!   assert (r.y, 0.5 * (1 - exp (-4 * r.t)), 1e-10);
%!   d = gfst_block (gfst_diagram (), 'q', 'discrete_state_space', 'sys', ss (0.5, 1, 1, 0, 0.01));
%!   assert (d.blocks(1).params.sample_time, 0.01);
%!   try
%!     gfst_block (gfst_diagram (), 'q', 'state_space', 'sys', ss (0.5, 1, 1, 0, 0.01));
%!     error ('no error');
%!   catch err
%!     assert (err.identifier, 'gfst:unsupported');
%!   end
%! end
%!error <sys of block 'p' must be a state space> gfst_block (gfst_diagram (), 'p', 'state_space', 'sys', 3)
%!error <block 'p' \(state_space\): A must be square> gfst_block (gfst_diagram (), 'p', 'state_space', 'A', ones (2, 3))
%!error <duplicate block name 'k'> gfst_block (gfst_block (gfst_diagram (), 'k', 'gain', 'K', 1), 'k', 'sum')
%!error <must be an identifier> gfst_block (gfst_diagram (), 'a.b', 'sum')
%!error <signs may hold only> gfst_block (gfst_diagram (), 's', 'sum', 'signs', '+*')
%!error id=gfst:notFound gfst_block (gfst_diagram (), 'x', 'nope')
%!error <wrong number of arguments> gfst_block (gfst_diagram (), 'x')
