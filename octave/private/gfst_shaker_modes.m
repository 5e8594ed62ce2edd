function sh = gfst_shaker_modes (sh)
% sh = gfst_shaker_modes (sh): the derived fields of each shaker, natural frequency f_hz
% = sqrt(k/m) / 2 pi and damping ratio zeta = c / (2 sqrt(k m)) of the moving body
% from its m, k and c.  A body without a resonance has zeta = NaN (undefined) and f_hz = Inf
% when massless (m = 0, an ideal exciter), 0 when free (k = 0, m > 0).
  for j = 1:numel (sh)
    if sh(j).m > 0 && sh(j).k > 0
      sh(j).f_hz = sqrt (sh(j).k / sh(j).m) / (2*pi);
      sh(j).zeta = sh(j).c / (2 * sqrt (sh(j).k * sh(j).m));
    elseif sh(j).m > 0
      sh(j).f_hz = 0;
      sh(j).zeta = NaN;
    else
      sh(j).f_hz = Inf;
      sh(j).zeta = NaN;
    end
  end
end

%!test
%! sh = gfst_shaker_modes (struct ('m', {0.153, 0}, 'k', {6340.5, 100}, 'c', {2.056, 1}));
%! assert (sh(1).f_hz, sqrt (6340.5 / 0.153) / (2*pi), 1e-12);
%! assert (sh(1).zeta, 2.056 / (2 * sqrt (6340.5 * 0.153)), 1e-15);
%! assert ([sh(2).f_hz, isnan(sh(2).zeta)], [Inf, true]);
%! sh = gfst_shaker_modes (struct ('m', 0.2, 'k', 0, 'c', 1));
%! assert ([sh.f_hz, isnan(sh.zeta)], [0, true]);
