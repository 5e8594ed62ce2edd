% -*- texinfo -*-
% @deftypefn {} {@var{r} =} gfst_simulate (@var{d}, @var{tfinal}, @var{dt})
% @deftypefnx {} {@var{r} =} gfst_simulate (@var{d}, @var{tfinal}, @var{dt}, 'solver', @var{s}, @dots{})
% @deftypefnx {} {[@var{r}, @var{stats}] =} gfst_simulate (@dots{})
% Simulate block diagram @var{d} from 0 to @var{tfinal} with base step @var{dt},
% entirely in C (one MEX call).
%
% @var{dt} is the fixed step of RK4 (solver @code{'rk4'}, the default) and the
% grid of the adaptive Dormand-Prince 5(4) solver (@code{'dp45'}: steps of at
% most @var{dt}, landing on every grid point).  Discrete blocks run at their
% sample times, which must be multiples of @var{dt}, and hold their outputs
% in between.  Options: @code{'rtol'} [1e-6], @code{'atol'} [1e-9],
% @code{'hmin'}, @code{'maxsteps'} [1e6] (dp45 only: a run that needs more steps,
% accepted and rejected, stops with @code{gfst:noConvergence}, e.g. a stiff diagram),
% @code{'algebraic'}: @code{'error'} (default) or @code{'solve'};
% @code{'progress'}: true prints one updating line of the steps done, with the
% time left (default: @code{gfst_options ('progress')}; the C engine reports
% about 100 times a run, between steps).
% A state, discrete state or block output that becomes NaN or Inf stops the run
% with @code{gfst:notFinite} naming the block.
%
% @code{'fuse'} [@code{'auto'}]: when every block is a source (no states, inputs
% only from sources: constants, steps, noise and what is computed from them), a
% logger, or linear time-invariant and continuous (gains, sums, muxes, state
% spaces, transfer functions, the SSCS and aerodynamic blocks), the linear
% part can be closed once at the start into one state space x' = A x + B w (w:
% the source signals it reads; algebraic loops solved), and the solver's
% stages then evaluate only the sources and that product (stored sparse when
% most of it is zero).  Outputs and loggers are still computed block by block
% at every step.  The result is the same to rounding (about 1e-15 relative).
% @code{'auto'} fuses when a cost model says it pays: the multiply-adds of one
% stage, fused (5/4 per nonzero of [A B] in compressed rows, or a third of its
% entries when dense) against block by block (each block's nonzeros of
% [A B; C D], or a third of its entries, its algebraic loops, 16 per call);
% @var{stats}.cost_blocks and @var{stats}.cost_fused give the two,
% @var{stats}.fused the decision.  A closed loop that couples every state (a
% GFST loop) fuses and runs 1.4 to 1.7 times faster; many small sparse blocks
% (118 states in 21 blocks) stay block by block, about 15 % faster there.  @code{true} fuses whenever the diagram allows it,
% @code{false} never.  Other diagrams (delays, products of states, discrete
% blocks) are stepped block by block whatever this option says.
%
% An algebraic loop is a cycle through direct-feedthrough ports.  By default
% it is an error (@code{gfst:algebraicLoop}) naming the ports of the loop.
% With @code{'algebraic', 'solve'} the loop's signals are solved at every
% evaluation.  When every block in the loop is declared linear (@code{.lti} in
% C: gains, sums, muxes, continuous state spaces and transfer functions, the
% SSCS and aerodynamic blocks), exactly: the loop is one linear system
% @code{(I - D) S = F0}, factorised once before the run.  Through any other
% block (a saturation, a product, a user type not declared linear) by Newton's
% method on the loop's torn signals, warm-started from the last solution, to
% 1e-12 relative in at most 50 iterations (@var{stats}.newton_iterations over
% the run, @var{stats}.newton_max in one solve); where it does not converge
% (no solution, e.g. y = -1 - y^2) the run stops with @code{gfst:noConvergence}
% naming the loop's blocks.  Where a nonlinear loop has several solutions
% (y = 1 - y^2: 0.618 and -1.618) it follows the one nearest the last.  A loop
% through a discrete block stays a @code{gfst:algebraicLoop} error.
%
% @var{r}.t is the time grid (column); @var{r}.@var{name} holds the samples
% of logger @var{name}, one row per sample, taken at
% @code{r.t(1:decimation:end)}.  @var{stats} gives the accepted and rejected
% steps, the derivative evaluations, whether the stages were fused and the
% Newton iterations of nonlinear algebraic loops.
% @seealso{gfst_diagram, gfst_block, gfst_linearize}
% @end deftypefn

