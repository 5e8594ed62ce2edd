function [Ad, Bd] = gfst_zoh (A, B, T)
% [Ad, Bd] = gfst_zoh (A, B, T): zero-order-hold discretisation of x' = A x + B u at the
% sample time T > 0, Ad = exp (A T), Bd = int_0^T exp (A t) dt B, from
% exp ([A B; 0 0] T) = [Ad Bd; 0 I] (Van Loan 1978).  The one implementation is C's
% gfst_lsim_zoh (src/lsim.c), through gfst_dlsim_mex; the callers check A, B and T.
% A first-order hold is the zero-order hold of an augmented system (gfst_ss_simulate).
  nx = size (A, 1);
  nu = size (B, 2);
  if nx == 0
    Ad = zeros (0, 0);
    Bd = zeros (0, nu);
    return;
  end
  [Ad, Bd] = gfst_dlsim_mex ('zoh', full (double (A)), full (double (reshape (B, nx, nu))), double (T));
end

%!test
%! % against Octave's expm of the augmented matrix: 6 states (a lightly damped pair, a
%! % stiff pole, a coupled block), 2 inputs
%! A = [0 1 0 0 0 0; -400 -0.8 0 0 0 0; 0 0 -2e3 0 0 0; 0 0 0 -1 5 0; 0 0 0 -5 -1 0.3; 1 0 0 0 0 -0.1];
%! B = [0 0; 1 0; 3 0; 0 1; 0 0; 0.5 -2];
%! T = 1 / 2048;
%! [Ad, Bd] = gfst_zoh (A, B, T);
%! E = expm ([A, B; zeros(2, 8)] * T);
%! assert (norm (Ad - E(1:6, 1:6), 1) / norm (E(1:6, 1:6), 1) < 1e-12);
%! assert (norm (Bd - E(1:6, 7:8), 1) / norm (E(1:6, 7:8), 1) < 1e-12);
%! % a longer step (scaling and squaring at work)
%! [Ad, Bd] = gfst_zoh (A, B, 0.3);
%! E = expm ([A, B; zeros(2, 8)] * 0.3);
%! assert (norm ([Ad, Bd] - E(1:6, :), 1) / norm (E(1:6, :), 1) < 1e-12);

%!test
%! % closed form of a first-order lag x' = -a x + b u: Ad = e^(-aT), Bd = b (1 - e^(-aT)) / a
%! for a = [1e-3, 0.7, 30]
%!   b = 2.5; T = 0.05;
%!   [Ad, Bd] = gfst_zoh (-a, b, T);
%!   assert (Ad, exp (-a * T), 1e-15);
%!   assert (Bd, b * (-expm1 (-a * T)) / a, 1e-14 * abs (Bd));
%! end
%! % the double integrator: Ad = [1 T; 0 1], Bd = [T^2/2; T]
%! [Ad, Bd] = gfst_zoh ([0 1; 0 0], [0; 1], 0.1);
%! assert (Ad, [1 0.1; 0 1], 1e-15);
%! assert (Bd, [0.005; 0.1], 1e-15);

%!test
%! % no inputs, and no states
%! [Ad, Bd] = gfst_zoh ([-1 0; 0 -2], zeros (2, 0), 0.5);
%! assert (Ad, diag (exp ([-0.5 -1])), 1e-15);
%! assert (size (Bd), [2 0]);
%! [Ad, Bd] = gfst_zoh (zeros (0), zeros (0, 3), 0.5);
%! assert (size (Ad), [0 0]);
%! assert (size (Bd), [0 3]);
%!error <sample time must be positive> gfst_zoh (-1, 1, 0)
%!error <gfst_zoh: A has a NaN or Inf value> gfst_zoh (NaN, 1, 0.1)
