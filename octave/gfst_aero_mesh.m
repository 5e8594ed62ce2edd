% -*- texinfo -*-
% @deftypefn {} {@var{aero} =} gfst_aero_mesh (@var{panels})
% Doublet-lattice boxes of trapezoidal lifting-surface panels (like NASTRAN CAERO1).
%
% @var{panels} is a struct array, one element per panel, with fields
% @table @code
% @item p1, p4
% root and tip leading-edge points [x y z] (x downstream, y spanwise, z up)
% @item c1, c4
% root and tip chords, along +x
% @item nspan, nchord
% number of box strips (root to tip) and of boxes per strip (leading to trailing edge)
% @item span_div, chord_div
% optional: nspan+1 (nchord+1) increasing fractions from 0 to 1 for non-uniform boxes
% @end table
%
% The panel normal is x^ x (p4 - p1), normalised: up (+z) for a right wing whose tip p4 lies
% at larger y.  Boxes are numbered panel by panel, chordwise fastest
% (box = offset + (strip-1)*nchord + row).  The result @var{aero} has one row per box in
% @table @code
% @item area
% box area (nbox x 1)
% @item load_points
% 1/4-chord point at mid-strip, where the box force acts (nbox x 3)
% @item control_points
% 3/4-chord point at mid-strip, where the normalwash is imposed (nbox x 3)
% @item normals
% unit normals (nbox x 3)
% @item chords, dihedral, edge_a, edge_b
% box chord at mid-strip, dihedral angle (normal = [0 -sin(g) cos(g)]), and the inboard and
% outboard ends of the box's 1/4-chord doublet line
% @end table
% and @code{nbox}, @code{panels} (the input), @code{panel_box} (first box of each panel).
%
% Example:
% @example
% p = struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 2 0], 'c4', 1, 'nspan', 8, 'nchord', 4);
% aero = gfst_aero_mesh (p);
% sum (aero.area)   % 2
% @end example
% @seealso{gfst_dlm, gfst_gaf, gfst_condensed_aero}
% @end deftypefn

function aero = gfst_aero_mesh (panels, varargin)
  if nargin ~= 1
    gfst_usage ('gfst_aero_mesh');
  end
  aero = gfst_aero_build ('gfst_aero_mesh', 'panels', panels);
end

%!test
%! % rectangular wing: areas, points and normals by hand
%! p = struct ('p1', [0 0 0], 'c1', 2, 'p4', [0 3 0], 'c4', 2, 'nspan', 3, 'nchord', 2);
%! a = gfst_aero_mesh (p);
%! assert (a.nbox, 6);
%! assert (a.area, ones (6, 1), 1e-14);
%! assert (a.load_points(1, :), [0.25 0.5 0], 1e-14);
%! assert (a.control_points(2, :), [1.75 0.5 0], 1e-14);
%! assert (a.control_points(3, :), [0.75 1.5 0], 1e-14);
%! assert (a.normals, repmat ([0 0 1], 6, 1), 1e-14);

%!test
%! % trapezoid with dihedral and given divisions: total area and normal
%! g = 0.3;
%! p = struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 2*cos(g) 2*sin(g)], 'c4', 0.5, ...
%!             'nspan', 4, 'nchord', 3, 'span_div', [0 0.1 0.4 0.7 1], 'chord_div', [0 0.2 0.6 1]);
%! a = gfst_aero_mesh (p);
%! assert (sum (a.area), 2 * (1 + 0.5) / 2, 1e-13);
%! assert (a.normals(5, :), [0 -sin(g) cos(g)], 1e-14);
%! assert (a.dihedral, g * ones (12, 1), 1e-14);
%! % load point of box 1: 1/4 of the first chord division at mid first strip
%! e = 0.05; c = 1 - 0.5 * e;
%! assert (a.load_points(1, :), [0.5*e + 0.05*c, 2*e*cos(g), 2*e*sin(g)], 1e-14);

%!test
%! % two panels: box numbering panel by panel
%! p(1) = struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 2, 'nchord', 2);
%! p(2) = struct ('p1', [3 0 0], 'c1', 0.5, 'p4', [3 0.5 0], 'c4', 0.5, 'nspan', 1, 'nchord', 1);
%! a = gfst_aero_mesh (p);
%! assert (a.nbox, 5);
%! assert (a.panel_box, [1; 5]);
%! assert (a.control_points(5, :), [3.375 0.25 0], 1e-14);

%!error <panels must be a struct> gfst_aero_mesh (1)
%!error <must have a field 'c4'> gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'nspan', 1, 'nchord', 1))
%!error <c1 must be positive> gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 0, 'p4', [0 1 0], 'c4', 1, 'nspan', 1, 'nchord', 1))
%!error <nspan must hold integers> gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 1.5, 'nchord', 1))
%!error <must have a span> gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [1 0 0], 'c4', 1, 'nspan', 1, 'nchord', 1))
%!error <span_div must have 3 elements> gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 2, 'nchord', 1, 'span_div', [0 1]))
%!error <must run from 0 to 1> gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 2, 'nchord', 1, 'span_div', [0 0.5 0.9]))