function [r, stats] = gfst_simulate (d, tfinal, dt, varargin)
  fn = 'gfst_simulate';
  if nargin < 3 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_simulate', varargin);
  end
  d = gfst_validate_diagram (fn, 'd', d);
  gfst_check (fn, 'tfinal', tfinal, 'real', 'scalar', 'finite', 'nonnegative');
  gfst_check (fn, 'dt', dt, 'real', 'scalar', 'finite', 'positive');
  gfst_mem_check (fn, sprintf ('the time grid (%g steps)', tfinal / dt), 16 * (tfinal / dt + 1));
  % defaults of the C engine (gfst_sim_opts_default) where empty
  o = gfst_opts (fn, struct ('solver', 'rk4', 'rtol', [], 'atol', [], 'hmin', [], 'maxsteps', [], ...
                             'algebraic', 'error', 'fuse', 'auto', 'progress', []), varargin);
  gfst_check (fn, 'solver', o.solver, 'string');
  if ~any (strcmpi (o.solver, {'rk4', 'dp45'}))
    error ('gfst:badValue', '%s: solver must be ''rk4'' or ''dp45'' (got ''%s'')', fn, o.solver);
  end
  v = o.fuse;
  if ischar (v) && strcmpi (v, 'auto')
    fuse = 2;   % GFST_FUSE_AUTO
  elseif isscalar (v) && (islogical (v) || isnumeric (v)) && any (v == [0 1])
    fuse = double (v);
  else
    error ('gfst:badValue', '%s: fuse must be true, false or ''auto''', fn);
  end
  opts = struct ('solver', double (strcmpi (o.solver, 'dp45')), 'algebraic', ...
                 gfst_algebraic_opt (fn, o.algebraic), 'fuse', fuse);
  % the numeric options, each positive and finite; maxsteps also an integer
  for f = {'rtol', {}; 'atol', {}; 'hmin', {}; 'maxsteps', {'integer'}}.'
    if ~isempty (o.(f{1}))
      opts.(f{1}) = gfst_check (fn, f{1}, o.(f{1}), 'real', 'scalar', 'finite', 'positive', f{2}{:});
    end
  end
  h = gfst_progress ('start', fn, round (tfinal / dt), o.progress, 'steps');
  if h.on
    opts.progress = @(i) gfst_progress ('update', h, i);
  end
  [r, stats] = gfst_blocks_mex ('simulate', d, double (tfinal), double (dt), opts);
  gfst_progress ('done', h);
end

%!shared d
%! % first-order lag 1/(tau s + 1) driven by a unit step: y = 1 - exp(-t/tau)
%! d = gfst_diagram ();
%! d = gfst_block (d, 'u', 'step');
%! d = gfst_block (d, 'lag', 'transfer_function', 'num', 1, 'den', [0.5 1]);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (d, 'u', 'lag');
%! d = gfst_connect (d, 'lag', 'y');

