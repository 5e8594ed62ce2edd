% -*- texinfo -*-
% @deftypefn  {} {@var{prob} =} gfst_place_problem (@var{fe}, @var{mdl}, @var{aero})
% @deftypefnx {} {@var{prob} =} gfst_place_problem (@var{fe}, @var{mdl}, @var{aero}, @var{cand})
% @deftypefnx {} {@var{prob} =} gfst_place_problem (@dots{}, @var{name}, @var{value}, @dots{})
% The problem of placing the measurement and excitation points of a GFST (paper section 4.2).
%
% The condensed aerodynamic force (@code{gfst_condensed_aero}, Eq. 31) is right only when
% the mode shapes splined from the measurement and excitation points onto the boxes equal
% the structure's own there.  @var{prob} holds what the objective needs and that does not
% depend on which points are chosen: the candidates @var{cand} (n x 2, x and y on the
% plate @var{fe}; default or @code{[]}: every FE node that is not clamped), the modes
% of @var{mdl} (@code{gfst_modal}) at the candidates and, from @code{gfst_fe_interp}, their
% displacements and streamwise slopes at the control points and displacements at the
% load points of the boxes of @var{aero} (@code{gfst_aero_mesh}, lying on the plate).
% For the objective (see @code{gfst_place_objective}) it factors, in C and once, the
% splines of all candidates at the boxes into Gram matrices, so that an evaluation costs
% a few microseconds whatever the number of boxes.
%
% Options:
% @table @code
% @item 'modes'
% indices of the modes of @var{mdl} kept (default: all)
% @item 'spline'
% 'ips' (default, @code{gfst_spline_ips}) or 'beam' (@code{gfst_spline_beam}, for
% collinear candidates); the splines of @code{gfst_condensed_aero}
% @item 'w_s'
% weight of the slope term (default 1; may also be changed in @code{prob.w_s})
% @item 'interp'
% the interpolation of the condensation, as in @code{gfst_condensed_aero}: 'ips' (default),
% 'beam' (both also as @code{'spline'}), or 'modal' (the modal expansion from the modes
% @code{'modes'} of @var{mdl}; its shaker side takes the first n_exc of @code{'modes_exc'},
% default @code{'modes'})
% @item 'zero_points', 'zero_slope'
% the splines' known zero points (the clamp) and zero slope there (@code{gfst_condensed_aero})
% @item 'objective'
% @table @asis
% @item 'modes'
% (default) the mode-shape error of the plain splines (the paper's objective);
% @item 'gaf'
% the relative Frobenius error of the condensed generalised force
% @code{Phi_e' * Qem * Phi_m} against the modal one @code{Qhh} over the reduced
% frequencies @code{'k'} (default @code{[0 0.1 0.2 0.4 0.8]}), with @code{'mach'} (0),
% @code{'b'} (default: half the mean chord of @var{aero}) and @code{'sym'}
% (@code{gfst_dlm}'s image about y = 0, default 'none'); for every interpolation, with
% the zero points for the splines;
% @item 'spillover'
% the flexibility-weighted spill-over
% @verbatim
% J = sum over modes j of (omega_1/omega_j)^2 (e_m,j + w_s e_m',j + e_e,j)
% @end verbatim
% over the kept modes and the higher modes of @var{mdl} up to @code{'spill_hz'} (default:
% all of mdl's modes), where e are the relative errors of mode j interpolated from the
% points to the boxes (sensor side: displacement and slope at the control points; shaker
% side: the load points) by the interpolation of the condensation.  The modal expansion
% cannot represent a mode it does not keep (sensor side @code{'modes'}, shaker side the
% first n_exc of @code{'modes_exc'}): its target for such a mode is zero, and the error
% is that mode aliased onto the kept ones (seen at the points as a mix of them, which the
% condensed forces then apply).  Build @var{mdl} with about twice the kept modes:
% it ranks points by the flutter error of a structure with those modes, which the
% 'modes' objective of the kept modes alone does not.  With the modal interpolation keep
% more sensors than 'modes' (least squares): as many sensors as modes is exact for them
% and amplifies the modes above (gfst_condensed_aero, 'modal').
% @end table
% The 'gaf' objective of the modal interpolation or with zero points, and 'spillover',
% are evaluated in Octave (@code{prob.eval}), the others in C.
% @end table
%
% Fields of @var{prob}: @code{cand}, @code{phi_cand} (modes at the candidates),
% @code{modes}, @code{freq_hz}, @code{spline}, @code{objective}, @code{w_s},
% @code{xy_cp}, @code{xy_lp}, @code{phi_cp}, @code{phi_cpx}, @code{phi_lp},
% @code{aero}, @code{outline} (the plate's corners), and the factored data
% @code{factor} ('modes') or @code{gaf} (k, b, mach, sym, the candidates' condensed
% forces @code{Qc} and the modal @code{Qhh}); problems evaluated in Octave carry
% @code{eval} (J = eval (imeas, iexc)) and its data @code{eval_data} instead, and
% 'spillover' the modes it covers, @code{spill_modes}.  Build a new problem rather than editing
% these fields (only @code{w_s} may be changed).
%
% Example:
% @example
% fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 12, 6), 'edge', 1);
% [M, K] = gfst_fe_matrices (fe);
% mdl = gfst_modal (M, K, 4, 0.01);
% aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 8, 'nchord', 8));
% prob = gfst_place_problem (fe, mdl, aero);
% [sel, info] = gfst_place_points (prob, 6, 3);
% mdl8 = gfst_modal (M, K, 8, 0.01);
% probm = gfst_place_problem (fe, mdl8, aero, 'modes', 1:4, 'interp', 'modal', 'objective', 'spillover');
% [sel, info] = gfst_place_points (probm, 6, 3);
% @end example
% @seealso{gfst_place_objective, gfst_place_points, gfst_place_plot, gfst_condensed_aero}
% @end deftypefn

function prob = gfst_place_problem (fe, mdl, aero, cand, varargin)
  fn = 'gfst_place_problem';
  if nargin < 3
    gfst_usage ('gfst_place_problem');
  end
  if nargin < 4
    cand = [];
  end
  if ischar (cand)
    varargin = [{cand}, varargin];
    cand = [];
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  if fe.kind_code ~= 1
    error ('gfst:unsupported', '%s: fe must be a plate model (gfst_fe_plate): the boxes need the plate''s modes', fn);
  end
  % only the mode shapes are used: a struct with Phi is enough
  if ~isstruct (mdl) || ~isscalar (mdl) || ~isfield (mdl, 'Phi')
    error ('gfst:badType', '%s: mdl must be a modal model from gfst_modal (a struct with Phi)', fn);
  end
  mdl.Phi = gfst_check (fn, 'mdl.Phi', mdl.Phi, 'real', 'finite', 'nonempty');
  if size (mdl.Phi, 1) ~= size (fe.dof, 1)
    error ('gfst:badSize', '%s: mdl.Phi must have one row per free DOF of fe (%d)', fn, size (fe.dof, 1));
  end
  aero = gfst_validate_aero (fn, 'aero', aero);
  o = gfst_opts (fn, struct ('modes', 1:size (mdl.Phi, 2), 'spline', 'ips', 'w_s', 1, ...
                             'objective', 'modes', 'k', [0 0.1 0.2 0.4 0.8], 'b', [], ...
                             'mach', 0, 'sym', 'none', 'interp', '', 'zero_points', [], ...
                             'zero_slope', false, 'modes_exc', [], 'spill_hz', Inf), varargin);
  nm_all = size (mdl.Phi, 2);
  gfst_check (fn, 'modes', o.modes, 'real', 'vector', 'nonempty', 'integer', 'range', [1 nm_all]);
  if numel (unique (o.modes)) ~= numel (o.modes)
    error ('gfst:badValue', '%s: modes must not repeat a mode', fn);
  end
  if ~ischar (o.spline) || ~any (strcmpi (o.spline, {'ips', 'beam'}))
    error ('gfst:badValue', '%s: spline must be ''ips'' or ''beam''', fn);
  end
  if ~ischar (o.objective) || ~any (strcmpi (o.objective, {'modes', 'gaf', 'spillover'}))
    error ('gfst:badValue', '%s: objective must be ''modes'', ''gaf'' or ''spillover''', fn);
  end
  gfst_check (fn, 'w_s', o.w_s, 'real', 'finite', 'scalar', 'nonnegative');
  if isempty (o.interp)
    o.interp = o.spline;
  end
  if ~ischar (o.interp) || ~any (strcmpi (o.interp, {'ips', 'beam', 'modal'}))
    error ('gfst:badValue', '%s: interp must be ''ips'', ''beam'' or ''modal''', fn);
  end
  o.interp = lower (o.interp);
  o.objective = lower (o.objective);
  in_octave = strcmp (o.interp, 'modal') || strcmp (o.objective, 'spillover') || ~isempty (o.zero_points) ...
              || ~isequal (o.zero_slope, false);
  if in_octave && strcmp (o.objective, 'modes')
    error ('gfst:badValue', '%s: objective ''modes'' is for the plain splines; use ''spillover'' (or ''gaf'') with interp ''modal'' or zero_points', fn);
  end

  if isempty (cand)
    free = ~all (reshape (fe.fixed, fe.ndof_node, []), 1)';
    cand = fe.nodes(free, 1:2);
  end
  gfst_check (fn, 'cand', cand, 'real', 'finite', 'nonempty', 'nonsparse');
  if ndims (cand) ~= 2 || size (cand, 2) < 2
    error ('gfst:badSize', '%s: cand must have 2 columns (x, y), one row per candidate', fn);
  end
  cand = double (cand(:, 1:2));
  modes = o.modes(:)';
  Phi = mdl.Phi(:, modes);
  phi_cand = on_plate (fn, fe, Phi, cand, 'cand');
  xy_cp = aero.control_points(:, 1:2);
  xy_lp = aero.load_points(:, 1:2);
  [phi_cp, phi_cpx] = on_plate (fn, fe, Phi, xy_cp, 'aero.control_points');
  phi_lp = on_plate (fn, fe, Phi, xy_lp, 'aero.load_points');

  prob.cand = cand;
  prob.phi_cand = phi_cand;
  prob.modes = modes;
  prob.freq_hz = [];   % for labels only
  if isfield (mdl, 'freq_hz')
    gfst_check (fn, 'mdl.freq_hz', mdl.freq_hz, 'real', 'finite', 'numel', size (mdl.Phi, 2));
    prob.freq_hz = mdl.freq_hz(modes);
  end
  prob.spline = o.interp;
  prob.objective = o.objective;
  prob.w_s = o.w_s;
  prob.xy_cp = xy_cp;
  prob.xy_lp = xy_lp;
  prob.phi_cp = phi_cp;
  prob.phi_cpx = phi_cpx;
  prob.phi_lp = phi_lp;
  prob.aero = aero;
  if isfield (fe, 'corners')
    prob.outline = fe.corners;
  else
    prob.outline = zeros (0, 2);
  end
  code = double (strcmp (prob.spline, 'beam'));
  prob.factor = [];
  prob.gaf = [];
  if in_octave
    prob = octave_objective (fn, prob, o, fe, mdl, aero);
  elseif strcmp (prob.objective, 'modes')
    [f.Gz, f.Gx, f.Ge, f.Rz, f.Rx, f.Re, f.nz, f.nx, f.ne] = ...
        gfst_place_factor_mex (code, cand, xy_cp, xy_lp, phi_cp, phi_cpx, phi_lp);
    for g = fieldnames (f)'
      gfst_finite_out (fn, ['prob.factor.' g{1}], f.(g{1}));
    end
    prob.factor = f;
  else
    gfst_check (fn, 'k', o.k, 'real', 'finite', 'vector', 'nonempty', 'nonnegative');
    gfst_check (fn, 'mach', o.mach, 'real', 'finite', 'scalar', 'nonnegative');
    if o.mach >= 1
      error ('gfst:badValue', '%s: mach must be below 1 (the DLM is subsonic), got %g', fn, o.mach);
    end
    if isempty (o.b)
      o.b = 0.5 * sum (aero.area) / span_of (aero);
    end
    gfst_check (fn, 'b', o.b, 'real', 'finite', 'scalar', 'positive');
    [~, d] = gfst_dlm_opts_check (fn, gfst_opts (fn, gfst_dlm_opts_check ('defaults'), {'sym', o.sym}));
    [Bz, Bx] = gfst_place_basis_mex (code, cand, xy_cp);
    Bl = gfst_place_basis_mex (code, cand, xy_lp);
    a = {aero.panel_data, aero.span_div, aero.chord_div, o.mach, o.k(:)', o.b, d};
    g.k = o.k(:)';
    g.b = o.b;
    g.mach = o.mach;
    g.sym = d.sym;
    g.Qc = gfst_dlm_forces_mex (a{:}, Bz, Bx, Bl);
    g.Qhh = gfst_dlm_forces_mex (a{:}, phi_cp, phi_cpx, phi_lp);
    prob.gaf = g;
  end
end

function prob = octave_objective (fn, prob, o, fe, mdl, aero)
% the objectives evaluated in Octave (gfst_place_eval): the data, and prob.eval
  io = struct ('interp', o.interp, 'zero_points', o.zero_points, 'zero_slope', o.zero_slope, ...
               'fe', [], 'mdl', [], 'modes', [], 'modes_exc', []);
  if strcmp (o.interp, 'modal')
    io.fe = fe;
    io.mdl = mdl;
    io.modes = prob.modes;
    io.modes_exc = o.modes_exc;
    if isempty (io.modes_exc)
      io.modes_exc = prob.modes;     % the GA's count decides; the first n_exc are used below
    end
  elseif ~isempty (o.modes_exc)
    error ('gfst:badValue', '%s: modes_exc is for interp ''modal''', fn);
  end
  io = gfst_cond_interp_check (fn, io, 1, []);
  if strcmp (o.interp, 'modal') && ~all (ismember (io.modes_exc, prob.modes))
    error ('gfst:badValue', '%s: modes_exc must be among modes', fn);
  end
  d.interp = o.interp;
  d.objective = o.objective;
  d.io = io;
  d.cand = prob.cand;
  d.w_s = o.w_s;
  d.xy_cp = prob.xy_cp;
  d.xy_lp = prob.xy_lp;
  K = prob.modes;
  all_modes = K;
  if strcmp (o.objective, 'spillover')
    if ~isfield (mdl, 'freq_hz')
      error ('gfst:badValue', '%s: objective ''spillover'' needs mdl.freq_hz (gfst_modal)', fn);
    end
    gfst_check (fn, 'spill_hz', o.spill_hz, 'real', 'scalar', 'positive');
    hi = setdiff (find (mdl.freq_hz(:)' <= o.spill_hz), K);
    all_modes = [K, hi];
  end
  Phi = mdl.Phi(:, all_modes);
  d.phi = on_plate (fn, fe, Phi, prob.cand, 'cand');
  [d.phi_cp, d.phi_cpx] = on_plate (fn, fe, Phi, prob.xy_cp, 'aero.control_points');
  d.phi_lp = on_plate (fn, fe, Phi, prob.xy_lp, 'aero.load_points');
  d.K = 1:numel (K);
  [~, d.Ke] = ismember (io.modes_exc, all_modes);
  if strcmp (o.objective, 'spillover')
    f = mdl.freq_hz(all_modes);
    d.w = min (f) ./ f(:)';          % flexibility weights omega_1 / omega_j
    prob.spill_modes = all_modes;
  else
    gfst_check (fn, 'k', o.k, 'real', 'finite', 'vector', 'nonempty', 'nonnegative');
    gfst_check (fn, 'mach', o.mach, 'real', 'finite', 'scalar', 'nonnegative');
    if isempty (o.b)
      o.b = 0.5 * sum (aero.area) / span_of (aero);
    end
    gfst_check (fn, 'b', o.b, 'real', 'finite', 'scalar', 'positive');
    A = gfst_dlm (aero, o.mach, o.k, o.b, 'sym', o.sym);
    d.T = A .* aero.area(:);          % diag (area) A_j: box forces / q from normalwash / V
    d.k = o.k(:)';
    d.b = o.b;
    d.Qhh = zeros (numel (K), numel (K), numel (d.k));
    for j = 1:numel (d.k)
      d.Qhh(:, :, j) = d.phi_lp.' * d.T(:, :, j) * (d.phi_cpx + 1i * d.k(j) / d.b * d.phi_cp);
    end
    prob.gaf = struct ('k', d.k, 'b', d.b, 'mach', o.mach, 'sym', o.sym, 'Qc', [], 'Qhh', d.Qhh);
  end
  prob.eval_data = d;
  prob.eval = @(im, ie) eval_subset (d, im, ie);
end

function [J, Qc] = eval_subset (d, im, ie)
% the shaker side of the modal interpolation takes the first n_exc of its modes
  if strcmp (d.interp, 'modal')
    d.Ke = d.Ke(1:min (numel (ie), numel (d.Ke)));
  end
  [J, Qc] = gfst_place_eval (d, im, ie);
end

function [w, wx] = on_plate (fn, fe, Phi, xy, name)
% mode displacements (and streamwise slopes) at points that must lie on the plate
  try
    W = gfst_fe_interp (fe, Phi, xy);
  catch e
    error (e.identifier, '%s', strrep (e.message, 'gfst_fe_interp: xy', [fn ': ' name]));
  end
  w = W(1:3:end, :);
  wx = W(2:3:end, :);
end

function s = span_of (aero)
% spanwise extent of the boxes (their strips' ends)
  y = [aero.edge_a(:, 2); aero.edge_b(:, 2)];
  s = max (y) - min (y);
end

%!shared fe, mdl, aero
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 6, 3), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 3, 0.01);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 4, 'nchord', 3));

%!test
%! % default candidates: every node off the clamped root; the modes there and at the boxes
%! p = gfst_place_problem (fe, mdl, aero, 'modes', [1 3]);
%! assert (rows (p.cand), 7 * 4 - 7);
%! assert (all (p.cand(:, 2) > 0));
%! W = gfst_fe_interp (fe, mdl.Phi(:, [1 3]), p.cand);
%! assert (p.phi_cand, W(1:3:end, :), 1e-14);
%! Wc = gfst_fe_interp (fe, mdl.Phi(:, [1 3]), aero.control_points(:, 1:2));
%! assert (p.phi_cpx, Wc(2:3:end, :), 1e-14);
%! assert (p.freq_hz, mdl.freq_hz([1 3]));
%! % the Gram data: B'B of the spline rows of all candidates (gfst_spline_ips, in their frame)
%! m = rows (p.cand) + 3;
%! assert (size (p.factor.Gz), [m m]);
%! assert (p.factor.nz, sum (p.phi_cp .^ 2)', 1e-14 * max (p.factor.nz));

%!test
%! % the beam spline on collinear candidates: the objective of the beam spline in plain Octave
%! c = [linspace(0.55, 0.95, 6)', 0.3 * ones(6, 1)];
%! p = gfst_place_problem (fe, mdl, aero, c, 'spline', 'beam', 'w_s', 0);
%! [Gm, Gmx] = gfst_spline_beam (c([1 3 6], :), aero.control_points);
%! Ge = gfst_spline_beam (c([2 5], :), aero.load_points);
%! t = sum ((Gm * p.phi_cand([1 3 6], :) - p.phi_cp) .^ 2) ./ sum (p.phi_cp .^ 2) ...
%!     + sum ((Ge * p.phi_cand([2 5], :) - p.phi_lp) .^ 2) ./ sum (p.phi_lp .^ 2);
%! assert (gfst_place_objective (p, [1 3 6], [2 5]), sum (t), 1e-10 * sum (t));

%!error <cand point 2 .* is not on the structure> gfst_place_problem (fe, mdl, aero, [0.5 0.2; 0.1 0.45; 0.8 0.3])
%!error <mdl.Phi must be finite> gfst_place_problem (fe, setfield (mdl, 'Phi', NaN (size (mdl.Phi))), aero)
%!error <mdl.Phi must have one row per free DOF> gfst_place_problem (fe, setfield (mdl, 'Phi', ones (5, 1)), aero)
%!error <gfst_place_problem: mach must be below 1> gfst_place_problem (fe, mdl, aero, 'objective', 'gaf', 'mach', 1.2)
%!error <modes must lie in> gfst_place_problem (fe, mdl, aero, [], 'modes', 4)
%!error <spline must be> gfst_place_problem (fe, mdl, aero, [], 'spline', 'cubic')
%!error <objective must be> gfst_place_problem (fe, mdl, aero, [], 'objective', 'flutter')
%!error <structural points 1 and 2 coincide> gfst_place_problem (fe, mdl, aero, [0.5 0.2; 0.5 0.2; 0.8 0.3])
%!error <not collinear> gfst_place_problem (fe, mdl, aero, [0.5 0.2; 0.6 0.25; 0.8 0.4], 'spline', 'beam')
%!error <fe must be a plate model> gfst_place_problem (gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1e-4, 'Iy', 1e-9), struct ('E', 7e10, 'rho', 2700), 4, 'planar'), mdl, aero)
%!error <aero must be a mesh> gfst_place_problem (fe, mdl, struct ())
%!error <aero.load_points point 3 .* is not on the structure> gfst_place_problem (fe, mdl, gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 0.5 0], 'c4', 1, 'nspan', 2, 'nchord', 2)))

