% -*- texinfo -*-
% @deftypefn  {} {@var{mc} =} gfst_flutter_frf_mc (@var{f}, @var{modes}, @var{aero}, @var{V}, @var{rho}, @var{n})
% @deftypefnx {} {[@var{mc}, @var{h}] =} gfst_flutter_frf_mc (@dots{}, @var{name}, @var{value}, @dots{})
% Monte Carlo of the FRF flutter route (@code{gfst_flutter_frf}) over the errors of a
% ground test: FRF noise, point positions and identified-mode errors.
%
% The test article is described by its modes: @var{modes} has @code{freq_hz},
% @code{zeta} (scalar or per mode), @code{shape} (a function handle: @code{shape(xy)} is
% the n x n_modes matrix of mass-normalised mode displacements at the points xy, n x 2),
% @code{xy_meas} and @code{xy_exc} (the nominal points, where @var{aero} was condensed).
% Each of the @var{n} samples measures
% @example
% H(:,:,j) = Phi(xy_meas + dm) diag (1 ./ (w_r^2 - w_j^2 + 2 i zeta_r w_r w_j)) Phi(xy_exc + de)'
%            .* (1 + e),   w_r = 2 pi freq_hz (1 + dw),  zeta_r (1 + dz)
% @end example
% with normal random errors: point coordinates dm, de of standard deviation
% @code{'position_std'} (the units of xy; for 1 mm on a plate in metres, 1e-3), relative
% mode errors dw and dz of @code{'freq_std'} and @code{'zeta_std'}, and complex
% circular FRF noise e of relative standard deviation @code{'noise'} per entry and
% frequency.  Instead of @code{'noise'}, @code{'coherence'} (gamma^2 of the test) with
% @code{'averages'} n_d (the test length in records) give
% @code{noise = sqrt ((1 - gamma^2) / (2 n_d gamma^2))}, the random error of an H1
% estimate (Bendat and Piersol, Random Data, Eq. 9.73).  The flutter of every sample
% is compared with that of the error-free H (the same modes and points).
%
% Options: those above [0]; @code{'seed'} [0] (sample i draws its errors from seed + i,
% so the numbers do not depend on the order or the process); @code{'rfa'} (passed to
% @code{gfst_flutter_frf}); @code{'parallel'}: true, false or 'auto' [default: for
% n >= 8 when Octave's parallel package loads; the same numbers either way; the shape
% handle must then be an anonymous function of functions on the path); @code{'progress'}:
% a line @code{gfst_flutter_frf_mc: samples i/n (p%), about T s left} (true, false; default
% @code{gfst_options ('progress')}), per sample serially, per chunk of samples in parallel.
% With a second
% output, @var{h} is a figure (invisible) of the error histograms.
%
% Fields of @var{mc}: @code{ref} (@code{Vf}, @code{ff} of the error-free H), @code{Vf},
% @code{ff} (n x 1; NaN for a sample without flutter in the range or whose H raised an
% error), @code{err_V}, @code{err_f} (relative errors against ref), @code{failed}
% (count), @code{stats} (for err_V and err_f: @code{mean}, @code{std}, @code{p05},
% @code{p50}, @code{p95}, @code{maxabs}, over the samples that flutter), @code{noise}
% (the relative noise used), and the options.
% @seealso{gfst_flutter_frf, gfst_modal_from_test}
% @end deftypefn

