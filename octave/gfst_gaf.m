% -*- texinfo -*-
% @deftypefn  {} {@var{Q} =} gfst_gaf (@var{aero}, @var{mach}, @var{k}, @var{b}, @var{xy_struct}, @var{Phi_struct})
% @deftypefnx {} {@var{Q} =} gfst_gaf (@dots{}, @var{name}, @var{value})
% @deftypefnx {} {[@var{Q}, @var{res}] =} gfst_gaf (@dots{})
% Generalised aerodynamic forces of a modal model by the doublet-lattice method.
%
% @var{Phi_struct} (ns x nmodes) holds the mode shapes' displacements along the surface
% normal (z for a flat wing) at the structural points @var{xy_struct} (ns x 2, x and y).
% The modes are splined to the boxes (infinite-plate spline by default), the normalwash is
% @code{w/V = (Gx + 1i*k/b*Gz) * Phi} at the control points, and
% @verbatim
% Q(:,:,j) = (Gz_load * Phi)' * diag (area) * A(:,:,j) * (Gx_ctrl + 1i*k(j)/b*Gz_ctrl) * Phi
% @end verbatim
% so the generalised aerodynamic force on the modes is @code{q_inf * Q * eta} for modal
% amplitudes eta (positive in the direction of the mode shapes).  @var{Q} is
% nmodes x nmodes x numel (k).  @var{A} comes from @code{gfst_dlm}; the options of
% @code{gfst_dlm} ('sym', 'scheme', 'approx', 'threads', 'progress') are passed on, and
% @code{'spline'} chooses 'ips' (default) or 'beam'.  With @code{'fe', fe} (a plate of
% @code{gfst_fe_plate}) @var{Phi_struct} has one row per DOF of @var{fe} (e.g.
% @code{mdl.Phi} of @code{gfst_modal}), @var{xy_struct} is ignored (give @code{[]}) and the
% modes at the boxes come from the element shape functions (@code{gfst_fe_interp}), with
% no spline: the reference of @code{gfst_condensed_aero}'s modal interpolation.
%
% @var{res} is the aerodynamic result struct with fields @code{Q}, @code{k} (column),
% @code{b} and @code{mach}: @code{gfst_flutter_pk (mdl, res, V, rho)} and
% @code{gfst_rfa (res, ...)} take it without b again.
%
% Example: heave and pitch (about x = 0) of a rectangular wing
% @example
% aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 2 0], 'c4', 1, ...
%                                'nspan', 8, 'nchord', 4));
% xy = [0 0; 1 0; 0 2; 1 2];
% Q = gfst_gaf (aero, 0, [0 0.5], 0.5, xy, [ones(4,1) -xy(:,1)], 'sym', 'symmetric');
% @end example
% @seealso{gfst_dlm, gfst_condensed_aero, gfst_spline_ips}
% @end deftypefn

