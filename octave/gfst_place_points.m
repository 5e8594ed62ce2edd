% -*- texinfo -*-
% @deftypefn  {} {[@var{sel}, @var{info}] =} gfst_place_points (@var{prob}, @var{nmeas}, @var{nexc})
% @deftypefnx {} {[@var{sel}, @var{info}] =} gfst_place_points (@dots{}, @var{name}, @var{value}, @dots{})
% Choose @var{nmeas} measurement and @var{nexc} excitation points among the candidates
% of @var{prob} (@code{gfst_place_problem}) by a genetic algorithm that minimises
% @code{gfst_place_objective} (paper section 4.2).
%
% An individual is a pair of index sets (measurement, excitation), each without repeats
% (a candidate may carry a sensor and a shaker).  Each generation keeps the @code{'elite'}
% best individuals and fills the rest with children of parents chosen by tournaments: a
% crossover keeps the points both parents share and draws the others from the union of
% their sets, and a mutation moves a point to one of its 8 nearest candidates or to any
% allowed one; both keep the indices distinct and the constraints satisfied, so every
% individual is feasible.  A child met before is moved again, and a subset met again is
% not evaluated again.  Every @code{'local_search'} generations and at the end, a local
% search refines the best individual (single points moved to one of their 8 nearest
% candidates while J falls).  The algorithm runs in C; the same @code{'seed'} gives the
% same result.
%
% Options:
% @table @code
% @item 'population', 'generations'
% population size (default 50) and generations after the initial one (100)
% @item 'tournament', 'elite', 'crossover', 'mutation'
% tournament size (3), individuals copied unchanged (2), probability of a crossover
% (0.9), probability per point of a move (default @code{1/(nmeas+nexc)})
% @item 'stall'
% stop after this many generations without improvement (default 0: never)
% @item 'local_search'
% generations between local searches of the best individual (default 10; 0: none)
% @item 'seed'
% non-negative integer (default 1)
% @item 'min_distance'
% least distance between two excitation points (shakers cannot stand on top of each
% other), or @code{[d_meas d_exc]} for both sets (default 0)
% @item 'exclude'
% candidates that may not be chosen (indices or a logical mask, e.g. near the clamp), or a
% struct with fields @code{meas} and @code{exc} for each set
% @item 'fixed'
% struct with fields @code{meas} and/or @code{exc}: candidates always chosen (counted in
% @var{nmeas}, @var{nexc})
% @item 'progress'
% true: print one updating line over the generations, with the time left (default:
% @code{gfst_options ('progress')})
% @end table
%
% @var{sel} has @code{meas}, @code{exc} (sorted indices), @code{xy_meas}, @code{xy_exc}
% and @code{J}; @var{J} is finite and the constraints hold.  @var{info} has
% @code{history} (one row per generation from the initial one: best and mean finite J;
% the final local search may lower @code{sel.J} below the last best),
% @code{evaluations} (objective evaluations), @code{generations} (run) and @code{options}.
%
% Example:
% @example
% [sel, info] = gfst_place_points (prob, 6, 3, 'min_distance', 0.1, 'seed', 2);
% gfst_place_plot (prob, sel, info);
% @end example
% @seealso{gfst_place_problem, gfst_place_objective, gfst_place_plot}
% @end deftypefn

