% -*- texinfo -*-
% @deftypefn  {} {@var{J} =} gfst_place_objective (@var{prob}, @var{imeas}, @var{iexc})
% @deftypefnx {} {[@var{J}, @var{Qc}] =} gfst_place_objective (@dots{})
% Objective of the point placement (paper section 4.2) for measurement points
% @var{imeas} and excitation points @var{iexc} (indices into @code{prob.cand}).
%
% With the default objective ('modes' in @code{gfst_place_problem}),
% @verbatim
% J = sum over the kept modes i of
%       ||G_m phi_i(imeas) - phi_i(cp)||^2 / ||phi_i(cp)||^2
%     + w_s ||G_m' phi_i(imeas) - phi_i'(cp)||^2 / ||phi_i'(cp)||^2
%     + ||G_e phi_i(iexc) - phi_i(lp)||^2 / ||phi_i(lp)||^2
% @end verbatim
% with cp the boxes' control points, lp their load points, ' the streamwise slope, and
% G the spline of @code{gfst_condensed_aero} from the chosen points to the boxes; 0 when
% the splined modes equal the structure's.  With the objective 'gaf' it is
% @verbatim
% J = sqrt (sum_j ||Phi_e' Qem(k_j) Phi_m - Qhh(k_j)||_F^2 / sum_j ||Qhh(k_j)||_F^2)
% @end verbatim
% for the condensed force Qem of @code{gfst_condensed_aero} and the modal GAF Qhh
% (@code{prob.gaf.Qhh}); for one subset, @var{Qc} is then its condensed generalised force
% @code{Phi_e' * Qem * Phi_m} (nmodes x nmodes x numel (prob.gaf.k)), to be used like
% @code{Qhh} (e.g. in @code{gfst_flutter_pk}: the flutter of the ideal condensed system).
% A subset whose spline is undetermined (collinear points for the plate spline) has
% @code{J = Inf}.  Problems of the modal interpolation, with zero points, or with the
% objective 'spillover' (see @code{gfst_place_problem}) are evaluated in Octave by
% @code{prob.eval}; their 'gaf' objective also gives @var{Qc}.
%
% @var{imeas} and @var{iexc} are index vectors (each without repeats; the two may share
% candidates), or matrices with one subset per row (the same number of rows), for which
% @var{J} is a column.  The evaluation runs in C on the data factored by
% @code{gfst_place_problem}.
%
% Example:
% @example
% J = gfst_place_objective (prob, [1 5 9 12], [2 7 11]);
% @end example
% @seealso{gfst_place_problem, gfst_place_points, gfst_condensed_aero}
% @end deftypefn

function [J, Qc] = gfst_place_objective (prob, imeas, iexc, varargin)
  fn = 'gfst_place_objective';
  if nargin ~= 3
    gfst_usage ('gfst_place_objective');
  end
  prob = gfst_validate_place (fn, 'prob', prob, 'objective');   % the fields the objective reads
  gfst_check (fn, 'imeas', imeas, 'real', 'finite', 'nonempty', 'integer');
  gfst_check (fn, 'iexc', iexc, 'real', 'finite', 'nonempty', 'integer');
  if isvector (imeas) && isvector (iexc)
    imeas = imeas(:)';
    iexc = iexc(:)';
  end
  if ndims (imeas) > 2 || ndims (iexc) > 2 || size (imeas, 1) ~= size (iexc, 1)
    error ('gfst:badSize', '%s: imeas and iexc must be vectors, or matrices with one subset per row (as many rows)', fn);
  end
  if isfield (prob, 'eval')
    % the objectives of gfst_place_eval (spill-over, modal, zero points)
    J = zeros (size (imeas, 1), 1);
    nc = size (prob.cand, 1);
    for s = 1:size (imeas, 1)
      for a = {'imeas', imeas(s, :); 'iexc', iexc(s, :)}'
        if any (a{2} < 1 | a{2} > nc) || numel (unique (a{2})) ~= numel (a{2})
          error ('gfst:badValue', '%s: %s must hold distinct candidate indices from 1 to %d', fn, a{1}, nc);
        end
      end
      if nargout > 1
        if size (imeas, 1) ~= 1 || ~strcmp (prob.objective, 'gaf')
          error ('gfst:badValue', '%s: the condensed force (second output) needs one subset of a problem with the ''gaf'' objective', fn);
        end
        [J(s), Qc] = prob.eval (imeas(s, :), iexc(s, :));
      else
        J(s) = prob.eval (imeas(s, :), iexc(s, :));
      end
    end
  elseif nargout > 1
    [J, Qc] = gfst_place_objective_mex (prob, double (imeas), double (iexc));
  else
    J = gfst_place_objective_mex (prob, double (imeas), double (iexc));
  end
end

%!shared fe, mdl, aero, prob
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 4, 0.01);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 5, 'nchord', 4));
%! prob = gfst_place_problem (fe, mdl, aero);

