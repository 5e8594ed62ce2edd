function [out, aux] = gfst_mc_run (fun, n, seed, varargin)
% The Monte Carlo runner of gfst_model_error and gfst_flutter_frf_mc: the samples' results
% in a cell (1 x n, in sample order), through Octave's parallel package (parcellfun) when
% it is installed and more than one process would run, serially otherwise, with the same
% numbers either way: every sample's random numbers come from its own seed.  The
% caller's rand and randn states are restored.  parcellfun's workers are fresh Octave
% processes with the caller's path: fun must be a function on the path or an anonymous
% function calling only such (no subfunctions or private functions).
%
% [out, par] = gfst_mc_run (fun, n, seed, opts): out{i} = fun (i, [seed; i]), fun seeding
%   its generators from the second argument; errors propagate.  opts (struct, fields
%   optional): parallel 'auto' (default), true (an error without the package) or false;
%   nproc (default nproc (), at most n); and the progress fields below.  par: whether
%   parcellfun ran.
% [out, draws] = gfst_mc_run (fun, n, seed, draw, use_parallel, opts): draws{i} = draw (i)
%   here, in order, with rand and randn seeded by seed + i, then out{i} = fun (draws{i}); a
%   sample whose fun raises an error gives out{i} = [].  use_parallel: 'auto' (default:
%   for n >= 8), true or false (falls back to serial without the package).
% Progress (opts fields): progress (the caller's 'progress' option; [] or absent: the
%   session default, gfst_options ('progress')), label (the public function's name),
%   weights (1 x n: the samples each call of fun runs, default ones; the line counts
%   samples).  Serially the line moves per sample; through parcellfun (its own output
%   off) per finished chunk of about n / 20 calls (at least one per process).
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
    opts = struct ();
    if numel (varargin) >= 3 && ~isempty (varargin{3})
      opts = varargin{3};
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
    out = run_cells (fun, {aux}, par, np, true, progress_of (opts, n));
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
  out = run_cells (fun, {idx, seeds}, par, np, false, progress_of (opts, n));
  rand ('state', st{1});
  randn ('state', st{2});
  aux = par;
end

% the progress fields of opts, with their defaults
function p = progress_of (opts, n)
  p = struct ('on', [], 'label', 'gfst_mc_run', 'w', ones (1, n));
  if isfield (opts, 'progress')
    p.on = opts.progress;
  end
  if isfield (opts, 'label') && ~isempty (opts.label)
    p.label = opts.label;
  end
  if isfield (opts, 'weights') && ~isempty (opts.weights)
    p.w = reshape (opts.weights, 1, []);
  end
end

% fun over the cells of args (one result per element), by parcellfun or serially, with a
% progress line; catch: a sample whose fun raises an error gives [] (else errors propagate)
function out = run_cells (fun, args, par, np, catch_errors, p)
  n = numel (args{1});
  out = cell (1, n);
  h = gfst_progress ('start', p.label, sum (p.w), p.on, 'samples');
  done = 0;
  if par
    eh = {};
    if catch_errors
      eh = {'ErrorHandler', @(varargin) []};
    end
    pkg ('load', 'parallel');
    chunk = n;   % one call when nobody watches: each call starts its processes anew
    if h.on
      chunk = max (np, ceil (n / 20));
    end
    for a = 1:chunk:n
      k = a:min (n, a + chunk - 1);
      sub = cellfun (@(c) c(k), args, 'UniformOutput', false);
      out(k) = reshape (parcellfun (np, fun, sub{:}, 'UniformOutput', false, 'VerboseLevel', 0, eh{:}), 1, []);
      done = done + sum (p.w(k));
      gfst_progress ('update', h, done);
    end
  else
    for i = 1:n
      a = cellfun (@(c) c{i}, args, 'UniformOutput', false);
      if catch_errors
        try
          out{i} = fun (a{:});
        catch
          out{i} = [];
        end
      else
        out{i} = fun (a{:});
      end
      done = done + p.w(i);
      gfst_progress ('update', h, done);
    end
  end
  gfst_progress ('done', h);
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

%!test
%! % progress: on prints the line to "samples n/n (100%)" (serially and through parcellfun),
%! % counting the weights; off prints nothing
%! g = @(i, s) i;
%! out = evalc ('r = gfst_mc_run (g, 4, 0, struct (''parallel'', false, ''progress'', true, ''label'', ''f''));');
%! assert (r, {1, 2, 3, 4});
%! lines = strtrim (strsplit (out, char (13)));
%! assert (lines{2}, 'f: samples 0/4 (0%)');
%! assert (~isempty (regexp (lines{4}, '^f: samples 2/4 \(50%\), about [0-9.]+ s left$', 'once')));
%! assert (~isempty (regexp (out, 'f: samples 4/4 \(100%\), done in', 'once')));
%! out = evalc ('r = gfst_mc_run (g, 3, 0, struct (''parallel'', false, ''progress'', false));');
%! assert (out, '');
%! out = evalc ('r = gfst_mc_run (g, 2, 0, struct (''parallel'', false, ''progress'', true, ''weights'', [3 5]));');
%! assert (~isempty (strfind (out, 'gfst_mc_run: samples 3/8 (38%)')));
%! assert (~isempty (strfind (out, 'samples 8/8 (100%), done in')));
%! if ~isempty (pkg ('list', 'parallel'))
%!   out = evalc ('r = gfst_mc_run (g, 5, 0, struct (''parallel'', true, ''nproc'', 2, ''progress'', true, ''label'', ''f''));');
%!   assert (r, {1, 2, 3, 4, 5});
%!   assert (~isempty (strfind (out, 'f: samples 2/5 (40%)')));
%!   assert (~isempty (strfind (out, 'f: samples 5/5 (100%), done in')));
%!   out = evalc ('r = gfst_mc_run (g, 5, 0, struct (''parallel'', true, ''nproc'', 2, ''progress'', false));');
%!   assert (out, '');
%! end
%! % draw form, both paths; a failing sample still counts
%! draw = @(i) i;
%! for par = [false true]
%!   out = evalc ('c = gfst_mc_run (@(d) [10 20](d), 3, 0, draw, par, struct (''progress'', true, ''label'', ''m''));');
%!   assert (c, {10, 20, []});
%!   assert (~isempty (strfind (out, 'm: samples 3/3 (100%), done in')));
%! end
