% -*- texinfo -*-
% @deftypefn  {} {[@var{P1}, @var{P2}, @var{S1}, @var{S2}] =} gfst_dlm_kernel (@var{x0}, @var{y0}, @var{z0}, @var{gr}, @var{gs}, @var{mach}, @var{kr})
% @deftypefnx {} {[@dots{}] =} gfst_dlm_kernel (@dots{}, @var{impl})
% Kernel numerators of the doublet-lattice method, in plain Octave (vectorised).
%
% For receiver-minus-sender offsets (@var{x0}, @var{y0}, @var{z0}) (arrays of one size),
% receiver and sender dihedrals @var{gr}, @var{gs} (radians), Mach number @var{mach} and
% @var{kr} = omega / V (= k / b), returns the oscillatory increments of the planar and
% non-planar numerators of Rodden, Taylor and McIntosh (J. Aircraft 35(5), 1998):
% @code{P1 = (K1 exp(-i kr x0) - K10) T1}, @code{P2 = (K2 exp(-i kr x0) - K20) T2}, and their
% steady parts @code{S1 = K10 T1}, @code{S2 = K20 T2}.  The AIC entry is
% @code{-dx/(8 pi) * integral (K / r1^2 ...)} over the doublet line (see @code{gfst_dlm}).
%
% @var{impl}: 'desmarais' (default; 12-term approximation of the kernel integrals I1, I2,
% Desmarais 1982), 'laschka' (11 terms, 1963), 'quad' (I1, I2 by adaptive quadrature: slow,
% for validation) or 'c' (the C kernel that @code{gfst_dlm} uses, Desmarais).
% @seealso{gfst_dlm}
% @end deftypefn

function [P1, P2, S1, S2] = gfst_dlm_kernel (x0, y0, z0, gr, gs, mach, kr, impl)
  fn = 'gfst_dlm_kernel';
  if nargin < 7 || nargin > 8
    gfst_usage ('gfst_dlm_kernel');
  end
  if nargin < 8
    impl = 'desmarais';
  end
  gfst_check (fn, 'x0', x0, 'real', 'finite');
  gfst_check (fn, 'y0', y0, 'real', 'finite', 'size', size (x0));
  gfst_check (fn, 'z0', z0, 'real', 'finite', 'size', size (x0));
  gfst_check (fn, 'gr', gr, 'real', 'finite', 'scalar');
  gfst_check (fn, 'gs', gs, 'real', 'finite', 'scalar');
  gfst_check (fn, 'mach', mach, 'real', 'finite', 'scalar', 'nonnegative');
  if mach >= 1
    error ('gfst:outOfRange', '%s: mach must be below 1', fn);
  end
  gfst_check (fn, 'kr', kr, 'real', 'finite', 'scalar', 'nonnegative');
  gfst_check (fn, 'impl', impl, 'string');
  r0 = sqrt (x0(:).^2 + y0(:).^2 + z0(:).^2);
  if any (r0 == 0)
    error ('gfst:badValue', '%s: (x0, y0, z0) must not be (0, 0, 0): the kernel is singular on the sending point (offset %d)', ...
           fn, find (r0 == 0, 1));
  end
  % exp(-i kr x0) and the kernel integrals lose every digit far beyond the DLM's
  % range (a box must be short against the wavelength 2 pi / kr)
  if kr * max (r0) > 1e8
    error ('gfst:outOfRange', '%s: kr * distance must not exceed 1e8 (it is %g): the kernel has no accurate value there', ...
           fn, kr * max (r0));
  end
  if strcmpi (impl, 'c')
    [P1, P2] = gfst_dlm_kernel_mex (x0, y0, z0, gr, gs, mach, kr, 0);
    P1 = reshape (P1, size (x0));
    P2 = reshape (P2, size (x0));
    if nargout < 3
      return
    end
  end
  b2 = 1 - mach^2;
  r1 = sqrt (y0.^2 + z0.^2);
  R = sqrt (x0.^2 + b2 * r1.^2);
  T1 = cos (gr - gs) * ones (size (x0));
  T2 = (z0 * cos (gr) - y0 * sin (gr)) .* (z0 * cos (gs) - y0 * sin (gs));
  S1 = (-1 - x0 ./ R) .* T1;
  S2 = (2 + x0 ./ R .* (2 + b2 * r1.^2 ./ R.^2)) .* T2;
  if strcmpi (impl, 'c')
    return
  end
  u1 = (mach * R - x0) ./ (b2 * r1);
  k1 = kr * r1;
  switch lower (impl)
    case 'desmarais'
      [I1, I2] = integrals (u1, k1, 1);
    case 'laschka'
      [I1, I2] = integrals (u1, k1, 2);
    case 'quad'
      I1 = zeros (size (u1)); I2 = I1;
      for n = 1:numel (u1)
        [I1(n), I2(n)] = quad_integrals (u1(n), k1(n));
      end
    otherwise
      error ('gfst:badValue', '%s: impl must be desmarais, laschka, quad or c', fn);
  end
  s = sqrt (1 + u1.^2);
  E = exp (-1i * k1 .* u1);
  mr = mach * r1 ./ R;
  K1 = -I1 - mr .* E ./ s;
  K2 = 3 * I2 + 1i * k1 .* mr.^2 .* E ./ s ...
       + mr .* ((1 + u1.^2) .* b2 .* r1.^2 ./ R.^2 + 2 + mach * r1 .* u1 ./ R) .* E ./ s.^3;
  ex = exp (-1i * kr * x0);
  P1 = (K1 .* ex) .* T1 - S1;
  P2 = (K2 .* ex) .* T2 - S2;
  % on the doublet line itself (r1 = 0): the limits K1 -> -2 (x0 > 0) or 0
  on = (r1 <= 1e-12 * abs (x0));
  P1(on) = 2 * (1 - ex(on)) .* T1(on) .* (x0(on) > 0);
  P2(on) = 0;
  gfst_finite_out (fn, 'P1', P1);
  gfst_finite_out (fn, 'P2', P2);
