% -*- texinfo -*-
% @deftypefn {} {@var{fe} =} gfst_fe_spring (@var{fe}, @var{nodes}, @var{dir}, @var{k})
% Add grounded springs of stiffness @var{k} (a scalar or one per node) on the DOF
% @var{dir} (index or name from @code{fe.dof_names}) of each of @var{nodes}.
% They add @var{k} to the diagonal of the stiffness of @code{gfst_fe_matrices}.
% @seealso{gfst_fe_mass, gfst_fe_clamp, gfst_fe_dof}
% @end deftypefn

function fe = gfst_fe_spring (fe, nodes, dir, k, varargin)
  fn = 'gfst_fe_spring';
  if nargin ~= 4
    gfst_usage ('gfst_fe_spring');
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  gfst_check (fn, 'nodes', nodes, 'real', 'nonempty', 'vector', 'integer', 'range', [1 size(fe.nodes, 1)]);
  d = gfst_fe_dirs (fn, fe, dir);
  if numel (d) ~= 1
    error ('gfst:badSize', '%s: dir must be one direction', fn);
  end
  gfst_check (fn, 'k', k, 'real', 'finite', 'nonnegative');
  if ~(isscalar (k) || numel (k) == numel (nodes))
    error ('gfst:badSize', '%s: k must be a scalar or have one value per node', fn);
  end
  fe.springs = [fe.springs; nodes(:), d * ones(numel (nodes), 1), k(:) .* ones(numel (nodes), 1)];
end

%!test
%! fe = gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1e-4, 'Iy', 1e-9), struct ('E', 70e9, 'rho', 2700), 4, 'planar');
%! f = gfst_fe_spring (fe, [1 5], 'w', 1000);
%! [~, K0] = gfst_fe_matrices (fe);
%! [~, K1] = gfst_fe_matrices (f);
%! D = zeros (10, 1);
%! D([1 9]) = 1000;
%! assert (full (K1 - K0), diag (D), 1e-9);

%!test
%! % one spring-supported rigid beam: a free beam on two end springs has the
%! % heave and pitch frequencies of a rigid bar (m = rho A L, J = m L^2 / 12)
%! sec = struct ('A', 1e-3, 'Iy', 1e-3);
%! mat = struct ('E', 70e9, 'rho', 2700);
%! fe = gfst_fe_beam ([0 0 0], [1 0 0], sec, mat, 8, 'planar');
%! fe = gfst_fe_spring (fe, [1 9], 1, 500);
%! [M, K] = gfst_fe_matrices (fe);
%! w2 = sort (eig (full (K), full (M)));
%! m = 2700 * 1e-3;
%! assert (w2(1:2)', [1000 / m, 500 * 0.5 / (m / 12)], 1e-4 * 1111);

%!error <dir.s. must name DOFs> gfst_fe_spring (gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 2, 'planar'), 1, 'rz', 1)
%!error <k must not be negative> gfst_fe_spring (gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 2, 'planar'), 1, 1, -1)
%!error <nodes must lie in> gfst_fe_spring (gfst_fe_beam ([0 0 0], [1 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 2, 'planar'), 4, 1, 1)
