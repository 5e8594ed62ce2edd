% -*- texinfo -*-
% @deftypefn {} {@var{id} =} gfst_shaker_identify (@var{t}, @var{y_free}, @var{y_mass}, @var{dm})
% @deftypefnx {} {@var{id} =} gfst_shaker_identify (@dots{}, 'skip', @var{nskip})
% Identify a shaker's moving body (mass, stiffness, damping) from two free-decay records.
%
% The paper's procedure (section 3.1.2): hold and release the excitation rod and record
% the amplifier's back-EMF (proportional to the moving body's velocity), once as it is
% (@var{y_free}) and once with an added mass @var{dm} [kg] on the rod (@var{y_mass}).
% Each record is fitted with a damped sinusoid plus offset,
% @code{y = a exp(-sigma t) cos(wd t + phi) + y0}: a matrix-pencil estimate (SVD of the
% Hankel matrix) refined by Levenberg-Marquardt on all samples (in C).  Leading samples of
% the release transient whose residual exceeds six robust standard deviations are dropped
% and the fit repeated, unless @var{nskip} fixes how many to leave out.
%
% @var{t} is the common uniformly sampled time vector [s], or a cell @code{@{t_free, t_mass@}}
% when the records differ.  With @code{f = sqrt(sigma^2 + wd^2)/(2 pi)} the undamped natural
% frequencies, the paper's Eq. 26-28 give
% @code{m = dm/((f1/f2)^2 - 1)}, @code{k = m (2 pi f1)^2}, @code{c = 2 zeta1 sqrt(k m)}.
%
% The struct @var{id} has fields:
% @table @code
% @item m, k, c
% moving mass [kg], stiffness [N/m], damping [N s/m]
% @item f1, f2
% undamped natural frequencies without and with @var{dm} [Hz]
% @item zeta, zeta2
% damping ratios without and with @var{dm}
% @item c_mass
% damping from the second record, @code{2 zeta2 sqrt(k (m + dm))}: a consistency check on @code{c}
% @item fit
% 1 x 2 struct array of the two fits (@code{f_hz, zeta, fd_hz, sigma, amplitude, phase,
% offset, rms_residual, snr_db, skip, iterations})
% @item resid
% rms residuals of the two fits; @code{resid_free}, @code{resid_mass}: the residual
% @code{y - fit} at every sample
% @item shaker
% the shaker model, as built by @code{gfst_shaker (m, k, c)}
% @end table
%
% A record that is too short (under 16 samples or 3 periods), holds no oscillation above
% its noise, does not decay to half its amplitude, or an added mass that does not lower
% the frequency raises a @code{gfst:} error.
%
% Example:
% @example
% id = gfst_shaker_identify (t, emf_free, emf_mass, 0.100);
% sh = id.shaker;
% @end example
% @seealso{gfst_shaker, gfst_sscs}
% @end deftypefn

