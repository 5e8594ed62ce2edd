% -*- texinfo -*-
% @deftypefn  {} {[@var{M}, @var{K}] =} gfst_fe_matrices (@var{fe})
% @deftypefnx {} {[@var{M}, @var{K}] =} gfst_fe_matrices (@var{fe}, 'full')
% Sparse mass and stiffness matrices of a finite-element model.
%
% The element matrices are computed in C (libgfst, returned as triplets) and
% assembled with @code{sparse}; point masses (@code{gfst_fe_mass}) and grounded
% springs (@code{gfst_fe_spring}) are added, and the DOFs fixed by
% @code{gfst_fe_clamp} are removed.  Row i of @var{M} and @var{K} is the DOF
% @code{fe.dof(i,:)} = [node, direction]; @code{gfst_fe_dof} finds the row of a
% point.  The result feeds @code{gfst_modal (M, K, nmodes, zeta)}.  With
% @code{'full'} the matrices are returned dense.
% @seealso{gfst_fe_plate, gfst_fe_beam, gfst_fe_dof, gfst_modal}
% @end deftypefn

function [M, K] = gfst_fe_matrices (fe, form)
  fn = 'gfst_fe_matrices';
  if nargin < 1 || nargin > 2
    gfst_usage ('gfst_fe_matrices');
  end
  fe = gfst_validate_fe (fn, 'fe', fe);
  dense = false;
  if nargin > 1
    if ~(ischar (form) && strcmp (form, 'full'))
      error ('gfst:badValue', '%s: the second input must be ''full''', fn);
    end
    dense = true;
  end
  nd = fe.ndof_node * size (fe.nodes, 1);
  % triplets I, J, K, M of every element matrix, then the sparse matrices
  ne = size (fe.elems, 1) * (size (fe.elems, 2) * fe.ndof_node)^2;
  gfst_mem_check (fn, sprintf ('the assembly (%g element matrix entries)', ne), 64 * ne);
  if dense
    gfst_mem_check (fn, sprintf ('full %d x %d matrices', nd, nd), 16 * nd^2);
  end
  [I, J, Kv, Mv] = gfst_fe_assemble_mex (fe.kind_code, fe.nodes, fe.elems, fe.prop);
  K = sparse (I, J, Kv, nd, nd);
  M = sparse (I, J, Mv, nd, nd);
  if ~isempty (fe.masses)
    mass = fe.masses;
    np = size (mass, 1);
    [~, tol] = gfst_fe_points (fn, fe, 'xyz', mass(:, 1:3));
    pts = mass(:, 1:3);
    if fe.kind_code == 1
      pts = pts(:, 1:2);
      wts = mass(:, [4 6 5]);          % w; dw/dx = -ry (Jy); dw/dy = rx (Jx)
    elseif fe.kind_code == 2
      wts = mass(:, [4 6]);            % w; theta (Jy)
    else
      wts = mass(:, [4 4 4 5 6 7]);    % ux uy uz; rx ry rz
    end
    [Ii, Jj, V] = gfst_fe_interp_mex (fe.kind_code, fe.nodes, fe.elems, pts, tol, 'xyz');
    nr = size (wts, 2);
    N = sparse (Ii, Jj, V, nr * np, nd);
    w = reshape (wts', [], 1);
    M = M + N' * spdiags (w, 0, nr * np, nr * np) * N;
  end
  if ~isempty (fe.springs)
    s = fe.springs;
    dof = (s(:, 1) - 1) * fe.ndof_node + s(:, 2);
    K = K + sparse (dof, dof, s(:, 3), nd, nd);
  end
  % Exact symmetry (the frame's coordinate rotation leaves round-off).
  K = (K + K') / 2;
  M = (M + M') / 2;
  keep = ~fe.fixed;
  M = M(keep, keep);
  K = K(keep, keep);
  if dense
    M = full (M);
    K = full (K);
  end
  gfst_finite_out (fn, 'M', M);
  gfst_finite_out (fn, 'K', K);
end

%!test
%! % one planar beam element: the textbook 4 x 4 matrices (Przemieniecki 1968)
%! sec = struct ('A', 2e-4, 'Iy', 3e-9);
%! mat = struct ('E', 70e9, 'rho', 2700);
%! L = 0.3;
%! fe = gfst_fe_beam ([0 0 0], [L 0 0], sec, mat, 1, 'planar');
%! [M, K] = gfst_fe_matrices (fe);
%! Ke = 70e9 * 3e-9 / L^3 * [12 6*L -12 6*L; 6*L 4*L^2 -6*L 2*L^2; -12 -6*L 12 -6*L; 6*L 2*L^2 -6*L 4*L^2];
%! Me = 2700 * 2e-4 * L / 420 * [156 22*L 54 -13*L; 22*L 4*L^2 13*L -3*L^2; 54 13*L 156 -22*L; -13*L -3*L^2 -22*L 4*L^2];
%! assert (full (K), Ke, 1e-12 * max (abs (Ke(:))));
%! assert (full (M), Me, 1e-15);
%! assert (issparse (K) && issparse (M));

%!test
%! % plate: total mass rho t A and symmetric PSD stiffness with three rigid modes
%! fe = gfst_fe_plate ([0 0; 1 0; 0.8 0.6; 0.1 0.5], 0.01, 70e9, 0.3, 2700, 3, 3);
%! [M, K] = gfst_fe_matrices (fe);
%! w = double (fe.dof(:, 2) == 1);
%! A = polyarea ([0 1 0.8 0.1], [0 0 0.6 0.5]);
%! assert (w' * M * w, 2700 * 0.01 * A, 1e-12);
%! assert (full (max (max (abs (K - K')))), 0);
%! e = sort (eig (full (K), full (M)));
%! assert (e(1:3), zeros (3, 1), 1e-12 * e(end));
%! assert (e(4) > 1e-8 * e(end));

%!test
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), 'edge', 1);
%! [Ms, Ks] = gfst_fe_matrices (fe);
%! [Mf, Kf] = gfst_fe_matrices (fe, 'full');
%! assert (~issparse (Mf) && ~issparse (Kf));
%! assert (Kf, full (Ks));
%! assert (size (Mf), [18 18]);

%!error <fe must be a model> gfst_fe_matrices (1)
%!error <the second input must be 'full'> gfst_fe_matrices (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 70e9, 0.3, 2700, 2, 2), 'dense')
