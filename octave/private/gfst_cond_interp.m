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
    [Gm, Gmx] = zspline (fn, o, xy_meas, xy_cp);
    Ge = zspline (fn, o, xy_exc, xy_lp);
  end
end

function [Gz, Gx] = zspline (fn, o, xs, xa)
% spline through the points and the zero points (columns of the zero points dropped); with
% zero slope also through the mirror images about the edge, carrying the same value
  if strcmp (o.interp, 'beam')
    spl = @gfst_spline_beam;
  else
    spl = @gfst_spline_ips;
  end
  if isempty (o.zero_points)
    [Gz, Gx] = spl (xs, xa);   % today's spline, untouched
    return;
  end
  n = size (xs, 1);
  P = [xs(:, 1:2); o.zero_points];
  np = size (P, 1);
  if ~o.zero_slope
    [Gz, Gx] = spl (P, xa);
  else
    [c, nrm] = edge_line (fn, o, P);
    d = (P - c) * nrm';                         % signed distances from the edge
    ext = max (max (P) - min (P));
    img = abs (d) > 1e-9 * ext;                 % points on the edge are their own image
    Pm = P(img, :) - 2 * d(img) * nrm;
    [Gf, Gxf] = spl ([P; Pm], xa);
    Gz = Gf(:, 1:np);
    Gx = Gxf(:, 1:np);
    Gz(:, img) = Gz(:, img) + Gf(:, np+1:end);
    Gx(:, img) = Gx(:, img) + Gxf(:, np+1:end);
  end
  Gz = Gz(:, 1:n);
  Gx = Gx(:, 1:n);
end

function [c, nrm] = edge_line (fn, o, P)
% the line of the zero points (the clamped edge) and its unit normal; one zero point (a
% beam's clamp): the edge normal is the beam's line
  x0 = o.zero_points;
  if size (x0, 1) >= 2
    c = mean (x0, 1);
    [~, S, V] = svd (x0 - c, 0);
    s = diag (S);
    if s(1) == 0 || (numel (s) > 1 && s(2) > 1e-9 * s(1))
      error ('gfst:badValue', '%s: zero_points must lie on one line (the edge) for zero_slope', fn);
    end
    nrm = V(:, 2)';
  else
    c = x0;
    [~, S, V] = svd (P - mean (P, 1), 0);
    if ~strcmp (o.interp, 'beam') || S(1, 1) == 0
      error ('gfst:badValue', '%s: zero_points must hold at least 2 points of the edge for zero_slope', fn);
    end
    nrm = V(:, 1)';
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
