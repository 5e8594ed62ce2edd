% -*- texinfo -*-
% @deftypefn  {} {@var{res} =} gfst_flutter_frf (@var{f}, @var{H}, @var{aero}, @var{V}, @var{rho})
% @deftypefnx {} {@var{res} =} gfst_flutter_frf (@dots{}, @var{name}, @var{value}, @dots{})
% Flutter from a measured structural FRF matrix and the condensed aerodynamics, by the
% multivariable Nyquist criterion (ground flutter boundary prediction, no modal model).
%
% @var{H} (n_meas x n_exc x nf, complex) is the FRF, displacement per force, from the
% excitation points to the measurement points where @var{aero} (the result struct of
% @code{gfst_condensed_aero}: fields @code{Q}, n_exc x n_meas x nk, @code{k}, @code{b})
% was condensed, at the frequencies @var{f} (Hz, increasing, positive).  Since
% @code{f_e = q_inf Q_em z_m} and @code{z_m = H f_e}, the loop gain is
% @example
% L(w) = q_inf Q_em(k) H(w)   (n_exc x n_exc),  k = w b / V,  q_inf = rho V^2 / 2
% @end example
% and the aeroelastic system is unstable when @code{det(I - L)} encircles the origin
% (the characteristic loci, eigenvalues of L over f, encircle the critical point 1).
% For a stable structure, with @code{d = det(I - L)} real and positive at w = 0 and tending
% to 1 as w grows, the number of unstable root pairs is @code{-(arg d(inf) - arg d(0)) / 2 pi}
% (the structural poles contribute +pi per pair, the aeroelastic ones +pi if stable and
% -pi if not).  A test covers a finite band only.  The band's winding
% @code{res.winding} (-(phase change of d over the band) / 2 pi) misses what lies
% below f(1) and above f(end); that part changes continuously with V, while a locus
% crossing 1 inside the band makes the winding jump by one.  So the count is the
% rounded winding at V(1) plus the rounded jumps between neighbouring speeds: assumed
% are a phase outside the band below half a turn at V(1) (H small there, q_inf small)
% and a change of it below half a turn between neighbouring speeds.
% @code{res.closure} = winding - count is that outside part (turns); when it reaches
% half a turn with no crossing inside the band, a gfst:outOfRange error says the band
% does not cover the flutter band.  Divergence (d(0) < 0) adds half a turn.
%
% H with the shakers attached: the FRF per sensed force f_er (z_m / f_er from the force
% sensors, a multi-reference estimate) is the structure's own, and gives the ideal
% test's flutter; the coupled FRF per drive (z_m / u_c = H_s G_u, the force FRF of
% @code{gfst_force_frf} included) gives the flutter of the loop without control
% (@code{gfst_loop} 'open', u_c = f_e).
%
% Frequency refinement: H is interpolated in f by a not-a-knot cubic spline per element,
% and Q_em in k by one (as @code{gfst_flutter_pk} does) or, with the option @code{'rfa'},
% evaluated from the rational approximation (@code{gfst_rfa_eval}, as the GFST loop uses
% it); @code{res.interp} says which.  Where k = w b / V exceeds max(aero.k) (high f,
% low V) the splines extrapolate: tabulate k up to 2 pi f(end) b / V(1).  At each speed,
% d is evaluated on the measured frequencies and, where its phase changes by more than
% @code{'max_phase'} between two of them, at midpoints, halving up to @code{'max_level'}
% times.  The flutter speed is
% bracketed by the lowest speed interval where the count turns from 0 to positive; then
% Newton's method (finite-difference Jacobian) solves @code{d(w, V) = 0} for w and V
% (two real equations), from the point of least margin, to a relative step of
% @code{'tol'}; where it fails (or with @code{'refine', 'bisection'}), bisection on the
% count to @code{'tol'}, the frequency then that of the least margin (to the resolution
% of the refined frequencies).  The flutter frequency must lie inside the band
% (otherwise a gfst:outOfRange error).
%
% Options: @code{'rfa'} an RFA struct of the same condensed forces ([]: splines in k);
% @code{'refine'} ['newton'] or 'bisection';
% @code{'tol'} [1e-12]; @code{'max_phase'} [pi/6]; @code{'max_level'} [12];
% @code{'xy_meas'}, @code{'xy_exc'}: the points (n x 2) where H was measured, checked
% against fields @code{xy_meas}, @code{xy_exc} of @var{aero} when it has them (to
% @code{'point_tol'} [1e-3], in the units of the points).
%
% Fields of @var{res}: @code{V} (row), @code{f} (column, the band), @code{qinf};
% @code{Vf}, @code{ff} (Hz; NaN if no flutter in the range; also when the count is
% positive already at V(1)); @code{count} (unstable root pairs at each V),
% @code{winding}, @code{closure}; @code{margin} (smallest distance of the loci to 1 at
% each V, over the refined frequencies) and @code{margin_f} (where, Hz); @code{loci}
% (n_exc x nf x nV, eigenvalues of L on the measured frequencies, in the order of
% @code{eig}; @code{gfst_plot_nyquist} orders them into curves); @code{interp}
% ('spline' or 'rfa'); @code{refine} (struct: @code{method} 'newton' or 'bisection',
% @code{iterations}, @code{residual} |d| at the flutter point); @code{assumptions} (a sentence).
%
% Example (condensed forces @var{cond} of @code{gfst_condensed_aero}, measured @var{H} at @var{f}):
% @example
% res = gfst_flutter_frf (f, H, cond, 300:10:800, 1.225);
% gfst_plot_nyquist (res, 'V', [400 res.Vf 700]);
% @end example
% @seealso{gfst_plot_nyquist, gfst_condensed_aero, gfst_flutter_pk, gfst_modal_from_test}
% @end deftypefn

