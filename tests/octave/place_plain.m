function J = place_plain (cand, xy_cp, xy_lp, phi_cand, phi_cp, phi_cpx, phi_lp, w_s, imeas, iexc)
% J = place_plain (...): the placement objective of gfst_place_objective in plain Octave
% for the subsets in the rows of imeas and iexc: splines from the chosen candidates to
% the control points (values, streamwise slopes) and load points (gfst_spline_ips), and
%   J = sum_i ||G_m phi_i(meas) - phi_i(cp)||^2 / ||phi_i(cp)||^2
%       + w_s ||G_m' phi_i(meas) - phi_i'(cp)||^2 / ||phi_i'(cp)||^2
%       + ||G_e phi_i(exc) - phi_i(lp)||^2 / ||phi_i(lp)||^2,
% and J = Inf where a spline is undetermined (collinear or coincident points).
  nz = sum (phi_cp .^ 2);
  nx = sum (phi_cpx .^ 2);
  ne = sum (phi_lp .^ 2);
  J = zeros (rows (imeas), 1);
  for s = 1:rows (imeas)
    im = imeas(s, :);
    ie = iexc(s, :);
    try
      [Gm, Gmx] = gfst_spline_ips (cand(im, :), xy_cp);
      Ge = gfst_spline_ips (cand(ie, :), xy_lp);
    catch
      J(s) = Inf;
      continue;
    end
    J(s) = sum (sum ((Gm * phi_cand(im, :) - phi_cp) .^ 2) ./ nz ...
                + w_s * sum ((Gmx * phi_cand(im, :) - phi_cpx) .^ 2) ./ nx ...
                + sum ((Ge * phi_cand(ie, :) - phi_lp) .^ 2) ./ ne);
  end
end
