% -*- texinfo -*-
% @deftypefn  {} {@var{mdl} =} gfst_modal_from_modes (@var{freq_hz}, @var{zeta}, @var{Phi})
% @deftypefnx {} {@var{mdl} =} gfst_modal_from_modes (@var{freq_hz}, @var{zeta}, @var{Phi}, @var{mq})
% Modal model from identified (test) modes.
%
% @var{freq_hz} natural frequencies in Hz (one per mode; 2 pi times round values
% give a @code{gfst:radPerSecond} warning), @var{zeta} damping ratios as fractions of
% critical (0.01 = 1 %; scalar or one per mode; >= 0.5 warns @code{gfst:zetaPercent}), @var{Phi} the mode shapes at the measured DOFs (one row per DOF, one
% column per mode) and @var{mq} the generalised masses (default 1: Phi mass-normalised).
% Returns the same struct as @code{gfst_modal}: @code{freq_hz}, @code{omega}, @code{zeta},
% @code{Phi}, and @code{Mq = diag(mq)}, @code{Cq = diag(2 zeta omega mq)},
% @code{Kq = diag(omega^2 mq)} (paper Eq. 6).
% @seealso{gfst_modal, gfst_sscs}
% @end deftypefn

function mdl = gfst_modal_from_modes (freq_hz, zeta, Phi, mq, varargin)
  fn = 'gfst_modal_from_modes';
  if nargin < 3 || nargin > 4
    gfst_usage ('gfst_modal_from_modes');
  end
  gfst_check (fn, 'freq_hz', freq_hz, 'real', 'finite', 'nonempty', 'vector', 'nonnegative');
  nm = numel (freq_hz);
  if nargin < 4
    mq = ones (nm, 1);
  end
  gfst_check (fn, 'zeta', zeta, 'real', 'finite', 'vector', 'nonnegative');
  if ~(isscalar (zeta) || numel (zeta) == nm)
    error ('gfst:badSize', '%s: zeta must be a scalar or have one entry per mode (%d)', fn, nm);
  end
  gfst_warn_units (fn, 'hz', 'freq_hz', freq_hz);
  gfst_warn_units (fn, 'zeta', 'zeta', zeta);
  gfst_check (fn, 'Phi', Phi, 'real', 'finite', 'size', [NaN nm]);
  gfst_check (fn, 'mq', mq, 'real', 'finite', 'vector', 'positive', 'numel', nm);
  mdl = gfst_modal_struct (freq_hz, 2*pi * freq_hz(:), zeta, Phi, mq);
  gfst_finite_out (fn, 'mdl.Kq', mdl.Kq);
  gfst_finite_out (fn, 'mdl.Cq', mdl.Cq);
end

%!test
%! mdl = gfst_modal_from_modes ([10 25], 0.02, [1 0.5; 0.3 -1; 0.1 0.2], [2 3]);
%! assert (mdl.omega, 2*pi*[10; 25], 1e-12);
%! assert (diag (mdl.Kq), [2; 3] .* (2*pi*[10; 25]).^2, 1e-8);
%! assert (diag (mdl.Cq), 2 * 0.02 * [2; 3] .* 2*pi .* [10; 25], 1e-12);
%! assert (mdl.zeta, [0.02; 0.02]);

%!test
%! % the same as gfst_modal for mass-normalised FE modes
%! M = diag ([2 1]); K = [3 -1; -1 1] * 50;
%! a = gfst_modal (M, K, 2, [0.01 0.02]);
%! b = gfst_modal_from_modes (a.freq_hz, [0.01 0.02], a.Phi);
%! assert (b.Kq, a.Kq, 1e-10);
%! assert (b.Cq, a.Cq, 1e-12);

%!error <Phi must be n x 2 \(2 columns> gfst_modal_from_modes ([1 2], 0, ones (3, 3))
%!error <mq must be positive> gfst_modal_from_modes ([1 2], 0, ones (3, 2), [1 0])
%!error <zeta must be a scalar or have one entry per mode> gfst_modal_from_modes ([1 2], [0 0 0], ones (3, 2))
%!error <freq_hz must not be negative> gfst_modal_from_modes (-1, 0, 1)
%!warning <freq_hz looks like rad/s> gfst_modal_from_modes (2*pi*[12 30], 0.01, eye (2))
%!warning <zeta = 2 is a fraction> gfst_modal_from_modes ([12 30], [0.01 2], eye (2))
