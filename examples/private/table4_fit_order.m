function [fit, q] = table4_fit_order (f, H, band, orders, rms_max)
% [fit, q] = table4_fit_order (f, H, band, orders, rms_max): the lowest order of
% ORDERS whose fit of the measured FRF H meets RMS_MAX (relative RMS error in BAND)
% with a stable decoupling controller: a rule that uses the test data only, never
% the loop.  Without one, the best-fitting order with a stable controller.
  best = [];
  for q = orders
    fit = gfst_tf_fit (f, H, band, q);
    c = gfst_ctrl_decoupling (fit);
    if ~c.stable
      continue;
    end
    if fit.rms <= rms_max
      return;
    end
    if isempty (best) || fit.rms < best.rms
      best = fit;
      qb = q;
    end
  end
  if isempty (best)
    error ('table4_fit_order: no order of %s gives a stable controller', mat2str (orders));
  end
  fit = best;
  q = qb;
end
