% -*- texinfo -*-
% @deftypefn {} {@var{Gi} =} gfst_inverse_frf (@var{sys}, @var{f_hz})
% Inverse force FRF of the coupling system: u_c / f_e (paper Eq. 23-25).
%
% @example
% Gi(s) = diag(gain .* a(s))^-1 [Z_c(s) Phi_e H_q(s) Phi_e' + I],
% H_q(s) = (Mq s^2 + Cq s + Kq)^-1   (the structure alone)
% @end example
% The voltages that make the shakers apply the wanted forces f_e.  Its poles are the
% structure's own, so the model-based inverse is stable; @code{G(:,:,j) * Gi(:,:,j)}
% is the identity (Woodbury).  Infinite at 0 Hz when an amplifier corner @code{fa > 0}
% blocks DC: such a frequency is an error.
% @seealso{gfst_force_frf, gfst_sscs}
% @end deftypefn

function Gi = gfst_inverse_frf (sys, f_hz, varargin)
  fn = 'gfst_inverse_frf';
  if nargin ~= 2
    gfst_usage ('gfst_inverse_frf');
  end
  sys = gfst_validate_sys (fn, 'sys', sys);
  f_hz = gfst_check (fn, 'f_hz', f_hz, 'real', 'finite', 'vector', 'nonnegative');
  gfst_warn_units (fn, 'hz', 'f_hz', f_hz);
  gfst_mem_check (fn, sprintf ('Gi (%d x %d x %d frequencies)', sys.n, sys.n, numel (f_hz)), ...
                  32 * sys.n^2 * numel (f_hz));
  Gi = gfst_sscs_mex ('inverse', sys, f_hz(:));
  gfst_finite_out (fn, 'Gi', Gi);
end

%!shared sys
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sys = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7], [3 5], 'fa', [1 0]), [3 1]);

%!test
%! f = linspace (0.1, 20, 200);
%! G = gfst_force_frf (sys, f);
%! Gi = gfst_inverse_frf (sys, f);
%! for j = 1:numel (f)
%!   assert (G(:,:,j) * Gi(:,:,j), eye (2), 1e-10);
%! end

%!test
%! % Eq. 23-24 written out in Octave
%! s = 2i*pi*3.3;
%! Gi = gfst_inverse_frf (sys, 3.3);
%! Hq = inv (sys.Mq*s^2 + sys.Cq*s + sys.Kq);
%! Zc = diag (sys.m*s^2 + sys.c*s + sys.k);
%! a = sys.gain .* [s/(s + 2*pi), 1];
%! Gr = diag (1 ./ a) * (Zc * sys.Phi_e * Hq * sys.Phi_e' + eye (2));
%! assert (Gi, Gr, 1e-12 * max (abs (Gr(:))));

%!error <inverse is infinite at 0 Hz> gfst_inverse_frf (sys, [0 1])
%!error <f_hz must be real> gfst_inverse_frf (sys, 1i)
