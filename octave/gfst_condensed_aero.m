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
% points with the same virtual work.  The options of @code{gfst_dlm} (also 'progress') are passed on.
% @var{res} is the aerodynamic result struct (fields @code{Q} = @var{Qem}, @code{k}
% (column), @code{b}, @code{mach}), which @code{gfst_rfa (res, ...)} takes without b.
%
% The interpolation (@code{'interp'}, or the older name @code{'spline'} for the first two):
% @table @code
% @item 'ips'
% (default) the infinite-plate spline (@code{gfst_spline_ips}) through the points, the
% paper's choice.  Through the points alone it does not know the clamp: through 3 shakers
% it is a plane, and it extrapolates across the clamped root, so the condensed forces do
% not converge as points are added (on the paper's plate the ideal condensed flutter
% scatters by tens of percent).  Options:
% @table @code
% @item 'zero_points', xy0
% known zero-displacement points (n0 x 2), e.g. along the clamped edge: the spline passes
% through them with value zero, and their columns (sensor side) and rows (shaker side, the
% forces the clamp takes) drop out.  Use it whenever the structure has a clamp.
% @item 'zero_slope', true
% also zero slope normal to the line of xy0: the spline runs through the mirror images of
% all points about that line, carrying the same values (for a beam with one zero point, the
% line normal to the beam).
% @end table
% @item 'beam'
% the beam spline (@code{gfst_spline_beam}) for points on one line; the same options.
% @item 'modal'
% modal expansion (SEREP-like, the "generalised force equivalence"):
% @code{G_m = Phi_cp pinv (Phi_m)}, @code{G_m' = Phi_cp' pinv (Phi_m)},
% @code{G_e = Phi_lp pinv (Phi_e)}, with Phi the FE modes at the boxes' control points,
% their streamwise slope, the load points and the points (@code{gfst_fe_interp}).  Options
% @code{'fe', fe} (a plate of @code{gfst_fe_plate}, clamped as tested) and @code{'mdl', mdl}
% (@code{gfst_modal} of it) are required; @code{'modes', m} (sensor side, default all
% modes of mdl) and @code{'modes_exc', me} (shaker side, modes of mdl, default the first
% min (n_exc, numel (m)) of m).  With at least as many well-placed points as modes on each
% side, @code{Phi_e' * Qem * Phi_m} is the modal GAF of those modes (@code{gfst_gaf} with
% @code{'fe'}) to rounding, so the ideal condensed system flutters where the modal one
% does.  Fewer points than modes warn @code{gfst:underdetermined}, mode shapes that the
% points do not tell apart (singular value ratio below 1e-8) @code{gfst:illConditioned}:
% the expansion is then a least-squares fit.  Modes outside the set are not represented
% (spill-over): check the condensed system against a model with more modes, about
% twice those expanded.  The shaker side can apply only as many modal forces as there are
% shakers; the sensor side is best a least-squares fit (more sensors than modes): an
% exact inverse of as many modes as sensors is exact for those modes but amplifies the
% next ones.  On the paper's plate with 3 shakers (modes 1-3 at the shakers): 8 sensors
% for modes 1-8 miss the 8-mode modal flutter by -0.75 % but go unstable near 150 m/s,
% 499 Hz with 12 or 16 modes in the structure (mode 9 aliased), while 8 sensors for modes
% 1-4 stay at -1.0 to -1.2 % with 8 to 16 modes; more modes expanded also make the
% condensation more sensitive to the model's error (examples/plate_table4_modal.m).
% @code{'exc_weights', w}: how the shakers fit the generalised forces of more modes
% (@code{modes_exc}) than there are shakers, by least squares: the forces f_e minimise
% @code{|| S (Phi_e' f_e - Phi_lp' f_box) ||}, S = diag (s), so
% @code{G_e = Phi_lp S pinv (Phi_e S)}.  @code{'flexibility'} (the default when
% modes_exc is longer than the shaker count) scales mode i by (omega_1/omega_i)^2, omega_1
% the lowest of modes_exc: a generalised-force error on mode i moves the structure by about
% that error over omega_i^2, so the fit makes the quasi-static response right.
% @code{'none'} (the default otherwise, where it is the exact expansion) is the plain
% pinv, whose minimum-norm fit weighs all modes alike and, with more modes than shakers,
% lets the higher, stiff ones spoil the first (on the paper's plate with 3 shakers and
% modes_exc 1-8: +16.5 % in flutter; warns @code{gfst:underdetermined}); a vector gives
% one s per mode of modes_exc.  With as many shakers as modes every weighting is the exact
% expansion.  On the paper's plate (3 shakers, 8 sensors for modes 1-4 by least squares,
% examples/plate_table4_modal.m) the flexibility-weighted fit of modes 1-8, against the
% exact fit of modes 1-3, takes the ideal condensed flutter from -0.91 % to -0.81 % with 4
% structural modes, from -1.01 % to -0.91 % with 8 and from -0.99 % to -0.89 % with 12: a
% small gain (3 shakers still apply 3 independent forces), but the fit no longer drops the
% forces of mode 4 and up.  With fewer shakers than kept modes, give modes_exc the kept
% modes or more and keep the default weights.
% @end table
% Which to choose: @code{'modal'} when an FE model is trusted (the usual case after a
% ground vibration test has updated it): it is exact for the kept modes with as few points
% as modes, and it degrades with the model's error (added masses, a flexible clamp) and with
% the modes left out.  A spline with @code{'zero_points'} on the clamp when no FE model is
% trusted: it needs no model, but many points (it converges slowly with the grid; see
% examples/plate_condensation.m), and zero slope as well on a clamp.  The points of a
% spline must reach the leading and trailing edges: beyond the outer points the spline
% extrapolates, and at the leading edge, where the DLM loads peak, that error does not fall
% as points are added (on the paper's plate, 10 x 36 points stopping 14-20 % of the chord
% short of the edges: +3.1 % with zero slope; from edge to edge: -0.3 %).  Plain
% @code{'ips'} only to reproduce the paper.
%
% Example:
% @example
% Qem = gfst_condensed_aero (aero, 0, [0.1 0.3], 0.375, xy_meas, xy_exc);
% Qem = gfst_condensed_aero (aero, 0, [0.1 0.3], 0.375, xy_meas, xy_exc, ...
%                            'zero_points', [0 0; 0.5 0; 1 0], 'zero_slope', true);
% Qem = gfst_condensed_aero (aero, 0, [0.1 0.3], 0.375, xy_meas, xy_exc, ...
%                            'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes', 1:4);
% @end example
% @seealso{gfst_gaf, gfst_dlm, gfst_spline_ips, gfst_fe_interp, gfst_place_problem}
% @end deftypefn