%!shared fe, mdl, aero, cp, lp, Wc, Wl, Wn
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 6, 0.01);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 5, 'nchord', 3));
%! cp = aero.control_points(:, 1:2); lp = aero.load_points(:, 1:2);
%! Wc = gfst_fe_interp (fe, mdl.Phi, cp); Wl = gfst_fe_interp (fe, mdl.Phi, lp);
%! Wn = @(xy) gfst_fe_interp (fe, mdl.Phi, xy)(1:3:end, :);

%!test
%! % modal interpolation, 'gaf': with points >= modes the condensed GAF is the modal one
%! p = gfst_place_problem (fe, mdl, aero, 'modes', 1:4, 'interp', 'modal', 'objective', 'gaf', 'sym', 'symmetric');
%! im = [5 9 14 20 26]; ie = [7 12 18 24];
%! [J, Qc] = gfst_place_objective (p, im, ie);
%! assert (J < 1e-10);
%! Q = gfst_gaf (aero, 0, p.gaf.k, p.gaf.b, [], mdl.Phi(:, 1:4), 'fe', fe, 'sym', 'symmetric');
%! assert (norm (Qc(:) - Q(:)) / norm (Q(:)) < 1e-10);
%! % 3 shakers for 4 modes: the 4th row of the shaker side is lost, J > 0
%! assert (gfst_place_objective (p, im, ie(1:3)) > 1e-3);

