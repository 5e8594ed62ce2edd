function [A, B, C, D] = gfst_pade_ss(T, N, n)
% State space of the order-N Pade approximation of exp(-s T), for n channels
% (block diagonal): controllable canonical form in x = s T, then A = a / T,
% B = b / T (coefficients of order 1 instead of T^-N).
%   exp(-s T) ~ sum_k (-1)^k c_k (s T)^k / sum_k c_k (s T)^k,
%   c_k = (2N - k)! N! / ((2N)! k! (N - k)!)   (e.g. Golub & Van Loan, Matrix
%   Computations, sec. 9.3, the [N/N] Pade approximant of the exponential).
  k = 0:N;
  c = exp(gammaln(2*N - k + 1) + gammaln(N + 1) - gammaln(2*N + 1) - gammaln(k + 1) - gammaln(N - k + 1));
  den = fliplr(c);                 % descending powers of x
  num = fliplr((-1).^k .* c);
  num = num / den(1);
  den = den / den(1);
  d0 = num(1);
  r = num(2:end) - d0 * den(2:end);
  a = [-den(2:end); eye(N - 1, N)];
  b = [1; zeros(N - 1, 1)];
  A = kron(eye(n), a / T);
  B = kron(eye(n), b / T);
  C = kron(eye(n), r);
  D = d0 * eye(n);
end

%!test
%! % against exp(-s T) at low frequency, and the all-pass magnitude 1
%! T = 2e-3;
%! [A, B, C, D] = gfst_pade_ss (T, 4, 1);
%! H = @(f) C * ((2i*pi*f*eye (4) - A) \ B) + D;
%! assert (abs (H (200)), 1, 1e-12);
%! assert (H (1), exp (-2i*pi*1*T), 1e-14);
%! % [4/4] error ~ (4!)^2 / (8! 9!) (w T)^9 = 2e-10 at 50 Hz
%! assert (abs (H (50) - exp (-2i*pi*50*T)) < 1e-9);
%! assert (abs (H (50) - exp (-2i*pi*50*T)) > 1e-11);
%! [A, B, C, D] = gfst_pade_ss (T, 2, 3);
%! assert (size (A), [6 6]);
%! assert (D, eye (3));