function [mc, h] = gfst_flutter_frf_mc (f, modes, aero, V, rho, n, varargin)
  fn = 'gfst_flutter_frf_mc';
  if nargin < 6
    gfst_usage (fn);
  end
  o = gfst_opts (fn, struct ('noise', 0, 'coherence', [], 'averages', [], 'position_std', 0, ...
                             'freq_std', 0, 'zeta_std', 0, 'seed', 0, 'rfa', [], 'parallel', 'auto', ...
                             'progress', []), varargin);
  f = gfst_check (fn, 'f', f, 'real', 'finite', 'vector', 'positive', 'increasing');
  f = f(:).';
  n = gfst_check (fn, 'n', n, 'real', 'finite', 'scalar', 'integer', 'positive');
  if n > 1e6
    error ('gfst:outOfRange', '%s: n must be at most 1e6 samples', fn);
  end
  gfst_check (fn, 'modes', modes, 'struct');
  for fld = {'freq_hz', 'zeta', 'shape', 'xy_meas', 'xy_exc'}
    if ~isfield (modes, fld{1})
      error ('gfst:badValue', '%s: modes has no field ''%s''', fn, fld{1});
    end
  end
  w0 = 2*pi * gfst_check (fn, 'modes.freq_hz', modes.freq_hz, 'real', 'finite', 'vector', 'positive');
  w0 = w0(:);
  nr = numel (w0);
  z0 = gfst_check (fn, 'modes.zeta', modes.zeta, 'real', 'finite', 'vector', 'nonnegative');
  if isscalar (z0)
    z0 = z0 * ones (nr, 1);
  elseif numel (z0) ~= nr
    error ('gfst:badSize', '%s: modes.zeta must be a scalar or have one entry per mode (%d)', fn, nr);
  end
  z0 = z0(:);
  if ~is_function_handle (modes.shape)
    error ('gfst:badType', '%s: modes.shape must be a function handle (shape(xy): points x modes)', fn);
  end
  xm = gfst_check (fn, 'modes.xy_meas', modes.xy_meas, 'real', 'finite', 'size', [NaN 2], 'nonempty');
  xe = gfst_check (fn, 'modes.xy_exc', modes.xy_exc, 'real', 'finite', 'size', [NaN 2], 'nonempty');
  nm = size (xm, 1);
  ne = size (xe, 1);
  for key = {'noise', 'position_std', 'freq_std', 'zeta_std'}
    o.(key{1}) = gfst_check (fn, key{1}, o.(key{1}), 'real', 'finite', 'scalar', 'nonnegative');
  end
  o.seed = gfst_check (fn, 'seed', o.seed, 'real', 'scalar', 'integer', 'nonnegative');
  noise = o.noise;
  if ~isempty (o.coherence)
    g2 = gfst_check (fn, 'coherence', o.coherence, 'real', 'finite', 'scalar', 'positive');
    if g2 > 1
      error ('gfst:outOfRange', '%s: coherence (gamma^2) must lie in (0, 1]', fn);
    end
    if isempty (o.averages)
      error ('gfst:badValue', '%s: coherence needs averages (the number of records of the test)', fn);
    end
    nd = gfst_check (fn, 'averages', o.averages, 'real', 'scalar', 'integer', 'positive');
    noise = sqrt ((1 - g2) / (2 * nd * g2));   % Bendat and Piersol, Eq. 9.73
  end
  par = o.parallel;
  if ~(ischar (par) && strcmp (par, 'auto')) && ~(isscalar (par) && (islogical (par) || isnumeric (par)) && any (par == [0 1]))
    error ('gfst:badValue', '%s: parallel must be true, false or ''auto''', fn);
  end
  if ~isempty (o.progress)
    gfst_check (fn, 'progress', o.progress, 'logical');
  end
  P0m = shape_at (fn, modes.shape, xm, nr);
  P0e = shape_at (fn, modes.shape, xe, nr);
  fo = {};
  if ~isempty (o.rfa)
    fo = {'rfa', o.rfa};
  end
  nf = numel (f);
  w = 2*pi * f;
  % H of the modes (anonymous: parcellfun runs it in other processes)
  Hmod = @(Pm, Pe, wr, zr) reshape (reshape (permute (Pm, [1 3 2]) .* permute (Pe, [3 1 2]), nm * ne, nr) ...
                                    * (1 ./ (wr.^2 - w.^2 + 2i * (zr .* wr) .* w)), nm, ne, nf);
  pick = @(r) [r.Vf, r.ff];
  ref = gfst_flutter_frf (f, Hmod (P0m, P0e, w0, z0), aero, V, rho, fo{:});
  shape = modes.shape;
  fun = @(d) pick (gfst_flutter_frf (f, Hmod (shape (xm + d.dm), shape (xe + d.de), w0 .* (1 + d.dw), ...
                                                z0 .* (1 + d.dz)) .* (1 + d.e), aero, V, rho, fo{:}));
  sd = [o.position_std, o.freq_std, o.zeta_std, noise];
  draw = @(i) struct ('dm', sd(1) * randn (nm, 2), 'de', sd(1) * randn (ne, 2), 'dw', sd(2) * randn (nr, 1), ...
                      'dz', sd(3) * randn (nr, 1), ...
                      'e', sd(4) / sqrt (2) * complex (randn (nm, ne, nf), randn (nm, ne, nf)));
  out = gfst_mc_run (fun, n, o.seed, draw, par, struct ('progress', o.progress, 'label', fn));
  r = NaN (n, 2);
  for i = 1:n
    if ~isempty (out{i})
      r(i,:) = out{i};
    end
  end
  mc = struct ('ref', struct ('Vf', ref.Vf, 'ff', ref.ff), 'Vf', r(:,1), 'ff', r(:,2), ...
               'err_V', r(:,1) / ref.Vf - 1, 'err_f', r(:,2) / ref.ff - 1, 'failed', sum (isnan (r(:,1))), ...
               'stats', struct (), 'noise', noise, 'options', o);
  mc.stats.err_V = stats (mc.err_V);
  mc.stats.err_f = stats (mc.err_f);
  if nargout > 1
    h = figure ('visible', 'off');
    fs = 7;
    names = {'err_V', 'flutter speed error'; 'err_f', 'flutter frequency error'};
    for j = 1:2
      subplot (2, 1, j);
      e = 100 * mc.(names{j,1});
      e = e(~isnan (e));
      if ~isempty (e)
        hist (e, max (5, min (30, round (sqrt (numel (e))))));
      end
      s = mc.stats.(names{j,1});
      title (sprintf ('%s (%d samples): mean %.3g %%, std %.3g %%, 5-95 %% [%.3g, %.3g] %%', ...
                      names{j,2}, numel (e), 100 * [s.mean, s.std, s.p05, s.p95]), 'fontsize', fs);
      xlabel ('error (%)', 'fontsize', fs);
      ylabel ('samples', 'fontsize', fs);
      grid on;
    end
  end