end

function [I1, I2] = integrals (u1, k1, which)
  % I1 = int_u1^inf e^(-i k1 u) (1+u^2)^(-3/2) du, I2 likewise with power -5/2
  neg = u1 < 0;
  u = abs (u1);
  [a1, a2] = positive (u, k1, which);
  [z1, z2] = positive (zeros (size (u)), k1, which);
  I1 = a1; I2 = a2;
  I1(neg) = 2 * real (z1(neg)) - conj (a1(neg));
  I2(neg) = 2 * real (z2(neg)) - conj (a2(neg));
end

function [I1, I2] = positive (u, k1, which)
  if which == 1
    % Desmarais (1982), 12 terms, p_n = b 2^n
    a = [0.000319759140, -0.000055461471, 0.002726074362, 0.005749551566, 0.031455895072, ...
         0.106031126212, 0.406838011567, 0.798112357155, -0.417749229098, 0.077480713894, ...
         -0.012677284771, 0.001787032960];
    p = 0.009054814793 * 2 .^ (1:12);
  else
    % Laschka (1963), 11 terms, p_n = 0.372 n
    a = [0.24186198, -2.7918027, 24.991079, -111.59196, 271.43549, -305.75288, -41.18363, ...
         545.98537, -644.78155, 328.72755, -64.279511];
    p = 0.372 * (1:11);
  end
  u = u(:); k = k1(:);
  q = p.^2 + k.^2;
  w = a .* exp (-u * p);
  I0 = sum (w ./ q .* (p - 1i * k), 2);
  J0 = sum (w ./ q.^2 .* (p.^2 - k.^2 + u .* p .* q - 1i * k .* (2 * p + u .* q)), 2);
  s = sqrt (1 + u.^2);
  f = 1 - u ./ s;
  E = exp (-1i * k .* u);
  I1 = reshape (E .* (f - 1i * k .* I0), size (k1));
  I2 = reshape (E .* ((2 + 1i * k .* u) .* f - u ./ s.^3 - 1i * k .* I0 + k.^2 .* J0) / 3, size (k1));
