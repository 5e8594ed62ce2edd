% -*- texinfo -*-
% @deftypefn  {} {@var{fe} =} gfst_fe_beam (@var{p0}, @var{p1}, @var{section}, @var{material}, @var{ne})
% @deftypefnx {} {@var{fe} =} gfst_fe_beam (@dots{}, @var{kind})
% Finite-element model of a straight uniform beam from @var{p0} to @var{p1}.
%
% @var{p0}, @var{p1} are the end points (x, y, z); the beam is cut into @var{ne}
% equal 2-node elements.  @var{section} has fields @code{A} (area), @code{Iy},
% @code{Iz} (second moments about the local y and z axes) and @code{J} (Saint-Venant
% torsion constant); @var{material} has @code{E}, @code{G} (moduli) and @code{rho}
% (density).  Local axes: x along the beam, y = normalise(Z x e_x) with Z the
% global z axis (global y for a vertical beam), z = x cross y; for a beam in the
% x-y plane local z is global z, so @code{Iy} governs its vertical bending.
%
% @var{kind}:
% @table @code
% @item 'frame'
% (default) 3D frame element, six DOFs per node @code{ux uy uz rx ry rz} in global
% axes: axial, Saint-Venant torsion (rotary inertia from the polar moment
% Iy + Iz) and Euler-Bernoulli bending about both local axes, consistent mass.
% @item 'planar'
% 2-node Euler-Bernoulli beam bending in one plane, two DOFs per node:
% @code{w} (transverse deflection) and @code{theta} (= dw/ds, s the distance
% from @var{p0}); uses @code{E*Iy} and @code{rho*A}; @code{Iz}, @code{J} and
% @code{G} are not needed.
% @end table
% The fields of @var{fe} are as for @code{gfst_fe_plate} (@code{nodes} one row
% (x, y, z) per node, @code{elems}, @code{dof}, @code{dof_names}), plus
% @code{section}, @code{material} and @code{length}.
%
% Example: a 40-element cantilever
% @example
% sec = struct ('A', 30e-3*4.8e-3, 'Iy', 30e-3*4.8e-3^3/12, 'Iz', 0, 'J', 0);
% mat = struct ('E', 70e9, 'G', 26e9, 'rho', 2700);
% fe = gfst_fe_beam ([0 0 0], [0.55 0 0], sec, mat, 40, 'planar');
% fe = gfst_fe_clamp (fe, 1);
% [M, K] = gfst_fe_matrices (fe);
% @end example
% @seealso{gfst_fe_plate, gfst_fe_clamp, gfst_fe_mass, gfst_fe_matrices, gfst_fe_interp}
% @end deftypefn

function fe = gfst_fe_beam (p0, p1, section, material, ne, kind)
  fn = 'gfst_fe_beam';
  if nargin < 5 || nargin > 6
    gfst_usage ('gfst_fe_beam');
  end
  if nargin < 6
    kind = 'frame';
  end
  p0 = gfst_check (fn, 'p0', p0, 'real', 'finite', 'numel', 3);
  p1 = gfst_check (fn, 'p1', p1, 'real', 'finite', 'numel', 3);
  gfst_check (fn, 'section', section, 'struct');
  gfst_check (fn, 'material', material, 'struct');
  ne = gfst_check (fn, 'ne', ne, 'real', 'finite', 'scalar', 'integer', 'positive');
  % nodes, DOF table and fixed flags: about 150 bytes per element for a frame
  gfst_mem_check (fn, sprintf ('a beam of %g elements', ne), 150 * (ne + 1));
  gfst_check (fn, 'kind', kind, 'string');
  switch kind
    case 'frame'
      code = 3;
      need = {'section', 'A'; 'section', 'Iy'; 'section', 'Iz'; 'section', 'J'; ...
              'material', 'E'; 'material', 'G'; 'material', 'rho'};
      names = {'ux', 'uy', 'uz', 'rx', 'ry', 'rz'};
    case 'planar'
      code = 2;
      need = {'section', 'A'; 'section', 'Iy'; 'material', 'E'; 'material', 'rho'};
      names = {'w', 'theta'};
    otherwise
      error ('gfst:badValue', '%s: kind must be ''frame'' or ''planar''', fn);
  end
  L = norm (p1(:) - p0(:));
  if ~(L > 0)
    error ('gfst:badValue', '%s: p1 must differ from p0 (zero-length beam)', fn);
  end
  vals = struct ('A', 0, 'Iy', 0, 'Iz', 0, 'J', 0, 'E', 0, 'G', 0, 'rho', 0);
  for i = 1:size (need, 1)
    if strcmp (need{i, 1}, 'section')
      s = section;
    else
      s = material;
    end
    arg = [need{i, 1} '.' need{i, 2}];
    if ~isfield (s, need{i, 2})
      error ('gfst:badValue', '%s: %s is missing', fn, arg);
    end
    v = s.(need{i, 2});
    v = gfst_check (fn, arg, v, 'real', 'finite', 'scalar', 'positive');
    vals.(need{i, 2}) = v;
  end

  s = (0:ne)' / ne;
  fe.kind = kind;
  fe.kind_code = code;
  fe.nodes = p0(:)' + s * (p1(:)' - p0(:)');
  fe.elems = [(1:ne)', (2:ne+1)'];
  fe.ndof_node = numel (names);
  fe.dof_names = names;
  fe.prop = [vals.A vals.Iy vals.Iz vals.J vals.E vals.G vals.rho];
  fe.section = section;
  fe.material = material;
  fe.length = L;
  fe.fixed = false (fe.ndof_node * (ne + 1), 1);
  fe.masses = zeros (0, 7);
  fe.springs = zeros (0, 3);
  fe = gfst_fe_update_dof (fe);
end

%!shared sec, mat
%! sec = struct ('A', 1e-4, 'Iy', 2e-9, 'Iz', 3e-9, 'J', 4e-9);
%! mat = struct ('E', 70e9, 'G', 26e9, 'rho', 2700);

%!test
%! fe = gfst_fe_beam ([0 0 0], [1 2 2], sec, mat, 6);
%! assert (size (fe.nodes), [7 3]);
%! assert (fe.nodes(4, :), [0.5 1 1], 1e-15);
%! assert (fe.length, 3, 1e-15);
%! assert (size (fe.dof), [42 2]);
%! assert (fe.dof_names{3}, 'uz');

%!test
%! fe = gfst_fe_beam ([0 0 0], [0.5 0 0], rmfield (sec, {'Iz', 'J'}), rmfield (mat, 'G'), 10, 'planar');
%! assert (fe.ndof_node, 2);
%! assert (fe.elems(end, :), [10 11]);

%!error <section.A must be positive> gfst_fe_beam ([0 0 0], [1 0 0], setfield (sec, 'A', 0), mat, 4)
%!error <material.G is missing> gfst_fe_beam ([0 0 0], [1 0 0], sec, rmfield (mat, 'G'), 4)
%!error <material.rho must be positive> gfst_fe_beam ([0 0 0], [1 0 0], sec, setfield (mat, 'rho', -1), 4)
%!error <zero-length beam> gfst_fe_beam ([1 0 0], [1 0 0], sec, mat, 4)
%!error <p0 must have 3 elements> gfst_fe_beam ([0 0], [1 0 0], sec, mat, 4)
%!error <ne must be positive> gfst_fe_beam ([0 0 0], [1 0 0], sec, mat, 0)
%!error <kind must be> gfst_fe_beam ([0 0 0], [1 0 0], sec, mat, 4, 'shell')
%!error <section must be a struct> gfst_fe_beam ([0 0 0], [1 0 0], 1, mat, 4)
