% -*- texinfo -*-
% @deftypefn  {} {@var{row} =} gfst_fe_dof (@var{fe}, @var{xyz})
% @deftypefnx {} {@var{row} =} gfst_fe_dof (@var{fe}, @var{xyz}, @var{dir})
% @deftypefnx {} {[@var{row}, @var{node}, @var{dist}] =} gfst_fe_dof (@dots{})
% Row of @code{gfst_fe_matrices} (and of @code{mdl.Phi}) of the free DOF nearest
% to each point, for attaching shakers and sensors at nodes.
%
% @var{xyz}: one point per row (plate: x, y; beams: x, y, z or a distance from p0).
% @var{dir}: direction index or name from @code{fe.dof_names}; default the
% out-of-plane deflection (@code{'w'} for plates and planar beams, @code{'uz'} for
% frames).  @var{node} is the node chosen and @var{dist} its distance from the
% point.  Use @code{gfst_fe_interp} for points between nodes.
% @seealso{gfst_fe_interp, gfst_fe_matrices}
% @end deftypefn

function [row, node, dist] = gfst_fe_dof (fe, xyz, dir, varargin)
  fn = 'gfst_fe_dof';
  if nargin < 2 || nargin > 3
    gfst_usage ('gfst_fe_dof');
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  if nargin < 3
    if fe.kind_code == 3
      dir = 'uz';
    else
      dir = 'w';
    end
  end
  pts = gfst_fe_points (fn, fe, 'xyz', xyz);
  d = gfst_fe_dirs (fn, fe, dir);
  if numel (d) ~= 1
    error ('gfst:badSize', '%s: dir must be one direction', fn);
  end
  cand = find (fe.dof(:, 2) == d);
  if isempty (cand)
    error ('gfst:notFound', '%s: every %s DOF is constrained', fn, fe.dof_names{d});
  end
  X = fe.nodes(fe.dof(cand, 1), :);
  np = size (pts, 1);
  row = zeros (np, 1);
  node = row;
  dist = row;
  for i = 1:np
    [dist(i), k] = min (sqrt (sum ((X - pts(i, :)) .^ 2, 2)));
    row(i) = cand(k);
    node(i) = fe.dof(cand(k), 1);
  end
  gfst_finite_out (fn, 'dist', dist);
end

%!test
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 4, 4), 'edge', 1);
%! [row, node, dist] = gfst_fe_dof (fe, [0.74 0.52; 1 1]);
%! assert (node', [14 25]);   % (0.75, 0.5) is node 2*5 + 3 + 1
%! assert (fe.dof(row, :), [14 1; 25 1]);
%! assert (dist, [hypot(0.01, 0.02); 0], 1e-15);
%! % the nearest free w DOF of a point on the clamped edge is on the next row
%! [~, n2] = gfst_fe_dof (fe, [0.5 0]);
%! assert (fe.nodes(n2, :), [0.5 0.25], 1e-15);
%! r3 = gfst_fe_dof (fe, [1 1], 'ry');
%! assert (fe.dof(r3, :), [25 3]);

%!test
%! fe = gfst_fe_beam ([0 0 0], [0 1 0], struct ('A', 1, 'Iy', 1, 'Iz', 1, 'J', 1), struct ('E', 1, 'G', 1, 'rho', 1), 4);
%! [r, n] = gfst_fe_dof (fe, 0.5);
%! assert (n, 3);
%! assert (fe.dof(r, :), [3 3]);

%!error <dir.s. must name DOFs> gfst_fe_dof (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), [0 0], 'uz')
%!error <every w DOF is constrained> gfst_fe_dof (gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 1, 1), 1:4), [0 0])
%!error <xyz must have 2 columns> gfst_fe_dof (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), 1)
