% -*- texinfo -*-
% @deftypefn  {} {@var{fe} =} gfst_fe_clamp (@var{fe}, @var{nodes})
% @deftypefnx {} {@var{fe} =} gfst_fe_clamp (@var{fe}, 'edge', @var{k})
% @deftypefnx {} {@var{fe} =} gfst_fe_clamp (@var{fe}, 'line', @var{p0}, @var{p1})
% @deftypefnx {} {@var{fe} =} gfst_fe_clamp (@var{fe}, 'point', @var{xyz})
% @deftypefnx {} {@var{fe} =} gfst_fe_clamp (@dots{}, 'dirs', @var{dirs})
% Clamp (fix) DOFs of a finite-element model.
%
% @var{nodes} are node numbers (rows of @code{fe.nodes}).  @code{'edge', k} clamps
% the plate edge from corner k to corner k+1 (edge 1: corners 1 -> 2);
% @code{'line'} every node on the segment @var{p0}-@var{p1}; @code{'point'} the
% node at @var{xyz} (one row per point).  By default every DOF of those nodes is
% fixed (a clamp); @code{'dirs'} fixes only some directions, by index or by name
% from @code{fe.dof_names} (e.g. @code{@{'w'@}} for a simple support).
%
% The fixed DOFs are removed from the matrices of @code{gfst_fe_matrices};
% @code{fe.dof} is updated accordingly.
% @seealso{gfst_fe_plate, gfst_fe_beam, gfst_fe_matrices}
% @end deftypefn

function fe = gfst_fe_clamp (fe, varargin)
  fn = 'gfst_fe_clamp';
  if nargin < 2
    gfst_usage ('gfst_fe_clamp');
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  args = varargin;
  dirs = 1:fe.ndof_node;
  k = find (cellfun (@(a) ischar (a) && strcmp (a, 'dirs'), args));
  if ~isempty (k)
    if k(1) == numel (args)
      error ('gfst:badArgCount', '%s: ''dirs'' needs a value', fn);
    end
    dirs = gfst_fe_dirs (fn, fe, args{k(1) + 1});
    args(k(1):k(1) + 1) = [];
  end
  if isempty (args)
    gfst_usage ('gfst_fe_clamp');
  end
  nn = size (fe.nodes, 1);
  span = max (max (fe.nodes, [], 1) - min (fe.nodes, [], 1));
  tol = 1e-6 * span;
  if ischar (args{1})
    how = args{1};
    switch how
      case 'edge'
        if fe.kind_code ~= 1
          error ('gfst:badValue', '%s: ''edge'' needs a plate model; use ''line'' or nodes for beams', fn);
        end
        if numel (args) ~= 2
          error ('gfst:badArgCount', '%s: ''edge'' takes one edge number', fn);
        end
        ke = gfst_check (fn, 'k', args{2}, 'real', 'scalar', 'integer', 'range', [1 4]);
        if ~isfield (fe, 'corners')
          error ('gfst:badValue', '%s: ''edge'' needs fe.corners (a model from gfst_fe_plate)', fn);
        end
        c = fe.corners;
        args{2} = ke;
        nodes = on_segment (fe.nodes, c(args{2}, :), c(mod (args{2}, 4) + 1, :), tol);
      case 'line'
        if numel (args) ~= 3
          error ('gfst:badArgCount', '%s: ''line'' takes two end points', fn);
        end
        d = size (fe.nodes, 2);
        p0 = gfst_check (fn, 'p0', args{2}, 'real', 'finite', 'numel', d);
        p1 = gfst_check (fn, 'p1', args{3}, 'real', 'finite', 'numel', d);
        nodes = on_segment (fe.nodes, p0(:)', p1(:)', tol);
        if isempty (nodes)
          error ('gfst:notFound', '%s: no node lies on the line from p0 to p1', fn);
        end
      case 'point'
        if numel (args) ~= 2
          error ('gfst:badArgCount', '%s: ''point'' takes one matrix of points', fn);
        end
        xyz = gfst_check (fn, 'xyz', args{2}, 'real', 'finite', 'size', [NaN size(fe.nodes, 2)]);
        nodes = zeros (size (xyz, 1), 1);
        for i = 1:size (xyz, 1)
          [dmin, nodes(i)] = min (sqrt (sum ((fe.nodes - xyz(i, :)) .^ 2, 2)));
          if dmin > tol
            error ('gfst:notFound', '%s: no node at xyz point %d', fn, i);
          end
        end
      otherwise
        error ('gfst:badValue', '%s: the clamp must be given by nodes, ''edge'', ''line'' or ''point''', fn);
    end
  else
    if numel (args) ~= 1
      error ('gfst:badArgCount', '%s: too many inputs', fn);
    end
    nodes = args{1};
    gfst_check (fn, 'nodes', nodes, 'real', 'nonempty', 'vector', 'integer', 'range', [1 nn]);
  end
  idx = (nodes(:) - 1) * fe.ndof_node + dirs(:)';
  fe.fixed(idx(:)) = true;
  fe = gfst_fe_update_dof (fe);
