function [results, par] = gfst_mc_run (fun, nsamples, seed, opts)
% [results, par] = gfst_mc_run (fun, nsamples, seed, opts): run the Monte Carlo samples
% fun (i, s) for i = 1:nsamples and return their results in a cell (1 x nsamples, in
% sample order); s = [seed; i] is the sample's seed, from which fun seeds its generators
% (rand ('state', s), randn ('state', s)), so the numbers do not depend on which process
% runs a sample.  par: whether parcellfun ran.  Through Octave's parallel package
% (parcellfun) its workers are fresh Octave processes with the caller's path: fun must be a
% function on the path or an anonymous function calling only such (no subfunctions or
% private functions).  The caller's rand and randn states are restored.  opts (struct,
% fields optional): parallel 'auto' (default: parcellfun when the package is installed
% and more than one process would run), true or false; nproc (default nproc (), at most
% nsamples).
  if nargin < 4 || isempty (opts)
    opts = struct ();
  end
  par = 'auto';
  if isfield (opts, 'parallel') && ~isempty (opts.parallel)
    par = opts.parallel;
  end
  np = nproc ();
  if isfield (opts, 'nproc') && ~isempty (opts.nproc)
    np = opts.nproc;
  end
  np = max (1, min (np, nsamples));
  if ischar (par)
    par = np > 1 && have_parallel ();
  else
    par = logical (par);
    if par && ~have_parallel ()
      error ('gfst:unsupported', 'gfst_mc_run: parallel needs Octave''s parallel package (Debian octave-parallel)');
    end
  end
  s_rand = rand ('state');
  s_randn = randn ('state');
  idx = 1:nsamples;
  seeds = arrayfun (@(i) [seed; i], idx, 'UniformOutput', false);
  if par
    pkg ('load', 'parallel');
    results = parcellfun (max (np, 1), fun, num2cell (idx), seeds, 'UniformOutput', false, 'VerboseLevel', 0);
    results = reshape (results, 1, []);
  else
    results = cell (1, nsamples);
    for i = idx
      results{i} = fun (i, seeds{i});
    end
  end
  rand ('state', s_rand);
  randn ('state', s_randn);
end

function ok = have_parallel ()
  ok = ~isempty (pkg ('list', 'parallel'));
end

%!test
%! % the same numbers serially and in parallel, in sample order; the caller's stream kept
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