function [Qem, res] = gfst_condensed_aero (aero, mach, k, b, xy_meas, xy_exc, varargin)
  fn = 'gfst_condensed_aero';
  if nargin < 6
    gfst_usage ('gfst_condensed_aero');
  end
  aero = gfst_validate_aero (fn, 'aero', aero);
  [io, rest] = interp_options (fn, varargin);
  [opt, c] = gfst_dlm_opts_check (fn, gfst_opts (fn, gfst_dlm_opts_check ('defaults', 'spline'), rest));
  if isempty (io.interp)
    io.interp = opt.spline;
  elseif any (strcmpi ('spline', rest(1:2:end)))
    error ('gfst:badValue', '%s: give interp or spline, not both', fn);
  end
  gfst_check (fn, 'mach', mach, 'real', 'finite', 'scalar', 'nonnegative');
  gfst_check (fn, 'k', k, 'real', 'finite', 'vector', 'nonempty', 'nonnegative');
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  gfst_check_points (fn, 'xy_meas', xy_meas);
  gfst_check_points (fn, 'xy_exc', xy_exc);
  gfst_mem_check (fn, sprintf ('the AIC (%d boxes squared, %d k)', aero.nbox, numel (k)), 32 * aero.nbox^2);
  if strcmp (io.interp, 'modal')   % the splines check their points themselves
    for a = {'xy_meas', xy_meas; 'xy_exc', xy_exc}'
      gfst_check (fn, a{1}, a{2}, 'real', 'finite', 'nonempty', 'nonsparse');
      if ndims (a{2}) > 2 || size (a{2}, 2) < 2
        error ('gfst:badSize', '%s: %s must have 2 columns (x, y), one row per point', fn, a{1});
      end
    end
  end
  [Gm, Gmx, Ge] = gfst_cond_interp (fn, io, xy_meas, xy_exc, aero.control_points(:, 1:2), aero.load_points(:, 1:2));
  % Qem(:,:,j) = G_e' S D_j^-1 (G_m' + i k/b G_m), in C with an LU solve per k
  Qem = gfst_dlm_by_k (fn, @(kk) gfst_dlm_forces_mex (aero.panel_data, aero.span_div, aero.chord_div, ...
                      mach, kk, b, c, Gm, Gmx, Ge), k, opt.progress);
  gfst_finite_out (fn, 'Qem', Qem);
  if nargout > 1
    res = gfst_aero_result ('make', Qem, k, b, mach);
  end