function [sel, info] = gfst_place_points (prob, nmeas, nexc, varargin)
  fn = 'gfst_place_points';
  if nargin < 3
    gfst_usage ('gfst_place_points');
  end
  prob = gfst_validate_place (fn, 'prob', prob);
  nc = size (prob.cand, 1);
  gfst_check (fn, 'nmeas', nmeas, 'real', 'scalar', 'integer', 'positive');
  gfst_check (fn, 'nexc', nexc, 'real', 'scalar', 'integer', 'positive');
  if nmeas > nc
    error ('gfst:badValue', '%s: nmeas (%d) must not exceed the number of candidates (%d)', fn, nmeas, nc);
  end
  if nexc > nc
    error ('gfst:badValue', '%s: nexc (%d) must not exceed the number of candidates (%d)', fn, nexc, nc);
  end
  o = gfst_opts (fn, struct ('population', 50, 'generations', 100, 'tournament', 3, 'elite', 2, ...
                             'crossover', 0.9, 'mutation', [], 'stall', 0, 'local_search', 10, 'seed', 1, 'progress', [], ...
                             'min_distance', 0, 'exclude', [], 'fixed', struct ()), varargin);
  gfst_check (fn, 'population', o.population, 'real', 'scalar', 'integer', 'range', [4 1e5]);
  gfst_check (fn, 'generations', o.generations, 'real', 'scalar', 'integer', 'range', [0 1e6]);
  gfst_check (fn, 'tournament', o.tournament, 'real', 'scalar', 'integer', 'range', [1 o.population]);
  gfst_check (fn, 'elite', o.elite, 'real', 'scalar', 'integer', 'range', [0 o.population - 1]);
  gfst_check (fn, 'crossover', o.crossover, 'real', 'scalar', 'range', [0 1]);
  if isempty (o.mutation)
    o.mutation = 1 / (nmeas + nexc);
  end
  gfst_check (fn, 'mutation', o.mutation, 'real', 'scalar', 'range', [0 1]);
  gfst_check (fn, 'stall', o.stall, 'real', 'scalar', 'integer', 'nonnegative');
  gfst_check (fn, 'local_search', o.local_search, 'real', 'scalar', 'integer', 'nonnegative');
  gfst_check (fn, 'seed', o.seed, 'real', 'scalar', 'integer', 'range', [0 2^53]);
  gfst_check (fn, 'min_distance', o.min_distance, 'real', 'finite', 'nonnegative', 'nonempty');
  if numel (o.min_distance) == 1
    dmin = [0 o.min_distance];
  elseif numel (o.min_distance) == 2
    dmin = o.min_distance(:)';
  else
    error ('gfst:badSize', '%s: min_distance must be a scalar (excitation points) or [d_meas d_exc]', fn);
  end
  [allow_m, allow_e] = allowed (fn, o.exclude, nc);
  [fix_m, fix_e] = fixed (fn, o.fixed, nc);
  c = struct ('population', o.population, 'generations', o.generations, 'tournament', o.tournament, ...
              'elite', o.elite, 'stall', o.stall, 'local', o.local_search, 'crossover', o.crossover, 'mutation', o.mutation, ...
              'seed', o.seed, 'dmin_meas', dmin(1), 'dmin_exc', dmin(2), 'allow_meas', double (allow_m), ...
              'allow_exc', double (allow_e), 'fixed_meas', fix_m, 'fixed_exc', fix_e);
  if isempty (o.progress)
    o.progress = gfst_options ('progress');   % the session default
  end
  gfst_check (fn, 'progress', o.progress, 'logical');
  h = gfst_progress ('start', fn, o.generations, o.progress, 'generations');
  c.progress = [];
  if o.progress
    c.progress = @(g) gfst_progress ('update', h, g);
  end
  if isfield (prob, 'eval')
    f = prob.eval;
    prob.eval = @(im, ie) guarded (f, im, ie);
  end
  try
    [m, e, J, hist, nev, ngen] = gfst_place_ga_mex (prob, nmeas, nexc, c);
    gfst_progress ('done', h);
  catch err
    % the C library names its fields; the user gave min_distance, exclude and fixed
    msg = regexprep (err.message, 'dmin_(meas|exc)', 'min_distance');
    msg = regexprep (msg, 'fixed_(meas|exc)', 'fixed.$1');
    error (err.identifier, '%s', msg);
  end
  sel.meas = m;
  sel.exc = e;
  sel.xy_meas = prob.cand(m, :);
  sel.xy_exc = prob.cand(e, :);
  sel.J = J;
  info.history = hist(1:ngen + 1, :);
  info.evaluations = nev;
  info.generations = ngen;
  info.options = o;
end

function [J, err] = guarded (f, im, ie)
% the objective of an Octave-evaluated problem, its error handed to the C GA as a value
  err = [];
  try
    J = f (im, ie);
  catch e
    J = NaN;
    err = struct ('message', e.message, 'identifier', e.identifier);
  end
end

function [am, ae] = allowed (fn, ex, nc)
% candidates allowed in each set
  if isstruct (ex)
    if ~isscalar (ex) || ~isempty (setdiff (fieldnames (ex), {'meas', 'exc'}))
      error ('gfst:badValue', '%s: exclude as a struct must have fields meas and/or exc', fn);
    end
    am = mask (fn, 'exclude.meas', field_or (ex, 'meas'), nc);
    ae = mask (fn, 'exclude.exc', field_or (ex, 'exc'), nc);
  else
    am = mask (fn, 'exclude', ex, nc);
    ae = am;
  end
