function [J, Qc] = gfst_place_eval (d, im, ie)
% [J, Qc] = gfst_place_eval (d, im, ie): the placement objectives that gfst_place_problem
% evaluates in Octave (prob.eval = @(im, ie) gfst_place_eval (d, im, ie)): 'spillover' for
% any interpolation, 'gaf' for the modal one and for splines with zero points.  im, ie:
% candidate indices.  d: interp, objective, cand, phi (candidates x modes: the kept ones
% first, then the higher ones of the spill-over check), K, Ke (columns of phi kept on the
% sensor and the shaker side), w (a weight per column), w_s, interpolation options io, the
% aero points xy_cp, xy_lp, the modes there (phi_cp, phi_cpx, phi_lp), and for 'gaf' T
% (nbox x nbox x nk: diag (area) A_j), k, b and Qhh.  J = Inf for an undetermined spline.
  fn = 'gfst_place_objective';
  Qc = [];
  if strcmp (d.interp, 'modal')
    % G phi = phi_aero(:, K) pinv (phi_S(:, K)) phi_S: expanded amplitudes of every mode
    Ym = pinv (d.phi(im, d.K)) * d.phi(im, :);
    Ye = pinv (d.phi(ie, d.Ke)) * d.phi(ie, :);
    Zm = d.phi_cp(:, d.K) * Ym;
    Zx = d.phi_cpx(:, d.K) * Ym;
    Ze = d.phi_lp(:, d.Ke) * Ye;
  else
    try
      [Gm, Gmx, Ge] = gfst_cond_interp (fn, d.io, d.cand(im, :), d.cand(ie, :), d.xy_cp, d.xy_lp);
    catch e
      if strcmp (e.identifier, 'gfst:badValue') && ~isempty (strfind (e.message, 'undetermined'))
        J = Inf;
        return;
      end
      rethrow (e);
    end
    Zm = Gm * d.phi(im, :);
    Zx = Gmx * d.phi(im, :);
    Ze = Ge * d.phi(ie, :);
  end
  if strcmp (d.objective, 'spillover')
    % sum over modes of (omega_1/omega_j)^2 times the relative interpolation errors; the
    % modal expansion cannot represent a mode it does not keep, so its target there is
    % zero (the truncated structure): what counts is the mode aliased onto the kept ones
    Tm = d.phi_cp; Tx = d.phi_cpx; Te = d.phi_lp;
    if strcmp (d.interp, 'modal')
      out = true (1, size (d.phi, 2));
      out(d.K) = false;
      Tm(:, out) = 0;
      Tx(:, out) = 0;
      out = true (1, size (d.phi, 2));
      out(d.Ke) = false;
      Te(:, out) = 0;
    end
    rel = @(Z, T, P) sum ((Z - T).^2, 1) ./ sum (P.^2, 1);
    e = rel (Zm, Tm, d.phi_cp) + d.w_s * rel (Zx, Tx, d.phi_cpx) + rel (Ze, Te, d.phi_lp);
    J = sum (d.w.^2 .* e);
  else
    K = d.K;
    nk = numel (d.k);
    Qc = zeros (numel (K), numel (K), nk);
    for j = 1:nk
      Qc(:, :, j) = Ze(:, K).' * d.T(:, :, j) * (Zx(:, K) + 1i * d.k(j) / d.b * Zm(:, K));
    end
    J = sqrt (sum (abs (Qc(:) - d.Qhh(:)).^2) / sum (abs (d.Qhh(:)).^2));
  end
  if ~isfinite (J)
    J = Inf;
  end
end
