function prob = gfst_validate_place (fn, argname, prob, scope)
% prob = gfst_validate_place (fn, argname, prob): raise a gfst: error naming the field
% unless PROB is a placement problem made by gfst_place_problem: candidates and their mode
% shapes, spline, objective, w_s, and the factored data of its objective, of consistent
% sizes, real and finite.
% prob = gfst_validate_place (fn, argname, prob, 'objective'): only what
% gfst_place_objective reads and its MEX gateway does not check itself (that checks
% type, size and finiteness of cand, phi_cand, w_s and the factor matrices, naming
% them): the fields, the strings, the ranges.  The full check rebuilds the
% aerodynamic mesh and was 89 % of a one-subset call.
  a = @(f) [argname '.' f];
  need = {'cand', 'phi_cand', 'modes', 'spline', 'objective', 'w_s', 'factor', 'gaf', 'aero', 'outline'};
  if ~isstruct (prob) || ~isscalar (prob) || ~all (isfield (prob, need))
    error ('gfst:badType', '%s: %s must be a placement problem made by gfst_place_problem', fn, argname);
  end
  if nargin > 3 && strcmp (scope, 'objective')
    objective_fields (fn, a, prob);
    return;
  end
  prob.cand = gfst_check (fn, a ('cand'), prob.cand, 'real', 'finite', 'nonempty', 'size', [NaN 2]);
  if max (abs (prob.cand(:))) > 1e100
    error ('gfst:outOfRange', '%s: %s must stay below 1e100 in magnitude', fn, a ('cand'));
  end
  prob.aero = gfst_validate_aero (fn, a ('aero'), prob.aero);
  if ~isempty (prob.outline)
    prob.outline = gfst_check (fn, a ('outline'), prob.outline, 'real', 'finite', 'size', [NaN 2]);
    if max (abs (prob.outline(:))) > 1e100
      error ('gfst:outOfRange', '%s: %s must stay below 1e100 in magnitude', fn, a ('outline'));
    end
  end
  nc = size (prob.cand, 1);
  gfst_check (fn, a ('phi_cand'), prob.phi_cand, 'real', 'finite', 'nonempty', 'size', [nc NaN]);
  nm = size (prob.phi_cand, 2);
  gfst_check (fn, a ('modes'), prob.modes, 'real', 'integer', 'positive', 'numel', nm);
  if ~ischar (prob.spline) || ~any (strcmp (prob.spline, {'ips', 'beam', 'modal'}))
    error ('gfst:badValue', '%s: %s must be ''ips'', ''beam'' or ''modal''', fn, a ('spline'));
  end
  if ~ischar (prob.objective) || ~any (strcmp (prob.objective, {'modes', 'gaf', 'spillover'}))
    error ('gfst:badValue', '%s: %s must be ''modes'', ''gaf'' or ''spillover''', fn, a ('objective'));
  end
  gfst_check (fn, a ('w_s'), prob.w_s, 'real', 'finite', 'scalar', 'nonnegative');
  if isfield (prob, 'eval')
    eval_fields (fn, a, prob, nc);
    return;
  end
  if strcmp (prob.spline, 'modal') || strcmp (prob.objective, 'spillover')
    error ('gfst:badType', '%s: %s must be a placement problem made by gfst_place_problem', fn, argname);
  end
  m = nc + 3 - strcmp (prob.spline, 'beam');
  if strcmp (prob.objective, 'modes')
    f = prob.factor;
    fields = {'Gz', 'Gx', 'Ge', 'Rz', 'Rx', 'Re', 'nz', 'nx', 'ne'};
    if ~isstruct (f) || ~all (isfield (f, fields))
      error ('gfst:badType', '%s: %s must hold the data of gfst_place_problem', fn, a ('factor'));
    end
    sz = {[m m], [m m], [m m], [m nm], [m nm], [m nm], [nm 1], [nm 1], [nm 1]};
    for i = 1:numel (fields)
      gfst_check (fn, a (['factor.' fields{i}]), f.(fields{i}), 'real', 'size', sz{i});
    end
  else
    g = prob.gaf;
    if ~isstruct (g) || ~all (isfield (g, {'k', 'Qc', 'Qhh'}))
      error ('gfst:badType', '%s: %s must hold the data of gfst_place_problem', fn, a ('gaf'));
    end
    nk = numel (g.k);
    gfst_check (fn, a ('gaf.Qc'), g.Qc, 'numeric', 'finite', 'numel', m * m * nk);
    gfst_check (fn, a ('gaf.Qhh'), g.Qhh, 'numeric', 'finite', 'numel', nm * nm * nk);
  end