end

function P = shape_at (fn, shape, xy, nr)
  P = shape (xy);
  if ~(isnumeric (P) && isreal (P) && isequal (size (P), [size(xy, 1), nr]) && all (isfinite (P(:))))
    error ('gfst:badValue', '%s: modes.shape(xy) must return a finite real %d x %d matrix (points x modes)', ...
           fn, size (xy, 1), nr);
  end
end

function s = stats (e)
  e = sort (e(~isnan (e)));
  if isempty (e)
    s = struct ('mean', NaN, 'std', NaN, 'p05', NaN, 'p50', NaN, 'p95', NaN, 'maxabs', NaN);
    return;
  end
  q = @(p) interp1 ((0:numel (e) - 1) / max (1, numel (e) - 1), e, p);
  if isscalar (e)
    q = @(p) e;
  end
  s = struct ('mean', mean (e), 'std', std (e), 'p05', q (0.05), 'p50', q (0.5), 'p95', q (0.95), ...
              'maxabs', max (abs (e)));
end

%!shared modes, aero, f, V
%! % the typical section (gfst_flutter_frf's tests) as a two-'point' article: the
%! % points are its dofs [h/b; theta], mode shapes from its eigenvectors; shape(xy)
%! % reads them off by the x coordinate (1 or 2) and moves them linearly with it
%! a = -1/5; xt = 0.1; m = 20 * pi;
%! Mh = m * [1 xt; xt 6/25];  Kh = m * diag ([0.16, 6/25]);
%! [Ph, L] = eig (Kh, Mh);
%! Ph = Ph ./ sqrt (diag (Ph' * Mh * Ph))';
%! modes = struct ('freq_hz', sqrt (diag (L)) / (2*pi), 'zeta', 0.005, ...
%!                 'shape', @(xy) interp1 ([1; 2], Ph, xy(:,1), 'linear', 'extrap'), ...
%!                 'xy_meas', [1 0; 2 0], 'xy_exc', [1 0; 2 0]);
%! k = [0, logspace(-3, log10 (3), 60)]';
%! aero = struct ('Q', gfst_theodorsen (k, a), 'k', k, 'b', 1);
%! f = (2e-3:2e-3:0.3)';
%! V = 1.8:0.1:2.6;

%!test
%! % no errors: every sample is the reference, which is p-k's flutter
%! mc = gfst_flutter_frf_mc (f, modes, aero, V, 1, 3, 'parallel', false);
%! assert (mc.err_V, zeros (3, 1), 1e-12);
%! C = modes.shape ([1 0; 2 0]);
%! Mh = inv (C * C');
%! Kh = Mh * C * diag ((2*pi * modes.freq_hz).^2) * C' * Mh;
%! Ch = Mh * C * diag (2 * 0.005 * 2*pi * modes.freq_hz) * C' * Mh;
%! pk = gfst_flutter_pk (Mh, Ch, Kh, aero.k, aero.Q, linspace (1, 3, 81), 1, 1);
%! assert (mc.ref.Vf, pk.Vf, 1e-6 * pk.Vf);
%! assert (mc.ref.ff, pk.ff, 1e-6 * pk.ff);

%!test
%! % a pure frequency error of mode 2: its known effect, sample by sample (seeded draws)
%! mc = gfst_flutter_frf_mc (f, modes, aero, V, 1, 4, 'freq_std', 0.01, 'seed', 5, 'parallel', false);
%! st = randn ('state');
%! for i = [1 3]
%!   randn ('state', 5 + i);
%!   randn (2, 2); randn (2, 2);
%!   dw = 0.01 * randn (2, 1);
%!   m2 = modes;
%!   m2.freq_hz = modes.freq_hz .* (1 + dw);
%!   r = gfst_flutter_frf_mc (f, m2, aero, V, 1, 1, 'parallel', false);
%!   assert (mc.Vf(i), r.ref.Vf, 1e-9 * r.ref.Vf);
%! end
%! randn ('state', st);
%! assert (all (abs (mc.err_V) > 1e-5) && all (abs (mc.err_V) < 0.1));
%! % the same numbers in parallel
%! mp = gfst_flutter_frf_mc (f, modes, aero, V, 1, 4, 'freq_std', 0.01, 'seed', 5, 'parallel', true);
%! assert (mp.Vf, mc.Vf);

%!test
%! % FRF noise from the coherence: its size, and the error it causes shrinks with it
%! [m1, h] = gfst_flutter_frf_mc (f, modes, aero, V, 1, 6, 'coherence', 0.98, 'averages', 50, 'parallel', false);
%! assert (m1.noise, sqrt (0.02 / (100 * 0.98)), 1e-15);
%! m2 = gfst_flutter_frf_mc (f, modes, aero, V, 1, 6, 'noise', m1.noise / 10, 'parallel', false);
%! assert (m2.stats.err_V.std < 0.3 * m1.stats.err_V.std);
%! assert (m1.failed, 0);
%! close (h);

%!test
%! % the progress line: on, it ends at "samples n/n (100%)"; off, nothing is printed
%! out = evalc ('mc = gfst_flutter_frf_mc (f, modes, aero, V, 1, 2, ''parallel'', false, ''progress'', true);');
%! assert (~isempty (strfind (out, 'gfst_flutter_frf_mc: samples 2/2 (100%), done in')));
%! assert (~isempty (strfind (out, 'gfst_flutter_frf_mc: samples 1/2 (50%)')));
%! out = evalc ('mc = gfst_flutter_frf_mc (f, modes, aero, V, 1, 2, ''parallel'', false, ''progress'', false);');
%! assert (out, '');

%!error <modes has no field 'shape'> gfst_flutter_frf_mc (f, rmfield (modes, 'shape'), aero, V, 1, 2)
%!error <modes.shape\(xy\) must return> gfst_flutter_frf_mc (f, setfield (modes, 'shape', @(xy) ones (3, 2)), aero, V, 1, 2)
%!error <coherence needs averages> gfst_flutter_frf_mc (f, modes, aero, V, 1, 2, 'coherence', 0.9)
%!error <coherence \(gamma\^2\) must lie in> gfst_flutter_frf_mc (f, modes, aero, V, 1, 2, 'coherence', 1.5, 'averages', 3)
%!error <parallel must be> gfst_flutter_frf_mc (f, modes, aero, V, 1, 2, 'parallel', 'x')
%!error <gfst_flutter_frf_mc: progress must be true or false> gfst_flutter_frf_mc (f, modes, aero, V, 1, 2, 'progress', 'yes')
