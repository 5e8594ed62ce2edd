% -*- texinfo -*-
% @deftypefn  {} {@var{W} =} gfst_fe_interp (@var{fe}, @var{Phi}, @var{xy})
% @deftypefnx {} {[@var{W}, @var{N}] =} gfst_fe_interp (@var{fe}, @var{Phi}, @var{xy})
% Interpolate nodal fields (mode shapes) at arbitrary points with the element
% shape functions.
%
% @var{Phi} has one row per DOF of @code{gfst_fe_matrices} (the rows of
% @code{fe.dof}; e.g. @code{mdl.Phi} from @code{gfst_modal}) or one per DOF of the
% unconstrained model, and any number of columns.  @var{xy}: one point per row
% (plate: x, y; beams: x, y, z, or one column of distances from p0).  A point off
% the structure is an error.
%
% @var{W} has, for each point in turn, the rows
% @table @asis
% @item plate
% w, dw/dx, dw/dy (3 rows per point).  w is the bilinearly blended (Coons) patch
% of cubic Hermite interpolants along the element edges, built from the nodal w
% and slopes: it reproduces quadratic fields exactly on parallelogram elements.
% The slopes are the interpolated (bilinear) normal rotations, which equal the
% slopes of a thin plate.
% @item planar beam
% w, dw/ds (2 rows per point, cubic Hermite)
% @item frame
% ux, uy, uz, rx, ry, rz (6 rows per point, global axes)
% @end table
% so @code{W(1:3:end,:)} are the plate deflections.  @var{N} is the sparse
% interpolation matrix, @code{W = N * Phi} (a spline matrix for sensors and shakers).
% @seealso{gfst_fe_dof, gfst_fe_matrices, gfst_modal}
% @end deftypefn

function [W, N] = gfst_fe_interp (fe, Phi, xy, varargin)
  fn = 'gfst_fe_interp';
  if nargin ~= 3
    gfst_usage ('gfst_fe_interp');
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  [pts, tol] = gfst_fe_points (fn, fe, 'xy', xy);
  nfull = numel (fe.fixed);
  nfree = size (fe.dof, 1);
  gfst_check (fn, 'Phi', Phi, 'numeric', 'finite');
  if ndims (Phi) ~= 2 || ~(size (Phi, 1) == nfree || size (Phi, 1) == nfull)
    error ('gfst:badSize', '%s: Phi must have one row per DOF (%d, or %d unconstrained), it has %d', ...
           fn, nfree, nfull, size (Phi, 1));
  end
  [I, J, V] = gfst_fe_interp_mex (fe.kind_code, fe.nodes, fe.elems, pts, tol, 'xy');
  rows_per_point = [3 2 6];
  nr = rows_per_point(fe.kind_code);
  N = sparse (I, J, V, nr * size (pts, 1), nfull);
  if size (Phi, 1) == nfree
    N = N(:, ~fe.fixed);
  end
  W = N * Phi;
end

%!test
%! % a plate displaced as a rigid plane w = a + b x + c y is reproduced exactly,
%! % with slopes b and c, at any point (distorted, trapezoidal mesh)
%! fe = gfst_fe_plate ([0 0; 1 0; 0.75 0.5; 0.25 0.5], 0.008, 70e9, 0.33, 2700, 5, 3);
%! x = fe.nodes(:, 1); y = fe.nodes(:, 2);
%! u = [0.1 + 0.2 * x - 0.3 * y, -0.3 * ones(size (x)), -0.2 * ones(size (x))]';  % w, rx = dw/dy, ry = -dw/dx
%! p = [0.5 0.25; 0.31 0.47; 0.999 0.001; 0.26 0.49];
%! W = gfst_fe_interp (fe, u(:), p);
%! assert (W(1:3:end), 0.1 + 0.2 * p(:, 1) - 0.3 * p(:, 2), 1e-14);
%! assert (W(2:3:end), 0.2 * ones (4, 1), 1e-14);
%! assert (W(3:3:end), -0.3 * ones (4, 1), 1e-14);

%!test
%! % at a node, interpolation returns the nodal values; N maps free DOFs
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), 'edge', 1);
%! Phi = rand (size (fe.dof, 1), 2);
%! [W, N] = gfst_fe_interp (fe, Phi, fe.nodes(5, :));
%! r = find (fe.dof(:, 1) == 5);
%! assert (W, Phi(r([1 3 2]), :) .* [1; -1; 1], 1e-14);   % w, -ry, rx
%! assert (size (N), [3 size(Phi, 1)]);

%!test
%! % a quadratic field is reproduced exactly on a parallelogram mesh, and closely
%! % on the trapezoid (the bilinear interpolation alone errs by about h^2/8 |w''|)
%! q = @(x, y) x .^ 2 - 0.8 * x .* y + 0.5 * y .^ 2;
%! qx = @(x, y) 2 * x - 0.8 * y;
%! qy = @(x, y) -0.8 * x + y;
%! p = [0.53 0.21; 0.71 0.44; 0.62 0.05];
%! err = [];
%! for c = {[0 0; 1 0; 1.3 0.5; 0.3 0.5], [0 0; 1 0; 0.75 0.5; 0.25 0.5]}
%!   fe = gfst_fe_plate (c{1}, 0.01, 70e9, 0.3, 2700, 4, 2);
%!   x = fe.nodes(:, 1); y = fe.nodes(:, 2);
%!   u = [q(x, y), qy(x, y), -qx(x, y)]';
%!   W = gfst_fe_interp (fe, u(:), p);
%!   w = W(1:3:end);
%!   err(end + 1) = max (abs (w - q (p(:, 1), p(:, 2))));
%! end
%! assert (err(1) < 1e-14);
%! assert (err(2) < 1e-3);

%!test
%! % beam: a cubic w(s) = s^3 is reproduced exactly by the Hermite interpolation
%! fe = gfst_fe_beam ([0 0 0], [2 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 3, 'planar');
%! s = fe.nodes(:, 1);
%! u = [s .^ 3, 3 * s .^ 2]';
%! W = gfst_fe_interp (fe, u(:), [0.1; 0.9; 1.7]);
%! assert (W(1:2:end), [0.1; 0.9; 1.7] .^ 3, 1e-14);
%! assert (W(2:2:end), 3 * [0.1; 0.9; 1.7] .^ 2, 1e-13);

%!error <xy point 2 .* is not on the structure> gfst_fe_interp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), zeros (27, 1), [0.5 0.5; 1.2 0.5])
%!error <Phi must have one row per DOF> gfst_fe_interp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), zeros (26, 1), [0.5 0.5])
%!error <xy must be finite> gfst_fe_interp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), zeros (27, 1), [NaN 0.5])
