% -*- texinfo -*-
% @deftypefn  {} {@var{h} =} gfst_fe_plot (@var{fe}, @var{u})
% @deftypefnx {} {@var{h} =} gfst_fe_plot (@var{fe}, @var{u}, @var{ax})
% @deftypefnx {} {@var{h} =} gfst_fe_plot (@dots{}, 'style', @var{style})
% Draw a nodal field @var{u} (a mode shape: one column with one row per DOF of
% @code{gfst_fe_matrices}, or of the unconstrained model) on the structure.
%
% A plate is drawn, by default (@var{style} @code{'contour'}), as filled contours of the
% deflection w over the planform with the nodal lines (w = 0) in black and a colour bar;
% with @var{style} @code{'3d'} as a surface deflected by w (scaled to 15 % of the plate's
% size) and coloured by w.  A planar beam is drawn as w against the distance from p0; a
% frame as its undeformed and deformed (scaled) axis in 3D.  @var{ax} is the axes to
% draw into (default the current axes).  @var{h} is the contour group, patch or line
% handle.  Axes are labelled in metres (the SI units of @code{gfst_fe_plate}); w has the
% units of @var{u}.  Save the figure with @code{gfst_save_plot}.
% @seealso{gfst_fe_interp, gfst_save_plot}
% @end deftypefn

function h = gfst_fe_plot (fe, u, varargin)
  fn = 'gfst_fe_plot';
  if nargin < 2
    gfst_usage ('gfst_fe_plot');
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  ax = [];
  if mod (numel (varargin), 2) == 1
    ax = varargin{1};
    varargin(1) = [];
    if ~(isscalar (ax) && ishghandle (ax) && strcmp (get (ax, 'type'), 'axes'))
      error ('gfst:badType', '%s: ax must be an axes handle', fn);
    end
  end
  o = gfst_opts (fn, struct ('style', 'contour'), varargin);
  if ~(ischar (o.style) && any (strcmpi (o.style, {'contour', '3d'})))
    error ('gfst:badValue', '%s: style must be ''contour'' or ''3d''', fn);
  end
  if isempty (ax)
    ax = gca ();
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
      if strcmpi (o.style, 'contour')
        h = plate_contour (fn, ax, fe, w);
      else
        s = 0.15 * span / max (max (abs (w)), realmin);
        % two triangles per element: gnuplot draws only triangular 3-D patches
        tri = [fe.elems(:, [1 2 3]); fe.elems(:, [1 3 4])];
        h = patch (ax, 'Faces', tri, 'Vertices', [fe.nodes, s * w], ...
                   'FaceVertexCData', w, 'FaceColor', 'interp', 'EdgeColor', [0.3 0.3 0.3]);
        view (ax, -35, 35);
        axis (ax, 'equal');
        xlabel (ax, 'x (m)');
        ylabel (ax, 'y (m)');
        zlabel (ax, 'w (scaled, units of u)');
      end
    case 2
      sdist = sqrt (sum ((fe.nodes - fe.nodes(1, :)) .^ 2, 2));
      h = plot (ax, sdist, U(:, 1), 'o-');
      xlabel (ax, 'distance from p0 (m)');
      ylabel (ax, 'w (units of u)');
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
      xlabel (ax, 'x (m)');
      ylabel (ax, 'y (m)');
      zlabel (ax, 'z (m)');
  end
end

