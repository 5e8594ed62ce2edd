% -*- texinfo -*-
% @deftypefn {} {@var{g} =} gfst_db2gain (@var{dB})
% Convert an amplifier gain in decibels to a linear factor: @code{g = 10^(dB/20)}.
%
% The paper quotes the power amplifiers' gains K_alpha K_beta in dB (e.g. 28.4 dB and
% 26.7 dB for the beam's two shakers); @code{gfst_shaker} wants the factor in N/V.
% @seealso{gfst_shaker}
% @end deftypefn

function g = gfst_db2gain (dB, varargin)
  if nargin ~= 1
    gfst_usage ('gfst_db2gain');
  end
  gfst_check ('gfst_db2gain', 'dB', dB, 'real', 'finite');
  g = 10 .^ (dB / 20);
  gfst_finite_out ('gfst_db2gain', 'g', g);
end

%!assert (gfst_db2gain (20), 10, 1e-14)
%!assert (gfst_db2gain ([0 6.0206]), [1 2], 1e-4)
%!assert (20 * log10 (gfst_db2gain (28.4)), 28.4, 1e-12)
%!error <dB must be finite> gfst_db2gain (NaN)
%!error <dB must be real> gfst_db2gain ('x')