function id = gfst_shaker_identify (t, y_free, y_mass, dm, varargin)
  fn = 'gfst_shaker_identify';
  if nargin < 4 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_shaker_identify', varargin);
  end
  o = gfst_opts (fn, struct ('skip', -1), varargin);   % -1: chosen from the record
  skip = o.skip;
  if ~(isnumeric (skip) && isscalar (skip) && skip == -1)
    skip = gfst_check (fn, 'skip', skip, 'real', 'scalar', 'integer', 'nonnegative');
  end
  if iscell (t)
    if numel (t) ~= 2
      error ('gfst:badSize', '%s: t must be a vector or a cell of two vectors', fn);
    end
    t1 = t{1};
    t2 = t{2};
  else
    t1 = t;
    t2 = t;
  end
  gfst_check (fn, 't', t1, 'real', 'finite', 'vector', 'nonempty');
  gfst_check (fn, 't', t2, 'real', 'finite', 'vector', 'nonempty');
  gfst_check (fn, 'y_free', y_free, 'real', 'finite', 'vector', 'numel', numel (t1));
  gfst_check (fn, 'y_mass', y_mass, 'real', 'finite', 'vector', 'numel', numel (t2));
  gfst_check (fn, 'dm', dm, 'real', 'finite', 'scalar', 'positive');

  [fit1, r1] = fit_record (fn, 'y_free', t1, y_free, skip);
  [fit2, r2] = fit_record (fn, 'y_mass', t2, y_mass, skip);
  f1 = fit1.f_hz;
  f2 = fit2.f_hz;
  if ~(f2 < f1)
    error ('gfst:badValue', ...
           '%s: y_mass must oscillate slower than y_free (f2 = %.5g Hz, f1 = %.5g Hz): the added mass must lower the natural frequency', ...
           fn, f2, f1);
  end
  [m, k, c] = gfst_decay_fit_mex ('shaker', f1, f2, fit1.zeta, dm);   % Eq. 26, 28

  id.m = m;
  id.k = k;
  id.c = c;
  id.f1 = f1;
  id.f2 = f2;
  id.zeta = fit1.zeta;
  id.zeta2 = fit2.zeta;
  id.c_mass = 2 * fit2.zeta * sqrt (k * (m + dm));
  id.fit = [fit1, fit2];
  id.resid = [fit1.rms_residual, fit2.rms_residual];
  id.resid_free = reshape (r1, size (y_free));
  id.resid_mass = reshape (r2, size (y_mass));
  gfst_finite_out (fn, 'the identified m, k, c', [m k c]);
  if ~(m > 0 && k > 0)
    error ('gfst:badValue', '%s: the identified mass or stiffness is not positive (m = %g, k = %g): check t, the records and dm', ...
           fn, m, k);
  end
  id.shaker = gfst_shaker (m, k, c);
end

