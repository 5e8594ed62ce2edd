% -*- texinfo -*-
% @deftypefn {} {[@var{Gz}, @var{Gx}] =} gfst_spline_ips (@var{xy_struct}, @var{xy_aero})
% Infinite-plate (Harder-Desmarais) spline from structural points to aerodynamic points.
%
% @var{xy_struct} (ns x 2) and @var{xy_aero} (na x 2) hold (x, y) coordinates in the plane
% of the surface (extra columns, such as z, are ignored).  Displacements are along the
% surface normal.  @var{Gz} (na x ns) interpolates them, @code{w_aero = Gz * w_struct};
% @var{Gx} (na x ns) gives the streamwise slope @code{dw/dx} at the aero points.  The
% transpose carries aerodynamic point forces back to the structural points with the same
% virtual work: @code{f_struct = Gz' * f_aero}.
%
% The spline is w = a0 + a1 x + a2 y + sum_i F_i r_i^2 ln r_i^2 with
% sum F = sum x F = sum y F = 0 (Harder and Desmarais, J. Aircraft 9(2), 1972); it
% reproduces rigid-body motion (any plane) exactly.  At least 3 distinct, non-collinear
% structural points are needed; for points on a line use @code{gfst_spline_beam}.
%
% Example:
% @example
% [Gz, Gx] = gfst_spline_ips ([0 0; 1 0; 0 1; 1 1], [0.5 0.5]);
% @end example
% @seealso{gfst_spline_beam, gfst_gaf, gfst_condensed_aero}
% @end deftypefn

function [Gz, Gx] = gfst_spline_ips (xy_struct, xy_aero, varargin)
  if nargin ~= 2
    gfst_usage ('gfst_spline_ips');
  end
  [xs, xa] = spline_args ('gfst_spline_ips', xy_struct, xy_aero);
  [Gz, Gx] = gfst_spline_mex (0, xs, xa);
  gfst_finite_out ('gfst_spline_ips', 'Gz', Gz);
  gfst_finite_out ('gfst_spline_ips', 'Gx', Gx);
end

function [xs, xa] = spline_args (fn, xy_struct, xy_aero)
  gfst_check (fn, 'xy_struct', xy_struct, 'real', 'finite', 'nonsparse');
  gfst_check (fn, 'xy_aero', xy_aero, 'real', 'finite', 'nonsparse');
  if size (xy_struct, 2) < 2 || ndims (xy_struct) > 2
    error ('gfst:badSize', '%s: xy_struct must be n x 2, one row (x, y) per structural point (it is %s)', ...
           fn, sizestr (xy_struct));
  end
  if size (xy_struct, 1) < 3 && size (xy_struct, 2) > 3
    % 2 x n: points given as columns
    error ('gfst:badSize', ['%s: xy_struct must be n x 2, one row (x, y) per structural point ' ...
           '(it is %s: transpose it)'], fn, sizestr (xy_struct));
  end
  if size (xy_aero, 2) < 2 || ndims (xy_aero) > 2
    error ('gfst:badSize', '%s: xy_aero must be n x 2, one row (x, y) per aerodynamic point (it is %s)', ...
           fn, sizestr (xy_aero));
  end
  xs = full (double (xy_struct(:, 1:2)));
  xa = full (double (xy_aero(:, 1:2)));
end

function s = sizestr (x)
  s = sprintf ('%d x %d', size (x, 1), size (x, 2));
end

%!error <xy_struct must be n x 2, one row \(x, y\) per structural point \(it is 2 x 5: transpose it\)> gfst_spline_ips ([0 1 0 1 0.5; 0 0 1 1 0.4], [0.5 0.5])

%!test
%! % rigid-body motion (a plane) is reproduced exactly, with its slope
%! xs = [0 0; 1 0; 0 1; 1 1; 0.3 0.6; 0.8 0.2];
%! xa = [0.5 0.5; 2 -1; 0.1 0.9];
%! [Gz, Gx] = gfst_spline_ips (xs, xa);
%! w = @(p) 0.3 + 1.7 * p(:,1) - 0.4 * p(:,2);
%! assert (Gz * w (xs), w (xa), 1e-12);
%! assert (Gx * w (xs), 1.7 * ones (3, 1), 1e-12);

%!test
%! % interpolates the data at the structural points; slope against finite differences
%! xs = [0 0; 1 0; 0 1; 1 1; 0.5 0.4];
%! ws = [0; 0.2; -0.1; 0.5; 0.3];
%! Gz = gfst_spline_ips (xs, xs);
%! assert (Gz * ws, ws, 1e-12);
%! p = [0.3 0.7]; h = 1e-6;
%! [G0, Gx] = gfst_spline_ips (xs, p);
%! Gp = gfst_spline_ips (xs, p + [h 0]); Gm = gfst_spline_ips (xs, p - [h 0]);
%! assert (Gx * ws, (Gp - Gm) * ws / (2 * h), 1e-7);

%!test
%! % independent evaluation of the Harder-Desmarais system in Octave
%! xs = [0 0; 2 0; 0 1; 2 1.5; 1 0.5]; ws = [1; -1; 0.5; 2; 0];
%! n = 5; K = zeros (n);
%! for i = 1:n, for j = 1:n, r2 = sum ((xs(i,:) - xs(j,:)).^2); if r2 > 0, K(i,j) = r2 * log (r2); end, end, end
%! P = [ones(n,1) xs];
%! c = [zeros(3) P'; P K] \ [zeros(3,1); ws];
%! p = [0.7 1.2]; r2 = sum ((p - xs).^2, 2);
%! assert (gfst_spline_ips (xs, p) * ws, [1 p] * c(1:3) + (r2 .* log (r2))' * c(4:end), 1e-11);

%!test
%! % the transpose carries forces: total force and both moments are preserved
%! xs = [0 0; 1 0; 0 1; 1 1; 0.3 0.6];
%! xa = [0.2 0.2; 0.7 0.4; 0.5 0.9; 0.9 0.8];
%! F = [1; -2; 0.5; 3];
%! fs = gfst_spline_ips (xs, xa)' * F;
%! assert ([sum(fs) xs(:,1)'*fs xs(:,2)'*fs], [sum(F) xa(:,1)'*F xa(:,2)'*F], 1e-12);

%!error <collinear> gfst_spline_ips ([0 0; 1 1; 2 2], [0 1])
%!error <coincide> gfst_spline_ips ([0 0; 1 0; 0 1; 1 0], [0 1])
%!error <at least 3> gfst_spline_ips ([0 0; 1 0], [0 1])
%!error <xy_aero must be n x 2> gfst_spline_ips ([0 0; 1 0; 0 1], [1; 2])
%!error <xy_struct must be finite> gfst_spline_ips ([0 0; 1 NaN; 0 1], [0 0])
