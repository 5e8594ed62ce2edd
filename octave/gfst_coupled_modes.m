% -*- texinfo -*-
% @deftypefn {} {[@var{f_hz}, @var{zeta}, @var{Phi_c}] =} gfst_coupled_modes (@var{sys})
% Modes of the shaker-structure coupling system, lowest first.
%
% @var{f_hz} are the undamped natural frequencies of @code{Kc Phi_g = w^2 Mc Phi_g}
% (paper Eq. 12); @var{zeta} the damping ratios @code{-real(lambda)/abs(lambda)} of the
% damped eigenvalues of the coupled state matrix (Eq. 16), matched to the modes in
% order of @code{abs(lambda)}; @var{Phi_c} = @code{sys.Phi * Phi_g} (Eq. 13), the
% coupled mode shapes at every DOF of the model, normalised to the coupled modal mass.
% @seealso{gfst_sscs, gfst_force_frf}
% @end deftypefn

function [f_hz, zeta, Phi_c] = gfst_coupled_modes (sys, varargin)
  if nargin ~= 1
    gfst_usage ('gfst_coupled_modes');
  end
  sys = gfst_validate_sys ('gfst_coupled_modes', 'sys', sys);
  [f_hz, zeta, Phi_g] = gfst_sscs_mex ('modes', sys);
  if nargout > 2
    Phi_c = sys.Phi * Phi_g;
  end
  gfst_finite_out ('gfst_coupled_modes', 'f_hz', f_hz);
  gfst_finite_out ('gfst_coupled_modes', 'zeta', zeta);
  gfst_finite_out ('gfst_coupled_modes', 'Phi_g', Phi_g);
end

%!test
%! % single mode + one shaker: closed form
%! mdl = gfst_modal_from_modes (10, 0.01, 1);
%! sh = gfst_shaker (0.2, 300, 0.4);
%! sys = gfst_sscs (mdl, sh, 1);
%! [f, z] = gfst_coupled_modes (sys);
%! w0 = 2*pi*10;
%! m = 1.2; k = w0^2 + 300; c = 2*0.01*w0 + 0.4;
%! assert (f, sqrt (k/m) / (2*pi), 1e-12);
%! assert (z, c / (2*sqrt (k*m)), 1e-12);

%!test
%! % Eq. 12 against eig on the coupled matrices; Phi_c is Mc-orthonormal in modal space
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sys = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7]), [3 1]);
%! [f, z, Pc] = gfst_coupled_modes (sys);
%! assert (f, sqrt (sort (eig (sys.Kc, sys.Mc))) / (2*pi), 1e-10);
%! Pg = mdl.Phi \ Pc;
%! assert (Pg' * sys.Mc * Pg, eye (3), 1e-10);
%! assert (all (z > 0 & z < 0.2));

%!error <sys must be the struct returned by gfst_sscs> gfst_coupled_modes (1)
%!error <sys has no field> gfst_coupled_modes (struct ('Mq', 1))