%!test
%! r = gfst_simulate (d, 2, 1e-3);
%! assert (r.t, (0:2000)' * 1e-3, 1e-14);
%! assert (r.y, 1 - exp (-r.t / 0.5), 1e-11);

%!test
%! [r, s] = gfst_simulate (d, 2, 0.1, 'solver', 'dp45', 'rtol', 1e-8, 'atol', 1e-10);
%! assert (r.y, 1 - exp (-r.t / 0.5), 1e-7);
%! assert (s.steps >= 20);

%!function d = feedback_loop (r, signs, plant, k)
%! % constant r -> sum (signs) -> state space plant -> gain k -> sum.2; plant -> logger y
%! d = gfst_diagram ();
%! d = gfst_block (d, 'r', 'constant', 'value', r);
%! d = gfst_block (d, 's', 'sum', 'signs', signs);
%! d = gfst_block (d, 'p', 'state_space', plant{:});
%! d = gfst_block (d, 'g', 'gain', 'K', k);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (d, 'r', 's.1');
%! d = gfst_connect (d, 'g', 's.2');
%! d = gfst_connect (d, 's', 'p');
%! d = gfst_connect (d, 'p', 'g');
%! d = gfst_connect (d, 'p', 'y');
%!endfunction

%!test
%! % u = k y + r around x' = a x + b u, y = c x + dd u (dd ~= 0): an algebraic
%! % loop; closed by hand y = (c x + dd r) / q, x' = acl x + b r / q, q = 1 - dd k
%! a = -2; b = 1.5; c = 0.8; dd = 1.2; k = -0.7; r = 2;
%! d = feedback_loop (r, '++', {'A', a, 'B', b, 'C', c, 'D', dd}, k);
%! res = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve');
%! q = 1 - dd * k;
%! acl = a + b * k * c / q;
%! x = b * r / q / acl * (exp (acl * res.t) - 1);
%! assert (res.y, (c * x + dd * r) / q, 1e-9);

%!test
%! % fused stages equal the block-by-block ones: a lightly damped MIMO plant in an
%! % algebraic loop with a controller, driven by noise through a window (sources)
%! rand ('seed', 7);
%! A = [0 1 0 0; -400 -2 50 0; 0 0 0 1; 30 0 -900 -3];
%! d = gfst_diagram ();
%! d = gfst_block (d, 'w', 'white_noise', 'variance', [1 2], 'seed', 3);
%! d = gfst_block (d, 'win', 'step', 'time', 0.5, 'initial', [1 1], 'final', 0);
%! d = gfst_block (d, 'nw', 'product');
%! d = gfst_block (d, 's', 'sum');
%! d = gfst_block (d, 'p', 'state_space', 'A', A, 'B', [0 0; 1 0; 0 0; 0 1], 'C', [1 0 0.5 0; 0 0.2 1 0], 'D', [0.3 0; 0.1 0.2]);
%! d = gfst_block (d, 'c', 'state_space', 'A', -50, 'B', [1 1], 'C', [2; -1], 'D', [-0.4 0.1; 0 -0.3]);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (d, 'w', 'nw.1');
%! d = gfst_connect (d, 'win', 'nw.2');
%! d = gfst_connect (d, 'nw', 's.1');
%! d = gfst_connect (d, 'c', 's.2');
%! d = gfst_connect (d, 's', 'p');
%! d = gfst_connect (d, 'p', 'c');
%! d = gfst_connect (d, 'p', 'y');
%! [r1, s1] = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve', 'fuse', true);
%! [r0, s0] = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve', 'fuse', false);
%! assert (max (abs (r1.y(:) - r0.y(:))) / max (abs (r0.y(:))) < 1e-12);
%! assert (max (abs (r0.y(:))) > 1e-3);     % the noise did drive it
%! assert (s1.rhs_evals, s0.rhs_evals);
%! assert (s1.fused && ~s0.fused);
%! [r2] = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve', 'solver', 'dp45', 'rtol', 1e-9, 'fuse', true);
%! [r3] = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve', 'solver', 'dp45', 'rtol', 1e-9, 'fuse', false);
%! assert (max (abs (r2.y(:) - r3.y(:))) / max (abs (r3.y(:))) < 1e-9);

%!test
%! % the cost model of 'fuse', 'auto': a diagonal plant x' = A x + b u, y = c' x in
%! % a rank-one feedback u = r - k y.  Block by block (per call 16, a product
%! % min(nnz, r c / 3) rounded up): the plant's [A b; c' 0] (3 n nonzeros, or
%! % (n+1)^2 / 3), the sum [1 1] and the gain k, one product each.  Fused: A - k b c'
%! % is full, with b for the source r: n (n + 1) entries, a third of them dense.
%! for n = [6 30]
%!   d = feedback_loop (1, '+-', {'A', -diag(1:n), 'B', ones(n, 1), 'C', ones(1, n) / n}, 0.5);
%!   [ra, sa] = gfst_simulate (d, 0.5, 1e-3);
%!   [r0, s0] = gfst_simulate (d, 0.5, 1e-3, 'fuse', false);
%!   [r1, s1] = gfst_simulate (d, 0.5, 1e-3, 'fuse', true);
%!   cost = @(nnz, r, c) min (nnz, ceil (r * c / 3)) + 16;
%!   assert (sa.cost_blocks, cost (3 * n, n + 1, n + 1) + cost (2, 1, 2) + cost (1, 1, 1));
%!   assert (sa.cost_fused, cost (n * (n + 1), n, n + 1));
%!   assert (sa.fused, sa.cost_fused < sa.cost_blocks);
%!   assert (sa.fused, n == 6);   % n = 30: the full closed loop costs more than the blocks
%!   assert (s1.cost_fused, sa.cost_fused);
%!   assert (s1.fused && ~s0.fused);
%!   assert (ra.y, r0.y, 1e-13);
%!   assert (r1.y, r0.y, 1e-13);
%!   % the step response of the closed loop, by its eigendecomposition
%!   Acl = -diag (1:n) - 0.5 * ones (n) / n;
%!   [V, L] = eig (Acl);
%!   l = diag (L);
%!   x = real (V * (((exp (l * r0.t.') - 1) ./ l) .* (V \ ones (n, 1))));
%!   assert (r0.y, (ones (1, n) / n * x).', 1e-9);
%! end

%!test
%! % ten unit lags 1/(s + 1) in series after a unit step (fused [A B] is bidiagonal,
%! % kept in compressed rows): y = 1 - exp(-t) sum_{k<10} t^k / k! (Erlang)
%! n = 10;
%! d = gfst_block (gfst_diagram (), 'u', 'step');
%! prev = 'u';
%! for k = 1:n
%!   d = gfst_block (d, sprintf ('lag%d', k), 'transfer_function', 'num', 1, 'den', [1 1]);
%!   d = gfst_connect (d, prev, sprintf ('lag%d', k));
%!   prev = sprintf ('lag%d', k);
%! end
%! d = gfst_connect (gfst_block (d, 'y', 'logger'), prev, 'y');
%! [r1, s1] = gfst_simulate (d, 20, 1e-2);
%! [r0, s0] = gfst_simulate (d, 20, 1e-2, 'fuse', false);
%! assert (s1.fused && ~s0.fused);
%! assert (s1.cost_fused, ceil (5 / 4 * 2 * n) + 16);   % 2 n nonzeros, 5/4 each in compressed rows
%! t = r1.t;
%! assert (r1.y, 1 - exp (-t) .* sum (t .^ (0:n-1) ./ factorial (0:n-1), 2), 1e-9);
%! assert (r1.y, r0.y, 1e-14);

%!test
%! % a product of a state with a source is not linear: block by block, still right
%! d = gfst_diagram ();
%! d = gfst_block (d, 'k', 'constant', 'value', -2);
%! d = gfst_block (d, 'm', 'product');
%! d = gfst_block (d, 'i', 'state_space', 'A', 0, 'B', 1, 'C', 1, 'D', 0, 'x0', 1);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (d, 'k', 'm.1');
%! d = gfst_connect (d, 'i', 'm.2');
%! d = gfst_connect (d, 'm', 'i');
%! d = gfst_connect (d, 'i', 'y');
%! [r, s] = gfst_simulate (d, 1, 1e-3);
%! assert (r.y, exp (-2 * r.t), 1e-11);
%! assert (~s.fused);

%!test
%! % 'progress': the line of gfst_progress, ending with all steps done
%! d = gfst_block (gfst_block (gfst_diagram (), 'u', 'step'), 'y', 'logger');
%! d = gfst_block (d, 'lag', 'transfer_function', 'num', 1, 'den', [0.5 1]);
%! d = gfst_connect (gfst_connect (d, 'u', 'lag'), 'lag', 'y');
%! out = evalc ('r = gfst_simulate (d, 2, 1e-3, ''progress'', true);');
%! assert (~isempty (strfind (out, 'gfst_simulate: steps 2000/2000 (100%), done in')));
%! assert (~isempty (regexp (out, 'steps (20|40|60|80|100|120)/2000', 'once')));   % reports on the way
%! assert (r.y, 1 - exp (-r.t / 0.5), 1e-11);
%! out = evalc ('gfst_simulate (d, 2, 1e-3, ''progress'', false);');
%! assert (isempty (out));

%!function d = quadratic_loop (c)
%! % y = c - y y: constant c -> s.1, product yy of s with itself -> s.2 (signs '+-')
%! d = gfst_block (gfst_block (gfst_diagram (), 'one', 'constant', 'value', c), 's', 'sum', 'signs', '+-');
%! d = gfst_block (gfst_block (d, 'yy', 'product'), 'y', 'logger');
%! d = gfst_connect (gfst_connect (gfst_connect (d, 'one', 's.1'), 'yy', 's.2'), 's', 'yy.1');
%! d = gfst_connect (gfst_connect (d, 's', 'yy.2'), 's', 'y');
%!endfunction

%!test
%! % y = 1 - y y through a product: Newton's method gives the root (sqrt (5) - 1) / 2
%! % (the affine pass of one point's Jacobian logged 0, 1, 0, 1, ... here)
%! [r, s] = gfst_simulate (quadratic_loop (1), 1, 0.1, 'algebraic', 'solve');
%! assert (r.y, (sqrt (5) - 1) / 2 * ones (11, 1), 1e-12);
%! assert (s.newton_max >= 3 && s.newton_max <= 8);
%! % and a saturation: y = sat (1 + y / 2) = 1
%! d = gfst_block (gfst_block (gfst_diagram (), 'r', 'constant'), 's', 'sum');
%! d = gfst_block (gfst_block (gfst_block (d, 'lim', 'saturation'), 'g', 'gain', 'K', 0.5), 'y', 'logger');
%! d = gfst_connect (gfst_connect (gfst_connect (d, 'r', 's.1'), 's', 'lim'), 'lim', 'g');
%! d = gfst_connect (gfst_connect (d, 'g', 's.2'), 'lim', 'y');
%! r = gfst_simulate (d, 0.2, 0.1, 'algebraic', 'solve');
%! assert (r.y, [1; 1; 1], 1e-12);

%!error <loop through blocks 's', 'yy' did not converge> gfst_simulate (quadratic_loop (-1), 1, 0.1, 'algebraic', 'solve')
%!error <'z' \(discrete_state_space\) has discrete feedthrough> gfst_simulate (gfst_connect (gfst_connect (gfst_block (gfst_block (gfst_diagram (), 'g', 'gain', 'K', 0.5), 'z', 'discrete_state_space', 'D', 1), 'g', 'z'), 'z', 'g'), 1, 0.1, 'algebraic', 'solve')
%!error <progress must be> gfst_simulate (d, 1, 0.1, 'progress', 'yes')
%!error <fuse must be true, false or 'auto'> gfst_simulate (d, 1, 0.1, 'fuse', 2)
%!error <gfst_simulate: algebraic must be 'error' or 'solve'> gfst_simulate (d, 1, 0.1, 'algebraic', 'yes')
%!error <solver must be 'rk4' or 'dp45'> gfst_simulate (d, 1, 0.1, 'solver', 'euler')
%!error <dt must be positive> gfst_simulate (d, 1, 0)
%!error <unknown option 'tol'> gfst_simulate (d, 1, 0.1, 'tol', 1)
%!error <must be a multiple of dt> gfst_simulate (d, 1, 0.3)
