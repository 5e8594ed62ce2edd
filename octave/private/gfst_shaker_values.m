function gfst_shaker_values (fn, a, m, k, c, gain, fa)
% gfst_shaker_values (fn, a, m, k, c, gain, fa): the signs gfst_shaker requires of
% shaker parameters (fields of A); gfst:badValue naming the field.
  gfst_check (fn, [a '.m'], m, 'nonnegative');
  gfst_check (fn, [a '.k'], k, 'nonnegative');
  gfst_check (fn, [a '.c'], c, 'nonnegative');
  gfst_check (fn, [a '.gain'], gain, 'positive');
  gfst_check (fn, [a '.fa'], fa, 'nonnegative');
end
