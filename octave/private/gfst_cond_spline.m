function [Gz, Gx] = gfst_cond_spline (fn, o, xs, xa)
% [Gz, Gx] = gfst_cond_spline (fn, o, xs, xa): the spline (o.interp 'ips' or 'beam') from
% the points xs to the points xa, displacement Gz and streamwise slope Gx; the one spline
% of gfst_gaf, gfst_condensed_aero and gfst_place_problem.  With o.zero_points it runs
% through those points with value zero as well (their columns dropped); with o.zero_slope
% also through the mirror images of all points about the line of the zero points, carrying
% the same value (an even extension: zero normal slope on that line).  fn names the caller
% in errors.
  if strcmp (o.interp, 'beam')
    spl = @gfst_spline_beam;
  else
    spl = @gfst_spline_ips;
  end
  if ~isfield (o, 'zero_points') || isempty (o.zero_points)
    [Gz, Gx] = spl (xs, xa);   % the plain spline, untouched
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
