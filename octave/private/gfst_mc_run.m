function [out, aux] = gfst_mc_run (fun, n, seed, varargin)
% The Monte Carlo runner of gfst_model_error and gfst_flutter_frf_mc: the samples' results
% in a cell (1 x n, in sample order), through Octave's parallel package (parcellfun) when
% it is installed and more than one process would run, serially (cellfun) otherwise, with
% the same numbers either way: every sample's random numbers come from its own seed.  The
% caller's rand and randn states are restored.  parcellfun's workers are fresh Octave
% processes with the caller's path: fun must be a function on the path or an anonymous
% function calling only such (no subfunctions or private functions).
%
% [out, par] = gfst_mc_run (fun, n, seed, opts): out{i} = fun (i, [seed; i]), fun seeding
%   its generators from the second argument; errors propagate.  opts (struct, fields
%   optional): parallel 'auto' (default), true (an error without the package) or false;
%   nproc (default nproc (), at most n).  par: whether parcellfun ran.
% [out, draws] = gfst_mc_run (fun, n, seed, draw, use_parallel): draws{i} = draw (i) here,
%   in order, with rand and randn seeded by seed + i, then out{i} = fun (draws{i}); a sample
%   whose fun raises an error gives out{i} = [].  use_parallel: 'auto' (default: for
%   n >= 8), true or false (falls back to cellfun without the package).
  st = {rand('state'), randn('state')};
  if numel (varargin) >= 1 && is_function_handle (varargin{1})
    draw = varargin{1};
    par = 'auto';
    if numel (varargin) >= 2
      par = varargin{2};
    end
    if ischar (par)
      par = n >= 8;
    end
    aux = cell (1, n);
    for i = 1:n
      rand ('state', seed + i);
      randn ('state', seed + i);
      aux{i} = draw (i);
    end
    rand ('state', st{1});
    randn ('state', st{2});
    np = max (2, nproc () - 1);
    par = par && n > 1 && nproc () > 1 && have_parallel ();
    out = run_cells (fun, {aux}, par, np, @(varargin) []);
    return;
  end
  opts = struct ();
  if numel (varargin) >= 1 && ~isempty (varargin{1})
    opts = varargin{1};
  end
  par = 'auto';
  if isfield (opts, 'parallel') && ~isempty (opts.parallel)
    par = opts.parallel;
  end
  np = nproc ();
  if isfield (opts, 'nproc') && ~isempty (opts.nproc)
    np = opts.nproc;
  end
  np = max (1, min (np, n));
  if ischar (par)
    par = np > 1 && have_parallel ();
  else
    par = logical (par);
    if par && ~have_parallel ()
      error ('gfst:unsupported', 'gfst_mc_run: parallel needs Octave''s parallel package (Debian octave-parallel)');
    end
  end
  idx = num2cell (1:n);
  seeds = cellfun (@(i) [seed; i], idx, 'UniformOutput', false);
  out = run_cells (fun, {idx, seeds}, par, np, []);
  rand ('state', st{1});
  randn ('state', st{2});
  aux = par;
end

% fun over the cells of args (one result per element), by parcellfun or cellfun; onerr: an
% ErrorHandler, or [] to let errors propagate
function out = run_cells (fun, args, par, np, onerr)
  eh = {};
  if ~isempty (onerr)
    eh = {'ErrorHandler', onerr};
  end
  if par
    pkg ('load', 'parallel');
    out = parcellfun (np, fun, args{:}, 'UniformOutput', false, 'VerboseLevel', 0, eh{:});
  else
    out = cellfun (fun, args{:}, 'UniformOutput', false, eh{:});
  end
  out = reshape (out, 1, []);
end

function ok = have_parallel ()
  ok = ~isempty (pkg ('list', 'parallel'));
  if ok
    try
      pkg ('load', 'parallel');
      ok = exist ('parcellfun') > 0;
    catch
      ok = false;
    end
  end
end

%!test
%! % (i, seed) form: the same numbers serially and in parallel, in sample order; the
%! % caller's stream kept
%! randn ('state', 7); x0 = randn ();
%! randn ('state', 7);
%! g = @(i, s) [i, s(:)'];
%! r1 = gfst_mc_run (g, 5, 11, struct ('parallel', false));
%! assert (randn (), x0);
%! assert (r1, arrayfun (@(i) [i 11 i], 1:5, 'UniformOutput', false));
%! if ~isempty (pkg ('list', 'parallel'))
%!   r2 = gfst_mc_run (@(i, s) [i, s(:)', norm(s)], 5, 11, struct ('nproc', 2, 'parallel', true));
%!   assert (r2, arrayfun (@(i) [i 11 i norm([11 i])], 1:5, 'UniformOutput', false));
%! end

%!test
%! % draw form: the same numbers serial and parallel; each sample's draws from its own seed
%! fun = @(d) [d(1), sum(d(2:end))];
%! draw = @(i) [i, randn(1, 3)];
%! [a, da] = gfst_mc_run (fun, 6, 10, draw, false);
%! b = gfst_mc_run (fun, 6, 10, draw, true);
%! assert (b, a);
%! randn ('state', 10 + 2);
%! assert (da{2}(2:4), randn (1, 3));
%! assert (numel (unique (cellfun (@(x) x(2), a))), 6);
%! % the caller's state is left as it was
%! randn ('state', 3); r1 = randn (); randn ('state', 3);
%! gfst_mc_run (fun, 2, 0, draw, false);
%! assert (randn (), r1);
%! % a failing sample (index 3 out of bound) gives []
%! c = gfst_mc_run (@(d) [10 20](d(1)), 3, 0, draw, false);
%! assert (c, {10, 20, []});