function [fit, r] = fit_record (fn, name, t, y, skip)
  try
    [fit, r] = gfst_decay_fit_mex (t(:), y(:), skip);
  catch err
    % the C message names "y"; say which record (and drop the MEX file's name)
    msg = regexprep (err.message, '^gfst_\w+_mex: ', '');
    msg = strrep (msg, 'the record', ['the record ' name]);
    msg = strrep (msg, ': y ', [': ' name ' ']);
    error (err.identifier, '%s', msg);
  end
end

%!function y = synth (m, k, c, t, snr, seed)
%! % back-EMF ~ velocity of an SDOF released from rest at x0 = 1 mm, an offset of
%! % 0.2 V and white noise snr dB below the oscillation's power
%! wn = sqrt (k / m); z = c / (2 * sqrt (k * m)); wd = wn * sqrt (1 - z^2);
%! v = -1e-3 * wn / sqrt (1 - z^2) * exp (-z * wn * t) .* sin (wd * t);
%! randn ('state', seed);
%! y = v + 0.2 + randn (size (t)) * sqrt (mean (v.^2)) * 10^(-snr/20);
%!endfunction

%!shared tab1
%! % Table 1 of the paper: TIRA S511-M and TIRA TV 51110-M
%! tab1 = [0.153 6340.5 2.056; 0.238 8439.8 3.048];

%!test
%! % both shakers, 30 and 40 dB SNR, offset, 4 leading samples of release transient
%! fs = 2048; t = (0:1/fs:1.5)';
%! dm = 0.100;
%! for s = 1:2
%!   for snr = [30 40]
%!     m = tab1(s,1); k = tab1(s,2); c = tab1(s,3);
%!     y1 = synth (m, k, c, t, snr, 10*s + snr);
%!     y2 = synth (m + dm, k, c, t, snr, 20*s + snr);
%!     y1(1:4) = [3 -2 4 1] * max (abs (y1));
%!     id = gfst_shaker_identify (t, y1, y2, dm);
%!     assert (abs (id.m / m - 1) < 0.01);
%!     assert (abs (id.k / k - 1) < 0.01);
%!     assert (abs (id.c / c - 1) < 0.05);
%!     assert (abs (id.c_mass / c - 1) < 0.05);
%!     assert (id.fit(1).skip >= 4 && id.fit(1).skip <= 6);
%!     assert (id.f1, sqrt (k/m) / (2*pi), 2e-3 * id.f1);
%!     assert ([id.shaker.m id.shaker.k id.shaker.c], [id.m id.k id.c]);
%!     assert (numel (id.resid_free), numel (t));
%!     % residual rms is the noise level: the fit leaves only noise
%!     sig = sqrt (mean ((y2 - mean (y2)).^2));
%!     assert (id.resid(2) / sig, 10^(-snr/20), 0.3 * 10^(-snr/20));
%!   end
%! end

%!test
%! % noise-free: the fit is exact (Eq. 26-28 round trip)
%! fs = 5000; t = (0:1/fs:1)';
%! m = 0.238; k = 8439.8; c = 3.048; dm = 0.05;
%! id = gfst_shaker_identify (t, synth (m, k, c, t, Inf, 1), synth (m+dm, k, c, t, Inf, 1), dm, 'skip', 0);
%! assert (id.m, m, 1e-8 * m);
%! assert (id.k, k, 1e-8 * k);
%! assert (id.c, c, 1e-7 * c);
%! assert (id.zeta, c / (2*sqrt (k*m)), 1e-9);
%! assert (max (abs (id.resid_free)) < 1e-8 * max (abs (synth (m, k, c, t, Inf, 1))));

%!test
%! % records of different lengths and rates, as a cell of time vectors
%! m = 0.153; k = 6340.5; c = 2.056; dm = 0.2;
%! ta = (0:1/2000:1.2)'; tb = (0:1/3000:2)';
%! id = gfst_shaker_identify ({ta, tb}, synth (m, k, c, ta, 40, 3), synth (m+dm, k, c, tb, 40, 4), dm);
%! assert (abs (id.m / m - 1) < 0.01 && abs (id.k / k - 1) < 0.01 && abs (id.c / c - 1) < 0.05);

%!error <too short> gfst_shaker_identify ((0:9)'/1000, randn (10,1), randn (10,1), 0.1)
%!error <record y_free is too short: it spans> ...
%! t = (0:1/2048:0.05)'; gfst_shaker_identify (t, sin (2*pi*32*t) .* exp (-t), sin (2*pi*25*t), 0.1)
%!error <y_free does not decay> ...
%! t = (0:1/2048:1)'; gfst_shaker_identify (t, sin (2*pi*32*t + 0.3), sin (2*pi*25*t), 0.1)
%!error <added mass must lower> ...
%! t = (0:1/2048:1)'; gfst_shaker_identify (t, exp (-5*t) .* sin (2*pi*25*t), exp (-5*t) .* sin (2*pi*32*t), 0.1)
%!error <y_mass holds no damped oscillation> ...
%! t = (0:1/2048:1)'; gfst_shaker_identify (t, exp (-5*t) .* sin (2*pi*30*t), exp (-8*t), 0.1)
%!error <y_free holds no damped oscillation above the noise> ...
%! t = (0:1/2048:1)'; randn ('state', 1); gfst_shaker_identify (t, randn (size (t)), exp (-5*t) .* sin (2*pi*25*t), 0.1)
%!error id=gfst:badValue ...
%! t = (0:1/2048:1)'; gfst_shaker_identify (t, exp (-5*t) .* sin (2*pi*25*t), exp (-5*t) .* sin (2*pi*32*t), 0.1)
%!error <dm must be positive> gfst_shaker_identify ((0:99)', zeros (100,1), zeros (100,1), -1)
%!error <y_mass must have 100 elements> gfst_shaker_identify ((0:99)', zeros (100,1), zeros (99,1), 1)
%!error <unknown option> gfst_shaker_identify ((0:99)', zeros (100,1), zeros (100,1), 1, 'foo', 1)
%!error <t must be uniformly sampled> ...
%! t = sort (rand (200, 1)); gfst_shaker_identify (t, sin (t), sin (t), 0.1)
%!error <skip must be real> gfst_shaker_identify ((0:999)' / 1000, randn (1000, 1), randn (1000, 1), 0.1, 'skip', {0})
%!error <skip must hold integers> gfst_shaker_identify ((0:999)' / 1000, randn (1000, 1), randn (1000, 1), 0.1, 'skip', Inf)

