function gfst_check_points (fn, name, xy)
% gfst_check_points (fn, name, xy): XY must be n x 2 (or n x 3), one row (x, y[, z]) per
% point; points given as the columns of a 2 x n or 3 x n array are named as such.
  gfst_check (fn, name, xy, 'real', 'finite', 'nonsparse');
  if ndims (xy) > 2 || size (xy, 2) < 2
    error ('gfst:badSize', '%s: %s must be n x 2, one row (x, y) per point (it is %s)', fn, name, ...
           strjoin (arrayfun (@num2str, size (xy), 'UniformOutput', false), ' x '));
  end
  if size (xy, 1) <= 3 && size (xy, 2) > 3
    error ('gfst:badSize', '%s: %s must be n x 2, one row (x, y) per point (it is %d x %d: transpose it)', ...
           fn, name, size (xy, 1), size (xy, 2));
  end
end

%!error <f: xy_meas must be n x 2, one row \(x, y\) per point \(it is 2 x 5: transpose it\)> gfst_check_points ('f', 'xy_meas', ones (2, 5))
%!error <f: xy must be n x 2, one row \(x, y\) per point \(it is 4 x 1\)> gfst_check_points ('f', 'xy', ones (4, 1))
%!error <xy must be finite> gfst_check_points ('f', 'xy', [1 NaN; 2 3])
%!test
%! gfst_check_points ('f', 'xy', [0 0; 1 0; 0 1]);
%! gfst_check_points ('f', 'xy', [0 0 0; 1 0 0; 0 1 0; 1 1 0]);