function [Q, res] = gfst_gaf (aero, mach, k, b, xy_struct, Phi_struct, varargin)
  fn = 'gfst_gaf';
  if nargin < 6
    gfst_usage ('gfst_gaf');
  end
  Phi_struct = gfst_numeric (fn, 'Phi_struct', Phi_struct);
  gfst_check (fn, 'Phi_struct', Phi_struct, 'real', 'finite', 'nonempty');
  fe = [];
  j = find (cellfun (@(a) ischar (a) && strcmpi (a, 'fe'), varargin(1:2:end)), 1);
  if ~isempty (j) && 2 * j <= numel (varargin)
    fe = varargin{2*j};
    varargin(2*j-1:2*j) = [];
  end
  [opt, c] = gfst_dlm_opts_check (fn, gfst_opts (fn, gfst_dlm_opts_check ('defaults', 'spline'), varargin));
  aero = gfst_validate_aero (fn, 'aero', aero);
  if ~isempty (fe)
    fe = gfst_validate_fe (fn, 'fe', fe);
    if fe.kind_code ~= 1
      error ('gfst:unsupported', '%s: fe must be a plate model (gfst_fe_plate): the boxes need the streamwise slope', fn);
    end
    if size (Phi_struct, 1) ~= size (fe.dof, 1)
      error ('gfst:badSize', '%s: Phi_struct must have one row per free DOF of fe (%d) with the option fe', fn, size (fe.dof, 1));
    end
  elseif size (Phi_struct, 1) ~= size (xy_struct, 1)
    error ('gfst:badSize', '%s: Phi_struct must have one row per structural point (%d)', fn, size (xy_struct, 1));
  end
  gfst_check (fn, 'mach', mach, 'real', 'finite', 'scalar', 'nonnegative');
  gfst_check (fn, 'k', k, 'real', 'finite', 'vector', 'nonempty', 'nonnegative');
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  if isempty (fe)   % with fe the points are the FE model's own
    gfst_check_points (fn, 'xy_struct', xy_struct);
  end
  gfst_mem_check (fn, sprintf ('the AIC (%d boxes squared, %d k)', aero.nbox, numel (k)), 32 * aero.nbox^2);
  if ~isempty (fe)
    % the FE shape functions at the boxes, no spline: Q = Phi_lp' S A (Phi_cp' + i k/b Phi_cp)
    Wc = gfst_fe_interp (fe, Phi_struct, aero.control_points(:, 1:2));
    Wl = gfst_fe_interp (fe, Phi_struct, aero.load_points(:, 1:2));
    Q = gfst_dlm_by_k (fn, @(kk) gfst_dlm_forces_mex (aero.panel_data, aero.span_div, aero.chord_div, ...
                      mach, kk, b, c, Wc(1:3:end, :), Wc(2:3:end, :), Wl(1:3:end, :)), k, opt.progress);
    gfst_finite_out (fn, 'Q', Q);
    if nargout > 1
      res = gfst_aero_result ('make', Q, k, b, mach);
    end
    return;
  end
  so = struct ('interp', opt.spline, 'zero_points', [], 'zero_slope', false);
  [Gzc, Gxc] = gfst_cond_spline (fn, so, xy_struct, aero.control_points);
  Gzl = gfst_cond_spline (fn, so, xy_struct, aero.load_points);
  % Q(:,:,j) = (Gzl Phi)' S D_j^-1 (Gxc + i k/b Gzc) Phi, in C with an LU solve per k
  Q = gfst_dlm_by_k (fn, @(kk) gfst_dlm_forces_mex (aero.panel_data, aero.span_div, aero.chord_div, ...
                    mach, kk, b, c, Gzc * Phi_struct, Gxc * Phi_struct, Gzl * Phi_struct), k, opt.progress);
  gfst_finite_out (fn, 'Q', Q);
  if nargout > 1
    res = gfst_aero_result ('make', Q, k, b, mach);
  end
end

%!shared aero, xy
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 2 0], 'c4', 1, 'nspan', 8, 'nchord', 4));
%! xy = [0 0; 1 0; 0 2; 1 2; 0.5 1];

%!test
%! % 'fe': the FE mode shapes at the boxes, Q = Phi_lp' S A (Phi_cp' + i k/b Phi_cp), checked
%! % against gfst_dlm's matrices; the spline from the FE nodes comes close to it
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 3, 0.01);
%! ae = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 6, 'nchord', 4));
%! k = [0 0.3];
%! Q = gfst_gaf (ae, 0.2, k, 0.375, [], mdl.Phi, 'fe', fe);
%! A = gfst_dlm (ae, 0.2, k, 0.375);
%! Wc = gfst_fe_interp (fe, mdl.Phi, ae.control_points(:, 1:2));
%! Wl = gfst_fe_interp (fe, mdl.Phi, ae.load_points(:, 1:2));
%! for j = 1:2
%!   Qd = Wl(1:3:end, :)' * diag (ae.area) * A(:, :, j) * (Wc(2:3:end, :) + 1i * k(j) / 0.375 * Wc(1:3:end, :));
%!   assert (Q(:, :, j), Qd, 1e-10 * norm (Qd));
%! end
%! W = gfst_fe_interp (fe, mdl.Phi, fe.nodes);
%! Qs = gfst_gaf (ae, 0.2, k, 0.375, fe.nodes, W(1:3:end, :));
%! assert (norm (Qs(:) - Q(:)) < 0.1 * norm (Q(:)));
%!error <one row per free DOF> gfst_gaf (aero, 0, 0, 1, [], ones (3, 1), 'fe', gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 7e10, 0.3, 2700, 2, 2), 'edge', 1))