function h = plate_contour (fn, ax, fe, w)
  % the mesh is structured: node (i, j) is row j*(nx+1) + i + 1 (gfst_fe_plate)
  nn = size (fe.nodes, 1);
  if ~(isfield (fe, 'corners') && isnumeric (fe.corners) && size (fe.corners, 2) == 2)
    error ('gfst:badValue', '%s: fe.corners must hold the plate''s corners (n x 2), as gfst_fe_plate makes them', fn);
  end
  if ~(max (fe.nodes(:, 1)) > min (fe.nodes(:, 1)) && max (fe.nodes(:, 2)) > min (fe.nodes(:, 2)))
    error ('gfst:badValue', '%s: fe.nodes must span an area to be plotted', fn);
  end
  if ~(isfield (fe, 'nx') && isfield (fe, 'ny') && isscalar (fe.nx) && isscalar (fe.ny) && ...
       (fe.nx + 1) * (fe.ny + 1) == nn)
    error ('gfst:badValue', '%s: fe.nx and fe.ny must give (nx + 1) (ny + 1) = %d nodes, as gfst_fe_plate makes them', ...
           fn, nn);
  end
  X = reshape (fe.nodes(:, 1), fe.nx + 1, fe.ny + 1);
  Y = reshape (fe.nodes(:, 2), fe.nx + 1, fe.ny + 1);
  W = reshape (w, fe.nx + 1, fe.ny + 1);
  wmax = max (abs (w));
  if wmax == 0
    wmax = 1;
  end
  lev = linspace (-wmax, wmax, 17);
  [~, h] = contourf (ax, X, Y, W, lev);
  set (h, 'linestyle', 'none');
  hold (ax, 'on');
  if any (w > 0) && any (w < 0)
    contour (ax, X, Y, W, [0 0], 'k', 'linewidth', 1.5);
  end
  c = fe.corners([1:end 1], :);
  plot (ax, c(:, 1), c(:, 2), 'k-');
  hold (ax, 'off');
  caxis (ax, [-wmax wmax]);
  axis (ax, 'equal');
  cb = colorbar (ax);
  title (cb, 'w');   % in the units of u
  xlabel (ax, 'x (m)');
  ylabel (ax, 'y (m)');
end

%!test
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 0.75 0.5; 0.25 0.5], 0.008, 70e9, 0.33, 2700, 4, 2), 'edge', 1);
%! u = zeros (size (fe.dof, 1), 1);
%! u(fe.dof(:, 2) == 1) = fe.nodes(fe.dof(fe.dof(:, 2) == 1, 1), 2) .^ 2;   % w = y^2
%! f = figure ('visible', 'off');
%! h = gfst_fe_plot (fe, u, 'style', '3d');
%! V = get (h, 'Vertices');
%! assert (V(:, 1:2), fe.nodes);
%! assert (size (get (h, 'Faces')), [16 3]);
%! assert (V(:, 3), 0.15 * 1 * fe.nodes(:, 2) .^ 2 / 0.25, 1e-14);
%! % the default: filled contours; the nodal line of w = y - 0.2 (unclamped) is y = 0.2
%! clf (f);
%! fe = gfst_fe_plate ([0 0; 1 0; 0.75 0.5; 0.25 0.5], 0.008, 70e9, 0.33, 2700, 4, 2);
%! u = zeros (size (fe.dof, 1), 1);
%! iw = fe.dof(:, 2) == 1;
%! u(iw) = fe.nodes(fe.dof(iw, 1), 2) - 0.2;
%! h = gfst_fe_plot (fe, u);
%! assert (get (h, 'levellist'), linspace (-0.3, 0.3, 17), 1e-15);
%! g = findobj (gca (), 'type', 'hggroup');
%! z = g(cellfun (@(L) isequal (L, 0), get (g, 'levellist')));
%! assert (numel (z), 1);
%! C = get (z, 'contourmatrix');
%! assert (C(1, 1), 0);
%! assert (C(2, 1), size (C, 2) - 1);
%! assert (C(2, 2:end), 0.2 * ones (1, size (C, 2) - 1), 1e-12);
%! assert (sort (C(1, 2:end))([1 end]), [0.1 0.9], 1e-12);   % edge to edge of the trapezoid
%! assert (get (get (gca (), 'xlabel'), 'string'), 'x (m)');
%! close (f);

%!test
%! fe = gfst_fe_beam ([0 0 0], [2 0 0], struct ('A', 1, 'Iy', 1), struct ('E', 1, 'rho', 1), 4, 'planar');
%! f = figure ('visible', 'off');
%! h = gfst_fe_plot (fe, (1:10)');
%! assert (get (h, 'XData'), 0:0.5:2, 1e-15);
%! assert (get (h, 'YData'), 1:2:9);
%! close (f);

%!error <style must be 'contour' or '3d'> gfst_fe_plot (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 1, 1), zeros (12, 1), 'style', 'flat')
%!error <ax must be an axes handle> gfst_fe_plot (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 1, 1), zeros (12, 1), 7)
%!error <u must have one entry per DOF> gfst_fe_plot (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 1, 1), 1:5)
