% -*- texinfo -*-
% @deftypefn {} {@var{fe} =} gfst_fe_plate (@var{corners}, @var{t}, @var{E}, @var{nu}, @var{rho}, @var{nx}, @var{ny})
% Finite-element model of a flat isotropic plate with a convex quadrilateral planform.
%
% @var{corners} (4 x 2) are the corners (x, y) in counter-clockwise order; the plate
% is meshed into @var{nx} x @var{ny} bilinearly mapped 4-node MITC4 elements
% (Mindlin-Reissner with assumed covariant transverse shear, Bathe and Dvorkin 1985:
% no shear locking, accurate on distorted meshes; consistent mass).  @var{nx}
% elements run along the edge corner 1 -> corner 2 and @var{ny} along corner 2 -> 3.
% @var{t} thickness, @var{E} Young's modulus, @var{nu} Poisson's ratio in (-1, 0.5),
% @var{rho} density, in consistent units (SI: m, Pa, kg/m^3).
%
% Each node has three DOFs: @code{w} (deflection along z), @code{rx} (rotation about
% x, = dw/dy) and @code{ry} (rotation about y, = -dw/dx).  Fields of @var{fe}:
% @table @code
% @item nodes
% one row (x, y) per node; node (i, j) (i = 0..nx along edge 1, j = 0..ny) is row
% @code{j*(nx+1) + i + 1}
% @item elems
% one row of 4 node numbers per element, counter-clockwise
% @item dof
% one row [node, direction] per DOF of the matrices of @code{gfst_fe_matrices}
% (constrained DOFs removed); @code{dof_names} names the directions
% @item corners, t, E, nu, rho, nx, ny
% the inputs
% @end table
% Clamp it with @code{gfst_fe_clamp}, add sensors with @code{gfst_fe_mass}, build
% the matrices with @code{gfst_fe_matrices}.
%
% Example (the paper's trapezoidal plate, clamped at the root):
% @example
% fe = gfst_fe_plate ([0 0; 1 0; 0.75 0.5; 0.25 0.5], 0.008, 70e9, 0.33, 2700, 16, 8);
% fe = gfst_fe_clamp (fe, 'edge', 1);
% [M, K] = gfst_fe_matrices (fe);
% mdl = gfst_modal (M, K, 6, 0.01);
% @end example
% @seealso{gfst_fe_beam, gfst_fe_clamp, gfst_fe_mass, gfst_fe_matrices, gfst_fe_interp, gfst_fe_dof}
% @end deftypefn

function fe = gfst_fe_plate (corners, t, E, nu, rho, nx, ny, varargin)
  fn = 'gfst_fe_plate';
  if nargin ~= 7
    gfst_usage ('gfst_fe_plate');
  end
  gfst_check (fn, 'corners', corners, 'real', 'finite', 'size', [4 2]);
  gfst_check (fn, 't', t, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'E', E, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'nu', nu, 'real', 'finite', 'scalar');
  if ~(nu > -1 && nu < 0.5)
    error ('gfst:outOfRange', '%s: nu must lie in (-1, 0.5)', fn);
  end
  gfst_check (fn, 'rho', rho, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'nx', nx, 'real', 'scalar', 'integer', 'positive');
  gfst_check (fn, 'ny', ny, 'real', 'scalar', 'integer', 'positive');
  gfst_mem_check (fn, sprintf ('a plate of %g x %g elements', nx, ny), 200 * (nx + 1) * (ny + 1));
  [nodes, elems] = gfst_fe_mesh_mex (double (corners), double (nx), double (ny));

  fe.kind = 'plate';
  fe.kind_code = 1;
  fe.nodes = nodes;
  fe.elems = elems;
  fe.ndof_node = 3;
  fe.dof_names = {'w', 'rx', 'ry'};
  fe.prop = [t E nu rho];
  fe.corners = corners;
  fe.t = t;
  fe.E = E;
  fe.nu = nu;
  fe.rho = rho;
  fe.nx = nx;
  fe.ny = ny;
  fe.fixed = false (3 * size (nodes, 1), 1);
  fe.masses = zeros (0, 7);
  fe.springs = zeros (0, 3);
  fe = gfst_fe_update_dof (fe);
end

%!test
%! fe = gfst_fe_plate ([0 0; 2 0; 2 1; 0 1], 0.01, 70e9, 0.3, 2700, 4, 2);
%! assert (size (fe.nodes), [15 2]);
%! assert (size (fe.elems), [8 4]);
%! assert (fe.nodes(end, :), [2 1], 1e-15);
%! assert (fe.nodes(6, :), [0 0.5], 1e-15);
%! assert (size (fe.dof), [45 2]);
%! assert (fe.dof(5, :), [2 2]);
%! % element areas sum to the plate area (shoelace per element)
%! x = reshape (fe.nodes(fe.elems, 1), [], 4);
%! y = reshape (fe.nodes(fe.elems, 2), [], 4);
%! A = 0.5 * sum (x .* y(:, [2 3 4 1]) - x(:, [2 3 4 1]) .* y, 2);
%! assert (all (A > 0));
%! assert (sum (A), 2, 1e-12);

%!test
%! % a trapezoid: nodes of a structured mesh lie on the straight edges
%! c = [0 0; 1 0; 0.75 0.5; 0.25 0.5];
%! fe = gfst_fe_plate (c, 0.008, 70e9, 0.33, 2700, 6, 3);
%! tip = fe.nodes(end-6:end, :);
%! assert (tip(:, 2), 0.5 * ones (7, 1), 1e-15);
%! assert (tip(:, 1), linspace (0.25, 0.75, 7)', 1e-15);

%!error <corners must be ordered counter-clockwise> gfst_fe_plate ([0 0; 0 1; 1 1; 1 0], 0.01, 70e9, 0.3, 2700, 2, 2)
%!error <corners must form a strictly convex> gfst_fe_plate ([0 0; 1 0; 0.2 0.2; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2)
%!error <corners must form a strictly convex> gfst_fe_plate ([0 0; 1 0; 2 0; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2)
%!error <corners must span a quadrilateral of non-zero area> gfst_fe_plate (zeros (4, 2), 0.01, 70e9, 0.3, 2700, 2, 2)
%!error <t must be positive> gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0, 70e9, 0.3, 2700, 2, 2)
%!error <E must be positive> gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, -1, 0.3, 2700, 2, 2)
%!error <nu must lie in> gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.5, 2700, 2, 2)
%!error <nu must lie in> gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, -1, 2700, 2, 2)
%!error <rho must be positive> gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 0, 2, 2)
%!error <nx must hold integers> gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2.5, 2)
%!error <corners must be 4 x 2> gfst_fe_plate ([0 0; 1 0; 1 1], 0.01, 70e9, 0.3, 2700, 2, 2)
%!error id=gfst:notFinite gfst_fe_plate ([0 0; 1 0; 1 NaN; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2)
