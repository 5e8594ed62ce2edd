function [out, draws] = gfst_mc_run (fun, n, seed, draw, use_parallel)
% [out, draws] = gfst_mc_run (fun, n, seed, draw, use_parallel): the Monte Carlo
% runner.  draws{i} = draw(i) with rand and randn seeded by seed + i just before (here,
% in order, and the caller's state restored after), then out{i} = fun(draws{i}): the
% random numbers of a sample do not depend on the order or on the process that runs it.
% use_parallel: true runs fun with parcellfun of Octave's parallel package (nproc - 1
% workers, at least 2) when 'pkg load parallel' works; 'auto' [default] likewise for
% n >= 8; false, or no package: cellfun.  The results are the same either way.
% parcellfun runs fun in other processes: fun must be an anonymous function of
% functions on the path (no subfunctions, no private functions); draw may be anything.
% A sample whose fun raises an error gives out{i} = [] (either way).
  if nargin < 5
    use_parallel = 'auto';
  end
  if ischar (use_parallel)
    use_parallel = n >= 8;
  end
  st = {rand('state'), randn('state')};
  draws = cell (1, n);
  for i = 1:n
    rand ('state', seed + i);
    randn ('state', seed + i);
    draws{i} = draw (i);
  end
  rand ('state', st{1});
  randn ('state', st{2});
  if use_parallel && n > 1 && nproc () > 1 && have_parallel ()
    out = parcellfun (max (2, nproc () - 1), fun, draws, 'UniformOutput', false, 'VerboseLevel', 0, ...
                      'ErrorHandler', @(varargin) []);
  else
    out = cellfun (fun, draws, 'UniformOutput', false, 'ErrorHandler', @(varargin) []);
  end
end

function ok = have_parallel ()
  try
    pkg ('load', 'parallel');
    ok = exist ('parcellfun') > 0;
  catch
    ok = false;
  end
end

%!test
%! % the same numbers serial and parallel; each sample's draws from its own seed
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
