% -*- texinfo -*-
% @deftypefn  {} {@var{S} =} gfst_sscs_ss (@var{sys})
% @deftypefnx {} {@var{S} =} gfst_sscs_ss (@var{sys}, @var{rows})
% State space of the shaker-structure coupling system (paper Eq. 16 and 18).
%
% States @code{x = [q; qdot; x_a]} (modal coordinates, their rates, and one state per
% amplifier with a corner @code{fa > 0}); input the amplifier voltages u_c (n);
% outputs the forces on the structure f_er (n) and, when @var{rows} is given, the
% displacements @code{Phi(rows,:) * q} at those rows of @code{sys.Phi}:
% @example
% xdot = A x + B u_c,   [f_er; z_rows] = C x + D u_c
% @end example
% @var{S} has fields @code{A}, @code{B}, @code{C}, @code{D}, @code{nx}, and
% @code{inputs}/@code{outputs} (cell arrays of names).  Its frequency response equals
% @code{gfst_force_frf} at every frequency.  The feedthrough @code{D} is why the force
% FRF is biproper (it has a proper inverse).
% @seealso{gfst_sscs, gfst_force_frf}
% @end deftypefn

function S = gfst_sscs_ss (sys, rows)
  fn = 'gfst_sscs_ss';
  if nargin < 1 || nargin > 2
    gfst_usage ('gfst_sscs_ss');
  end
  gfst_sscs_arg (fn, sys);
  if nargin < 2
    rows = [];
  end
  ndof = size (sys.Phi, 1);
  if ~isempty (rows)
    gfst_check (fn, 'rows', rows, 'real', 'vector', 'integer', 'range', [1 ndof]);
  end
  Pr = zeros (0, size (sys.Mq, 1));
  if ~isempty (rows)
    Pr = full (sys.Phi(rows, :));
  end
  [S.A, S.B, S.C, S.D] = gfst_sscs_mex ('ss', sys, Pr);
  S.nx = size (S.A, 1);
  n = numel (sys.m);
  S.inputs = arrayfun (@(i) sprintf ('u_c%d', i), 1:n, 'UniformOutput', false);
  S.outputs = [arrayfun(@(i) sprintf ('f_er%d', i), 1:n, 'UniformOutput', false), ...
                arrayfun(@(r) sprintf ('z%d', r), rows(:)', 'UniformOutput', false)];
end

%!shared sys
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sys = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7], [3 5], 'fa', [2 0]), [3 1]);

%!test
%! % the frequency response of (A, B, C, D) equals gfst_force_frf
%! S = gfst_sscs_ss (sys, [1 2]);
%! assert (S.nx, 7);
%! f = logspace (-1, 2, 40);
%! G = gfst_force_frf (sys, f);
%! for j = 1:numel (f)
%!   H = S.C * ((2i*pi*f(j)*eye (S.nx) - S.A) \ S.B) + S.D;
%!   assert (H(1:2,:), G(:,:,j), 1e-10 * max (max (abs (G(:,:,j)))));
%! end

%!test
%! % displacement outputs: static deflection under constant force (no amplifier corner)
%! s2 = sys; s2.fa = [0 0];
%! S = gfst_sscs_ss (s2, 1:3);
%! u = [0.3; -0.2];
%! y = -S.C * (S.A \ (S.B * u)) + S.D * u;
%! Fc = s2.gain(:) .* u;
%! q = s2.Kc \ (s2.Phi_e' * Fc);
%! assert (y(3:5), s2.Phi * q, 1e-12);
%! assert (y(1:2), Fc - s2.k(:) .* (s2.Phi_e * q), 1e-12);
%! assert (S.outputs{3}, 'z1');

%!error <rows must lie in> gfst_sscs_ss (sys, 9)
%!error <sys must be the struct> gfst_sscs_ss ('x')
