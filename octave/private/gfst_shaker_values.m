function gfst_shaker_values (fn, a, m, k, c, gain, fa)
% gfst_shaker_values (fn, a, m, k, c, gain, fa): the signs gfst_shaker requires of
% shaker parameters (fields of A, or the arguments themselves when A is empty);
% gfst:badValue naming the field.  A moving body has mass and a suspension: m and k
% positive, so that f_hz and zeta are defined.
  if ~isempty (a)
    a = [a '.'];
  end
  gfst_check (fn, [a 'm'], m, 'positive');
  gfst_check (fn, [a 'k'], k, 'positive');
  gfst_check (fn, [a 'c'], c, 'nonnegative');
  gfst_check (fn, [a 'gain'], gain, 'positive');
  gfst_check (fn, [a 'fa'], fa, 'nonnegative');
end