%!test
%! % steady rigid modes: lift due to pitch equals the lift-curve slope times the area
%! Phi = [ones(5,1) -xy(:,1)];             % heave (up), pitch nose-up about x = 0
%! Q = gfst_gaf (aero, 0, 0, 0.5, xy, Phi, 'sym', 'symmetric');
%! A = gfst_dlm (aero, 0, 0, 0.5, 'sym', 'symmetric');
%! CLa = sum (aero.area .* (A * -ones (aero.nbox, 1))) / sum (aero.area);
%! assert (real (Q(1,2)), CLa * sum (aero.area), 1e-10);
%! assert (Q(:,1), [0; 0], 1e-12);          % steady heave: no normalwash, no force
%! assert (real (Q(2,2)) < 0);              % lift acts aft of x = 0, where the pitch mode is negative

%!test
%! % the result struct carries k, b and Mach with the forces
%! Phi = [ones(5,1) -xy(:,1)];
%! [Q, r] = gfst_gaf (aero, 0.3, [0 0.4 0.8], 0.5, xy, Phi);
%! assert (r.Q, Q);
%! assert (r.k, [0; 0.4; 0.8]);
%! assert (r.b, 0.5);
%! assert (r.mach, 0.3);

%!test
%! % rigid modes do not depend on where the structural points are
%! Phi = @(p) [ones(size (p,1),1) -p(:,1) p(:,2)];
%! xy2 = [0.1 0.3; 0.9 0.1; 0.2 1.8; 0.7 1.5; 0.4 0.9; 0.6 0.6];
%! Q1 = gfst_gaf (aero, 0.3, [0.2 1], 0.5, xy, Phi (xy));
%! Q2 = gfst_gaf (aero, 0.3, [0.2 1], 0.5, xy2, Phi (xy2));
%! assert (Q1, Q2, 1e-10 * max (abs (Q1(:))));

%!test
%! % beam spline from points on the 1/4-chord line: heave (exact for both splines) agrees
%! yb = [0 0.5 1 1.5 2]'; xb = [0.25 * ones(5,1) yb];
%! Qb = gfst_gaf (aero, 0.2, [0.1 0.8], 0.5, xb, ones (5, 1), 'spline', 'beam');
%! Qi = gfst_gaf (aero, 0.2, [0.1 0.8], 0.5, xy, ones (5, 1));
%! assert (Qb, Qi, 1e-10 * max (abs (Qi(:))));
%! assert (abs (imag (Qb(1,1,2))) > 0);

%!error <Phi_struct must have one row per structural point> gfst_gaf (aero, 0, 0, 1, xy, ones (3, 1))
%!test
%! % 'progress' prints one updating line and gives the same Q (the k in groups)
%! k = linspace (0, 1.2, 13);
%! Q0 = gfst_gaf (aero, 0.3, k, 0.5, xy, [ones(5,1) -xy(:,1)]);
%! out = evalc ('Q1 = gfst_gaf (aero, 0.3, k, 0.5, xy, [ones(5,1) -xy(:,1)], ''progress'', true);');
%! assert (Q1, Q0, 1e-12 * max (abs (Q0(:))));
%! lines = strtrim (strsplit (out, char (13)));
%! assert (numel (lines), 13);   % before the first \r, start, 10 groups, done
%! assert (lines{2}, 'gfst_gaf: k 0/13 (0%)');
%! assert (~isempty (regexp (lines{end}, '^gfst_gaf: k 13/13 \(100%\), done in [0-9.]+ s$', 'once')));
%!error <progress must be true or false> gfst_gaf (aero, 0, 0, 1, xy, ones (5, 1), 'progress', 'yes')
%!error <spline must be> gfst_gaf (aero, 0, 0, 1, xy, ones (5, 1), 'spline', 'x')

%!test
%! % the C route equals the explicit product with the inverse from gfst_dlm
%! Phi = [xy(:,2).^2, (xy(:,1) - 0.3) .* xy(:,2)];
%! kk = [0.3 1.1];
%! Q = gfst_gaf (aero, 0.4, kk, 0.5, xy, Phi);
%! [Gz, Gx] = gfst_spline_ips (xy, aero.control_points); Gl = gfst_spline_ips (xy, aero.load_points);
%! A = gfst_dlm (aero, 0.4, kk, 0.5);
%! for j = 1:2
%!   Qd = (Gl * Phi)' * (aero.area .* (A(:,:,j) * ((Gx + 1i * kk(j) / 0.5 * Gz) * Phi)));
%!   assert (Q(:,:,j), Qd, 1e-10 * max (abs (Qd(:))));
%! end
