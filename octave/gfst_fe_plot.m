% -*- texinfo -*-
% @deftypefn  {} {@var{h} =} gfst_fe_plot (@var{fe}, @var{u})
% @deftypefnx {} {@var{h} =} gfst_fe_plot (@var{fe}, @var{u}, @var{ax})
% Draw a nodal field @var{u} (a mode shape: one column with one row per DOF of
% @code{gfst_fe_matrices}, or of the unconstrained model) on the structure.
%
% A plate is drawn as a surface deflected by w (scaled to 15 % of the plate's
% size) and coloured by w; a planar beam as w against the distance from p0; a
% frame as its undeformed and deformed (scaled) axis in 3D.  @var{ax} is the
% axes to draw into (default the current axes).  @var{h} is the patch or line
% handle.  Save the figure with @code{gfst_save_plot}.
% @seealso{gfst_fe_interp, gfst_save_plot}
% @end deftypefn

function h = gfst_fe_plot (fe, u, ax, varargin)
  fn = 'gfst_fe_plot';
  if nargin < 2 || nargin > 3
    gfst_usage ('gfst_fe_plot');
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  if nargin < 3
    ax = gca ();
  elseif ~(isnumeric (ax) && isreal (ax) && isscalar (ax) && isaxes (ax))
    error ('gfst:badValue', '%s: ax must be an axes handle', fn);
  end
  nfull = numel (fe.fixed);
  u = gfst_check (fn, 'u', u, 'real', 'finite', 'vector');
  if max (abs (fe.nodes(:))) > 1e100 || max (abs (u)) > 1e100
    error ('gfst:outOfRange', '%s: fe.nodes and u must stay below 1e100 in magnitude to be plotted', fn);
  end
  if numel (u) == size (fe.dof, 1)
    full_u = zeros (nfull, 1);
    full_u(~fe.fixed) = u;
  elseif numel (u) == nfull
    full_u = u(:);
  else
    error ('gfst:badSize', '%s: u must have one entry per DOF (%d, or %d unconstrained)', ...
           fn, size (fe.dof, 1), nfull);
  end
  U = reshape (full_u, fe.ndof_node, [])';
  span = max (max (fe.nodes, [], 1) - min (fe.nodes, [], 1));
  switch fe.kind_code
    case 1
      w = U(:, 1);
      s = 0.15 * span / max (max (abs (w)), realmin);
      % two triangles per element: gnuplot draws only triangular 3-D patches
      tri = [fe.elems(:, [1 2 3]); fe.elems(:, [1 3 4])];
      h = patch (ax, 'Faces', tri, 'Vertices', [fe.nodes, s * w], ...
                 'FaceVertexCData', w, 'FaceColor', 'interp', 'EdgeColor', [0.3 0.3 0.3]);
      view (ax, -35, 35);
      axis (ax, 'equal');
      xlabel (ax, 'x');
      ylabel (ax, 'y');
      zlabel (ax, 'w (scaled)');
    case 2
      sdist = sqrt (sum ((fe.nodes - fe.nodes(1, :)) .^ 2, 2));
      h = plot (ax, sdist, U(:, 1), 'o-');
      xlabel (ax, 'distance from p0');
      ylabel (ax, 'w');
      grid (ax, 'on');
    otherwise
      d = U(:, 1:3);
      s = 0.15 * span / max (max (abs (d(:))), realmin);
      X = fe.nodes;
      plot3 (ax, X(:, 1), X(:, 2), X(:, 3), 'k--');
      hold (ax, 'on');
      h = plot3 (ax, X(:, 1) + s * d(:, 1), X(:, 2) + s * d(:, 2), X(:, 3) + s * d(:, 3), 'o-');
      hold (ax, 'off');
      axis (ax, 'equal');
      grid (ax, 'on');
  end
end

%!test
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 0.75 0.5; 0.25 0.5], 0.008, 70e9, 0.33, 2700, 4, 2), 'edge', 1);
%! u = zeros (size (fe.dof, 1), 1);
%! u(fe.dof(:, 2) == 1) = fe.nodes(fe.dof(fe.dof(:, 2) == 1, 1), 2) .^ 2;   % w = y^2
%! f = figure ('visible', 'off');
%! h = gfst_fe_plot (fe, u);
%! V = get (h, 'Vertices');
%! assert (V(:, 1:2), fe.nodes);
%! assert (size (get (h, 'Faces')), [16 3]);
%! assert (V(:, 3), 0.15 * 1 * fe.nodes(:, 2) .^ 2 / 0.25, 1e-14);
%! close (f);

%!test
%! fe = gfst_fe_beam ([0 0 0], [2 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 4, 'planar');
%! f = figure ('visible', 'off');
%! h = gfst_fe_plot (fe, (1:10)');
%! assert (get (h, 'XData'), 0:0.5:2, 1e-15);
%! assert (get (h, 'YData'), 1:2:9);
%! close (f);

%!error <u must have one entry per DOF> gfst_fe_plot (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 1, 1), 1:5)
