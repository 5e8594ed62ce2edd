% -*- texinfo -*-
% @deftypefn  {} {@var{ctrl} =} gfst_ctrl_inverse_fit (@var{f}, @var{Gi}, @var{band}, @var{order})
% @deftypefnx {} {@var{ctrl} =} gfst_ctrl_inverse_fit (@dots{}, @var{name}, @var{value}, @dots{})
% Force controller fitted directly to the inverse FRF u_c / f_e (the paper's
% "inverse transfer function"), stable by construction.
%
% @var{Gi} (n x n x nf) is the inverse of the measured force FRF at each frequency
% @var{f} (Hz), e.g. @code{Gi(:,:,k) = inv (H(:,:,k))} of a stepped-sine or H1
% estimate, or @code{gfst_inverse_frf} of a model.  It is fitted over @var{band} with
% @var{order} common poles by @code{gfst_tf_fit} (same options: @code{'proper'},
% @code{'maxiter'}, @code{'tol'}, @code{'weights'}, @code{'poles'},
% @code{'threads'}, @code{'sigma'}, @code{'progress'}), unstable poles reflected every iteration; @code{'stable', false}
% is refused.  Unlike
% @code{gfst_ctrl_decoupling}, whose poles are the fit's zeros, the controller's poles
% are the fitted ones, so it is stable whatever the band; its error is in the
% control effect instead (@code{gfst_ctrl_effect}).
%
% @var{ctrl} has @code{A}, @code{B}, @code{C}, @code{D} (input f_e, output u_c: a
% @code{state_space} block of @code{gfst_block}), @code{poles}, @code{stable},
% @code{type} = 'inverse_fit', @code{inputs}/@code{outputs} (f_e1.., u_c1..),
% @code{band} and @code{fit} (the @code{gfst_tf_fit} result, with its @code{rms}).
% Indices as in @code{gfst_tf_fit}: @code{Gi(i,j)} is u_c_i / f_e_j.
% @seealso{gfst_tf_fit, gfst_ctrl_decoupling, gfst_ctrl_effect, gfst_inverse_frf}
% @end deftypefn

function ctrl = gfst_ctrl_inverse_fit (f, Gi, band, order, varargin)
  fn = 'gfst_ctrl_inverse_fit';
  if nargin < 4 || mod (numel (varargin), 2) ~= 0
    gfst_usage (fn, varargin);
  end
  for i = 1:2:numel (varargin)
    if ischar (varargin{i}) && strcmpi (varargin{i}, 'stable') && ~isequal (logical (varargin{i+1}), true)
      error ('gfst:badValue', '%s: stable must be true (an inverse-fit controller is stable by construction)', fn);
    end
  end
  if isnumeric (Gi) && (size (Gi, 1) ~= size (Gi, 2))
    error ('gfst:badSize', '%s: Gi must be n x n x nf (square: u_c per f_e)', fn);
  end
  fit = gfst_tf_fit_impl (fn, 'Gi', f, Gi, band, order, varargin);
  ctrl.A = fit.A;
  ctrl.B = fit.B;
  ctrl.C = fit.C;
  ctrl.D = fit.D;
  ctrl = gfst_ctrl_finish (ctrl, 'inverse_fit');
  ctrl.band = fit.band;
  ctrl.fit = fit;
end

%!shared sys, f
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sys = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7], [3 5]), [3 1]);
%! f = linspace (0.5, 10, 300);

%!test
%! % the model's inverse is rational with the structure's 6 poles: an exact fit, E = I
%! ctrl = gfst_ctrl_inverse_fit (f, gfst_inverse_frf (sys, f), [0.5 10], 6);
%! assert (ctrl.type, 'inverse_fit');
%! assert (ctrl.stable && ctrl.fit.rms < 1e-9);
%! lam = eig ([zeros(3), eye(3); -sys.Mq \ sys.Kq, -sys.Mq \ sys.Cq]);
%! p = sortrows ([real(ctrl.fit.poles) imag(ctrl.fit.poles)]);
%! assert (p, sortrows ([real(lam) imag(lam)]), 1e-7 * max (abs (lam)));
%! [~, m] = gfst_ctrl_effect (sys, ctrl, linspace (0.1, 30, 200));
%! assert (m.mag_err < 1e-7 && m.offdiag < 1e-7);

%!test
%! % too few poles: still stable, the error shows in the control effect
%! ctrl = gfst_ctrl_inverse_fit (f, gfst_inverse_frf (sys, f), [2 6], 2);
%! assert (ctrl.stable);
%! [~, m] = gfst_ctrl_effect (sys, ctrl, linspace (2, 6, 50), [2 6]);
%! assert (m.mag_err > 1e-3);
%! assert (size (ctrl.A), [4 4]);

%!error <stable must be true> gfst_ctrl_inverse_fit (f, gfst_inverse_frf (sys, f), [1 9], 4, 'stable', false)
%!error <Gi must be n x n x nf> gfst_ctrl_inverse_fit (f, ones (2, 3, 300), [1 9], 4)
%!error <band \[0.1 9\] Hz must lie within the data> gfst_ctrl_inverse_fit (f, gfst_inverse_frf (sys, f), [0.1 9], 4)
%!error <Gi must be finite> gfst_ctrl_inverse_fit (f, NaN (2, 2, 300), [1 9], 4)