end

% evaluated in Octave (gfst_place_eval) from the data it carries
function eval_fields (fn, a, prob, nc)
  if ~isa (prob.eval, 'function_handle') || ~isfield (prob, 'eval_data') || ~isstruct (prob.eval_data) || ...
     ~isfield (prob.eval_data, 'phi')
    error ('gfst:badType', '%s: %s must be the objective function of gfst_place_problem', fn, a ('eval'));
  end
  if size (prob.eval_data.phi, 1) ~= nc
    error ('gfst:badSize', '%s: %s must have one row per candidate (%d)', fn, a ('eval_data.phi'), nc);
  end
end

% The objective's own checks, one cheap test each (gfst_check only for the message);
% the gateway (mex/gfst_mex_place.h) checks the arrays.
function objective_fields (fn, a, prob)
  if isfield (prob, 'eval')   % an objective evaluated in Octave: what it carries
    if ~ischar (prob.spline) || ~any (strcmp (prob.spline, {'ips', 'beam', 'modal'})) || ...
       ~ischar (prob.objective) || ~any (strcmp (prob.objective, {'modes', 'gaf', 'spillover'}))
      error ('gfst:badValue', '%s: %s and %s must be those of gfst_place_problem', fn, a ('spline'), a ('objective'));
    end
    eval_fields (fn, a, prob, size (prob.cand, 1));
    return;
  end
  c = prob.cand;
  if ~(isa (c, 'double') && isreal (c)) || max (abs (c(:))) > 1e100
    c = gfst_check (fn, a ('cand'), c, 'real', 'finite', 'nonempty', 'size', [NaN 2]);
    if max (abs (c(:))) > 1e100
      error ('gfst:outOfRange', '%s: %s must stay below 1e100 in magnitude', fn, a ('cand'));
    end
  end
  if ~ischar (prob.spline) || ~any (strcmp (prob.spline, {'ips', 'beam'}))
    error ('gfst:badValue', '%s: %s must be ''ips'' or ''beam''', fn, a ('spline'));
  end
  if ~ischar (prob.objective) || ~any (strcmp (prob.objective, {'modes', 'gaf'}))
    error ('gfst:badValue', '%s: %s must be ''modes'' or ''gaf''', fn, a ('objective'));
  end
  w = prob.w_s;
  if ~(isa (w, 'double') && isreal (w) && isscalar (w) && w >= 0 && isfinite (w))
    gfst_check (fn, a ('w_s'), w, 'real', 'finite', 'scalar', 'nonnegative');
  end
  if strcmp (prob.objective, 'modes')
    if ~isstruct (prob.factor) || ~all (isfield (prob.factor, {'Gz', 'Gx', 'Ge', 'Rz', 'Rx', 'Re', 'nz', 'nx', 'ne'}))
      error ('gfst:badType', '%s: %s must hold the data of gfst_place_problem', fn, a ('factor'));
    end
  else
    g = prob.gaf;
    if ~isstruct (g) || ~all (isfield (g, {'k', 'Qc', 'Qhh'}))
      error ('gfst:badType', '%s: %s must hold the data of gfst_place_problem', fn, a ('gaf'));
    end
    gfst_check (fn, a ('gaf.Qc'), g.Qc, 'numeric', 'finite');
    gfst_check (fn, a ('gaf.Qhh'), g.Qhh, 'numeric', 'finite');
  end
end
