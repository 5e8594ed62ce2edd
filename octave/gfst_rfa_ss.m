% -*- texinfo -*-
% @deftypefn  {} {@var{S} =} gfst_rfa_ss (@var{rfa}, @var{V}, @var{b}, @var{qinf})
% @deftypefnx {} {@var{S} =} gfst_rfa_ss (@var{rfa}, @var{V})
% @deftypefnx {} {@var{S} =} gfst_rfa_ss (@var{rfa}, @var{V}, 'rho', @var{rho})
% State space of a rational aerodynamic approximation at velocity @var{V} (m/s)
% (paper Eq. 33): the force @code{f = qinf Q(p) z} with @code{p = s b / V}.
%
% @var{b} (m) is the reference semichord of the fit; omitted or empty, it is
% @code{rfa.b} (set by @code{gfst_rfa} from its aerodynamic result).  @var{qinf}
% (Pa) is the dynamic pressure; omitted, it is @code{rho V^2 / 2} with the option
% @code{'rho'} (kg/m^3), and without @code{'rho'} it is 1: @var{S} is then the
% force per unit dynamic pressure, like @code{Q} itself.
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

function S = gfst_rfa_ss (rfa, V, varargin)
  fn = 'gfst_rfa_ss';
  if nargin < 2
    gfst_usage ('gfst_rfa_ss');
  end
  b = [];
  qinf = [];
  if numel (varargin) >= 1 && ~ischar (varargin{1})
    b = varargin{1};
    varargin(1) = [];
    if numel (varargin) >= 1 && ~ischar (varargin{1})
      qinf = varargin{1};
      varargin(1) = [];
    end
  end
  if mod (numel (varargin), 2) ~= 0
    gfst_usage (fn, varargin);
  end
  opt = gfst_opts (fn, struct ('rho', []), varargin);
  rfa = gfst_validate_rfa (fn, 'rfa', rfa);
  gfst_check (fn, 'V', V, 'real', 'finite', 'scalar', 'positive');
  if isempty (b)
    if ~isfield (rfa, 'b') || isempty (rfa.b)
      error ('gfst:badValue', '%s: b (the reference semichord, m) must be given: rfa has no b', fn);
    end
    b = rfa.b;
  end
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  if isempty (qinf)
    if isempty (opt.rho)
      qinf = 1;
    else
      gfst_check (fn, 'rho', opt.rho, 'real', 'finite', 'scalar', 'positive');
      qinf = 0.5 * opt.rho * V^2;
    end
  elseif ~isempty (opt.rho)
    error ('gfst:badValue', '%s: give qinf or ''rho'', not both', fn);
  end
  gfst_check (fn, 'qinf', qinf, 'real', 'finite', 'scalar', 'nonnegative');
  [S.A, S.B, S.C, S.D] = gfst_rfa_mex ('ss', rfa.A0, rfa.A1, rfa.A2, rfa.D, rfa.E, ...
                                           diag (rfa.R), V, b, qinf);
  gfst_finite_out (fn, 'S.D', S.D);
  gfst_finite_out (fn, 'S.C', S.C);
  gfst_finite_out (fn, 'S.A', S.A);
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
%!error <rfa must be the struct returned by gfst_rfa> gfst_rfa_ss (3, 3, 1, 1)
%!test
%! % b from rfa.b, qinf = 1 by default, or rho V^2 / 2 with 'rho'
%! k = [0 0.1 0.3 0.6 1]';
%! Q = zeros (1, 1, 5);
%! for j = 1:5
%!   p = 1i*k(j);
%!   Q(1,1,j) = 2 + 0.5*p + 0.1*p^2 + 0.7*p/(p + 0.2);
%! end
%! rfa = gfst_rfa (struct ('Q', Q, 'k', k, 'b', 0.4, 'mach', 0), 'roger', -0.2);
%! assert (rfa.b, 0.4);
%! S1 = gfst_rfa_ss (rfa, 50);
%! S2 = gfst_rfa_ss (rfa, 50, 0.4, 1);
%! assert ([S1.b S1.qinf], [0.4 1]);
%! assert (S1.D, S2.D, 1e-15);
%! S3 = gfst_rfa_ss (rfa, 50, 'rho', 1.2);
%! assert (S3.qinf, 0.5 * 1.2 * 50^2, 1e-12);
%! assert (S3.D, S3.qinf * S2.D, 1e-12 * S3.qinf);
%! S4 = gfst_rfa_ss (rfa, 50, [], 700);
%! assert ([S4.b S4.qinf], [0.4 700]);
%!error <b \(the reference semichord, m\) must be given> gfst_rfa_ss (setfield (gfst_rfa ((0:3)', ones (1, 1, 4), 'roger', -0.5), 'b', []), 50)
%!error <give qinf or 'rho', not both> gfst_rfa_ss (gfst_rfa ((0:3)', ones (1, 1, 4), 'roger', -0.5), 50, 1, 2, 'rho', 1.2)
%!error <option 'rho' needs a value> gfst_rfa_ss (gfst_rfa ((0:3)', ones (1, 1, 4), 'roger', -0.5), 50, 1, 2, 'rho')
