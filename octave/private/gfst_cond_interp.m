function [Gm, Gmx, Ge, o] = gfst_cond_interp (fn, o, xy_meas, xy_exc, xy_cp, xy_lp)
% [Gm, Gmx, Ge, o] = gfst_cond_interp (fn, o, xy_meas, xy_exc, xy_cp, xy_lp): the
% interpolations of a condensed aerodynamic force (gfst_condensed_aero, gfst_place_problem)
% from the measurement points to the control points (displacement Gm, streamwise slope Gmx)
% and from the excitation points to the load points (Ge).  o: interp ('ips', 'beam',
% 'modal'), zero_points, zero_slope, fe, mdl, modes, modes_exc, exc_weights (checked
% here; o returns with the defaults filled in).
  o = gfst_cond_interp_check (fn, o, size (xy_meas, 1), size (xy_exc, 1));
  if strcmp (o.interp, 'modal')
    [Gm, Gmx, Ge] = modal (fn, o, xy_meas, xy_exc, xy_cp, xy_lp);
  else
    [Gm, Gmx] = gfst_cond_spline (fn, o, xy_meas, xy_cp);
    Ge = gfst_cond_spline (fn, o, xy_exc, xy_lp);
  end
end

function [Gm, Gmx, Ge] = modal (fn, o, xy_meas, xy_exc, xy_cp, xy_lp)
% modal expansion: G = Phi_aero pinv (Phi_points) (SEREP-like; PAPER-NOTES "Beyond the paper")
  Phi = o.mdl.Phi;
  nm = size (xy_meas, 1);
  ncp = size (xy_cp, 1);
  W = on_plate (fn, o.fe, Phi(:, o.modes), [xy_meas(:, 1:2); xy_cp], 'xy_meas or the control points');
  w = W(1:3:end, :);
  wx = W(2:3:end, :);
  phi_m = w(1:nm, :);
  We = on_plate (fn, o.fe, Phi(:, o.modes_exc), [xy_exc(:, 1:2); xy_lp], 'xy_exc or the load points');
  we = We(1:3:end, :);
  ne = size (xy_exc, 1);
  phi_e = we(1:ne, :);
  expansion_warn (fn, phi_m, 'measurement', 'modes');
  Pm = pinv (phi_m);
  Gm = w(nm+1:end, :) * Pm;
  Gmx = wx(nm+1:end, :) * Pm;
  s = exc_scale (o);
  if isempty (s)
    expansion_warn (fn, phi_e, 'excitation', 'modes_exc');
    Ge = we(ne+1:end, :) * pinv (phi_e);
  else
    % weighted least squares of the generalised forces: f_e minimises
    % || S (Phi_e' f_e - Phi_lp' f_box) ||, S = diag (s), so G_e' = pinv (S Phi_e') S Phi_lp'
    % and G_e = Phi_lp S pinv (Phi_e S); with as many shakers as modes it is pinv (Phi_e)
    phi_es = phi_e .* s;
    if ne < numel (s)
      rank_warn (fn, phi_es);
    else
      expansion_warn (fn, phi_es, 'excitation', 'modes_exc');
    end
    Ge = (we(ne+1:end, :) .* s) * pinv (phi_es);
  end
  assert (size (Gm, 1) == ncp);
end

function s = exc_scale (o)
% the scaling of the shaker side's generalised-force residuals ([] for the plain pinv)
  if ischar (o.exc_weights)
    if strcmp (o.exc_weights, 'none')
      s = [];
    else
      % flexibility: a generalised-force error r_i on mode i moves the structure by about
      % r_i / omega_i^2 (quasi-static modal response, mass-normalised modes), so the
      % residuals are scaled by (omega_1 / omega_i)^2, omega_1 the lowest of modes_exc
      f = o.mdl.freq_hz(o.modes_exc);
      s = (min (f) ./ f(:)') .^ 2;
    end
  else
    s = o.exc_weights;
  end
end

function rank_warn (fn, phi)
% fewer shakers than modes (a least-squares fit by design): the shakers' rows must be
% independent
  sv = svd (phi);
  if sv(1) == 0 || sv(end) < 1e-8 * sv(1)
    warning ('gfst:illConditioned', ...
             '%s: the weighted modes (modes_exc) at the excitation points are ill-conditioned (singular value ratio %.1e): the forces are not determined', ...
             fn, sv(end) / max (sv(1), realmin));
  end
end

function expansion_warn (fn, phi, what, name)
% the expansion is exact for the modes only when the points determine them
  [np, nq] = size (phi);
  if np < nq
    warning ('gfst:underdetermined', ...
             '%s: %d %s points for %d modes (%s): the modal expansion is not exact for these modes', ...
             fn, np, what, nq, name);
    return;
  end
  s = svd (phi);
  if s(1) == 0 || s(end) < 1e-8 * s(1)
    warning ('gfst:illConditioned', ...
             '%s: the modes (%s) at the %s points are ill-conditioned (singular value ratio %.1e): the expansion is not exact', ...
             fn, name, what, s(end) / max (s(1), realmin));
  end
end

function W = on_plate (fn, fe, Phi, xy, name)
  try
    W = gfst_fe_interp (fe, Phi, xy);
  catch e
    error (e.identifier, '%s', strrep (e.message, 'gfst_fe_interp: xy', [fn ': ' name]));
  end
end