end

function nodes = on_segment (X, a, b, tol)
  d = b - a;
  s = ((X - a) * d') / (d * d');
  s = min (max (s, 0), 1);
  dist = sqrt (sum ((X - (a + s * d)) .^ 2, 2));
  nodes = find (dist <= tol);
end

%!shared fe
%! fe = gfst_fe_plate ([0 0; 2 0; 2 1; 0 1], 0.01, 70e9, 0.3, 2700, 4, 2);

%!test
%! f = gfst_fe_clamp (fe, 'edge', 4);
%! % the nodes at x = 0: 1, 6, 11, all three DOFs each
%! assert (find (f.fixed)', [1 2 3 16 17 18 31 32 33]);
%! assert (size (f.dof, 1), 45 - 9);
%! assert (any (f.dof(:, 1) == 6), false);

%!test
%! f = gfst_fe_clamp (fe, 'line', [2 0], [2 1], 'dirs', {'w'});
%! assert (find (f.fixed)', [13 28 43]);
%! f2 = gfst_fe_clamp (fe, [5 10 15], 'dirs', 1);
%! assert (f2.fixed, f.fixed);
%! f3 = gfst_fe_clamp (fe, 'point', [2 0; 2 0.5; 2 1], 'dirs', 'w');
%! assert (f3.fixed, f.fixed);

%!test
%! % edge 1 of a trapezoid is the root chord
%! fp = gfst_fe_plate ([0 0; 1 0; 0.75 0.5; 0.25 0.5], 0.008, 70e9, 0.33, 2700, 4, 2);
%! fp = gfst_fe_clamp (fp, 'edge', 1);
%! assert (unique (fp.nodes(~ismember (1:15, fp.dof(:, 1)), 2)), 0);
%! assert (size (fp.dof, 1), 30);

%!error <k must lie in> gfst_fe_clamp (fe, 'edge', 5)
%!error <no node lies on the line> gfst_fe_clamp (fe, 'line', [5 5], [6 6])
%!error <nodes must lie in> gfst_fe_clamp (fe, 16)
%!error <dir.s. must name DOFs> gfst_fe_clamp (fe, 1, 'dirs', 'uz')
%!error <dir.s. must be DOF names> gfst_fe_clamp (fe, 1, 'dirs', {{'w'}})
%!error <dir.s. must be DOF names> gfst_fe_clamp (fe, 1, 'dirs', ['w'; 'w'])
%!test
%! % sparse end points are taken as the full ones
%! assert (gfst_fe_clamp (fe, 'line', sparse ([2 0]), [2 1]).fixed, gfst_fe_clamp (fe, 'line', [2 0], [2 1]).fixed);
%!error <no node at xyz> gfst_fe_clamp (fe, 'point', [0.1 0.1])
%!error <fe must be a model> gfst_fe_clamp (struct ('a', 1), 1)
%!error <the clamp must be given> gfst_fe_clamp (fe, 'circle', 1)
