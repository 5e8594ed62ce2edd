% -*- texinfo -*-
% @deftypefn  {} {@var{E} =} gfst_ctrl_effect (@var{sys}, @var{ctrl}, @var{f})
% @deftypefnx {} {[@var{E}, @var{m}] =} gfst_ctrl_effect (@var{sys}, @var{ctrl}, @var{f}, @var{band})
% Control effect of a force controller on the shaker-structure system: the forces on
% the structure per wanted force, f_er / f_e (the paper's Figure 18).
%
% @example
% E(:,:,k) = G_u(s) C(s),   s = 2 pi i f(k)
% @end example
% with G_u the force FRF u_c -> f_er of the model @var{sys} (@code{gfst_force_frf},
% Eq. 19) and C(s) the controller @var{ctrl} (any struct with @code{A}, @code{B},
% @code{C}, @code{D} from f_e to u_c: @code{gfst_ctrl_decoupling},
% @code{gfst_ctrl_inverse_fit}, @code{gfst_ctrl_model_inverse}, or a control-package
% @code{ss} / @code{tf} object).  @code{E(i,j,k)} is
% f_er_i / f_e_j; an ideal controller gives the identity.  @var{E} is n x n x nf.
%
% @var{m} measures it over the samples of @var{f} inside @var{band} = [fmin fmax] Hz
% (default: all of @var{f}):
% @table @code
% @item mag_err
% max over the band and channels of @code{| |E_ii| - 1 |}
% @item phase_err_deg
% max of @code{|arg E_ii|} in degrees
% @item offdiag
% max of @code{|E_ij|}, i ~= j
% @item mag_err_ch, phase_err_deg_ch, offdiag_ch
% the same per channel i (n x 1; offdiag over row i: f_er_i from the other f_e_j)
% @item band, nf
% the band and the number of samples in it
% @end table
% @seealso{gfst_ctrl_decoupling, gfst_ctrl_model_inverse, gfst_force_frf}
% @end deftypefn

function [E, m] = gfst_ctrl_effect (sys, ctrl, f, band)
  fn = 'gfst_ctrl_effect';
  if nargin < 3 || nargin > 4
    gfst_usage (fn);
  end
  gfst_sscs_arg (fn, sys);
  ctrl = gfst_validate_ctrl (fn, 'ctrl', ctrl);
  n = numel (sys.m);
  if size (ctrl.D, 1) ~= n
    error ('gfst:badSize', '%s: ctrl has %d channels but sys has %d shakers', fn, size (ctrl.D, 1), n);
  end
  gfst_check (fn, 'f', f, 'real', 'finite', 'vector', 'nonempty', 'nonnegative');
  f = double (f(:));
  if nargin < 4 || isempty (band)
    band = [min(f) max(f)];
  end
  gfst_check (fn, 'band', band, 'real', 'finite', 'numel', 2, 'nonnegative');
  if band(2) < band(1)
    error ('gfst:badValue', '%s: band must be [fmin fmax] with fmin <= fmax', fn);
  end
  G = gfst_force_frf (sys, f);
  Cf = gfst_ctrl_mex ('freqresp', fn, ctrl.A, ctrl.B, ctrl.C, ctrl.D, 2i*pi*f);
  nf = numel (f);
  E = zeros (n, n, nf);
  for k = 1:nf
    E(:, :, k) = G(:, :, k) * Cf(:, :, k);
  end
  if nargout < 2
    return;
  end
  sel = f >= band(1) & f <= band(2);
  if ~any (sel)
    error ('gfst:badValue', '%s: band [%g %g] Hz holds no frequency of f', fn, band(1), band(2));
  end
  Eb = E(:, :, sel);
  d = reshape (Eb(repmat (logical (eye (n)), [1 1 nnz(sel)])), n, []);
  o = abs (Eb);
  o(repmat (logical (eye (n)), [1 1 nnz(sel)])) = 0;
  m.mag_err_ch = max (abs (abs (d) - 1), [], 2);
  m.phase_err_deg_ch = max (abs (angle (d)), [], 2) * 180 / pi;
  m.offdiag_ch = max (max (o, [], 3), [], 2);
  m.mag_err = max (m.mag_err_ch);
  m.phase_err_deg = max (m.phase_err_deg_ch);
  m.offdiag = max (m.offdiag_ch);
  m.band = band(:)';
  m.nf = nnz (sel);
end

%!shared sys
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sys = gfst_sscs (mdl, gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7], [3 5], 'fa', [0.5 0.5]), [3 1]);

%!test
%! % the model-based inverse: E = s / (s + 2 pi fc) I, so the measures are analytic
%! ctrl = gfst_ctrl_model_inverse (sys, 'corner', 0.05);
%! f = linspace (1, 20, 50);
%! [E, m] = gfst_ctrl_effect (sys, ctrl, f, [2 10]);
%! s = 2i*pi*f;
%! hp = s ./ (s + 2*pi*0.05);
%! assert (squeeze (E(1, 1, :)), hp(:), 1e-9);
%! assert (squeeze (E(2, 1, :)), zeros (50, 1), 1e-9);
%! in = f >= 2 & f <= 10;
%! assert (m.mag_err, max (abs (abs (hp(in)) - 1)), 1e-9);
%! assert (m.phase_err_deg, max (angle (hp(in))) * 180 / pi, 1e-7);
%! assert (m.offdiag < 1e-9);
%! assert (m.nf, nnz (in));
%! assert (size (m.mag_err_ch), [2 1]);

%!test
%! % no controller (D = I): E = G_u, per channel maxima from the plant itself
%! ctrl = struct ('A', zeros (0), 'B', zeros (0, 2), 'C', zeros (2, 0), 'D', eye (2));
%! f = [3 4 5];
%! [E, m] = gfst_ctrl_effect (sys, ctrl, f);
%! G = gfst_force_frf (sys, f);
%! assert (E, G, 1e-12);
%! assert (m.offdiag_ch(1), max (abs (G(1, 2, :))), 1e-12);
%! assert (m.mag_err_ch(2), max (abs (abs (G(2, 2, :)) - 1)), 1e-12);

%!error <ctrl has 1 channels but sys has 2> gfst_ctrl_effect (sys, struct ('A', -1, 'B', 1, 'C', 1, 'D', 1), 1)
%!error <ctrl has no field 'D'> gfst_ctrl_effect (sys, struct ('A', -1, 'B', 1, 'C', 1), 1)
%!error <ctrl.B must be 1 x 2> gfst_ctrl_effect (sys, struct ('A', -1, 'B', 1, 'C', [1; 1], 'D', eye (2)), 1)
%!error <band \[30 40\] Hz holds no frequency> [E, m] = gfst_ctrl_effect (sys, struct ('A', [], 'B', [], 'C', [], 'D', eye (2)), 1:10, [30 40])
%!error <f must be finite> gfst_ctrl_effect (sys, struct ('A', [], 'B', [], 'C', [], 'D', eye (2)), [1 NaN])
%!error <sys must be the struct> gfst_ctrl_effect (1, 2, 3)