end

function [io, rest] = interp_options (fn, args)
% the interpolation's options out of the name-value pairs; the rest go to gfst_dlm
  io = struct ('interp', '', 'zero_points', [], 'zero_slope', false, 'fe', [], 'mdl', [], ...
               'modes', [], 'modes_exc', [], 'exc_weights', []);
  names = fieldnames (io);
  if mod (numel (args), 2) ~= 0
    error ('gfst:badArgCount', '%s: options must come in name, value pairs', fn);
  end
  keep = true (size (args));
  for i = 1:2:numel (args)
    if ischar (args{i})
      j = find (strcmpi (args{i}, names), 1);
      if ~isempty (j)
        io.(names{j}) = args{i+1};
        keep(i:i+1) = false;
      end
    end
  end
  rest = args(keep);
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

%!shared fe, mdl, aero2, xm2, xe2, kk, Phi_at
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 4, 0.01);
%! aero2 = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 6, 'nchord', 4));
%! xm2 = [0.3 0.2; 0.9 0.15; 0.6 0.3; 0.95 0.45; 0.65 0.45];
%! xe2 = [0.5 0.15; 0.9 0.3; 0.7 0.45; 0.6 0.25];
%! kk = [0 0.05 0.2 0.5 1 2];
%! Phi_at = @(xy, m) gfst_fe_interp (fe, mdl.Phi(:, m), xy)(1:3:end, :);

%!test
%! % modal expansion with points >= modes: Phi_e' Qem Phi_m is the modal GAF, and the
%! % ideal condensed system flutters where the modal one does
%! Qem = gfst_condensed_aero (aero2, 0, kk, 0.375, xm2, xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'sym', 'symmetric');
%! Q = gfst_gaf (aero2, 0, kk, 0.375, [], mdl.Phi, 'fe', fe, 'sym', 'symmetric');
%! pe = Phi_at (xe2, 1:4); pm = Phi_at (xm2, 1:4);
%! Qc = zeros (size (Q));
%! for j = 1:numel (kk)
%!   Qc(:, :, j) = pe' * Qem(:, :, j) * pm;
%! end
%! assert (norm (Qc(:) - Q(:)) / norm (Q(:)) < 1e-10);
%! V = 50:10:800;
%! pk1 = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, kk, Q, V, 1.225, 0.375);
%! pk2 = gfst_flutter_pk (mdl.Mq, mdl.Cq, mdl.Kq, kk, Qc, V, 1.225, 0.375);
%! assert (isfinite (pk1.Vf));
%! assert (abs (pk2.Vf / pk1.Vf - 1) < 1e-6);
%! assert (abs (pk2.ff / pk1.ff - 1) < 1e-6);
%! % a mode subset on each side: exact for those modes (the block of the modal GAF)
%! Qs = gfst_condensed_aero (aero2, 0, kk(3), 0.375, xm2(1:3, :), xe2(1:2, :), 'interp', 'modal', ...
%!                           'fe', fe, 'mdl', mdl, 'modes', [1 2 4], 'modes_exc', [2 3], 'sym', 'symmetric');
%! Qb = Phi_at (xe2(1:2, :), [2 3])' * Qs * Phi_at (xm2(1:3, :), [1 2 4]);
%! assert (Qb, Q([2 3], [1 2 4], 3), 1e-10 * norm (Q(:, :, 3)));

