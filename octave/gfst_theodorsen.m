% -*- texinfo -*-
% @deftypefn {} {@var{Q} =} gfst_theodorsen (@var{k}, @var{a})
% @deftypefnx {} {[@var{Q}, @var{Ck}] =} gfst_theodorsen (@var{k}, @var{a})
% Theodorsen's unsteady aerodynamic matrix of a pitch-plunge typical section.
%
% Degrees of freedom @code{z = [h/b; theta]}: plunge h (positive down) over the
% semi-chord b, and pitch theta (nose up) about the elastic axis at @var{a}
% semi-chords behind mid-chord.  For harmonic motion at reduced frequency
% @code{k = w b / U} the generalised forces (per unit span) are
% @example
% [-L*b; M_ea] = qinf * b^2 * Q(k) * z,    qinf = rho U^2 / 2,
% @end example
% with the lift L positive up and the moment M_ea about the elastic axis
% positive nose up, so that @code{Q} has the sign convention of
% @code{gfst_flutter_pk} (structure @code{M q'' + C q' + K q = qinf Q q}):
% use @code{Qhh = b^2 * Q} with the structural matrices of @code{z}.
%
% @var{k} is a vector of reduced frequencies (>= 0); @var{Q} is 2 x 2 x numel(k)
% complex.  @var{Ck} is Theodorsen's function
% @code{C(k) = H1(k) / (H1(k) + i H0(k))} (Hankel functions of the second kind,
% @code{besselh}); @code{C(0) = 1}.
%
% Source: the classical Theodorsen lift and moment, e.g. Hodges and Pierce,
% Introduction to Structural Dynamics and Aeroelasticity, ch. 5.
% @seealso{gfst_flutter_pk, gfst_rfa}
% @end deftypefn

function [Q, Ck] = gfst_theodorsen (k, a, varargin)
  fn = 'gfst_theodorsen';
  if nargin ~= 2
    gfst_usage ('gfst_theodorsen');
  end
  gfst_check (fn, 'k', k, 'real', 'finite', 'nonempty', 'vector', 'nonnegative');
  gfst_check (fn, 'a', a, 'real', 'finite', 'scalar');
  k = k(:).';
  Ck = ones (size (k));
  nz = k > 0;
  H1 = besselh (1, 2, k(nz));
  H0 = besselh (0, 2, k(nz));
  Ck(nz) = H1 ./ (H1 + 1i * H0);
  ik = 1i * k;
  % circulatory part: 2 pi C(k) times the 3/4-chord downwash [i k, 1 + (1/2 - a) i k]
  Q = zeros (2, 2, numel (k));
  Q(1,1,:) = 2*pi * k.^2 - 4*pi * Ck .* ik;
  Q(1,2,:) = -2*pi * (ik + a * k.^2) - 4*pi * Ck .* (1 + (0.5 - a) * ik);
  Q(2,1,:) = -2*pi * a * k.^2 + 4*pi * (a + 0.5) * Ck .* ik;
  Q(2,2,:) = 2*pi * ((1/8 + a^2) * k.^2 - (0.5 - a) * ik) + 4*pi * (a + 0.5) * Ck .* (1 + (0.5 - a) * ik);
  Ck = Ck(:);
  gfst_finite_out (fn, 'Q', Q);
end

%!test
%! % quasi-steady limit: lift slope 2 pi, moment about the elastic axis (a + 1/2) b L
%! [Q, C0] = gfst_theodorsen (0, -0.2);
%! assert (C0, 1);
%! assert (Q, [0, -4*pi; 0, 4*pi*0.3], 1e-14);

%!test
%! % published values of C(k) (Theodorsen 1935 tables): C(0.1) = 0.8319 - 0.1723i,
%! % C(0.5) = 0.5979 - 0.1507i, C(1) = 0.5394 - 0.1003i; C -> 1/2 for large k
%! [~, C] = gfst_theodorsen ([0.1 0.5 1 200], 0);
%! assert (C(1:3), [0.8319 - 0.1723i; 0.5979 - 0.1507i; 0.5394 - 0.1003i], 2e-4);
%! assert (C(4), 0.5, 2e-3);

%!test
%! % elastic axis at the quarter chord (a = -1/2): the circulatory lift acts there, so
%! % the moment about it has no C(k) term (apparent mass and pitch-rate terms only)
%! k = [0.05 0.3 1.2];
%! Q = gfst_theodorsen (k, -0.5);
%! assert (squeeze (Q(2,1,:)).', pi * k.^2, 1e-13);
%! assert (squeeze (Q(2,2,:)).', 2*pi * (3/8 * k.^2 - 1i * k), 1e-13);

%!error <k must not be negative> gfst_theodorsen (-0.1, 0)
%!error <a must be a scalar> gfst_theodorsen (0.1, [0 1])
