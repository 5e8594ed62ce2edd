% -*- texinfo -*-
% @deftypefn {} {[@var{H}, @var{coh}, @var{f}] =} gfst_frf_estimate (@var{u}, @var{y}, @var{fs})
% @deftypefnx {} {[@var{H}, @var{coh}, @var{f}, @var{info}] =} gfst_frf_estimate (@var{u}, @var{y}, @var{fs}, @var{opts})
% @deftypefnx {} {[@dots{}] =} gfst_frf_estimate (@var{u}, @var{y}, @var{fs}, @var{name}, @var{value}, @dots{})
% Multi-input multi-output FRF estimate from time records by Welch averaging.
%
% @var{u} (n x ni) are the input records (e.g. amplifier voltages u_c), @var{y} (n x no)
% the outputs (e.g. force-sensor signals f_er), one column per channel, sampled at
% @var{fs} [Hz].  The records are cut into segments of @code{nfft} samples, windowed and
% transformed (FFTW3, in C); the averaged cross-spectral matrices
% @code{Guu = E[U U']}, @code{Gyu = E[Y U']}, @code{Gyy = E[Y Y']} give
% @table @asis
% @item H1
% @code{Gyu / Guu} (default): unbiased by output noise, the paper's estimator (section 3.1.4)
% @item H2
% @code{Gyy / Gyu'}: unbiased by input noise; needs as many outputs as inputs
% @end table
% @var{H} is no x ni x nf (@code{H(i,j,:)} = output i over input j, the layout of
% @code{gfst_force_frf}); @var{f} (nf x 1) are the bin frequencies @code{(0:nfft/2)' fs/nfft}.
% @var{coh} (no x nf) is the multiple coherence of each output with all inputs,
% @code{(H1 Gyu')_ii / Gyy_ii}; for one input it is the ordinary coherence.
% Bins without excitation (singular @code{Guu}), or coherences of an output without
% power there, give NaN.
%
% Options (a struct, or name-value pairs):
% @table @code
% @item nfft
% segment length in samples (default: the largest power of 2 not above n/4).  For burst
% random excitation set it to the frame length, with a rectangular window and no overlap.
% @item window
% @code{'hann'} (periodic Hann, default) or @code{'rect'}
% @item overlap
% fraction of a segment shared with the next, in [0, 1) (default 0.5 for Hann, 0 for rect)
% @item estimator
% @code{'H1'} (default) or @code{'H2'}
% @end table
% The struct @var{info} has the ordinary coherences @code{coh_ordinary} (no x ni x nf,
% @code{|Gyu_ij|^2/(Gyy_ii Guu_jj)}), @code{H1}, @code{H2} (when asked for), the one-sided
% spectral densities @code{Guu}, @code{Gyu}, @code{Gyy}, @code{nseg}, @code{nfft}, @code{df}.
%
% Example (burst random, 10 s frames at 2048 Hz):
% @example
% [H, coh, f] = gfst_frf_estimate (u, y, 2048, struct ('nfft', 20480, 'window', 'rect'));
% semilogy (f, abs (squeeze (H(1,1,:))));
% @end example
% @seealso{gfst_frf_stepped_sine, gfst_signal_burst_random, gfst_force_frf}
% @end deftypefn

function [H, coh, f, info] = gfst_frf_estimate (u, y, fs, varargin)
  fn = 'gfst_frf_estimate';
  if nargin < 3
    gfst_usage ('gfst_frf_estimate');
  end
  if isnumeric (u) && isvector (u)
    u = u(:);
  end
  if isnumeric (y) && isvector (y)
    y = y(:);
  end
  % NaN and Inf are found in C, in the pass that reads the records.  The checks are
  % inline (no copies); gfst_check only runs to word the error.
  if ~(isnumeric (u) && isreal (u) && ~isempty (u) && ~issparse (u))
    gfst_check (fn, 'u', u, 'real', 'nonempty', 'nonsparse');
  end
  if ~(isnumeric (y) && isreal (y) && ~isempty (y) && ~issparse (y))
    gfst_check (fn, 'y', y, 'real', 'nonempty', 'nonsparse');
  end
  if ndims (u) > 2 || ndims (y) > 2
    error ('gfst:badSize', '%s: u and y must be matrices, one column per channel', fn);
  end
  n = size (u, 1);
  if size (y, 1) ~= n
    error ('gfst:badSize', '%s: y must have as many samples (rows) as u (%d), it has %d', ...
           fn, n, size (y, 1));
  end
  if ~(isnumeric (fs) && isreal (fs) && isscalar (fs) && isfinite (fs) && fs > 0)
    gfst_check (fn, 'fs', fs, 'real', 'finite', 'scalar', 'positive');
  end
  o = parse_opts (fn, n, varargin{:});
  ni = size (u, 2);
  no = size (y, 2);
  want_h2 = strcmpi (o.estimator, 'H2');
  if want_h2 && no ~= ni
    error ('gfst:unsupported', '%s: the H2 estimator needs as many outputs as inputs (%d outputs, %d inputs)', ...
           fn, no, ni);
  end
  win = 0;
  if strcmpi (o.window, 'rect')
    win = 1;
  end
  noverlap = min (floor (o.overlap * o.nfft), o.nfft - 1);
  if ~isa (u, 'double')
    u = double (u);
  end
  if ~isa (y, 'double')
    y = double (y);
  end
  args = {u, y, double(fs), struct('nfft', o.nfft, 'noverlap', noverlap, 'window', win, ...
                                  'h2', logical(want_h2))};
  try
    if nargout > 3
      [H1, coh, cord, H2, Guu, Gyu, Gyy, nseg] = gfst_frf_mex (args{:});
    elseif want_h2
      [H1, coh, cord, H2] = gfst_frf_mex (args{:});
    else
      [H1, coh] = gfst_frf_mex (args{:});
    end
  catch err
    % drop the MEX file's name from the message
    error (err.identifier, '%s', regexprep (err.message, '^gfst_\w+_mex: ', ''));
  end
  if want_h2
    H = H2;
  else
    H = H1;
  end
  % bins without excitation give NaN (documented); all bins NaN, or Inf, is an error,
  % diagnosed after the fact to keep the common case free of extra passes
  if any (isinf (H(:))) || any (isinf (coh(:))) || ~any (isfinite (H(:))) || ~any (isfinite (coh(:)))
    if max (abs (u(:))) > 1e100 || max (abs (y(:))) > 1e100
      error ('gfst:notFinite', '%s: u or y is too large (above 1e100): the spectra overflow', fn);
    end
    error ('gfst:singular', ['%s: no frequency bin has a non-singular spectrum (an input or output ' ...
           'has no power, or the inputs are dependent)'], fn);
  end
  nf = floor (o.nfft / 2) + 1;
  f = (0:nf-1)' * fs / o.nfft;
  if nargout > 3
    info = struct ('coh_ordinary', cord, 'H1', H1, 'H2', H2, 'Guu', Guu, 'Gyu', Gyu, ...
                   'Gyy', Gyy, 'nseg', nseg, 'nfft', o.nfft, 'df', fs / o.nfft);
  end
end

function o = parse_opts (fn, n, varargin)
  args = varargin;
  if numel (args) == 1 && isempty (args{1})
    args = {};
  end
  o = gfst_opts (fn, struct ('nfft', max (2, 2^floor (log2 (max (n / 4, 2)))), 'window', 'hann', ...
                             'overlap', [], 'estimator', 'H1'), args);
  % cheap tests first: this runs once per estimate, often in loops
  val = o.nfft;
  if ~(isnumeric (val) && isreal (val) && isscalar (val) && val == round (val) && val >= 2 && val <= n)
    gfst_check (fn, 'nfft', val, 'real', 'scalar', 'integer', 'range', [2 n]);
  end
  o.nfft = double (val);
  val = o.window;
  if ~(ischar (val) && (isrow (val) || isempty (val)))
    gfst_check (fn, 'window', val, 'string');
  end
  if ~any (strcmpi (val, {'hann', 'rect'}))
    error ('gfst:badValue', '%s: window must be ''hann'' or ''rect''', fn);
  end
  o.window = lower (val);
  val = o.overlap;
  if ~isempty (val)
    if ~(isnumeric (val) && isreal (val) && isscalar (val) && isfinite (val))
      gfst_check (fn, 'overlap', val, 'real', 'scalar', 'finite');
    end
    if ~(val >= 0 && val < 1)
      error ('gfst:outOfRange', '%s: overlap must be a fraction in [0, 1)', fn);
    end
  end
  val = o.estimator;
  if ~(ischar (val) && (isrow (val) || isempty (val)))
    gfst_check (fn, 'estimator', val, 'string');
  end
  if ~any (strcmpi (val, {'H1', 'H2'}))
    error ('gfst:badValue', '%s: estimator must be ''H1'' or ''H2''', fn);
  end
  o.estimator = upper (val);
  if isempty (o.overlap)
    o.overlap = 0.5 * strcmp (o.window, 'hann');
  end
end

%!test
%! % 3 outputs x 2 inputs: output shapes, and the multiple coherence of the two-output call
%! % against its definition from the spectra of the four-output call
%! randn ('state', 5);
%! n = 4096; u = randn (n, 2); y = [u * [1 0.5; -0.3 2; 0.2 0.1].'] + 0.3 * randn (n, 3);
%! o = struct ('nfft', 256, 'window', 'rect');
%! [H, coh] = gfst_frf_estimate (u, y, 100, o);
%! [H4, coh4, f, info] = gfst_frf_estimate (u, y, 100, o);
%! assert (size (H), [3 2 129]);
%! assert (size (coh), [3 129]);
%! assert (iscomplex (H) && isreal (coh));
%! assert (isequal (H, H4) && isequal (coh, coh4));
%! for a = 1:3
%!   s = real (sum (squeeze (H(a,:,:)) .* conj (squeeze (info.Gyu(a,:,:))), 1));
%!   c = s(:) ./ real (squeeze (info.Gyy(a,a,:)));
%!   assert (coh(a,:).', c, 1e-10);
%! end
%! assert (all (coh(:) >= 0 & coh(:) <= 1 + 1e-12));
%! assert (mean (coh(1,:)) > 0.9 && mean (coh(3,:)) < 0.8);

%!test
%! % SISO: second-order resonance driven by white noise, against its exact discrete FRF
%! randn ('state', 3);
%! fs = 200; n = 2^16;
%! u = randn (n, 1);
%! b = [0.02 0.04 0.02]; a = [1 -1.6 0.8];
%! y = filter (b, a, u);
%! [H, coh, f] = gfst_frf_estimate (u, y, fs, struct ('nfft', 1024));
%! z = exp (1i * 2 * pi * f / fs);
%! Hx = (b(1) + b(2) ./ z + b(3) ./ z.^2) ./ (a(1) + a(2) ./ z + a(3) ./ z.^2);
%! ok = coh > 0.99;
%! assert (sum (ok) > 400);
%! assert (max (abs (squeeze (H(1,1,ok)) - Hx(ok)) ./ abs (Hx(ok))) < 0.02);
%! assert (size (H), [1 1 513]);
%! assert (f(end), fs / 2);

%!test
%! % 2 x 2 static mixing: H1 = H2 = A; ordinary coherences of independent inputs sum to 1
%! randn ('state', 4);
%! A = [1 0.5; -1 2];
%! u = randn (8192, 2);
%! y = u * A.';
%! [H, coh, f, info] = gfst_frf_estimate (u, y, 1, 'nfft', 256, 'estimator', 'H2');
%! assert (H(:,:,10), A, 1e-10);
%! assert (info.H1(:,:,77), A, 1e-10);
%! assert (coh(:, 2:end), ones (2, 128), 1e-10);
%! co = info.coh_ordinary(:,:,2:end);
%! assert (mean (squeeze (sum (co, 2)), 2), [1; 1], 0.05);
%! assert (info.nseg, 63);

%!test
%! % rectangular window on a periodic signal: exact at its lines
%! fs = 64; n = 64 * 8; t = (0:n-1)' / fs;
%! u = cos (2*pi*4*t) + sin (2*pi*9*t);
%! y = 3 * cos (2*pi*4*t - 0.5) + 2 * sin (2*pi*9*t + 0.25);
%! [H, coh, f] = gfst_frf_estimate (u, y, fs, struct ('nfft', 64, 'window', 'rect'));
%! assert (H(1,1,5), 3 * exp (-0.5i), 1e-10);
%! assert (H(1,1,10), 2 * exp (0.25i), 1e-10);
%! assert (isnan (H(1,1,2)));

%!test
%! % Welch spectra (periodic Hann, 50 % overlap, one-sided density) against a plain
%! % Octave computation of the same averages
%! randn ('state', 9);
%! fs = 50; nfft = 64; n = 1000;
%! u = randn (n, 2); y2 = filter (1, [1 -0.5], u(:,2));
%! y = [u(:,1) + 0.3 * randn(n, 1), y2];
%! [H, coh, f, info] = gfst_frf_estimate (u, y, fs, 'nfft', nfft, 'overlap', 0.5);
%! w = 0.5 - 0.5 * cos (2 * pi * (0:nfft-1)' / nfft);
%! hop = nfft / 2; nseg = floor ((n - nfft) / hop) + 1;
%! Guu = zeros (2, 2, nfft/2 + 1); Gyu = Guu;
%! for s = 1:nseg
%!   idx = (s - 1) * hop + (1:nfft);
%!   U = fft (u(idx, :) .* w); Y = fft (y(idx, :) .* w);
%!   for j = 1:nfft/2 + 1
%!     Guu(:,:,j) = Guu(:,:,j) + U(j,:).' * conj (U(j,:));
%!     Gyu(:,:,j) = Gyu(:,:,j) + Y(j,:).' * conj (U(j,:));
%!   end
%! end
%! sc = [1; 2 * ones(nfft/2 - 1, 1); 1] / (fs * sum (w.^2) * nseg);
%! Guu = Guu .* reshape (sc, 1, 1, []); Gyu = Gyu .* reshape (sc, 1, 1, []);
%! assert (info.nseg, nseg);
%! assert (info.Guu, Guu, 1e-12 * max (abs (Guu(:))));
%! assert (info.Gyu, Gyu, 1e-12 * max (abs (Gyu(:))));
%! for j = 2:nfft/2
%!   assert (H(:,:,j), Gyu(:,:,j) / Guu(:,:,j), 1e-10 * norm (H(:,:,j)));
%! end
%! % ordinary coherence of a single input is the multiple coherence
%! [H1, c1, f1, i1] = gfst_frf_estimate (u(:,1), y(:,1), fs, 'nfft', nfft);
%! assert (c1, squeeze (i1.coh_ordinary)', 1e-12);

%!test
%! % 3 x 3 burst-style case (rectangular window, no overlap): the fused C path (H and
%! % coh only) against a plain Octave H1 = Gyu / Guu per bin, and against the per-bin
%! % LAPACK path the library takes for H2 (info.H1, info.coh_ordinary)
%! randn ('state', 12);
%! nfft = 512; nseg = 6; n = nfft * nseg + 100;
%! u = randn (n, 3);
%! y = filter (1, [1 -0.6], u * [1 0.3 -0.2; 0.5 2 0.1; -0.4 0.2 1.5].') + 0.01 * randn (n, 3);
%! [H, coh, f] = gfst_frf_estimate (u, y, 100, 'nfft', nfft, 'window', 'rect');
%! [H2, coh2, f2, info] = gfst_frf_estimate (u, y, 100, 'nfft', nfft, 'window', 'rect', ...
%!                                          'estimator', 'H2');
%! nf = nfft / 2 + 1;
%! U = zeros (nf, 3, nseg); Y = U;
%! for s = 1:nseg
%!   idx = (s - 1) * nfft + (1:nfft);
%!   Fu = fft (u(idx, :)); Fy = fft (y(idx, :));
%!   U(:, :, s) = Fu(1:nf, :); Y(:, :, s) = Fy(1:nf, :);
%! end
%! err = 0; errc = 0;
%! for j = 1:nf
%!   Uj = squeeze (U(j, :, :)); Yj = squeeze (Y(j, :, :));
%!   Guu = Uj * Uj'; Gyu = Yj * Uj'; Gyy = Yj * Yj';
%!   Hj = Gyu / Guu;
%!   err = max (err, norm (H(:, :, j) - Hj) / norm (Hj));
%!   errc = max (errc, max (abs (coh(:, j) - real (diag (Hj * Gyu')) ./ real (diag (Gyy)))));
%! end
%! assert (err < 1e-12);
%! assert (errc < 1e-12);
%! assert (H, info.H1, 1e-12 * max (abs (H(:))));
%! cm = zeros (3, nf);
%! for j = 1:nf
%!   cm(:, j) = real (sum (info.H1(:, :, j) .* conj (info.Gyu(:, :, j)), 2)) ./ real (diag (info.Gyy(:, :, j)));
%! end
%! assert (coh, cm, 1e-12);
%! [H3, coh3, f3, info3] = gfst_frf_estimate (u, y, 100, 'nfft', nfft, 'window', 'rect');
%! assert (info3.coh_ordinary, info.coh_ordinary, 1e-12);
%! assert (H3, H);
%! assert (coh3, coh);

%!error <y must have as many samples> gfst_frf_estimate (ones (10, 1), ones (9, 1), 1)
%!error <H2 estimator needs> gfst_frf_estimate (randn (64, 2), randn (64, 1), 1, 'estimator', 'H2', 'nfft', 16)
%!error <nfft must lie in> gfst_frf_estimate (randn (64, 1), randn (64, 1), 1, 'nfft', 65)
%!error <window must be> gfst_frf_estimate (randn (64, 1), randn (64, 1), 1, 'window', 'hamming')
%!error <overlap must be a fraction> gfst_frf_estimate (randn (64, 1), randn (64, 1), 1, 'overlap', 1)
%!error <fs must be positive> gfst_frf_estimate (randn (64, 1), randn (64, 1), 0)
%!error <gfst_frf_estimate: u has a NaN or Inf value \(element 1\)> gfst_frf_estimate ([NaN; ones(63, 1)], randn (64, 1), 1)
%!error id=gfst:notFinite gfst_frf_estimate (randn (64, 1), [ones(63, 1); Inf], 1)
%!error <unknown option> gfst_frf_estimate (randn (64, 1), randn (64, 1), 1, 'foo', 2)
