% -*- texinfo -*-
% @deftypefn {} {@var{lin} =} gfst_linearize (@var{d})
% @deftypefnx {} {@var{lin} =} gfst_linearize (@var{d}, @var{inputs}, @var{outputs})
% @deftypefnx {} {@var{lin} =} gfst_linearize (@dots{}, 'algebraic', 'solve')
% State-space model x' = A x + B w, z = C x + D w of diagram @var{d} at its
% initial state and current parameters.
%
% The inputs w are additive perturbations of signals and the outputs z are
% signals, each named @code{'block.port'} (an input port names the signal
% driving it); give a string or a cell array of them.  By default the inputs
% are the outputs of every source block (blocks without inputs or states) and
% the outputs are the signals into the loggers, so for a closed loop
% @code{eig (lin.A)} tells its stability.  Linear blocks enter exactly; blocks
% without a Jacobian of their own are differentiated numerically (central
% differences).  A zero-order hold counts as a unit gain; other discrete blocks
% with inputs, and transport delays, are refused (replace a delay by a Pade
% transfer function to linearise).
%
% With @code{'algebraic', 'solve'} a diagram with algebraic loops is linearised
% with the loops solved at the initial point (as in @code{gfst_simulate}: loops
% of linear blocks exactly, others by Newton's method); by default such a loop
% is a @code{gfst:algebraicLoop} error.
%
% @var{lin} has fields @code{A}, @code{B}, @code{C}, @code{D} and
% @code{state_block} (the block of each state), and @code{inputs}, @code{outputs} (the
% signal names) when they are given; @code{gfst_to_ss (lin)} makes a control ss object.
% @seealso{gfst_simulate, gfst_diagram}
% @end deftypefn

function lin = gfst_linearize (d, varargin)
  fn = 'gfst_linearize';
  opts = struct ('algebraic', 0);
  args = varargin;
  if numel (args) >= 2 && ischar (args{end - 1}) && strcmp (args{end - 1}, 'algebraic')
    opts.algebraic = gfst_algebraic_opt (fn, args{end});
    args = args(1:end - 2);
  end
  if nargin < 1 || ~(numel (args) == 0 || numel (args) == 2)
    gfst_usage ('gfst_linearize');
  end
  d = gfst_validate_diagram (fn, 'd', d);
  if isempty (args)
    args = {{}, {}};
  end
  lin = gfst_blocks_mex ('linearise', d, args{1}, args{2}, opts);
  if ~isempty (args{1})
    lin.inputs = cellstr (args{1});
    lin.outputs = cellstr (args{2});
  end
end

%!test
%! % unity feedback around 2/(s (s + 3)) from reference r to output y:
%! % closed loop 2 / (s^2 + 3 s + 2)
%! d = gfst_diagram ();
%! d = gfst_block (d, 'r', 'constant', 'value', 0);
%! d = gfst_block (d, 'e', 'sum', 'signs', '+-');
%! d = gfst_block (d, 'p', 'transfer_function', 'num', 2, 'den', [1 3 0]);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (d, 'r', 'e.1');
%! d = gfst_connect (d, 'p', 'e.2');
%! d = gfst_connect (d, 'e', 'p');
%! d = gfst_connect (d, 'p', 'y');
%! lin = gfst_linearize (d);
%! assert (sort (eig (lin.A)), [-2; -1], 1e-12);
%! s = 1.7i;
%! H = lin.C * ((s * eye (2) - lin.A) \ lin.B) + lin.D;
%! assert (H, 2 / (s^2 + 3*s + 2), 1e-12);
%! % a perturbation of the error signal seen at the plant output: P / (1 + P) again
%! lo = gfst_linearize (d, 'e.y', 'p.y');
%! assert ({lo.inputs, lo.outputs}, {{'e.y'}, {'p.y'}});
%! H = lo.C * ((s * eye (2) - lo.A) \ lo.B) + lo.D;
%! assert (H, 2 / (s^2 + 3*s + 2) + 0, 1e-12);

%!test
%! % an algebraic loop: unity feedback around (s + 2)/(s + 1) (biproper),
%! % closed loop (s + 2) / (2 s + 3): pole -3/2, D = 1/2
%! d = gfst_diagram ();
%! d = gfst_block (d, 'r', 'constant', 'value', 0);
%! d = gfst_block (d, 'e', 'sum', 'signs', '+-');
%! d = gfst_block (d, 'p', 'transfer_function', 'num', [1 2], 'den', [1 1]);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (d, 'r', 'e.1');
%! d = gfst_connect (d, 'p', 'e.2');
%! d = gfst_connect (d, 'e', 'p');
%! d = gfst_connect (d, 'p', 'y');
%! lin = gfst_linearize (d, 'algebraic', 'solve');
%! assert (eig (lin.A), -1.5, 1e-12);
%! assert (lin.D, 0.5, 1e-12);
%! s = 0.9i;
%! assert (lin.C * ((s - lin.A) \ lin.B) + lin.D, (s + 2) / (2 * s + 3), 1e-12);
%! lo = gfst_linearize (d, 'r.y', 'p.y', 'algebraic', 'solve');
%! assert (lo.D, 0.5, 1e-12);
%!test
%! % y = c - y y through a product, about its root y = (sqrt (5) - 1) / 2 at c = 1:
%! % dy/dc = 1 / (1 + 2 y) = 1 / sqrt (5)
%! d = gfst_block (gfst_block (gfst_diagram (), 'one', 'constant'), 's', 'sum', 'signs', '+-');
%! d = gfst_block (gfst_block (d, 'yy', 'product'), 'y', 'logger');
%! d = gfst_connect (gfst_connect (gfst_connect (d, 'one', 's.1'), 'yy', 's.2'), 's', 'yy.1');
%! d = gfst_connect (gfst_connect (d, 's', 'yy.2'), 's', 'y');
%! lin = gfst_linearize (d, 'one.y', 's.y', 'algebraic', 'solve');
%! assert (lin.D, 1 / sqrt (5), 1e-9);

%!error <algebraic loop> gfst_linearize (gfst_connect (gfst_connect (gfst_block (gfst_block (gfst_diagram (), 'k', 'gain', 'K', [0.5 0; 0 1]), 'y', 'logger'), 'k', 'k'), 'k', 'y'))
%!error <algebraic must be 'error' or 'solve'> gfst_linearize (gfst_diagram (), 'algebraic', 1)

%!error <no signal|has no output port> gfst_linearize (gfst_block (gfst_diagram (), 'c', 'constant'), 'c.9', 'c')
%!error <wrong number of arguments> gfst_linearize (gfst_diagram (), {})