%!test
%! % splines with zero points, 'gaf': the GAF error of gfst_condensed_aero's forces
%! z = [0 0; 0.5 0; 1 0];
%! p = gfst_place_problem (fe, mdl, aero, 'modes', 1:3, 'objective', 'gaf', 'zero_points', z, 'k', [0 0.3]);
%! im = [5 9 14 20 26]; ie = [7 12 18 24];
%! Qem = gfst_condensed_aero (aero, 0, [0 0.3], p.gaf.b, p.cand(im, :), p.cand(ie, :), 'zero_points', z);
%! Q = gfst_gaf (aero, 0, [0 0.3], p.gaf.b, [], mdl.Phi(:, 1:3), 'fe', fe);
%! pe = Wn (p.cand(ie, :))(:, 1:3); pm = Wn (p.cand(im, :))(:, 1:3);
%! D = [pe' * Qem(:, :, 1) * pm - Q(:, :, 1), pe' * Qem(:, :, 2) * pm - Q(:, :, 2)];
%! Jd = norm (D, 'fro') / norm (Q(:));
%! assert (gfst_place_objective (p, im, ie), Jd, 1e-8 * Jd);

%!test
%! % 'spillover', modal: zero over the kept modes alone (spill_hz = f_4) when points >= modes;
%! % with the higher modes the weighted sum of their expansion errors, computed here directly
%! im = [5 9 14 20 26]; ie = [7 12 18 24];
%! p4 = gfst_place_problem (fe, mdl, aero, 'modes', 1:4, 'interp', 'modal', 'objective', 'spillover', 'spill_hz', mdl.freq_hz(4));
%! assert (p4.spill_modes, 1:4);
%! assert (gfst_place_objective (p4, im, ie) < 1e-20);
%! p = gfst_place_problem (fe, mdl, aero, 'modes', 1:4, 'interp', 'modal', 'objective', 'spillover');
%! assert (p.spill_modes, 1:6);
%! w = Wc(1:3:end, :); wx = Wc(2:3:end, :); wl = Wl(1:3:end, :);
%! ps = Wn (p.cand(im, :)); pe = Wn (p.cand(ie, :));
%! % (the modal expansion's target for modes 5-6, which it does not keep, is zero)
%! rel = @(Z, T, P) sum ((Z - T) .^ 2) ./ sum (P .^ 2);
%! kept = @(W) [W(:, 1:4), zeros(rows (W), 2)];
%! Y = pinv (ps(:, 1:4)) * ps; Ye = pinv (pe(:, 1:4)) * pe;
%! e = rel (w(:, 1:4) * Y, kept (w), w) + rel (wx(:, 1:4) * Y, kept (wx), wx) + rel (wl(:, 1:4) * Ye, kept (wl), wl);
%! Jd = sum ((mdl.freq_hz(1) ./ mdl.freq_hz(:)') .^ 2 .* e);
%! assert (gfst_place_objective (p, im, ie), Jd, 1e-10 * Jd);
%! assert (Jd > 1e-3);
%! % the splines' spill-over: the same sum with the spline rows
%! ps2 = gfst_place_problem (fe, mdl, aero, 'modes', 1:4, 'objective', 'spillover');
%! [Gm, Gx] = gfst_spline_ips (p.cand(im, :), cp); Ge = gfst_spline_ips (p.cand(ie, :), lp);
%! e = rel (Gm * ps, w, w) + rel (Gx * ps, wx, wx) + rel (Ge * pe, wl, wl);
%! Jd = sum ((mdl.freq_hz(1) ./ mdl.freq_hz(:)') .^ 2 .* e);
%! assert (gfst_place_objective (ps2, im, ie), Jd, 1e-10 * Jd);

%!test
%! % the GA on an Octave objective: a feasible, finite optimum no worse than its start
%! p = gfst_place_problem (fe, mdl, aero, 'modes', 1:3, 'interp', 'modal', 'objective', 'spillover');
%! [sel, info] = gfst_place_points (p, 4, 3, 'population', 12, 'generations', 6, 'seed', 3);
%! assert (numel (sel.meas), 4);
%! assert (numel (sel.exc), 3);
%! assert (sel.J, gfst_place_objective (p, sel.meas, sel.exc), 1e-12);
%! assert (sel.J <= info.history(1, 1));
%! % an error in the objective reaches the caller as it is
%! p.eval = @(a, b) error ('gfst:notFound', 'objective failed on purpose');
%! try
%!   gfst_place_points (p, 4, 3, 'population', 4, 'generations', 1);
%!   assert (false);
%! catch err
%!   assert (err.identifier, 'gfst:notFound');
%!   assert (err.message, 'objective failed on purpose');
%! end

%!error <objective 'modes' is for the plain splines> gfst_place_problem (fe, mdl, aero, 'interp', 'modal')
%!error <interp must be> gfst_place_problem (fe, mdl, aero, 'interp', 'cubic')
%!error <modes_exc must be among modes> gfst_place_problem (fe, mdl, aero, 'modes', 1:3, 'interp', 'modal', 'objective', 'spillover', 'modes_exc', 5)
%!error <modes_exc is for interp 'modal'> gfst_place_problem (fe, mdl, aero, 'objective', 'spillover', 'modes_exc', 1)
%!error <spill_hz must be> gfst_place_problem (fe, mdl, aero, 'objective', 'spillover', 'spill_hz', -1)
%!error <needs mdl.freq_hz> gfst_place_problem (fe, rmfield (mdl, 'freq_hz'), aero, 'objective', 'spillover')
%!error <zero_slope needs zero_points> gfst_place_problem (fe, mdl, aero, 'objective', 'gaf', 'zero_slope', true)
