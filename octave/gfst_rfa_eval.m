% -*- texinfo -*-
% @deftypefn {} {@var{Qfit} =} gfst_rfa_eval (@var{rfa}, @var{k})
% Evaluate a rational approximation from @code{gfst_rfa} at reduced frequencies
% @var{k}: @code{Qfit(:,:,j) = A0 + A1 p + A2 p^2 + D (I p - R)^-1 E p} with
% @code{p = i k(j)}.  @var{Qfit} is nr x nc x numel(k).
% @seealso{gfst_rfa, gfst_rfa_ss}
% @end deftypefn

function Qfit = gfst_rfa_eval (rfa, k, varargin)
  fn = 'gfst_rfa_eval';
  if nargin ~= 2
    gfst_usage ('gfst_rfa_eval');
  end
  rfa = gfst_validate_rfa (fn, 'rfa', rfa);
  k = gfst_numeric (fn, 'k', k);
  gfst_check (fn, 'k', k, 'real', 'finite', 'vector');
  Qfit = gfst_rfa_mex ('eval', rfa.A0, rfa.A1, rfa.A2, rfa.D, rfa.E, diag (rfa.R), k);
  gfst_finite_out (fn, 'Qfit', Qfit);
end

%!test
%! % one lag: A0 + A1 p + A2 p^2 + d e p / (p - r) by hand
%! f = struct ('A0', 2, 'A1', 0.5, 'A2', -0.1, 'D', 3, 'E', 0.25, 'R', -0.4);
%! k = [0 0.3 2];
%! p = 1i * k;
%! assert (squeeze (gfst_rfa_eval (f, k)).', 2 + 0.5*p - 0.1*p.^2 + 0.75*p./(p + 0.4), 1e-14);

%!test
%! % rectangular 1 x 2, no lag states
%! f = struct ('A0', [1 2], 'A1', [0 1], 'A2', [0 0], 'D', zeros (1,0), 'E', zeros (0,2), 'R', zeros (0,0));
%! assert (gfst_rfa_eval (f, 2), [1, 2 + 2i]);

%!error <rfa has no field> gfst_rfa_eval (struct ('A0', 1), 0.1)
%!error <inconsistent sizes> gfst_rfa_eval (struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', [1 1], 'E', 1, 'R', -1), 0.1)
