% -*- texinfo -*-
% @deftypefn  {} {@var{fl} =} gfst_flutter_ss (@var{Mhh}, @var{Chh}, @var{Khh}, @var{rfa}, @var{V}, @var{rho}, @var{b})
% @deftypefnx {} {@var{fl} =} gfst_flutter_ss (@var{mdl}, @var{rfa}, @var{V}, @var{rho})
% @deftypefnx {} {@var{fl} =} gfst_flutter_ss (@dots{}, @var{name}, @var{value}, @dots{})
% Flutter from the eigenvalues of the aeroelastic state space built on a rational
% approximation @var{rfa} of the generalised aerodynamic forces (paper Eq. 32-33).
%
% With @code{qinf = rho V^2 / 2} and the state @code{x = [q; q'; xa]}:
% @example
% (Mhh - qinf (b/V)^2 A2) q'' + (Chh - qinf (b/V) A1) q' + (Khh - qinf A0) q = qinf D xa
% xa' = (V/b) R xa + E q'
% @end example
% (the structure closed with the @code{gfst_rfa_ss} force).  Its eigenvalues are
% computed in C (LAPACK dgeev) for each velocity; the n structural roots are
% followed from the in-vacuo ones by a linear predictor in V and a greedy
% nearest assignment (each root used once), the lag roots are left out.
% @var{rfa} must be square (n x n, from @code{gfst_rfa}).  The second form takes
% the modal model @var{mdl} of @code{gfst_modal} (fields @code{Mq}, @code{Kq}, and
% @code{Cq} if present) and b from @code{rfa.b}, set when @var{rfa} was fitted to an
% aerodynamic result (@code{gfst_rfa (res, ...)}).
%
% Options (name-value pairs):
% @table @code
% @item progress
% true: print one updating progress line over the speeds, with the time left
% (default: @code{gfst_options ('progress')})
% @end table
%
% @var{fl} has the fields of @code{gfst_flutter_pk} (@code{V, s, freq_hz, damping,
% zeta, Vf, ff, flutter_mode, divergence}), with the same damping convention
% @code{g = 2 real(s) / abs(s)}; the divergence uses @code{Q(0) = A0}.
% At the flutter point the root is on the imaginary axis, where both methods solve
% @code{det(-w^2 Mhh + i w Chh + Khh - qinf Q(i k)) = 0} with the same Q, so p-k on
% the tabulated fit and this method agree there.
% @seealso{gfst_flutter_pk, gfst_rfa, gfst_rfa_ss, gfst_plot_vg}
% @end deftypefn

function fl = gfst_flutter_ss (varargin)
  fn = 'gfst_flutter_ss';
  if nargin >= 1 && isstruct (varargin{1})   % gfst_flutter_ss (mdl, rfa, V, rho, ...)
    if nargin < 4
      gfst_usage (fn);
    end
    [Mhh, Chh, Khh] = gfst_mdl_mck (fn, varargin{1});
    [rfa, V, rho] = varargin{2:4};
    if ~isstruct (rfa) || ~isfield (rfa, 'b') || ~(rfa.b > 0)
      error ('gfst:badValue', '%s: rfa.b must be set (fit with gfst_rfa (res, ...)) or give b', fn);
    end
    b = rfa.b;
    args = varargin(5:end);
  else
    if nargin < 7
      gfst_usage (fn);
    end
    [Mhh, Chh, Khh, rfa, V, rho, b] = varargin{1:7};
    args = varargin(8:end);
  end
  o = gfst_opts (fn, struct ('progress', []), args);
  if isempty (o.progress)
    o.progress = gfst_options ('progress');   % the session default
  end
  gfst_check (fn, 'progress', o.progress, 'logical');
  gfst_check (fn, 'Mhh', Mhh, 'real', 'finite', 'square', 'nonempty');
  n = size (Mhh, 1);
  gfst_check (fn, 'Chh', Chh, 'real', 'finite', 'size', [n n]);
  gfst_check (fn, 'Khh', Khh, 'real', 'finite', 'size', [n n]);
  gfst_check (fn, 'V', V, 'real', 'finite', 'vector', 'nonempty', 'positive', 'increasing');
  gfst_check (fn, 'rho', rho, 'real', 'finite', 'scalar', 'positive');
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  rfa = gfst_validate_rfa (fn, 'rfa', rfa);
  if ~isequal (size (rfa.A0), [n n])
    error ('gfst:badSize', '%s: rfa must be %d x %d like Mhh (it is %s)', fn, n, n, mat2str (size (rfa.A0)));
  end
  r = diag (rfa.R);
  if any (r >= 0)
    error ('gfst:badValue', '%s: the lag roots (diagonal of rfa.R) must be strictly negative', fn);
  end
  V = V(:).';
  h = gfst_progress ('start', fn, numel (V), o.progress, 'speeds');
  cb = [];
  if h.on
    cb = @(i) gfst_progress ('update', h, i);
  end
  [sr, si, Vf, ff, mode] = gfst_flutter_ss_mex (full (Mhh), full (Chh), full (Khh), rfa.A0, rfa.A1, ...
                                                rfa.A2, rfa.D, rfa.E, r, V(:), rho, b, struct ('progress', cb));
  gfst_progress ('done', h);
  fl = gfst_flutter_result ('ss', complex (sr, si), V, Vf, ff, mode, Khh, rfa.A0, rho);
end

%!shared Mh, Kh, k, Q, rfa, b, rho, V
%! % Hodges and Pierce's typical section with Theodorsen forces fitted by 4 lag states
%! a = -1/5; xt = 0.1; mu = 20; r2 = 6/25; sig = 2/5;
%! b = 1; rho = 1; m = mu * pi;
%! Mh = m * [1 xt; xt r2];  Kh = m * diag ([sig^2, r2]);
%! k = [0, logspace(-3, log10 (3), 120)]';
%! Q = gfst_theodorsen (k, a);
%! rfa = gfst_rfa (k, Q, 'ms', 4, 'optimise', true, 'exact_k0', true);
%! V = linspace (0.2, 3, 141);

%!test
%! fl = gfst_flutter_ss (Mh, zeros (2), Kh, rfa, V, rho, b);
%! % p-k on the fitted forces tabulated densely: same flutter point
%! pk = gfst_flutter_pk (Mh, zeros (2), Kh, k, gfst_rfa_eval (rfa, k), V, rho, b);
%! assert (fl.Vf, pk.Vf, 1e-4 * pk.Vf);
%! assert (fl.ff, pk.ff, 1e-4 * pk.ff);
%! % and close to exact Theodorsen (published 2.184, 0.649)
%! assert (fl.Vf, 2.184, 0.01);
%! assert (2*pi*fl.ff, 0.649, 0.005);
%! % at V = Vf a root of the state matrix lies on the imaginary axis at w_f
%! qf = 0.5 * rho * fl.Vf^2;
%! Mb = Mh - qf * (b/fl.Vf)^2 * rfa.A2; Kb = Kh - qf * rfa.A0; Cb = -qf * (b/fl.Vf) * rfa.A1;
%! ns = size (rfa.R, 1);
%! A = [zeros(2), eye(2), zeros(2, ns); -Mb\Kb, -Mb\Cb, qf * (Mb\rfa.D); zeros(ns, 2), rfa.E, fl.Vf/b * rfa.R];
%! ev = eig (A);
%! assert (min (abs (ev - 2i*pi*fl.ff)) < 1e-6);
%! % a fit made exact at the p-k flutter frequency of the exact forces flutters there
%! pke = gfst_flutter_pk (Mh, zeros (2), Kh, k, Q, V, rho, b);
%! kf = 2*pi*pke.ff * b / pke.Vf;
%! g = gfst_rfa (k, Q, 'ms', 4, 'exact_k0', true, 'exact_at', kf);
%! fg = gfst_flutter_ss (Mh, zeros (2), Kh, g, V, rho, b);
%! assert (fg.Vf, pke.Vf, 1e-6 * pke.Vf);
%! assert (fg.ff, pke.ff, 1e-6 * pke.ff);
%! % divergence equals the exact one when A0 = Q(0)
%! assert (fl.divergence.V, sqrt (8), 1e-9);   % sqrt (mu r^2 / (2 (a + 1/2)))

%!test
%! % no aerodynamic coupling never flutters: diagonal structure, diagonal stable lag
%! n = 2;
%! f = struct ('A0', -diag ([1 2]), 'A1', -diag ([0.5 0.8]), 'A2', -0.1*eye (2), ...
%!             'D', diag ([0.3 0.2]), 'E', -eye (2), 'R', diag ([-0.4 -1]));
%! fl = gfst_flutter_ss (eye (2), zeros (2), diag ([10 40]), f, linspace (1, 100, 50), 1.2, 0.5);
%! assert (isnan (fl.Vf));
%! assert (all (fl.damping(:) < 0));

%!test
%! % modal model and an RFA fitted to an aerodynamic result: b from the fit
%! res = struct ('Q', Q, 'k', k, 'b', b, 'mach', 0);
%! f = gfst_rfa (res, 'ms', diag (rfa.R), 'exact_k0', true);
%! assert (f.b, b);
%! f1 = gfst_flutter_ss (struct ('Mq', Mh, 'Kq', Kh), f, V, rho);
%! f2 = gfst_flutter_ss (Mh, zeros (2), Kh, f, V, rho, b);
%! assert (f1.s, f2.s, 0);
%! assert (f1.Vf, f2.Vf, 0);

%!test
%! % 'progress': one line rewritten per speed, ending with the total time; same roots
%! out = evalc ('fl = gfst_flutter_ss (Mh, zeros (2), Kh, rfa, V(1:4), rho, b, ''progress'', true);');
%! lines = strtrim (strsplit (out, char (13)));
%! assert (lines{2}, 'gfst_flutter_ss: speeds 0/4 (0%)');
%! assert (~isempty (regexp (lines{4}, '^gfst_flutter_ss: speeds 2/4 \(50%\), about [0-9.]+ s left$', 'once')));
%! assert (~isempty (regexp (lines{end}, '^gfst_flutter_ss: speeds 4/4 \(100%\), done in [0-9.]+ s$', 'once')));
%! assert (numel (lines), 7);
%! assert (fl.s, gfst_flutter_ss (Mh, zeros (2), Kh, rfa, V(1:4), rho, b).s, 0);
%! assert (evalc ('gfst_flutter_ss (Mh, zeros (2), Kh, rfa, V(1:4), rho, b, ''progress'', false);'), '');
%! f = rfa; f.b = b;
%! out = evalc ('gfst_flutter_ss (struct (''Mq'', Mh, ''Kq'', Kh), f, V(1:3), rho, ''progress'', true);');
%! assert (~isempty (strfind (out, 'gfst_flutter_ss: speeds 3/3 (100%), done in')));

%!error <rfa.b must be set> gfst_flutter_ss (struct ('Mq', 1, 'Kq', 1), struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', -1), 1, 1)
%!error <mdl must be a modal model> gfst_flutter_ss (struct ('M', 1), struct ('A0', 1, 'b', 1), 1, 1)
%!error <rfa must be 2 x 2> gfst_flutter_ss (eye (2), zeros (2), eye (2), struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', -1), 1, 1, 1)
%!error <strictly negative> gfst_flutter_ss (1, 0, 1, struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', 0.2), 1, 1, 1)
%!error <rho must be positive> gfst_flutter_ss (1, 0, 1, struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', -1), 1, -1, 1)
%!error <progress must be true or false> gfst_flutter_ss (1, 0, 1, struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', -1), 1, 1, 1, 'progress', 2)
%!error <unknown option 'progres'> gfst_flutter_ss (1, 0, 1, struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', -1), 1, 1, 1, 'progres', true)
%!error <V must be positive> gfst_flutter_ss (1, 0, 1, struct ('A0', 1, 'A1', 1, 'A2', 1, 'D', 1, 'E', 1, 'R', -1), [-1 2], 1, 1)