end

function a = mask (fn, name, ex, nc)
  a = true (nc, 1);
  if isempty (ex)
    return;
  end
  if islogical (ex)
    if numel (ex) ~= nc
      error ('gfst:badSize', '%s: %s as a logical mask must have one entry per candidate (%d)', fn, name, nc);
    end
    a(ex(:)) = false;
  else
    gfst_check (fn, name, ex, 'real', 'finite', 'vector', 'integer', 'range', [1 nc]);
    a(ex) = false;
  end
end

function [fm, fe] = fixed (fn, fx, nc)
  if ~isstruct (fx) || ~isscalar (fx)
    error ('gfst:badType', '%s: fixed must be a struct with fields meas and/or exc', fn);
  end
  bad = setdiff (fieldnames (fx), {'meas', 'exc'});
  if ~isempty (bad)
    error ('gfst:badValue', '%s: fixed has an unknown field ''%s'' (meas, exc)', fn, bad{1});
  end
  fm = field_or (fx, 'meas');
  fe = field_or (fx, 'exc');
  if ~isempty (fm)
    gfst_check (fn, 'fixed.meas', fm, 'real', 'finite', 'vector', 'integer', 'range', [1 nc]);
  end
  if ~isempty (fe)
    gfst_check (fn, 'fixed.exc', fe, 'real', 'finite', 'vector', 'integer', 'range', [1 nc]);
  end
  fm = double (fm(:)');
  fe = double (fe(:)');
end

function v = field_or (s, f)
  if isfield (s, f)
    v = s.(f);
  else
    v = [];
  end
end

%!shared prob, prob16, fe, mdl, aero
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 4, 0.01);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 5, 'nchord', 4));
%! prob = gfst_place_problem (fe, mdl, aero);
%! [gx, gy] = meshgrid ([0.55 0.7 0.85 1.0], [0.08 0.2 0.32 0.44]);
%! prob16 = gfst_place_problem (fe, mdl, aero, [gx(:) gy(:)], 'modes', 1:3);

%!test
%! % 'progress': one line rewritten per generation, the same result, quiet by default
%! out = evalc ('[s1, i1] = gfst_place_points (prob16, 3, 3, ''generations'', 4, ''progress'', true);');
%! lines = strsplit (out, char (13));
%! assert (~isempty (strfind (lines{2}, 'gfst_place_points: generations 0/4')));
%! assert (~isempty (regexp (lines{end}, '4/4 \(100%\), done in [0-9.]+ s', 'once')));
%! [s2, i2] = gfst_place_points (prob16, 3, 3, 'generations', 4);
%! assert ([s1.meas s1.exc s1.J], [s2.meas s2.exc s2.J]);
%! assert (evalc ('gfst_place_points (prob16, 3, 3, ''generations'', 4);'), '');

%!test
%! % 3 + 3 points out of 16: the GA finds the exhaustive optimum in at least 9 of 10 seeds,
%! % with far fewer evaluations than the 560^2 subsets.  The modes objective is a sum of a
%! % measurement and an excitation part, so the optimum of the enumeration is found by
%! % enumerating each part with the other held fixed (checked: the cross sums agree).
%! C = nchoosek (1:16, 3);
%! n = rows (C);
%! Jm = gfst_place_objective (prob16, C, repmat ([1 2 5], n, 1));   % any non-collinear set
%! [~, im] = min (Jm);
%! Je = gfst_place_objective (prob16, repmat (C(im, :), n, 1), C);
%! [Jbest, ie] = min (Je);
%! Jx = gfst_place_objective (prob16, C([im 7], :), C([ie 7], :));
%! Jy = gfst_place_objective (prob16, C([im 7], :), C([7 ie], :));
%! assert (sum (Jx), sum (Jy), 1e-10 * sum (Jx));
%! hits = 0;
%! for seed = 1:10
%!   [sel, info] = gfst_place_points (prob16, 3, 3, 'population', 30, 'generations', 60, 'seed', seed);
%!   hits = hits + (abs (sel.J - Jbest) <= 1e-12 * Jbest);
%!   assert (info.evaluations < n ^ 2 / 100);
%!   assert (sel.J >= Jbest * (1 - 1e-12));
%! end
%! assert (hits >= 9);

