% -*- texinfo -*-
% @deftypefn {} {@var{H} =} gfst_tf_eval (@var{fit}, @var{f})
% Frequency response of a transfer-function fit of @code{gfst_tf_fit}.
%
% @example
% H(:,:,k) = fit.D + sum_j fit.residues(:,:,j) / (2 pi i f(k) - fit.poles(j))
% @end example
% @var{f} in Hz (any real values); @var{H} is no x ni x numel(@var{f}), the layout of
% @code{gfst_force_frf}.  Computed in C from the poles and residues (the state space
% @code{fit.A}, @code{fit.B}, @code{fit.C}, @code{fit.D} gives the same response).
% @seealso{gfst_tf_fit}
% @end deftypefn

function H = gfst_tf_eval (fit, f, varargin)
  fn = 'gfst_tf_eval';
  if nargin ~= 2
    gfst_usage (fn);
  end
  fit = gfst_validate_fit (fn, 'fit', fit);
  gfst_check (fn, 'f', f, 'real', 'finite', 'vector');
  % H (complex), the complex copy inside the gateway and f's copy, before any work
  gfst_mem_check (fn, sprintf ('H (%d x %d x %d)', size (fit.D, 1), size (fit.D, 2), numel (f)), ...
                  32 * numel (fit.D) * numel (f) + 8 * numel (f));
  H = gfst_ctrl_mex ('eval', fn, fit.poles(:), fit.residues, fit.D, double (f(:)));
  H = reshape (H, size (fit.D, 1), size (fit.D, 2), numel (f));
end

%!test
%! % a hand-made fit: one real pole and one pair, 2 x 1
%! fit.poles = [-3; -1 + 20i; -1 - 20i];
%! r = [2 + 1i; -1 + 0.5i];
%! fit.residues = cat (3, [4; -1], r, conj (r));
%! fit.D = [0.5; 0];
%! f = [0 1.5 3.2 10];
%! H = gfst_tf_eval (fit, f);
%! for k = 1:4
%!   s = 2i*pi*f(k);
%!   Hr = fit.D + [4; -1] / (s + 3) + r / (s - fit.poles(2)) + conj (r) / (s - fit.poles(3));
%!   assert (H(:, :, k), Hr, 1e-14);
%! end
%! % a real system: H(-f) = conj (H(f))
%! assert (gfst_tf_eval (fit, -2.5), conj (gfst_tf_eval (fit, 2.5)), 1e-14);

%!error <fit must be a fit struct> gfst_tf_eval (1, 2)
%!error <fit has no field 'residues'> gfst_tf_eval (struct ('poles', -1, 'D', 0), 2)
%!error <fit.residues must be 1 x 1 x 2> gfst_tf_eval (struct ('poles', [-1; -2], 'residues', 1, 'D', 0), 2)
%!error <f must be finite> gfst_tf_eval (struct ('poles', -1, 'residues', 1, 'D', 0), NaN)
