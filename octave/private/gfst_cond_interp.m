function [Gm, Gmx, Ge, o] = gfst_cond_interp (fn, o, xy_meas, xy_exc, xy_cp, xy_lp)
% [Gm, Gmx, Ge, o] = gfst_cond_interp (fn, o, xy_meas, xy_exc, xy_cp, xy_lp): the
% interpolations of a condensed aerodynamic force (gfst_condensed_aero, gfst_place_problem)
% from the measurement points to the control points (displacement Gm, streamwise slope Gmx)
% and from the excitation points to the load points (Ge).  o: interp ('ips', 'beam',
% 'modal'), zero_points, zero_slope, fe, mdl, modes, modes_exc (checked here; o returns
% with the defaults filled in).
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
  expansion_warn (fn, phi_e, 'excitation', 'modes_exc');
  Pm = pinv (phi_m);
  Gm = w(nm+1:end, :) * Pm;
  Gmx = wx(nm+1:end, :) * Pm;
  Ge = we(ne+1:end, :) * pinv (phi_e);
  assert (size (Gm, 1) == ncp);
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
