function r = gfst_loop_real_growth(t, z, t0)
% Growth rate r (1/s) of the record z(t) when a real (non-oscillating) root dominates
% it late, NaN when it oscillates: the part of gfst_loop_growth (t >= t0 + 0.1 (tf -
% t0), its second half; for a record that ends before t0 (stopped at an overflow) its
% second half) keeps one sign throughout, and r is the least-squares slope of log |z|
% there.  A divergence (a real root > 0) gives r > 0; a free response whose slowest
% real root outlives its oscillations gives r < 0.
  t = t(:);
  z = z(:);
  dt = t(2) - t(1);
  tf = t(end);
  if tf > t0 + 4 * dt
    seg = t >= t0 + 0.1 * (tf - t0) - dt / 2;
  else
    seg = true(size(t));
  end
  ts = t(seg);
  y = z(seg);
  h = ts >= ts(1) + 0.5 * (ts(end) - ts(1)) - dt / 2;
  y = y(h);
  th = ts(h);
  r = NaN;
  if numel(y) < 4 || ~(all(y > 0) || all(y < 0))
    return;
  end
  p = polyfit(th - th(1), log(abs(y)), 1);
  r = p(1);
end

%!test
%! t = (0:20000)' * 1e-4;
%! % a divergence under a decaying oscillation, and a slowly decaying real root
%! for s = [3 0.2 -0.5]
%!   z = 2e-3 * exp (s * t) + 1e-3 * exp (-15 * t) .* sin (2*pi*40*t);
%!   assert (gfst_loop_real_growth (t, z, 0.2), s, 1e-3);
%! end
%! % an oscillation dominates: NaN
%! assert (isnan (gfst_loop_real_growth (t, 1e-3 * exp (0.2 * t) + exp (2 * t) .* sin (2*pi*40*t), 0.2)));
%! % a record stopped before the end of the burst (an overflow): its second half
%! ts = t(1:500);
%! assert (gfst_loop_real_growth (ts, -exp (500 * ts) .* (1 + 0.01 * sin (2*pi*50*ts)), 0.2), 500, 1);
