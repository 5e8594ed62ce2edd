function p = phase_match (p, f, p_ref, f_ref, f0)
% p = phase_match (p, f, p_ref, f_ref, f0): the unwrapped phase p (deg) over f shifted by
% the multiple of 360 deg that brings it closest to the reference p_ref (over f_ref) at
% f0, so that curves that agree are drawn on top of each other, not 360 deg apart.
  d = interp1 (f_ref(:), p_ref(:), f0) - interp1 (f(:), p(:), f0);
  p = p + 360 * round (d / 360);
end
