function n = gfst_bracket_steps (width, tol, maxiter)
% n = gfst_bracket_steps (width, tol, maxiter): the trials a bracket refinement of WIDTH
% expects until it is narrower than TOL, ceil (log2 (width / tol)) (bisection: the bracket
% halves per trial; a secant or regula falsi step does at least as well once the root is
% near), at most MAXITER and 0 when the bracket is already narrow enough.  The total of a
% progress line: gfst_loop_flutter's is 2 (the ends) + gfst_bracket_steps (Vhi - Vlo, tol,
% maxiter) (plus the same again for a divergence refinement).
  if ~(width > tol)
    n = 0;
    return;
  end
  % width / tol a power of two up to rounding: that many halvings, not one more
  n = min (maxiter, max (0, ceil (log2 (width / tol) - 1e-9)));
end

%!test
%! % [20, 40] m/s to 0.1 m/s: 200 = 2^7.6, 8 halvings (bisection reaches 20 / 2^8 = 0.078)
%! assert (gfst_bracket_steps (20, 0.1, 60), 8);
%! assert (20 / 2^8 <= 0.1 && 20 / 2^7 > 0.1);
%! % capped by maxiter; none for a narrow bracket
%! assert (gfst_bracket_steps (20, 1e-9 * 40, 10), 10);
%! assert (gfst_bracket_steps (0.05, 0.1, 60), 0);
%! assert (gfst_bracket_steps (0.1, 0.1, 60), 0);
%! % a power of two times tol, up to rounding, takes that many halvings; clearly over, one more
%! assert (gfst_bracket_steps (0.4, 0.1, 60), 2);
%! assert (gfst_bracket_steps (0.4 * (1 + 1e-13), 0.1, 60), 2);
%! assert (gfst_bracket_steps (0.4 * (1 - 1e-13), 0.1, 60), 2);
%! assert (gfst_bracket_steps (0.4 * (1 + 1e-6), 0.1, 60), 3);
%! % the count is what a bisection takes: simulate one on a root at 27.3 m/s
%! a = 20; b = 40; k = 0;
%! while b - a > 0.1
%!   m = (a + b) / 2;
%!   if m < 27.3, a = m; else, b = m; end
%!   k = k + 1;
%! end
%! assert (k, gfst_bracket_steps (20, 0.1, 60));
