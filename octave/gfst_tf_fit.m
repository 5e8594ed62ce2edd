% -*- texinfo -*-
% @deftypefn  {} {@var{fit} =} gfst_tf_fit (@var{f}, @var{H}, @var{band}, @var{order})
% @deftypefnx {} {@var{fit} =} gfst_tf_fit (@dots{}, @var{name}, @var{value}, @dots{})
% Rational MIMO transfer function fitted to an FRF over a band, by vector fitting.
%
% @var{f} (nf, Hz, increasing) and @var{H} (ny x nu x nf, the layout of
% @code{gfst_force_frf}: @code{H(i,j,k)} is output i over input j at @code{f(k)}; a
% vector of nf values for one entry).  Only the samples with
% @code{band(1) <= f <= band(2)} are fitted; @var{band} must lie within the data.
% @var{order} is the number of poles, common to all entries:
% @example
% H(s) ~ D + sum_k residues(:,:,k) / (s - poles(k)),   s = 2 pi i f
% @end example
% Method: vector fitting with relaxation (Gustavsen and Semlyen 1999; Gustavsen 2006)
% with the fast QR per entry of Deschrijver et al. (2008), in C over LAPACK.  With
% weights common to all entries (uniform or per frequency) the pole-relocation least
% squares is by default solved from its normal equations, their Gram-type products
% in closed form from Cauchy sums (work proportional to order, not its square) and
% refined against residuals through an orthonormal basis of the residue columns
% (corrected semi-normal equations, Bjorck 1996): the least-squares solution of the
% per-entry QRs to rounding, 2 to 10 times faster at the sizes of the examples; the
% QRs take over in a relocation where the normal equations are singular (more poles
% than the data hold).  Each iteration relocates the poles to the zeros of the
% weighting function sigma; unstable poles are reflected into the left half plane
% (@code{'stable'}).  The residues and @code{D} follow from a linear least squares
% with the poles.  When the order is too low for the data the poles need not settle;
% the poles of the iteration with the smallest weighted error are kept.
%
% Options:
% @table @code
% @item 'proper'
% @code{'biproper'} (default: a fitted feedthrough D, as the force FRFs of a
% shaker-structure system have) or @code{'strict'} (D = 0).
% @item 'stable'
% true (default): reflect unstable poles every iteration.
% @item 'maxiter'
% at most this many pole relocations (default 30); the iteration stops once no pole
% moves by more than @code{'tol'} (default 1e-10) relative to its size.
% @code{'iterations'} is a deprecated alias (a @code{gfst:deprecated} warning).
% @item 'weights'
% @code{'uniform'} (default), @code{'inverse'} (1/|H| per entry: relative errors
% count), or numeric: nf values (one per frequency) or the size of @var{H}.
% @item 'poles'
% starting poles (order x 1, conjugate pairs adjacent); default: pairs
% -w/100 +- i w spread evenly over the band (and one real pole when order is odd).
% @item 'threads'
% the number of OpenMP threads; 0 (default): as many as the machine has.
% Here they share out the per-entry QRs (@code{'sigma', 'qr'}, the relocations the
% normal equations hand over, and per-entry weights); the fit is the same, to the
% last bit, for any number.  While another program keeps a core busy, use 1: waiting
% OpenMP threads spin and lose their turn (about 9 times slower measured).
% @item 'sigma'
% how each relocation's least squares is solved: @code{'auto'} (default: the refined
% normal equations where the weights are common to all entries, the QRs elsewhere and
% after two failures of the normal equations in a row), @code{'normal'} (the refined
% normal equations at every relocation, the QRs only where they fail; weights must be
% common to all entries) or @code{'qr'} (the entries' QRs always, the reference
% route).  All give the same fit to rounding (poles agree to about 1e-12 relative).
% @item 'progress'
% true: print one updating line on the progress over the relocations, with the time
% left (default: @code{gfst_options ('progress')})
% @end table
%
% @var{fit} has @code{poles} (order x 1, ordered by frequency, pairs with the positive
% imaginary part first), @code{residues} (ny x nu x order), @code{D} (ny x nu), a real
% state space @code{A}, @code{B}, @code{C} of the same fit (with @code{D}; one block
% of the order poles per input, so @code{order * nu} states; complex pairs as real
% 2 x 2 blocks), @code{rms} (relative RMS error in the band:
% @code{sqrt(sum |Hfit - H|^2 / sum |H|^2)}), @code{max_err}
% (@code{max |Hfit - H| / max |H|} in the band), @code{band}, @code{iterations} (the
% relocations done), @code{normal_steps} (those solved by the normal equations),
% @code{converged}, @code{stable} (all poles in the left half plane), @code{proper},
% @code{order}.  @code{gfst_tf_eval} evaluates it.
%
% Indices: gfst's @code{H(i,j)} is output i over input j (for a force FRF,
% f_er_i / u_c_j).  The paper's Eq. 29 uses the same order; its Eq. 30 is typeset
% transposed (G_cij from input i to output j), so the paper's G_cij of Eq. 30 is
% gfst's @code{G(j,i)}.
% @seealso{gfst_tf_eval, gfst_ctrl_decoupling, gfst_ctrl_inverse_fit}
% @end deftypefn