%!test
%! % the shaker side defaults to the first n_exc modes: with 2 shakers and 4 modes no warning
%! lastwarn ('');
%! Qem = gfst_condensed_aero (aero2, 0, 0.2, 0.375, xm2, xe2(1:2, :), 'interp', 'modal', 'fe', fe, 'mdl', mdl);
%! assert (size (Qem), [2 5]);
%! assert (lastwarn (), '');

%!warning <underdetermined|3 measurement points for 4 modes> ...
%! gfst_condensed_aero (aero2, 0, 0.2, 0.375, xm2(1:3, :), xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl);
%!warning <excitation points for 4 modes> ...
%! gfst_condensed_aero (aero2, 0, 0.2, 0.375, xm2, xe2(1:3, :), 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes_exc', 1:4, 'exc_weights', 'none');
%!warning <modes \(modes\) at the measurement points are ill-conditioned> ...
%! % a repeated point cannot tell the modes apart (rank 3 of 4)
%! gfst_condensed_aero (aero2, 0, 0.2, 0.375, xm2([1:3 3], :), xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl);
%!test
%! % ... moved by 0.05 m it can, and the warning goes
%! x = xm2([1:3 3], :) + [0 0; 0 0; 0 0; 0.05 0];
%! lastwarn ('');
%! gfst_condensed_aero (aero2, 0, 0.2, 0.375, x, xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl);
%! [~, id] = lastwarn ();
%! assert (id, '');

%!test
%! % today's calls stay bit for bit: 'interp', 'ips' and 'spline', 'ips' are the default
%! Q0 = gfst_condensed_aero (aero2, 0, [0.1 0.4], 0.375, xm2, xe2);
%! assert (gfst_condensed_aero (aero2, 0, [0.1 0.4], 0.375, xm2, xe2, 'interp', 'ips'), Q0);
%! assert (gfst_condensed_aero (aero2, 0, [0.1 0.4], 0.375, xm2, xe2, 'spline', 'ips'), Q0);
%! assert (gfst_condensed_aero (aero2, 0, [0.1 0.4], 0.375, xm2, xe2, 'zero_points', []), Q0);

%!test
%! % zero points: the splines vanish there; the zero slope makes them even about the edge,
%! % so the normal slope is zero on it (checked at mirrored aero points)
%! addpath (fullfile (fileparts (which ('gfst_condensed_aero')), 'private'));
%! o = struct ('interp', 'ips', 'zero_points', [0 0; 0.5 0; 1 0], 'zero_slope', false, ...
%!             'fe', [], 'mdl', [], 'modes', [], 'modes_exc', []);
%! xa = [0.25 0; 0.4 0.01; 0.4 -0.01; 0.8 0.2; 0.8 -0.2];
%! [Gz, Gx, Ge] = gfst_cond_interp ('t', o, xm2, xe2, xa, xa);
%! assert (size (Gz), [5 5]);
%! assert (size (Ge), [5 4]);
%! [Gz0, Gx0] = gfst_spline_ips ([xm2; o.zero_points], xa);
%! assert (Gz, Gz0(:, 1:5));
%! assert (max (abs (Gz0(1, :))) > 1e-3);     % between the zero points the spline is not 0 ...
%! assert (max (abs (Gz(4, :) - Gz(5, :))) > 1e-3);   % ... and not even about the edge
%! o.zero_slope = true;
%! [Gz, Gx, Ge] = gfst_cond_interp ('t', o, xm2, xe2, xa, xa);
%! assert (Gz(2, :), Gz(3, :), 1e-12);
%! assert (Gz(4, :), Gz(5, :), 1e-12);
%! assert (Gx(4, :), Gx(5, :), 1e-12);          % d/dx of an even function of y is even
%! assert (Ge(4, :), Ge(5, :), 1e-12);

%!test
%! % on a coarse plate the zero points cut the condensed GAF error (shaker side: 4 points,
%! % which the plain spline extrapolates across the root)
%! Q = gfst_gaf (aero2, 0, kk, 0.375, [], mdl.Phi, 'fe', fe, 'sym', 'symmetric');
%! pe = Phi_at (xe2, 1:4); pm = Phi_at (xm2, 1:4);
%! err = @(Qem) norm (cell2mat (arrayfun (@(j) pe' * Qem(:, :, j) * pm - Q(:, :, j), 1:numel (kk), 'UniformOutput', false)), 'fro') / norm (Q(:));
%! e0 = err (gfst_condensed_aero (aero2, 0, kk, 0.375, xm2, xe2, 'sym', 'symmetric'));
%! e1 = err (gfst_condensed_aero (aero2, 0, kk, 0.375, xm2, xe2, 'sym', 'symmetric', 'zero_points', [0 0; 0.5 0; 1 0]));
%! assert (e1 < 0.7 * e0);

%!test
%! % with zero points on the root, and with zero slope there, the condensed GAF error falls
%! % as the grid (from the leading to the trailing edge) is refined
%! Q = gfst_gaf (aero2, 0, [0 0.1 0.3 0.6], 0.375, [], mdl.Phi, 'fe', fe, 'sym', 'symmetric');
%! pg = @(nu, nv) [0.5 * kron((1:nv)' / nv, ones (nu, 1)) + kron(1 - 0.5 * (1:nv)' / nv, ones (nu, 1)) ...
%!                 .* repmat((0:nu-1)' / (nu - 1), nv, 1), 0.5 * kron((1:nv)' / nv, ones (nu, 1))];
%! root = [linspace(0, 1, 9)', zeros(9, 1)];
%! e = [];
%! for g = [2 2 3 2; 3 2 4 3; 4 3 6 4]'
%!   xe = pg (g(1), g(2)); xm = pg (g(3), g(4));
%!   pe = Phi_at (xe, 1:4); pm = Phi_at (xm, 1:4);
%!   for zs = [false true]
%!     Qem = gfst_condensed_aero (aero2, 0, [0 0.1 0.3 0.6], 0.375, xm, xe, 'zero_points', root, 'zero_slope', zs, 'sym', 'symmetric');
%!     D = cell2mat (arrayfun (@(j) pe' * Qem(:, :, j) * pm - Q(:, :, j), 1:4, 'UniformOutput', false));
%!     e(zs+1, end+1-zs) = norm (D, 'fro') / norm (Q(:));
%!   end
%! end
%! assert (all (e(:, 2) < 0.9 * e(:, 1)) && all (e(:, 3) < 0.9 * e(:, 2)));

%!test
%! % the flexibility-weighted shaker side (2 shakers, modes 1-4): the box loads' generalised
%! % forces are fitted in the weighted least-squares sense (the normal equations
%! % Phi_e S^2 (Phi_e' f_e - Phi_lp' f_box) = 0, S = diag ((omega_1/omega_i)^2), checked
%! % for random box loads), better than the plain pinv in that norm; it is the default for
%! % more modes than shakers, and with as many modes as shakers it is the exact expansion
%! addpath (fullfile (fileparts (which ('gfst_condensed_aero')), 'private'));
%! o = struct ('interp', 'modal', 'zero_points', [], 'zero_slope', false, 'fe', fe, 'mdl', mdl, ...
%!             'modes', 1:4, 'modes_exc', 1:4, 'exc_weights', 'flexibility');
%! xc = aero2.control_points(:, 1:2); xl = aero2.load_points(:, 1:2);
%! xe = xe2([1 3], :);
%! [~, ~, Ge] = gfst_cond_interp ('t', o, xm2, xe, xc, xl);
%! s = diag ((mdl.omega(1) ./ mdl.omega(:)) .^ 2);
%! pe = Phi_at (xe, 1:4); pl = Phi_at (xl, 1:4);
%! randn ('state', 1);
%! fbox = randn (rows (xl), 3);
%! r = pe' * (Ge' * fbox) - pl' * fbox;
%! assert (norm (pe * s^2 * r) < 1e-10 * norm (pe * s^2 * pl' * fbox));
%! o.exc_weights = 'none';
%! w = warning ('off', 'gfst:underdetermined');
%! [~, ~, Ge0] = gfst_cond_interp ('t', o, xm2, xe, xc, xl);
%! warning (w);
%! r0 = pe' * (Ge0' * fbox) - pl' * fbox;
%! assert (norm (s * r, 'fro') < norm (s * r0, 'fro'));
%! o.exc_weights = [];
%! [~, ~, Gd] = gfst_cond_interp ('t', o, xm2, xe, xc, xl);
%! assert (Gd, Ge);
%! o.modes_exc = [1 2]; o.exc_weights = 'flexibility';
%! [~, ~, Ge2] = gfst_cond_interp ('t', o, xm2, xe, xc, xl);
%! o.exc_weights = 'none';
%! [~, ~, Ge1] = gfst_cond_interp ('t', o, xm2, xe, xc, xl);
%! assert (Ge2, pl(:, 1:2) / pe(:, 1:2), 1e-10 * norm (Ge1));
%! assert (Ge2, Ge1, 1e-10 * norm (Ge1));
%! % through gfst_condensed_aero, a weight vector scaled as a whole changes nothing
%! Qf = gfst_condensed_aero (aero2, 0, 0.2, 0.375, xm2, xe, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes_exc', 1:4);
%! Qv = gfst_condensed_aero (aero2, 0, 0.2, 0.375, xm2, xe, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes_exc', 1:4, ...
%!                           'exc_weights', 3 * diag (s));
%! assert (Qv, Qf, 1e-10 * norm (Qf));

%!error <interp must be> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'q')
%!error <exc_weights must be 'none', 'flexibility' or> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'exc_weights', 'q')
%!error <exc_weights must have one weight per mode of modes_exc \(4\)> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'exc_weights', [1 2])
%!error <exc_weights must be positive> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'exc_weights', [1 2 0 1])
%!error <exc_weights are for interp 'modal'> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'exc_weights', 'none')
%!error <needs the options fe and mdl> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'modal')
%!error <are for interp 'modal'> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'fe', fe)
%!error <zero_slope needs zero_points> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'zero_slope', true)
%!error <zero_points must lie on one line> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'zero_points', [0 0; 1 0; 0.5 0.1], 'zero_slope', true)
%!error <zero_points must have 2 columns> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'zero_points', [0 0 0]')
%!error <zero_points and zero_slope are for the splines> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'zero_points', [0 0; 1 0])
%!error <modes must not repeat> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes', [1 1])
%!error <modes_exc> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl, 'modes_exc', 5)
%!error <interp or spline, not both> gfst_condensed_aero (aero2, 0, 0, 1, xm2, xe2, 'interp', 'ips', 'spline', 'beam')
%!error <xy_meas or the control points> gfst_condensed_aero (aero2, 0, 0, 1, [5 5], xe2, 'interp', 'modal', 'fe', fe, 'mdl', mdl)