%!test
%! % w_s weighs the slope term: J falls with it; several subsets in one call
%! im = [3 10 17 24 30 33]; ie = [5 14 28];
%! p2 = prob; p2.w_s = 0;
%! J = gfst_place_objective (prob, [im; im], [ie; ie]);
%! J0 = gfst_place_objective (p2, im, ie);
%! assert (J(1), J(2));
%! assert (J0 < J(1));
%! p3 = prob; p3.w_s = 2;
%! assert (gfst_place_objective (p3, im, ie) - J(1), J(1) - J0, 1e-12 * J(1));

%!test
%! % the 'gaf' objective against gfst_condensed_aero and the modal forces, in plain Octave
%! k = [0 0.3 1]; b = 0.4;
%! pg = gfst_place_problem (fe, mdl, aero, 'objective', 'gaf', 'k', k, 'b', b, 'mach', 0.2, 'modes', [1 2 3]);
%! im = [3 10 17 24 30 33]; ie = [5 14 28];
%! [J, Qg] = gfst_place_objective (pg, im, ie);
%! Qem = gfst_condensed_aero (aero, 0.2, k, b, pg.cand(im, :), pg.cand(ie, :));
%! W = gfst_fe_interp (fe, mdl.Phi(:, 1:3), aero.control_points(:, 1:2));
%! Wl = gfst_fe_interp (fe, mdl.Phi(:, 1:3), aero.load_points(:, 1:2));
%! A = gfst_dlm (aero, 0.2, k, b);
%! e2 = 0; r2 = 0;
%! for j = 1:3
%!   Qc = pg.phi_cand(ie, :)' * Qem(:, :, j) * pg.phi_cand(im, :);
%!   Qh = Wl(1:3:end, :)' * diag (aero.area) * A(:, :, j) * (W(2:3:end, :) + 1i * k(j) / b * W(1:3:end, :));
%!   e2 = e2 + norm (Qc - Qh, 'fro') ^ 2; r2 = r2 + norm (Qh, 'fro') ^ 2;
%!   assert (Qg(:, :, j), Qc, 1e-10 * norm (Qc, 'fro'));
%!   assert (pg.gaf.Qhh(:, :, j), Qh, 1e-10 * norm (Qh, 'fro'));
%! end
%! assert (J, sqrt (e2 / r2), 1e-9 * sqrt (e2 / r2));

%!test
%! % more points reproduce the modes better; rigid planes are exact (J = 0 for a plane mode)
%! J3 = gfst_place_objective (prob, [3 17 30], [5 14 28]);
%! J9 = gfst_place_objective (prob, [1 3 6 10 14 17 24 30 33], [5 14 28]);
%! assert (J9 < J3);
%! fe2 = gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 8, 4);   % free plate
%! xyz = fe2.nodes(fe2.dof(:, 1), :);
%! mdl2.Phi = (0.2 + 0.5 * xyz(:, 1) - 0.3 * xyz(:, 2)) .* (fe2.dof(:, 2) == 1) ...
%!            + (-0.3) * (fe2.dof(:, 2) == 2) + (-0.5) * (fe2.dof(:, 2) == 3);   % w, rx = dw/dy, ry = -dw/dx
%! p = gfst_place_problem (fe2, mdl2, aero);
%! assert (gfst_place_objective (p, [3 17 30], [5 14 28]), 0, 1e-9);

%!test
%! % collinear points: the plate spline is undetermined, J = Inf
%! c = prob.cand;
%! row = find (abs (c(:, 2) - c(1, 2)) < 1e-12);
%! assert (gfst_place_objective (prob, row(1:3)', [5 14 28]), Inf);

%!error <prob must be a placement problem> gfst_place_objective (struct (), 1:3, 1:3)
%!error <needs one subset of a problem with the 'gaf' objective> [~, Q] = gfst_place_objective (prob, 1:3, [1 2 5])
%!error <imeas must hold candidate indices> gfst_place_objective (prob, [1 2 1000], 1:3)
%!error <imeas holds candidate 2 twice> gfst_place_objective (prob, [1 2 2 4], 1:3)
%!error <iexc must hold at least 3 points> gfst_place_objective (prob, 1:4, [1 2])
%!error <as many rows> gfst_place_objective (prob, [1:4; 2:5], [1 2 3])
%!error <prob.factor.Gz must have 39 x 39 \(it is 1 x 1\)> gfst_place_objective (setfield (prob, 'factor', setfield (prob.factor, 'Gz', 1)), 1:3, 1:3)
%!error <prob.w_s must not be negative> gfst_place_objective (setfield (prob, 'w_s', -1), 1:3, 1:3)