end

function [I1, I2] = quad_integrals (u1, k1)
  % u = tan(t): finite range, integrand e^(-i k1 tan t) cos(t)^(1 or 3)
  t0 = atan (u1);
  o = {'AbsTol', 1e-12, 'RelTol', 1e-10};
  ws = warning ('off', 'all');
  I1 = integral (@(t) exp (-1i * k1 * tan (t)) .* cos (t), t0, pi/2, o{:});
  I2 = integral (@(t) exp (-1i * k1 * tan (t)) .* cos (t).^3, t0, pi/2, o{:});
  warning (ws);
end

%!test
%! % the C kernel and this one agree to round-off (same formulas, independent code)
%! x0 = [1.3 -0.7 2 0.5 -3 4]; y0 = [0.4 0.8 -1.5 0.05 2 0]; z0 = [0.3 -0.2 0.7 0.1 0.5 0];
%! for M = [0 0.5 0.85]
%!   [a1, a2] = gfst_dlm_kernel (x0, y0, z0, 0.2, -0.3, M, 1.7);
%!   [c1, c2] = gfst_dlm_kernel (x0, y0, z0, 0.2, -0.3, M, 1.7, 'c');
%!   assert (c1, a1, 1e-12 * max (abs (a1)));
%!   assert (c2, a2, 1e-12 * max (abs (a2)));
%! end

%!test
%! % the exponential approximations against quadrature of I1, I2 (Desmarais is the closer)
%! x0 = [1.3 -0.7 2 0.5 -3]; y0 = [0.4 0.8 -1.5 0.05 2]; z0 = [0.3 -0.2 0.7 0.1 0.5];
%! [q1, q2] = gfst_dlm_kernel (x0, y0, z0, 0.2, -0.3, 0.6, 1.2, 'quad');
%! [d1, d2] = gfst_dlm_kernel (x0, y0, z0, 0.2, -0.3, 0.6, 1.2);
%! [l1, l2] = gfst_dlm_kernel (x0, y0, z0, 0.2, -0.3, 0.6, 1.2, 'laschka');
%! assert (max (abs (d1 - q1)) < 2e-4 * max (abs (q1)));
%! assert (max (abs (d2 - q2)) < 2e-4 * max (abs (q2)));
%! assert (max (abs (l1 - q1)) < 3e-3 * max (abs (q1)));
%! assert (max (abs (l2 - q2)) < 3e-3 * max (abs (q2)));

%!test
%! % steady limit: the increments vanish at kr = 0, and P ~ kr for small kr
%! x0 = [1 -2 0.3]; y0 = [0.5 0.1 -1]; z0 = [0.2 0.4 0];
%! [p1, p2] = gfst_dlm_kernel (x0, y0, z0, 0.1, 0.3, 0.4, 0);
%! assert (abs ([p1 p2]), zeros (1, 6), 1e-12);
%! [p1, p2] = gfst_dlm_kernel (x0, y0, z0, 0.1, 0.3, 0.4, 1e-6);
%! assert (max (abs ([p1 p2])) < 1e-5);

%!error <y0 must be> gfst_dlm_kernel (1, [1 2], 1, 0, 0, 0, 1)
%!error <mach must be below 1> gfst_dlm_kernel (1, 1, 1, 0, 0, 1.2, 1)
%!error <impl must be> gfst_dlm_kernel (1, 1, 1, 0, 0, 0, 1, 'foo')
%!error <must not be \(0, 0, 0\)> gfst_dlm_kernel ([0 1], [0 0], [0 0], 0, 0, 0.5, 1)
%!error <kr \* distance must not exceed> gfst_dlm_kernel (1, 0.5, 0, 0, 0, 0.5, 1e308)

