% -*- texinfo -*-
% @deftypefn {} {@var{G} =} gfst_force_frf (@var{sys}, @var{f_hz})
% Force FRF of the shaker-structure coupling system: f_er / u_c (paper Eq. 19).
%
% @example
% G(s) = [I - Z_c(s) Phi_e (Mc s^2 + Cc s + Kc)^-1 Phi_e'] diag(gain .* a(s))
% Z_c(s) = diag(m s^2 + c s + k),  a(s) = s / (s + 2 pi fa)  (1 when fa = 0)
% @end example
% @var{G} is n x n x numel(@var{f_hz}) complex: @code{G(i,j,:)} is the force measured
% at shaker i per volt into amplifier j.  @var{f_hz} in Hz (non-negative).
%
% Computed in C from the poles and residues of the coupled state matrix, diagonalised
% once: O(modes x shakers^2) per frequency.  When that matrix is nearly defective it
% falls back to a dense solve per frequency.
% @seealso{gfst_sscs, gfst_inverse_frf, gfst_sscs_ss}
% @end deftypefn

function G = gfst_force_frf (sys, f_hz, varargin)
  fn = 'gfst_force_frf';
  if nargin ~= 2
    gfst_usage ('gfst_force_frf');
  end
  sys = gfst_validate_sys (fn, 'sys', sys);
  f_hz = gfst_check (fn, 'f_hz', f_hz, 'real', 'finite', 'vector', 'nonnegative');
  gfst_warn_units (fn, 'hz', 'f_hz', f_hz);
  gfst_mem_check (fn, sprintf ('G (%d x %d x %d frequencies)', sys.n, sys.n, numel (f_hz)), ...
                  32 * sys.n^2 * numel (f_hz));
  G = gfst_sscs_mex ('frf', sys, f_hz(:));
  gfst_finite_out (fn, 'G', G);
end

%!shared sys
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sys = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7], [3 5], 'fa', [0 2]), [3 1]);

%!test
%! % Eq. 19 written out in Octave
%! f = [0 0.5 1.7 3.2 10];
%! G = gfst_force_frf (sys, f);
%! for j = 1:numel (f)
%!   s = 2i*pi*f(j);
%!   Zc = diag (sys.m * s^2 + sys.c * s + sys.k);
%!   a = sys.gain .* [1, s / (s + 2*pi*2)];
%!   Gr = (eye (2) - Zc * sys.Phi_e * ((sys.Mc*s^2 + sys.Cc*s + sys.Kc) \ sys.Phi_e')) * diag (a);
%!   assert (G(:,:,j), Gr, 1e-12 * max (abs (Gr(:))));
%! end

%!test
%! % an amplifier corner changes only the low frequencies
%! sys0 = sys; sys0.fa = [0 0];
%! f = [0.5 50 200];
%! G = gfst_force_frf (sys, f); G0 = gfst_force_frf (sys0, f);
%! assert (G(:,1,:), G0(:,1,:), 1e-12);
%! assert (abs (G(1,2,1) / G0(1,2,1)), 0.5 / sqrt (0.5^2 + 2^2), 1e-12);
%! assert (abs (G(:,2,3) ./ G0(:,2,3)), [1; 1], 1e-4);

%!error <f_hz must not be negative> gfst_force_frf (sys, -1)
%!error <f_hz must be finite> gfst_force_frf (sys, [1 NaN])
%!error <sys must be the struct> gfst_force_frf ([], 1)