function fit = gfst_tf_fit (f, H, band, order, varargin)
  if nargin < 4 || mod (numel (varargin), 2) ~= 0
    gfst_usage ('gfst_tf_fit', varargin);
  end
  fit = gfst_tf_fit_impl ('gfst_tf_fit', 'H', f, H, band, order, varargin);
end

%!shared f, H, pt, Rt, Dt, ff, Ht
%! % a stable 3 x 3 system with 12 poles (2 real, 5 pairs) and a feedthrough D
%! pt = [-30; -2*pi*4; -3+2i*pi*6; -3-2i*pi*6; -2+2i*pi*14; -2-2i*pi*14; ...
%!       -6+2i*pi*23; -6-2i*pi*23; -4+2i*pi*31; -4-2i*pi*31; -9+2i*pi*44; -9-2i*pi*44];
%! randn ('state', 3);
%! Rt = zeros (3, 3, 12);
%! Rt(:, :, 1) = 20 * randn (3); Rt(:, :, 2) = 15 * randn (3);
%! for k = 3:2:11
%!   Rt(:, :, k) = 30 * (randn (3) + 1i * randn (3)); Rt(:, :, k+1) = conj (Rt(:, :, k));
%! end
%! Dt = eye (3) + 0.2 * randn (3);
%! resp = @(fr) reshape (Dt(:) + reshape (Rt, 9, 12) * (1 ./ (2i*pi*fr(:)' - pt)), 3, 3, []);
%! f = linspace (1, 60, 300)';
%! H = resp (f);
%! ff = linspace (1, 60, 1777)';
%! Ht = resp (ff);

%!test
%! % exact samples of a rational system: poles to 1e-8, response to 1e-10 on a finer grid
%! fit = gfst_tf_fit (f, H, [1 60], 12);
%! assert (fit.converged && fit.stable);
%! ps = sortrows ([real(fit.poles) imag(fit.poles)]);
%! pr = sortrows ([real(pt) imag(pt)]);
%! assert (max (abs (ps(:,1) + 1i*ps(:,2) - pr(:,1) - 1i*pr(:,2)) ./ abs (pr(:,1) + 1i*pr(:,2))) < 1e-8);
%! Hf = gfst_tf_eval (fit, ff);
%! assert (max (abs (Hf(:) - Ht(:))) / max (abs (Ht(:))) < 1e-10);
%! assert (fit.D, Dt, 1e-8);
%! assert (fit.rms < 1e-10);

%!test
%! % the two routes of the relocation least squares give the same fit; the normal
%! % equations also where the QRs must take over (14 poles for a 12-pole system)
%! Hn = H .* (1 + 0.01 * sin (reshape (1:numel (H), size (H))));
%! for ord = [8 12 14]
%!   a = gfst_tf_fit (f, Hn, [1 60], ord, 'sigma', 'normal', 'maxiter', 8, 'tol', 0);
%!   b = gfst_tf_fit (f, Hn, [1 60], ord, 'sigma', 'qr', 'maxiter', 8, 'tol', 0);
%!   assert (a.poles, b.poles, 1e-9 * max (abs (b.poles)));
%!   assert (a.rms, b.rms, 1e-9 * b.rms);
%! end
%! a = gfst_tf_fit (f, H, [1 60], 14, 'sigma', 'normal', 'maxiter', 5, 'tol', 0);
%! b = gfst_tf_fit (f, H, [1 60], 14, 'sigma', 'qr', 'maxiter', 5, 'tol', 0);
%! assert (a.rms < 1e-9 && b.rms < 1e-9);

%!test
%! % the real state space equals the pole-residue form (plain Octave)
%! fit = gfst_tf_fit (f, H, [1 60], 12);
%! assert (size (fit.A), [36 36]);
%! for fr = [3.3 27 58]
%!   s = 2i*pi*fr;
%!   Hs = fit.C * ((s * eye (36) - fit.A) \ fit.B) + fit.D;
%!   Hp = fit.D + sum (fit.residues ./ reshape (s - fit.poles, 1, 1, []), 3);
%!   assert (Hs, Hp, 1e-9 * max (abs (Hp(:))));
%! end

%!test
%! % 1 % noise: the fit's error is the noise level, and it is closer to the truth than the data
%! randn ('state', 11);
%! Hn = H .* (1 + 0.01 * (randn (size (H)) + 1i * randn (size (H))) / sqrt (2));
%! fit = gfst_tf_fit (f, Hn, [1 60], 12, 'weights', 'inverse');
%! noise = sqrt (sum (abs (Hn(:) - H(:)).^2) / sum (abs (Hn(:)).^2));
%! assert (fit.rms > 0.8 * noise && fit.rms < 1.05 * noise);
%! Hf = gfst_tf_eval (fit, f);
%! assert (sqrt (sum (abs (Hf(:) - H(:)).^2) / sum (abs (H(:)).^2)) < 0.5 * noise);
%! assert (fit.stable);

%!test
%! % unstable starting poles end stable, and the fit is still exact
%! w = 2*pi*linspace (2, 55, 6);
%! p0 = reshape ([w/50 + 1i*w; w/50 - 1i*w], [], 1);
%! assert (all (real (p0) > 0));
%! fit = gfst_tf_fit (f, H, [1 60], 12, 'poles', p0, 'maxiter', 60);
%! assert (all (real (fit.poles) < 0) && fit.stable);
%! assert (fit.rms < 1e-9);

%!test
%! % an unstable system: kept with 'stable' false, reflected with 'stable' true
%! pu = [2 + 2i*pi*10; 2 - 2i*pi*10; -5 + 2i*pi*30; -5 - 2i*pi*30];
%! ru = [3 + 1i; 3 - 1i; 20i; -20i];
%! h = 0.5 + sum (ru ./ (2i*pi*f' - pu), 1).';
%! a = gfst_tf_fit (f, h, [1 60], 4, 'stable', false);
%! assert (sort (real (a.poles)), [-5; -5; 2; 2], 1e-8);
%! assert (~a.stable && a.rms < 1e-10);
%! b = gfst_tf_fit (f, h, [1 60], 4);
%! assert (b.stable && all (real (b.poles) < 0));
%! assert (b.rms > 1e-3);

%!test
%! % a band: only its samples are used; a strictly proper SISO fit of a strictly proper entry
%! h = squeeze (H(2, 1, :)) - Dt(2, 1);
%! fit = gfst_tf_fit (f, h, [5 20], 4, 'proper', 'strict');
%! assert (fit.D, 0);
%! assert (fit.band, [5 20]);
%! in = f >= 5 & f <= 20;
%! hf = squeeze (gfst_tf_eval (fit, f));
%! e = abs (hf - h) / max (abs (h(in)));
%! assert (max (e(in)) < 0.2 && max (e(in)) > 1e-6);
%! assert (abs (fit.rms - norm (hf(in) - h(in)) / norm (h(in))) < 1e-12);

%!test
%! % numeric weights per frequency equal the same weights per entry
%! w = 1 + (f > 30);
%! a = gfst_tf_fit (f, H, [1 60], 6, 'weights', w);
%! b = gfst_tf_fit (f, H, [1 60], 6, 'weights', repmat (reshape (w, 1, 1, []), 3, 3));
%! assert (a.poles, b.poles, 1e-8 * max (abs (a.poles)));

%!test
%! % the entries' QRs on 1 or 2 threads: the same fit to the last bit (order 8 for the
%! % 12-pole system, 15 relocations: the poles wander, a last-bit difference would grow)
%! a = gfst_tf_fit (f, H, [1 60], 8, 'maxiter', 15, 'tol', 0, 'threads', 1, 'sigma', 'qr');
%! b = gfst_tf_fit (f, H, [1 60], 8, 'maxiter', 15, 'tol', 0, 'threads', 2, 'sigma', 'qr');
%! assert (isequal (a.poles, b.poles) && isequal (a.residues, b.residues) && isequal (a.D, b.D));
%! assert (a.rms > 1e-4 && a.rms < 0.5);
%! % and the default route agrees with them to rounding
%! c = gfst_tf_fit (f, H, [1 60], 8, 'maxiter', 15, 'tol', 0);
%! assert (c.poles, a.poles, 1e-9 * max (abs (a.poles)));

%!test
%! % a 2-output, 3-input FRF (H is ny x nu x nf): each entry of the fit matches its own
%! % data, so the gateway's dimension order is checked
%! G = H(1:2, :, :);
%! fit = gfst_tf_fit (f, G, [1 60], 12);
%! assert (size (fit.residues), [2 3 12]);
%! assert (size (fit.D), [2 3]);
%! assert (size (fit.B), [36 3]);
%! assert (size (fit.C), [2 36]);
%! assert (fit.D, Dt(1:2, :), 1e-8);
%! Gf = gfst_tf_eval (fit, ff);
%! assert (max (abs (Gf(:) - reshape (Ht(1:2, :, :), [], 1))) / max (abs (Ht(:))) < 1e-10);

%!test
%! % 'iterations' is the deprecated name of 'maxiter': the same fit, with a warning
%! a = gfst_tf_fit (f, H, [1 60], 8, 'maxiter', 3, 'tol', 0);
%! lastwarn ('');
%! evalc ('b = gfst_tf_fit (f, H, [1 60], 8, ''iterations'', 3, ''tol'', 0);');
%! [~, id] = lastwarn ();
%! assert (id, 'gfst:deprecated');
%! assert (isequal (a.poles, b.poles) && a.iterations == 3 && b.iterations == 3);

%!test
%! % 'progress': one line over the relocations with true, nothing with false
%! out = evalc ('fit = gfst_tf_fit (f, H, [1 60], 8, ''maxiter'', 4, ''tol'', 0, ''progress'', true);');
%! assert (~isempty (strfind (out, 'gfst_tf_fit: iterations 4/4')));
%! assert (fit.iterations, 4);
%! out = evalc ('fit = gfst_tf_fit (f, H, [1 60], 8, ''maxiter'', 4, ''tol'', 0, ''progress'', false);');
%! assert (isempty (out));

%!test
%! % 'sigma': 'normal' solves every relocation by the normal equations, 'qr' none, and
%! % 'normal' refuses weights per entry
%! a = gfst_tf_fit (f, H, [1 60], 8, 'maxiter', 5, 'tol', 0, 'sigma', 'normal');
%! b = gfst_tf_fit (f, H, [1 60], 8, 'maxiter', 5, 'tol', 0, 'sigma', 'qr');
%! assert ([a.normal_steps b.normal_steps], [5 0]);
%! assert (a.poles, b.poles, 1e-9 * max (abs (b.poles)));

%!error <sigma 'normal' needs weights common to all entries> gfst_tf_fit (f, H, [1 60], 4, 'sigma', 'normal', 'weights', 'inverse')
%!error <sigma must be 'auto', 'normal' or 'qr'> gfst_tf_fit (f, H, [1 60], 4, 'sigma', 'fast')

%!error <band \[0.5 60\] Hz must lie within the data> gfst_tf_fit (f, H, [0.5 60], 4)
%!error <order 12 needs at least 13 frequencies> gfst_tf_fit (f, H, [1 3], 12)
%!error <order must be positive> gfst_tf_fit (f, H, [1 60], 0)
%!error <order must hold integers> gfst_tf_fit (f, H, [1 60], 2.5)
%!error <H must be finite> gfst_tf_fit (f, cat (3, H(:,:,1:end-1), NaN (3)), [1 60], 4)
%!error id=gfst:notFinite gfst_tf_fit (f, cat (3, H(:,:,1:end-1), Inf(3,3)), [1 60], 4)
%!error <H must be ny x nu x 300> gfst_tf_fit (f, H(:, :, 1:10), [1 60], 4)
%!error <f must be strictly increasing> gfst_tf_fit (flipud (f), H, [1 60], 4)
%!error <proper must be> gfst_tf_fit (f, H, [1 60], 4, 'proper', 'improper')
%!error <weights must be positive> gfst_tf_fit (f, H, [1 60], 4, 'weights', -ones (300, 1))
%!error <weights must have numel> gfst_tf_fit (f, H, [1 60], 4, 'weights', ones (7, 1))
%!error <unknown option 'order'> gfst_tf_fit (f, H, [1 60], 4, 'order', 3)
%!error <poles must have 4 elements> gfst_tf_fit (f, H, [1 60], 4, 'poles', [-1 -2])
%!error <followed by its conjugate> gfst_tf_fit (f, H, [1 60], 2, 'poles', [-1+2i; -1+2i])
%!error id=gfst:badArgCount gfst_tf_fit (f, H, [1 60])
%!error <threads must not be negative> gfst_tf_fit (f, H, [1 60], 4, 'threads', -1)
%!error <threads must hold integers> gfst_tf_fit (f, H, [1 60], 4, 'threads', 1.5)
%!error <sigma must be a string> gfst_tf_fit (f, H, [1 60], 4, 'sigma', 1)
%!warning <f looks like rad/s> gfst_tf_fit (2*pi*(1:0.5:20), 1 ./ (1 + 1i*(1:0.5:20)), [2*pi 2*pi*19], 2);
%!error <gfst_tf_fit: option 'iterations' needs a value> gfst_tf_fit (1:10, ones (1, 10), [2 8], 2, 'iterations')
