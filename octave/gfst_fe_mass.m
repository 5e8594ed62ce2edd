% -*- texinfo -*-
% @deftypefn  {} {@var{fe} =} gfst_fe_mass (@var{fe}, @var{xyz}, @var{m})
% @deftypefnx {} {@var{fe} =} gfst_fe_mass (@var{fe}, @var{xyz}, @var{m}, @var{Jrot})
% Add point masses (sensors, shaker armatures) to a finite-element model.
%
% @var{xyz}: one point per row, anywhere on the structure, not only at nodes
% (plate: x, y; beams: x, y, z, or a single column of distances from p0).
% @var{m}: the masses, a scalar or one per point.  @var{Jrot} (optional): rotary
% inertia, a scalar or one per point (the same about every axis), or one row
% [Jx Jy Jz] per point (global axes; a planar beam uses Jy, a plate Jx and Jy).
% The mass is spread over the element DOFs with the element's shape functions
% (@code{M = M + m N_w' N_w + J N_theta' N_theta}, N from @code{gfst_fe_interp}),
% so it is exact when the point is a node and consistent in between.
% @seealso{gfst_fe_matrices, gfst_fe_interp, gfst_fe_spring}
% @end deftypefn

function fe = gfst_fe_mass (fe, xyz, m, Jrot)
  fn = 'gfst_fe_mass';
  if nargin < 3 || nargin > 4
    gfst_usage ('gfst_fe_mass');
  end
  if nargin < 4
    Jrot = 0;
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  [pts, tol] = gfst_fe_points (fn, fe, 'xyz', xyz);
  np = size (pts, 1);
  gfst_check (fn, 'm', m, 'real', 'finite', 'nonnegative');
  if ~(isscalar (m) || numel (m) == np)
    error ('gfst:badSize', '%s: m must be a scalar or have one value per point (%d)', fn, np);
  end
  gfst_check (fn, 'Jrot', Jrot, 'real', 'finite', 'nonnegative');
  if isscalar (Jrot) || (isvector (Jrot) && numel (Jrot) == np && np ~= 3)
    Jrot = Jrot(:) .* ones (np, 3);
  elseif ~isequal (size (Jrot), [np 3])
    error ('gfst:badSize', '%s: Jrot must be a scalar, one value per point or one row [Jx Jy Jz] per point', fn);
  end
  % Fails naming xyz if a point is off the structure.
  gfst_fe_interp_mex (fe.kind_code, fe.nodes, fe.elems, pts, tol, 'xyz');
  if size (pts, 2) == 2
    pts(:, 3) = 0;
  end
  fe.masses = [fe.masses; pts, m(:) .* ones(np, 1), Jrot];
end

%!shared fe
%! fe = gfst_fe_plate ([0 0; 2 0; 2 1; 0 1], 0.01, 70e9, 0.3, 2700, 4, 2);

%!test
%! f = gfst_fe_mass (fe, [0.3 0.4; 1 1], [0.023 0.05]);
%! assert (f.masses, [0.3 0.4 0 0.023 0 0 0; 1 1 0 0.05 0 0 0]);
%! f = gfst_fe_mass (f, [2 0], 0.1, [1 2 3]);
%! assert (f.masses(3, 4:7), [0.1 1 2 3]);

%!test
%! % a mass added anywhere raises the total translational mass by m:
%! % the w rows of the interpolation sum to one (partition of unity)
%! f = gfst_fe_mass (fe, [0.37 0.81], 0.5);
%! [M0, K0] = gfst_fe_matrices (fe);
%! [M1, K1] = gfst_fe_matrices (f);
%! w = double (fe.dof(:, 2) == 1);
%! assert (w' * (M1 - M0) * w, 0.5, 1e-12);
%! assert (full (max (abs (K1(:) - K0(:)))), 0);

%!error <xyz point 1 .* is not on the structure> gfst_fe_mass (fe, [2.5 0.5], 1)
%!error <xyz point 1 .* is not on the structure> gfst_fe_mass (gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 4, 'planar'), [0.5 0.1 0], 1)
%!error <xyz point 2 .* is not on the structure> gfst_fe_mass (gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 4, 'planar'), [0.5; 1.2], 1)
%!error <m must not be negative> gfst_fe_mass (fe, [1 0.5], -1)
%!error <m must be a scalar or have one value per point> gfst_fe_mass (fe, [1 0.5; 1 0.2], [1 2 3])
%!error <Jrot must be a scalar> gfst_fe_mass (fe, [1 0.5], 1, [1 2])
%!error <xyz must have 2 columns> gfst_fe_mass (fe, [1 0.5 0 0], 1)
%!error <xyz must be finite> gfst_fe_mass (fe, [NaN 0.5], 1)