function res = gfst_flutter_frf (f, H, aero, V, rho, varargin)
  fn = 'gfst_flutter_frf';
  if nargin < 5
    gfst_usage (fn);
  end
  o = gfst_opts (fn, struct ('rfa', [], 'refine', 'newton', 'tol', 1e-12, 'max_phase', pi/6, 'max_level', 12, ...
                             'xy_meas', [], 'xy_exc', [], 'point_tol', 1e-3), varargin);
  f = gfst_check (fn, 'f', f, 'real', 'finite', 'vector', 'positive', 'increasing');
  f = f(:);
  nf = numel (f);
  if nf < 4
    error ('gfst:badSize', '%s: f must hold at least 4 frequencies', fn);
  end
  [k, Q, b] = gfst_aero_result ('unpack', fn, 'aero', aero);
  k = gfst_check (fn, 'aero.k', k, 'real', 'finite', 'vector', 'nonnegative', 'increasing');
  b = gfst_check (fn, 'aero.b', b, 'real', 'finite', 'scalar', 'positive');
  Q = gfst_check (fn, 'aero.Q', Q, 'numeric', 'finite', 'nonempty');
  k = k(:);
  if ndims (Q) > 3 || size (Q, 3) ~= numel (k)
    error ('gfst:badSize', '%s: aero.Q must be n_exc x n_meas x numel(aero.k) (%d), it is %s', ...
           fn, numel (k), mat2str (size (Q)));
  end
  ne = size (Q, 1);
  nm = size (Q, 2);
  H = gfst_check (fn, 'H', H, 'numeric', 'finite');
  if ndims (H) > 3 || size (H, 3) ~= nf
    error ('gfst:badSize', '%s: H must be n_meas x n_exc x numel(f) (%d frequencies), it is %s', ...
           fn, nf, mat2str (size (H)));
  end
  if size (H, 1) ~= nm || size (H, 2) ~= ne
    error ('gfst:badSize', ['%s: H must be n_meas x n_exc = %d x %d (aero.Q is n_exc x n_meas), it is %d x %d:', ...
                            ' H from other points than Q_em was condensed at?'], fn, nm, ne, size (H, 1), size (H, 2));
  end
  V = gfst_check (fn, 'V', V, 'real', 'finite', 'vector', 'nonempty', 'positive', 'increasing');
  V = V(:).';
  rho = gfst_check (fn, 'rho', rho, 'real', 'finite', 'scalar', 'positive');
  if ~(ischar (o.refine) && any (strcmp (o.refine, {'newton', 'bisection'})))
    error ('gfst:badValue', '%s: refine must be ''newton'' or ''bisection''', fn);
  end
  o.tol = gfst_check (fn, 'tol', o.tol, 'real', 'finite', 'scalar', 'positive');
  o.max_phase = gfst_check (fn, 'max_phase', o.max_phase, 'real', 'finite', 'scalar', 'positive');
  if o.max_phase >= pi
    error ('gfst:badValue', '%s: max_phase must be less than pi (the phase steps would be ambiguous)', fn);
  end
  o.max_level = gfst_check (fn, 'max_level', o.max_level, 'real', 'scalar', 'integer', 'nonnegative');
  o.point_tol = gfst_check (fn, 'point_tol', o.point_tol, 'real', 'finite', 'scalar', 'positive');
  o.xy_meas = check_points (fn, 'xy_meas', o.xy_meas, aero, nm, o.point_tol);
  o.xy_exc = check_points (fn, 'xy_exc', o.xy_exc, aero, ne, o.point_tol);

  % interpolants: H in f; Q_em in k (splines, or the RFA)
  ev.ppH = spline (f.', reshape (H, nm * ne, nf));
  ev.nm = nm;
  ev.ne = ne;
  ev.b = b;
  ev.rho = rho;
  if isempty (o.rfa)
    ev.ppQ = spline (k.', reshape (Q, ne * nm, numel (k)));
    ev.rfa = [];
    interp = 'spline';
  else
    rfa = gfst_validate_rfa (fn, 'rfa', o.rfa);
    if size (rfa.A0, 1) ~= ne || size (rfa.A0, 2) ~= nm
      error ('gfst:badSize', '%s: rfa must be n_exc x n_meas = %d x %d (as aero.Q), it is %d x %d', ...
             fn, ne, nm, size (rfa.A0, 1), size (rfa.A0, 2));
    end
    ev.rfa = rfa;
    interp = 'rfa';
  end

  nV = numel (V);
  res = struct ('V', V, 'f', f, 'qinf', 0.5 * rho * V.^2, 'Vf', NaN, 'ff', NaN, ...
                'count', zeros (1, nV), 'winding', zeros (1, nV), 'closure', zeros (1, nV), 'margin', zeros (1, nV), ...
                'margin_f', zeros (1, nV), 'loci', complex (zeros (ne, nf, nV)), 'interp', interp, ...
                'refine', struct ('method', '', 'iterations', 0, 'residual', NaN), ...
                'assumptions', ['the structure alone is stable; outside the band the phase of det(I - L) ', ...
                                'changes by less than half a turn at V(1) and its change between ', ...
                                'neighbouring speeds is less than half a turn']);
  Hf = reshape (H, nm, ne, nf);
  for iv = 1:nV
    [res.winding(iv), res.margin(iv), res.margin_f(iv), lam] = scan (ev, f, Hf, V(iv), o);
    res.loci(:, :, iv) = lam;
  end

  % the count by its jumps: the phase outside the band drifts with V, a locus crossing
  % 1 inside it makes the winding jump by one
  res.count = round (res.winding(1)) + [0, cumsum(round (diff (res.winding)))];
  res.closure = res.winding - res.count;
  % flutter: the lowest interval where the count turns from 0 to positive
  i = find (res.count(1:end-1) == 0 & res.count(2:end) > 0, 1);
  if isempty (i) || res.count(1) > 0
    % no crossing of 1 inside the band: if the phase outside it reaches half a turn, a
    % locus may encircle 1 out there
    j = find (abs (res.closure) >= 0.5, 1);
    if isempty (i) && ~isempty (j)
      error ('gfst:outOfRange', ['%s: at V = %g the phase of det(I - L) outside the band of H (%g to %g Hz)', ...
                                 ' reaches half a turn and no locus crosses 1 inside it: f must cover the flutter band'], ...
             fn, V(j), f(1), f(end));
    end
    return;
  end
  Va = V(i);
  Vb = V(i+1);
  t = res.margin(i) / (res.margin(i) + res.margin(i+1));
  x0 = [2*pi * (res.margin_f(i) + t * (res.margin_f(i+1) - res.margin_f(i))); Va + t * (Vb - Va)];
  ok = false;
  if strcmp (o.refine, 'newton')
    [x, ok, it, r] = newton (ev, x0, [Va Vb], 2*pi * [f(1) f(end)], o.tol);
  end
  if ok
    res.refine = struct ('method', 'newton', 'iterations', it, 'residual', r);
  else
    % bisection on the count, frequency at the least margin
    wa = res.winding(i);
    for it = 1:200
      if Vb - Va <= o.tol * Vb
        break;
      end
      Vc = 0.5 * (Va + Vb);
      c = scan (ev, f, Hf, Vc, o);
      if round (c - wa) > 0
        Vb = Vc;
      else
        Va = Vc;
      end
    end
    [~, ~, fc] = scan (ev, f, Hf, Vb, o);
    x = [2*pi * fc; 0.5 * (Va + Vb)];
    res.refine = struct ('method', 'bisection', 'iterations', it, 'residual', abs (detIL (ev, x(1), x(2))));
  end
  res.Vf = x(2);
  res.ff = x(1) / (2*pi);
  if res.ff < f(1) || res.ff > f(end)
    error ('gfst:outOfRange', ['%s: the flutter frequency (%g Hz) lies outside the band of H (%g to %g Hz):', ...
                               ' f must cover the flutter band'], fn, res.ff, f(1), f(end));
  end
end

function xy = check_points (fn, name, xy, aero, n, tol)
  if isempty (xy)
    return;
  end
  xy = gfst_check (fn, name, xy, 'real', 'finite', 'size', [n 2]);
  if isfield (aero, name)
    ref = aero.(name);
    if ~isequal (size (ref), [n 2]) || max (abs (ref(:) - xy(:))) > tol
      error ('gfst:badValue', '%s: %s must be the points where aero was condensed (aero.%s, to %g): H from the wrong points', ...
             fn, name, name, tol);
    end
  end
end

function [L, lam] = loop_gain (ev, fq, V)
  % L(:,:,j) = q_inf Q_em(k_j) H(f_j), k_j = 2 pi f_j b / V
  nq = numel (fq);
  Hq = reshape (ppval (ev.ppH, fq(:).'), ev.nm, ev.ne, nq);
  kq = 2*pi * fq(:).' * ev.b / V;
  if isempty (ev.rfa)
    Qq = reshape (ppval (ev.ppQ, kq), ev.ne, ev.nm, nq);
  else
    Qq = gfst_rfa_eval (ev.rfa, kq);
  end
  L = complex (zeros (ev.ne, ev.ne, nq));
  for j = 1:ev.nm
    L = L + Qq(:, j, :) .* Hq(j, :, :);
  end
  L = (0.5 * ev.rho * V^2) * L;
  if ~all (isfinite (L(:)))
    error ('gfst:notFinite', 'gfst_flutter_frf: the loop gain q_inf Q_em H overflows at V = %g (H, aero or V too large)', V);
  end
  if nargout > 1
    lam = complex (zeros (ev.ne, nq));
    for j = 1:nq
      lam(:, j) = eig (L(:, :, j));
    end
  end
end

function d = detIL (ev, w, V)
  L = loop_gain (ev, w / (2*pi), V);
  d = det (eye (ev.ne) - L);
end

function [wind, margin, margin_f, lam0] = scan (ev, f, Hf, V, o)
  % phase of det(I - L) over the band, refined where it turns fast
  [~, lam0] = loop_gain (ev, f, V);
  fq = f;
  lam = lam0;
  d = prod (1 - lam, 1);
  for lev = 1:o.max_level
    dphi = angle (d(2:end) ./ d(1:end-1));
    fast = find (abs (dphi) > o.max_phase);
    if isempty (fast)
      break;
    end
    fm = 0.5 * (fq(fast) + fq(fast + 1));
    [~, lm] = loop_gain (ev, fm, V);
    [fq, order] = sort ([fq; fm(:)]);
    lam = [lam, lm];
    lam = lam(:, order);
    d = prod (1 - lam, 1);
  end
  if ~all (isfinite (d))
    error ('gfst:notFinite', 'gfst_flutter_frf: det(I - q_inf Q_em H) overflows at V = %g (H, aero or V too large)', V);
  end
  wind = -sum (angle (d(2:end) ./ d(1:end-1))) / (2*pi);
  dist = min (abs (lam - 1), [], 1);
  [margin, j] = min (dist);
  margin_f = fq(j);
end

function [x, ok, it, r] = newton (ev, x, Vb, wb, tol)
  % d(w, V) = 0 in two real unknowns; central differences for the Jacobian
  ok = false;
  r = NaN;
  width = Vb(2) - Vb(1);
  for it = 1:60
    d = detIL (ev, x(1), x(2));
    h = 1e-6 * x;
    Jw = (detIL (ev, x(1) + h(1), x(2)) - detIL (ev, x(1) - h(1), x(2))) / (2 * h(1));
    JV = (detIL (ev, x(1), x(2) + h(2)) - detIL (ev, x(1), x(2) - h(2))) / (2 * h(2));
    J = [real(Jw) real(JV); imag(Jw) imag(JV)];
    if rcond (J) < 1e-14
      return;
    end
    dx = -J \ [real(d); imag(d)];
    x = x + dx;
    if ~all (isfinite (x)) || x(2) < Vb(1) - width || x(2) > Vb(2) + width || x(1) <= 0
      return;
    end
    if all (abs (dx) <= tol * abs (x))
      r = abs (detIL (ev, x(1), x(2)));
      % the root must lie in the bracket (to the tolerance) for the count to agree
      ok = x(2) >= Vb(1) * (1 - 1e-9) && x(2) <= Vb(2) * (1 + 1e-9);
      return;
    end
  end
end

%!shared Mh, Ch, Kh, Q, k, b, rho, f, H, aero
%! % Hodges and Pierce's typical section (as in gfst_flutter_pk's tests), light damping;
%! % dofs [h/b; theta] stand for the points, H = (-w^2 M + i w C + K)^-1
%! a = -1/5; e = -1/10; mu = 20; r2 = 6/25; sig = 2/5; xt = e - a;
%! b = 1; rho = 1; m = mu * pi * rho * b^2;
%! Mh = m * [1 xt; xt r2];  Kh = m * diag ([sig^2, r2]);  Ch = 0.01 * Kh;
%! k = [0, logspace(-3, log10 (3), 80)]';
%! Q = b^2 * gfst_theodorsen (k, a);
%! aero = struct ('Q', Q, 'k', k, 'b', b);
%! f = (1e-3:1e-3:0.3)';
%! H = zeros (2, 2, numel (f));
%! for j = 1:numel (f)
%!   w = 2*pi * f(j);
%!   H(:,:,j) = inv (-w^2 * Mh + 1i*w * Ch + Kh);
%! end

%!test
%! % the FRF route equals p-k on the same structure and Theodorsen forces
%! pk = gfst_flutter_pk (Mh, Ch, Kh, k, Q, linspace (0.2, 3, 141), rho, b);
%! r = gfst_flutter_frf (f, H, aero, 1.5:0.1:3, rho);
%! assert (r.Vf, pk.Vf, 1e-6 * pk.Vf);
%! assert (r.ff, pk.ff, 1e-6 * pk.ff);
%! assert (r.refine.method, 'newton');
%! assert (r.interp, 'spline');
%! % one unstable pair above flutter, none below; the margin closes at flutter
%! assert (r.count, double (r.V > r.Vf));
%! [~, i] = min (abs (r.V - r.Vf));
%! assert (r.margin(i) < 0.05 && all (r.margin([1 end]) > 0.1));
%! % the flutter point is a root of the flutter determinant on the axis (an independent check)
%! w = 2*pi * r.ff;
%! Qf = b^2 * gfst_theodorsen (w * b / r.Vf, -1/5);
%! F = -w^2 * Mh + 1i*w * Ch + Kh - 0.5 * rho * r.Vf^2 * Qf;
%! assert (abs (det (F)) / det (Kh) < 1e-6);
%! % the loci are the eigenvalues of q_inf Q_em H on the measured frequencies
%! j = 100;
%! kj = 2*pi * f(j) * b / r.V(4);
%! Lj = r.qinf(4) * b^2 * gfst_theodorsen (kj, -1/5) * H(:,:,j);
%! assert (sort (r.loci(:, j, 4)), sort (eig (Lj)), 1e-6 * max (abs (eig (Lj))));

%!test
%! % a speed grid with a speed a hair's breadth either side of flutter (the count's rounding)
%! r0 = gfst_flutter_frf (f, H, aero, 1.5:0.1:3, rho);
%! for d = [-1e-9 1e-9]
%!   r = gfst_flutter_frf (f, H, aero, [2 r0.Vf * (1 + d) 2.5], rho);
%!   assert (r.Vf, r0.Vf, 1e-9 * r0.Vf);
%!   assert (r.count, [0, d > 0, 1]);
%! end

%!test
%! % bisection on the count finds the same speed
%! r0 = gfst_flutter_frf (f, H, aero, 1.5:0.1:3, rho);
%! r = gfst_flutter_frf (f, H, aero, 1.5:0.1:3, rho, 'refine', 'bisection');
%! assert (r.refine.method, 'bisection');
%! assert (r.Vf, r0.Vf, 1e-9 * r0.Vf);
%! assert (r.ff, r0.ff, 1e-3);

%!test
%! % the RFA route: Q_em(ik) from a rational approximation of the same forces
%! rfa = gfst_rfa (k, Q, 'roger', [-0.2 -0.8]);
%! r = gfst_flutter_frf (f, H, aero, 1.5:0.1:3, rho, 'rfa', rfa);
%! assert (r.interp, 'rfa');
%! fl = gfst_flutter_ss (Mh, Ch, Kh, rfa, [1.5 3], rho, b);
%! assert (r.Vf, fl.Vf, 1e-5 * fl.Vf);
%! assert (r.ff, fl.ff, 1e-5 * fl.ff);

%!error <gfst_flutter_frf: H must be n_meas x n_exc x numel> gfst_flutter_frf (f, H(:,:,1:10), aero, 1:3, 1)
%!error <H from other points> gfst_flutter_frf (f, H(1,:,:), aero, 1:3, 1)
%!error <f must be strictly increasing> gfst_flutter_frf (flipud (f), H, aero, 1:3, 1)
%!error <aero must be an aerodynamic result> gfst_flutter_frf (f, H, 1, 1:3, 1)
%!error <f must cover the flutter band> gfst_flutter_frf (f(1:95), H(:,:,1:95), aero, 1.5:0.1:3, rho)
%!error <H from the wrong points> gfst_flutter_frf (f, H, setfield (aero, 'xy_meas', [0 0; 1 0]), 1:3, 1, 'xy_meas', [0 0; 0.9 0])
%!error <rfa must be n_exc x n_meas> gfst_flutter_frf (f, H, aero, 1:3, 1, 'rfa', gfst_rfa (k, Q(1,:,:), 'roger', -0.2))
%!error <refine must be> gfst_flutter_frf (f, H, aero, 1:3, 1, 'refine', 'x')
%!error <max_phase must be less than pi> gfst_flutter_frf (f, H, aero, 1:3, 1, 'max_phase', 4)
