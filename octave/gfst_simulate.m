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
% @code{'algebraic'}: @code{'error'} (default) or @code{'solve'}.
% A state, discrete state or block output that becomes NaN or Inf stops the run
% with @code{gfst:notFinite} naming the block.
%
% @code{'fuse'} [true]: when every block is a source (no states, inputs only
% from sources: constants, steps, noise and what is computed from them), a
% logger, or linear time-invariant and continuous (gains, sums, muxes, state
% spaces, transfer functions, the SSCS and aerodynamic blocks), the linear
% part is closed once at the start into one state space x' = A x + B w (w:
% the source signals it reads; algebraic loops solved) and the solver's
% stages evaluate only the sources and that product.  Outputs and loggers
% are still computed block by block at every step.  The result is the same
% to rounding (about 1e-15 relative); a GFST loop runs about 1.6 times faster.
% Other diagrams (delays, products of states, discrete blocks) are stepped
% block by block whatever this option says; @code{'fuse', false} forces it.
%
% An algebraic loop is a cycle through direct-feedthrough ports.  By default
% it is an error (@code{gfst:algebraicLoop}) naming the ports of the loop.
% With @code{'algebraic', 'solve'} the loop's signals are solved exactly at
% every evaluation: when every block in the loop has linear feedthrough
% (gains, sums, state spaces and transfer functions, the SSCS and aerodynamic
% blocks), the loop is one linear system @code{(I - D) S = F0}, factorised
% once before the run.  A loop through a nonlinear block (saturation,
% product) stays an error that names the block.
%
% @var{r}.t is the time grid (column); @var{r}.@var{name} holds the samples
% of logger @var{name}, one row per sample, taken at
% @code{r.t(1:decimation:end)}.  @var{stats} gives the accepted and rejected
% steps, the derivative evaluations and whether the stages were fused.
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
                             'algebraic', 'error', 'fuse', true), varargin);
  gfst_check (fn, 'solver', o.solver, 'string');
  if ~any (strcmpi (o.solver, {'rk4', 'dp45'}))
    error ('gfst:badValue', '%s: solver must be ''rk4'' or ''dp45'' (got ''%s'')', fn, o.solver);
  end
  opts = struct ('solver', double (strcmpi (o.solver, 'dp45')), 'algebraic', gfst_algebraic_opt (fn, o.algebraic));
  for f = {'rtol', 'atol', 'hmin'}
    if ~isempty (o.(f{1}))
      gfst_check (fn, f{1}, o.(f{1}), 'real', 'scalar', 'finite', 'positive');
      opts.(f{1}) = double (o.(f{1}));
    end
  end
  v = o.fuse;
  if ~(isscalar (v) && (islogical (v) || isnumeric (v)) && any (v == [0 1]))
    error ('gfst:badValue', '%s: fuse must be true or false', fn);
  end
  opts.fuse = double (v);
  if ~isempty (o.maxsteps)
    opts.maxsteps = gfst_check (fn, 'maxsteps', o.maxsteps, 'real', 'scalar', 'finite', 'positive', 'integer');
  end
  [r, stats] = gfst_blocks_mex ('simulate', d, double (tfinal), double (dt), opts);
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

%!test
%! % u = k y + r around x' = a x + b u, y = c x + dd u (dd ~= 0): an algebraic
%! % loop; closed by hand y = (c x + dd r) / q, x' = acl x + b r / q, q = 1 - dd k
%! a = -2; b = 1.5; c = 0.8; dd = 1.2; k = -0.7; r = 2;
%! d = gfst_diagram ();
%! d = gfst_block (d, 'r', 'constant', 'value', r);
%! d = gfst_block (d, 's', 'sum');
%! d = gfst_block (d, 'p', 'state_space', 'A', a, 'B', b, 'C', c, 'D', dd);
%! d = gfst_block (d, 'g', 'gain', 'K', k);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_connect (d, 'r', 's.1');
%! d = gfst_connect (d, 'g', 's.2');
%! d = gfst_connect (d, 's', 'p');
%! d = gfst_connect (d, 'p', 'g');
%! d = gfst_connect (d, 'p', 'y');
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
%! [r1, s1] = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve');
%! [r0, s0] = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve', 'fuse', false);
%! assert (max (abs (r1.y(:) - r0.y(:))) / max (abs (r0.y(:))) < 1e-12);
%! assert (max (abs (r0.y(:))) > 1e-3);     % the noise did drive it
%! assert (s1.rhs_evals, s0.rhs_evals);
%! assert (s1.fused && ~s0.fused);
%! [r2] = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve', 'solver', 'dp45', 'rtol', 1e-9);
%! [r3] = gfst_simulate (d, 1, 1e-3, 'algebraic', 'solve', 'solver', 'dp45', 'rtol', 1e-9, 'fuse', false);
%! assert (max (abs (r2.y(:) - r3.y(:))) / max (abs (r3.y(:))) < 1e-9);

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

%!error <fuse must be true or false> gfst_simulate (d, 1, 0.1, 'fuse', 2)
%!error <'lim' has nonlinear feedthrough> gfst_simulate (gfst_connect (gfst_connect (gfst_block (gfst_block (gfst_diagram (), 'g', 'gain', 'K', [0.5 0; 0 1]), 'lim', 'saturation'), 'g', 'lim'), 'lim', 'g'), 1, 0.1, 'algebraic', 'solve')
%!error <gfst_simulate: algebraic must be 'error' or 'solve'> gfst_simulate (d, 1, 0.1, 'algebraic', 'yes')
%!error <solver must be 'rk4' or 'dp45'> gfst_simulate (d, 1, 0.1, 'solver', 'euler')
%!error <dt must be positive> gfst_simulate (d, 1, 0)
%!error <unknown option 'tol'> gfst_simulate (d, 1, 0.1, 'tol', 1)
%!error <must be a multiple of dt> gfst_simulate (d, 1, 0.3)
