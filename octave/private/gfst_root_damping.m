function [g, zeta] = gfst_root_damping (s)
% Damping of roots s (rad/s), elementwise: g = 2 real(s) ./ abs(s) (= -2 zeta, positive
% when unstable) and the damping ratio zeta = -real(s) ./ abs(s); both 0 at s = 0.
% The one definition of the flutter results (C: gfst_flutter_damping).
  a = abs (s);
  a(a == 0) = 1;
  g = 2 * real (s) ./ a;
  zeta = -real (s) ./ a;
end

%!test
%! s = [-0.1 + 2i, 0, 3, -1i, -4];
%! [g, zeta] = gfst_root_damping (s);
%! assert (g, [-0.2 / abs(s(1)), 0, 2, 0, -2], 1e-15);
%! assert (zeta, -g / 2, 1e-15);
%! % a lightly damped mode: zeta = c / (2 sqrt (k m)) for m x'' + c x' + k x = 0
%! m = 2; c = 0.3; k = 50;
%! r = roots ([m c k]);
%! [~, z] = gfst_root_damping (r);
%! assert (z, c / (2 * sqrt (k * m)) * [1; 1], 1e-14);
