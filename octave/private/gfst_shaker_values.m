function gfst_shaker_values (fn, a, m, k, c, gain, fa)
% gfst_shaker_values (fn, a, m, k, c, gain, fa): the signs gfst_shaker requires of
% shaker parameters (fields of A, or the arguments themselves when A is empty);
% gfst:badValue naming the field.  m = 0 (an ideal, massless exciter) and k = 0 (a free
% moving body) are allowed: gfst_shaker_modes gives their f_hz and zeta by convention.
  if ~isempty (a)
    a = [a '.'];
  end
  gfst_check (fn, [a 'm'], m, 'nonnegative');
  gfst_check (fn, [a 'k'], k, 'nonnegative');
  gfst_check (fn, [a 'c'], c, 'nonnegative');
  gfst_check (fn, [a 'gain'], gain, 'positive');
  gfst_check (fn, [a 'fa'], fa, 'nonnegative');
end
