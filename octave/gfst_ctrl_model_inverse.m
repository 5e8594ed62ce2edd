% -*- texinfo -*-
% @deftypefn  {} {@var{ctrl} =} gfst_ctrl_model_inverse (@var{sys})
% @deftypefnx {} {@var{ctrl} =} gfst_ctrl_model_inverse (@var{sys}, 'corner', @var{fc})
% Model-based inverse force controller of the paper's Eq. 25 from the SSCS model
% @var{sys} (@code{gfst_sscs}), as a state space u_c = Gi(s) f_e.
%
% @example
% Gi(s) = diag(gain .* a(s))^-1 [Z_c(s) Phi_e H_q(s) Phi_e' + I],
% H_q(s) = (Mq s^2 + Cq s + Kq)^-1,   Z_c(s) = diag(m s^2 + c s + k)
% @end example
% (the state-space form of @code{gfst_inverse_frf}, built in C from the SSCS code).
% Its states are the structure's modal coordinates and rates, so its poles are the
% structure's own (without the shakers), stable for a damped structure; by the
% Woodbury identity @code{G_u Gi = I} for the same model (section 2.3).
%
% The amplifier corner: with @code{a(s) = s / (s + 2 pi fa)} the exact inverse
% contains @code{(s + 2 pi fa) / s}, a pole at s = 0 (an integrator of the wanted
% force: a DC force would need an unbounded voltage).  The controller is therefore
% the exact inverse times a first-order high-pass @code{s / (s + 2 pi fc)}, the same
% in every channel, so that the control effect is exactly
% @example
% G_u(s) Gi(s) = s / (s + 2 pi fc) I      ((s + 2 pi fa) / s  ->  (s + 2 pi fa) / (s + 2 pi fc))
% @end example
% The corner @var{fc} (Hz, a scalar, @code{0 <= fc < min(fa)}) defaults to
% @code{min(fa(fa > 0)) / 10} (0 when no amplifier has a corner): the control effect
% is then 1 to within 0.01 % in magnitude and 0.6 degrees in phase above
% @code{10 min(fa)}, e.g. above 5 Hz for TIRA amplifiers (@code{fa} about 0.5 Hz).
% @code{'corner', 0} gives the exact inverse with its pole at s = 0 (not stable:
% @code{ctrl.stable} is false).  Each channel with @code{fa > 0} or @code{fc > 0}
% has one extra state.
%
% @var{ctrl} has @code{A}, @code{B}, @code{C}, @code{D} (input f_e, output u_c: a
% @code{state_space} block of @code{gfst_block}; states [q; qdot; x_h]),
% @code{poles}, @code{stable}, @code{type} = 'model_inverse', @code{inputs}/@code{outputs}
% (signal names f_e1.., u_c1..) and @code{corner} (fc, Hz).
% @seealso{gfst_inverse_frf, gfst_ctrl_effect, gfst_ctrl_decoupling, gfst_sscs}
% @end deftypefn

function ctrl = gfst_ctrl_model_inverse (sys, varargin)
  fn = 'gfst_ctrl_model_inverse';
  if nargin < 1 || mod (numel (varargin), 2) ~= 0
    gfst_usage (fn, varargin);
  end
  sys = gfst_validate_sys (fn, 'sys', sys);
  o = gfst_opts (fn, struct ('corner', []), varargin);
  fa = sys.fa(:)';
  if isempty (o.corner)
    fc = min ([fa(fa > 0), Inf]) / 10;
    if isinf (fc)
      fc = 0;
    end
  else
    gfst_check (fn, 'corner', o.corner, 'real', 'finite', 'scalar', 'nonnegative');
    fc = double (o.corner);
    bad = find (fa > 0 & fc >= fa, 1);
    if ~isempty (bad)
      error ('gfst:outOfRange', '%s: corner = %g Hz must lie below every amplifier corner (fa(%d) = %g Hz)', ...
             fn, fc, bad, fa(bad));
    end
  end
  [ctrl.A, ctrl.B, ctrl.C, ctrl.D] = gfst_sscs_mex ('inverse_ss', sys, fc);
  for f = {'A', 'B', 'C', 'D'}
    gfst_finite_out (fn, ['ctrl.' f{1}], ctrl.(f{1}));
  end
  ctrl = gfst_ctrl_finish (ctrl, 'model_inverse');
  ctrl.corner = fc;
end

%!shared sys
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sys = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7], [3 5]), [3 1]);

%!test
%! % no corner: G_u Gi = I at every frequency, and the poles are the structure's
%! ctrl = gfst_ctrl_model_inverse (sys);
%! assert (ctrl.type, 'model_inverse');
%! f = [0 0.3 1.1 2.5 3.4 10 100];
%! G = gfst_force_frf (sys, f);
%! Gi = gfst_inverse_frf (sys, f);
%! for k = 1:numel (f)
%!   s = 2i*pi*f(k);
%!   Ck = ctrl.C * ((s * eye (6) - ctrl.A) \ ctrl.B) + ctrl.D;
%!   assert (G(:, :, k) * Ck, eye (2), 1e-9);
%!   assert (Ck, Gi(:, :, k), 1e-10 * norm (Gi(:, :, k)));
%! end
%! lam = eig ([zeros(3), eye(3); -sys.Mq \ sys.Kq, -sys.Mq \ sys.Cq]);
%! assert (sortrows ([real(ctrl.poles) imag(ctrl.poles)]), sortrows ([real(lam) imag(lam)]), 1e-10);
%! assert (ctrl.stable);

%!test
%! % amplifier corners: E = s / (s + 2 pi fc) I, default fc = min (fa) / 10
%! s2 = sys; s2.fa = [0.5 0];
%! ctrl = gfst_ctrl_model_inverse (s2);
%! assert (ctrl.corner, 0.05);
%! assert (size (ctrl.A), [8 8]);
%! f = [0.01 0.05 0.4 3 30];
%! G = gfst_force_frf (s2, f);
%! for k = 1:numel (f)
%!   s = 2i*pi*f(k);
%!   Ck = ctrl.C * ((s * eye (8) - ctrl.A) \ ctrl.B) + ctrl.D;
%!   assert (G(:, :, k) * Ck, s / (s + 2*pi*0.05) * eye (2), 1e-9);
%! end
%! assert (ctrl.stable);
%! % corner 0: the exact inverse, with its pole at s = 0
%! c0 = gfst_ctrl_model_inverse (s2, 'corner', 0);
%! assert (size (c0.A), [7 7]);
%! assert (min (abs (c0.poles)) < 1e-12);
%! assert (~c0.stable);
%! Gi = gfst_inverse_frf (s2, 3);
%! C3 = c0.C * ((6i*pi * eye (7) - c0.A) \ c0.B) + c0.D;
%! assert (C3, Gi, 1e-10 * norm (Gi));

%!error <corner = 0.6 Hz must lie below> gfst_ctrl_model_inverse (setfield (sys, 'fa', [0.5 0]), 'corner', 0.6)
%!error <corner must be a scalar> gfst_ctrl_model_inverse (sys, 'corner', [1 2])
%!error <corner must not be negative> gfst_ctrl_model_inverse (sys, 'corner', -1)
%!error <sys has no field 'Mq'> gfst_ctrl_model_inverse (struct ('A', 1))
%!error <sys must be the struct> gfst_ctrl_model_inverse (3)
%!error <unknown option 'form'> gfst_ctrl_model_inverse (sys, 'form', 'loop')