%!test
%! % with the same number of evaluations, the GA beats the best of random subsets
%! rand ('state', 3);
%! nc = rows (prob.cand);
%! for seed = 1:3
%!   [sel, info] = gfst_place_points (prob, 6, 3, 'seed', seed, 'generations', 60);
%!   N = info.evaluations;
%!   Rm = zeros (N, 6); Re = zeros (N, 3);
%!   for i = 1:N
%!     p = randperm (nc); Rm(i, :) = p(1:6);
%!     p = randperm (nc); Re(i, :) = p(1:3);
%!   end
%!   assert (sel.J < min (gfst_place_objective (prob, Rm, Re)));
%!   % the J returned is the objective of the subset returned
%!   assert (sel.J, gfst_place_objective (prob, sel.meas, sel.exc), 1e-12 * sel.J);
%!   assert (sel.xy_meas, prob.cand(sel.meas, :));
%!   h = info.history;
%!   assert (rows (h), info.generations + 1);
%!   assert (all (diff (h(:, 1)) <= 0));              % elitism: the best never gets worse
%!   assert (sel.J <= h(end, 1));
%! end

%!test
%! % constraints: min_distance between the shakers (and sensors), exclude, fixed; same seed, same result
%! d = 0.3;
%! [sel, info] = gfst_place_points (prob, 5, 3, 'min_distance', [0.15 d], 'generations', 30, ...
%!                                  'exclude', find (prob.cand(:, 1) > 0.9), 'fixed', struct ('exc', 2));
%! D = @(xy) sqrt ((xy(:, 1) - xy(:, 1)') .^ 2 + (xy(:, 2) - xy(:, 2)') .^ 2) + 1e9 * eye (rows (xy));
%! assert (min (min (D (sel.xy_exc))) >= d);
%! assert (min (min (D (sel.xy_meas))) >= 0.15);
%! assert (all ([sel.xy_meas(:, 1); sel.xy_exc(:, 1)] <= 0.9));
%! assert (any (sel.exc == 2));
%! assert (isfinite (sel.J));
%! sel2 = gfst_place_points (prob, 5, 3, 'min_distance', [0.15 d], 'generations', 30, ...
%!                           'exclude', find (prob.cand(:, 1) > 0.9), 'fixed', struct ('exc', 2));
%! assert (isequal (sel2, sel));

%!test
%! % candidates on two lines: most triples on one line are collinear (J = Inf);
%! % the GA never returns such a subset
%! c = prob.cand;
%! two = find (abs (c(:, 2) - 0.125) < 1e-9 | abs (c(:, 2) - 0.375) < 1e-9);
%! p2 = gfst_place_problem (fe, mdl, aero, c(two, :));
%! [sel, info] = gfst_place_points (p2, 3, 3, 'generations', 20);
%! assert (isfinite (sel.J));
%! assert (numel (unique (sel.xy_meas(:, 2))) == 2 && numel (unique (sel.xy_exc(:, 2))) == 2);

%!test
%! % the GA on the 'gaf' objective: the J returned is the condensed force's error of the subset
%! pg = gfst_place_problem (fe, mdl, aero, 'objective', 'gaf', 'k', [0.1 0.3], 'b', 0.4, 'modes', 1:2);
%! [sel, info] = gfst_place_points (pg, 4, 3, 'generations', 10, 'population', 20);
%! assert (sel.J, gfst_place_objective (pg, sel.meas, sel.exc), 1e-12 * sel.J);
%! assert (sel.J < info.history(1, 2));

%!error <nmeas \(40\) must not exceed the number of candidates> gfst_place_points (prob, 40, 3)
%!error <no set of 3 excitation points min_distance apart> gfst_place_points (prob, 3, 3, 'min_distance', 5)
%!error <fixed.exc\(1\) \(candidate 4\) is excluded> gfst_place_points (prob, 3, 3, 'exclude', 4, 'fixed', struct ('exc', 4))
%!error <more points> gfst_place_points (prob, 3, 3, 'exclude', 1:34)
%!error <unknown option> gfst_place_points (prob, 3, 3, 'colour', 1)
%!error <population must lie> gfst_place_points (prob, 3, 3, 'population', 2)
%!error <nexc must be at least 3> gfst_place_points (prob, 3, 2)
%!error <prob must be a placement problem> gfst_place_points (1, 3, 3)
