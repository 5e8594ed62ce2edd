% -*- texinfo -*-
% @deftypefn  {} {@var{Qem} =} gfst_condensed_aero (@var{aero}, @var{mach}, @var{k}, @var{b}, @var{xy_meas}, @var{xy_exc})
% @deftypefnx {} {@var{Qem} =} gfst_condensed_aero (@dots{}, @var{name}, @var{value})
% @deftypefnx {} {[@var{Qem}, @var{res}] =} gfst_condensed_aero (@dots{})
% Condensed aerodynamic force matrix of the GFST (paper Eq. 31), without q_inf.
%
% The ground test measures the displacements z_m at n_meas points @var{xy_meas} and applies
% forces f_e at n_exc points @var{xy_exc} (both n x 2, x and y, displacements and forces
% along the surface normal).  With splines G_m from the measurement points to the control
% points (displacement G_m, streamwise slope G_m') and G_e from the excitation points to the
% load points,
% @verbatim
% f_e = q_inf * Qem(:,:,j) * z_m,
% Qem(:,:,j) = G_e' * diag (area) * A(:,:,j) * (G_m' + 1i*k(j)/b * G_m)
% @end verbatim
% (n_exc x n_meas x numel (k)), where A (normalwash/V -> dCp, @code{gfst_dlm}) and the
% normalwash w/V = dz/dx + 1i k/b z follow the conventions of @code{gfst_dlm}; f_e is
% positive along the normal, like z_m.  G_e' carries the box forces to the excitation
% points with the same virtual work.  The options of @code{gfst_dlm} (also 'progress') are passed on;
% @code{'spline'} chooses 'ips' (default) or 'beam' for both point sets.
% @var{res} is the aerodynamic result struct (fields @code{Q} = @var{Qem}, @code{k}
% (column), @code{b}, @code{mach}), which @code{gfst_rfa (res, ...)} takes without b.
%
% Example:
% @example
% Qem = gfst_condensed_aero (aero, 0, [0.1 0.3], 0.375, xy_meas, xy_exc);
% @end example
% @seealso{gfst_gaf, gfst_dlm, gfst_spline_ips}
% @end deftypefn

function [Qem, res] = gfst_condensed_aero (aero, mach, k, b, xy_meas, xy_exc, varargin)
  fn = 'gfst_condensed_aero';
  if nargin < 6
    gfst_usage ('gfst_condensed_aero');
  end
  aero = gfst_validate_aero (fn, 'aero', aero);
  opt = gfst_dlm_options (fn, varargin);
  gfst_check (fn, 'mach', mach, 'real', 'finite', 'scalar', 'nonnegative');
  gfst_check (fn, 'k', k, 'real', 'finite', 'vector', 'nonempty', 'nonnegative');
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  gfst_check_points (fn, 'xy_meas', xy_meas);
  gfst_check_points (fn, 'xy_exc', xy_exc);
  gfst_mem_check (fn, sprintf ('the AIC (%d boxes squared, %d k)', aero.nbox, numel (k)), 32 * aero.nbox^2);
  if strcmp (opt.spline, 'beam')
    [Gm, Gmx] = gfst_spline_beam (xy_meas, aero.control_points);
    Ge = gfst_spline_beam (xy_exc, aero.load_points);
  else
    [Gm, Gmx] = gfst_spline_ips (xy_meas, aero.control_points);
    Ge = gfst_spline_ips (xy_exc, aero.load_points);
  end
  % Qem(:,:,j) = G_e' S D_j^-1 (G_m' + i k/b G_m), in C with an LU solve per k
  Qem = gfst_dlm_by_k (fn, @(kk) gfst_dlm_forces_mex (aero.panel_data, aero.span_div, aero.chord_div, ...
                      mach, kk, b, opt.sym, opt.scheme, opt.approx, opt.threads, Gm, Gmx, Ge), ...
                      k, opt.progress);
  gfst_finite_out (fn, 'Qem', Qem);
  if nargout > 1
    res = gfst_aero_result ('make', Qem, k, b, mach);
  end
end

%!shared aero, xm, xe
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.25 1.5 0], 'c4', 0.5, 'nspan', 8, 'nchord', 5));
%! xm = [0.1 0.1; 0.9 0.2; 0.4 1.4; 0.7 1.3];
%! xe = [0.2 0.3; 0.8 0.4; 0.5 1.2];

%!test
%! % consistency with the modal route (gfst_gaf) for rigid motions, where splines are exact
%! Qem = gfst_condensed_aero (aero, 0.2, [0.05 0.4], 0.375, xm, xe);
%! assert (size (Qem), [3 4 2]);
%! % rigid heave and pitch: splines are exact, so the force sums agree with the modal GAF
%! Phr = @(p) [ones(size (p,1),1), -(p(:,1) - 0.3)];
%! Pe = Phr (xe); Pm = Phr (xm);
%! Q = gfst_gaf (aero, 0.2, [0.05 0.4], 0.375, [xm; xe], Phr ([xm; xe]));
%! for j = 1:2
%!   zm = Pm * [0; 1];   % pitch of 1 rad about x = 0.3
%!   fe = Qem(:,:,j) * zm;
%!   % total force of fe equals the generalised heave force of the pitch mode
%!   assert (sum (fe), Q(1,2,j), 1e-9 * abs (Q(1,2,j)));
%! end
%! % the result struct carries k, b and Mach; gfst_rfa takes it as it is
%! [Q2, r] = gfst_condensed_aero (aero, 0.2, [0 0.05 0.4], 0.375, xm, xe);
%! assert (r.Q, Q2);
%! assert (r.k, [0; 0.05; 0.4]);
%! assert ([r.b r.mach], [0.375 0.2]);
%! f1 = gfst_rfa (r, 'roger', -0.2);
%! f2 = gfst_rfa ([0 0.05 0.4], Q2, 'roger', -0.2);
%! assert (f1.A0, f2.A0);
%! assert (f1.E, f2.E);
%! assert ([f1.b f1.mach], [0.375 0.2]);

%!error <aero must be a mesh> gfst_condensed_aero (1, 0, 0, 1, xm, xe)
%!error <spline must be> gfst_condensed_aero (aero, 0, 0, 1, xm, xe, 'spline', 'q')
%!error <gfst_condensed_aero: xy_meas must be n x 2, one row \(x, y\) per point \(it is 2 x 5: transpose it\)> gfst_condensed_aero (gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 2, 'nchord', 2)), 0, 0.1, 0.5, [0 1 0 1 0.5; 0 0 1 1 0.5], [0 0; 1 0; 0 1])
