% -*- texinfo -*-
% @deftypefn {} {[@var{Gz}, @var{Gx}] =} gfst_spline_beam (@var{xy_struct}, @var{xy_aero})
% Beam spline from collinear structural points to aerodynamic points.
%
% For beam-like structures whose measured points lie on one line (an elastic axis).
% Along the line coordinate s the displacement is the free-free beam spline
% w(s) = a0 + a1 s + sum_i F_i |s - s_i|^3 with sum F = sum s F = 0 (a natural cubic
% spline); an aero point takes the value at its projection on the line, so chordwise
% rotation is not represented.  @var{Gz} (na x ns) interpolates displacements, @var{Gx}
% (na x ns) the streamwise slope dw/dx (dw/ds times the x-component of the line direction:
% zero for a line along y).  Rigid motions along the line (w = a + b s) are exact.
% At least 2 distinct points, all on one line, are needed; otherwise use
% @code{gfst_spline_ips}.
%
% Example:
% @example
% Gz = gfst_spline_beam ([0 0; 0 0.2; 0 0.4], [0.1 0.3; 0.3 0.1]);
% @end example
% @seealso{gfst_spline_ips}
% @end deftypefn

function [Gz, Gx] = gfst_spline_beam (xy_struct, xy_aero, varargin)
  fn = 'gfst_spline_beam';
  if nargin ~= 2
    gfst_usage ('gfst_spline_beam');
  end
  gfst_check (fn, 'xy_struct', xy_struct, 'real', 'finite', 'nonsparse');
  gfst_check (fn, 'xy_aero', xy_aero, 'real', 'finite', 'nonsparse');
  if ndims (xy_struct) > 2 || ndims (xy_aero) > 2
    error ('gfst:badSize', '%s: xy_struct and xy_aero must be n x 2 matrices of points (x, y), not 3-D arrays', fn);
  end
  if size (xy_struct, 2) < 2 || size (xy_aero, 2) < 2
    error ('gfst:badSize', '%s: xy_struct and xy_aero must have at least 2 columns (x, y)', fn);
  end
  [Gz, Gx] = gfst_spline_mex (1, full (double (xy_struct(:, 1:2))), full (double (xy_aero(:, 1:2))));
  gfst_finite_out (fn, 'Gz', Gz);
  gfst_finite_out (fn, 'Gx', Gx);
end

%!test
%! % points along y: linear motion exact, slope zero, natural cubic spline interpolation
%! ys = [0; 0.1; 0.25; 0.4; 0.55];
%! xs = [0.2 * ones(5,1) ys];
%! xa = [0 0.05; 0.5 0.3; 1 0.5];
%! [Gz, Gx] = gfst_spline_beam (xs, xa);
%! assert (Gz * (1 + 2 * ys), 1 + 2 * xa(:,2), 1e-12);
%! assert (Gx, zeros (3, 5), 1e-14);
%! % independent solve of the free-free cubic spline system
%! w = ys.^2; n = 5;
%! K = abs (ys - ys').^3; P = [ones(n,1) ys];
%! c = [zeros(2) P'; P K] \ [0; 0; w];
%! s = xa(:,2);
%! assert (Gz * w, [ones(3,1) s] * c(1:2) + abs (s - ys').^3 * c(3:end), 1e-10);
%! % a natural spline: zero curvature beyond the end points (linear extrapolation)
%! G2 = gfst_spline_beam (xs, [0 0.7; 0 0.8; 0 0.9]);
%! assert (diff (G2 * w, 2), 0, 1e-12);

%!test
%! % an inclined line: slope = dw/ds * cos(angle)
%! t = [0; 1; 2; 3]; xs = [t * cos(0.5), t * sin(0.5)];
%! [~, Gx] = gfst_spline_beam (xs, [1 1]);
%! assert (Gx * (2 * t), 2 * cos (0.5), 1e-12);

%!error <not collinear> gfst_spline_beam ([0 0; 1 0; 0 1], [0 0])
%!error <coincide> gfst_spline_beam ([0 0; 0 0], [0 0])
%!error <at least 2> gfst_spline_beam ([0 0], [0 0])
%!error <must be n x 2 matrices> gfst_spline_beam ([0 0; 0 1], ones (2, 3, 2))

