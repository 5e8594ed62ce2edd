function [pts, tol] = gfst_fe_points (fn, fe, name, xyz)
% [pts, tol] = gfst_fe_points (fn, fe, name, xyz): points in the coordinates the FE
% kernels take (plate: n x 2; beams: n x 3, or one column of distances along the
% beam from p0) and the geometric tolerance for "on the structure".
% FE must have passed gfst_validate_fe.
  xyz = gfst_numeric (fn, name, xyz);
  gfst_check (fn, name, xyz, 'real', 'finite', 'nonempty');
  if ndims (xyz) ~= 2
    error ('gfst:badSize', '%s: %s must be a matrix with one point per row', fn, name);
  end
  span = max (max (fe.nodes, [], 1) - min (fe.nodes, [], 1));
  tol = 1e-6 * span;
  if fe.kind_code == 1
    if size (xyz, 2) == 3
      xyz = xyz(:, 1:2);
    end
    if size (xyz, 2) ~= 2
      error ('gfst:badSize', '%s: %s must have 2 columns (x, y), one row per point', fn, name);
    end
    pts = xyz;
  else
    if size (xyz, 2) == 1
      p0 = fe.nodes(1, :);
      e = (fe.nodes(end, :) - p0) / fe.length;
      pts = p0 + xyz(:) * e;
    elseif size (xyz, 2) == 3
      pts = xyz;
    else
      error ('gfst:badSize', '%s: %s must have 3 columns (x, y, z) or one (distance from p0)', fn, name);
    end
  end
  pts = double (pts);
end
