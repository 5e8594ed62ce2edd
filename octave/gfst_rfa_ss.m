% -*- texinfo -*-
% @deftypefn {} {@var{S} =} gfst_rfa_ss (@var{rfa}, @var{V}, @var{b}, @var{qinf})
% State space of a rational aerodynamic approximation at velocity @var{V}
% (paper Eq. 33): the force @code{f = qinf Q(p) z} with @code{p = s b / V}.
%
% With @code{p = s b/V}, @code{A1 p z = A1 (b/V) zdot} and
% @code{A2 p^2 z = A2 (b/V)^2 zddot}; the lag states @code{x = (I p - R)^-1 E p z}
% obey @code{xdot = (V/b) R x + E zdot}.  Hence, with inputs
% @code{u = [z; zdot; zddot]} (3 nc) and output the force f (nr):
% @example
% A = (V/b) R,   B = [0, E, 0],   C = qinf D,
% D = qinf [A0, (b/V) A1, (b/V)^2 A2].
% @end example
% Its frequency response to @code{u = [I; i w I; -w^2 I] z} equals
% @code{qinf * gfst_rfa_eval (rfa, w b / V)}.  Besides the fields below, @code{ny} (nr),
% @code{inputs} (@code{z1.., zdot1.., zddot1..}) and @code{outputs} (@code{f1..}).
%
% @var{S} has fields @code{A, B, C, D}, and @code{V, b, qinf, nz} (nc).
% @seealso{gfst_rfa, gfst_flutter_ss}
% @end deftypefn

function S = gfst_rfa_ss (rfa, V, b, qinf)
  fn = 'gfst_rfa_ss';
  if nargin ~= 4
    gfst_usage ('gfst_rfa_ss');
  end
  gfst_rfa_eval (rfa, []);   % validates the struct
  gfst_check (fn, 'V', V, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'qinf', qinf, 'real', 'finite', 'scalar', 'nonnegative');
  [S.A, S.B, S.C, S.D] = gfst_rfa_mex ('ss', rfa.A0, rfa.A1, rfa.A2, rfa.D, rfa.E, ...
                                           diag (rfa.R), V, b, qinf);
  [nr, nc] = size (rfa.A0);
  S.V = V;
  S.b = b;
  S.qinf = qinf;
  S.nz = nc;
  S.ny = nr;
  S.inputs = [arrayfun(@(i) sprintf ('z%d', i), 1:nc, 'UniformOutput', false), ...
               arrayfun(@(i) sprintf ('zdot%d', i), 1:nc, 'UniformOutput', false), ...
               arrayfun(@(i) sprintf ('zddot%d', i), 1:nc, 'UniformOutput', false)]';
  S.outputs = arrayfun (@(i) sprintf ('f%d', i), (1:nr)', 'UniformOutput', false);
end

%!test
%! % frequency response of the state space equals qinf * Qfit at k = w b / V
%! k = linspace (0, 2, 21)';
%! Q = zeros (2, 3, 21);
%! for j = 1:21
%!   p = 1i*k(j);
%!   Q(:,:,j) = [1 2 0; -1 0.5 3] + p*[0.1 0 0.2; 0.3 -0.1 0] + p^2*[0 0.1 0; 0.05 0 0] + ...
%!              [1; 2] * [0.5 -1 0.3] * p / (p + 0.3) + [0.4; -1] * [1 1 -2] * p / (p + 1.1);
%! end
%! rfa = gfst_rfa (k, Q, 'ms', [-0.3; -1.1]);
%! V = 80; b = 0.5; qinf = 1500;
%! S = gfst_rfa_ss (rfa, V, b, qinf);
%! w = [0.5 10 37 150 400];
%! for j = 1:numel (w)
%!   s = 1i*w(j);
%!   H = S.C * ((s*eye (size (S.A)) - S.A) \ S.B) + S.D;
%!   G = H * [eye(3); s*eye(3); s^2*eye(3)];
%!   assert (G, qinf * gfst_rfa_eval (rfa, w(j)*b/V), 1e-9 * qinf);
%! end
%! assert (S.inputs([1 4 9])', {'z1', 'zdot1', 'zddot3'});
%! assert (S.outputs', {'f1', 'f2'});
%! % Roger's form through the same realisation
%! g = gfst_rfa (k, Q, 'roger', [-0.3; -1.1]);
%! Sg = gfst_rfa_ss (g, V, b, qinf);
%! s = 1i*55;
%! H = Sg.C * ((s*eye (size (Sg.A)) - Sg.A) \ Sg.B) + Sg.D;
%! assert (H * [eye(3); s*eye(3); s^2*eye(3)], qinf * gfst_rfa_eval (g, 55*b/V), 1e-9*qinf);

%!error <V must be positive> gfst_rfa_ss (struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', -1), -3, 1, 1)
%!error <strictly negative> gfst_rfa_ss (struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', 0.5), 3, 1, 1)
%!error <rfa must be a struct> gfst_rfa_ss (3, 3, 1, 1)
