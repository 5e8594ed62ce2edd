% Virtual FRF tests of the shaker-structure coupling system (paper section 3.1.4):
% burst random and stepped-sine signals run through gfst_sscs_ss with an exact
% (first-order hold) discretisation, sensor noise added, FRFs estimated and compared
% with the model gfst_force_frf.
function test_virtual_frf ()
end

%!function sys = two_shaker_system (fa)
%! % 3-DOF structure and the two TIRA shakers of the paper's Table 1, beam gains
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300] * 100;
%! mdl = gfst_modal (M, K, 3, 0.02);
%! sh = gfst_shaker ([0.153 0.238], [6340.5 8439.8], [2.056 3.048], ...
%!                   gfst_db2gain ([28.4 26.7]), 'fa', fa);
%! sys = gfst_sscs (mdl, sh, [3 1]);
%!endfunction

%!function [H, coh, f, G] = burst_test (sys, snr_db, seed)
%! fs = 1024; Tf = 8; nfr = 15;
%! u = gfst_signal_burst_random (fs, Tf, nfr, 'channels', numel (sys.m), 'burst', 0.4, ...
%!                               'band', [0.5 100], 'rms', 0.1, 'seed', seed);
%! y = gfst_ss_simulate (gfst_sscs_ss (sys), u, fs, 'hold', 'foh');
%! st = randn ('state'); randn ('state', seed + 1);
%! y = y + randn (size (y)) .* (10^(-snr_db/20) * sqrt (mean (y.^2)));
%! randn ('state', st);
%! [H, coh, f] = gfst_frf_estimate (u, y, fs, struct ('nfft', Tf * fs, 'window', 'rect'));
%! G = gfst_force_frf (sys, f);
%!endfunction

%!test
%! % 2 x 2 burst random, H1, 50 dB sensor noise: within 2 % where coherence > 0.99
%! % (diagonal terms relative to themselves, the small cross terms relative to the row)
%! sys = two_shaker_system (5);
%! [H, coh, f, G] = burst_test (sys, 50, 1);
%! band = f >= 0.5 & f <= 100;
%! for i = 1:2
%!   ok = band & coh(i,:)' > 0.99;
%!   assert (sum (ok) > 0.9 * sum (band));
%!   gii = squeeze (G(i,i,:)); rown = sqrt (sum (abs (squeeze (G(i,:,:))).^2, 1))';
%!   ed = abs (squeeze (H(i,i,:)) - gii) ./ abs (gii);
%!   assert (max (ed(ok)) < 0.02);
%!   for j = 1:2
%!     ej = abs (squeeze (H(i,j,:) - G(i,j,:))) ./ rown;
%!     assert (max (ej(ok)) < 0.02);
%!   end
%! end

%!test
%! % the amplifier corner (fa = 5 Hz, Eq. 2): at low frequency the estimate follows the
%! % model with the corner (smaller, leading phase), not the pure-gain one
%! sys = two_shaker_system (5);
%! [H, coh, f, G] = burst_test (sys, 50, 2);
%! G0 = gfst_force_frf (two_shaker_system (0), f);
%! k = find (f >= 1 & f <= 3);
%! h = squeeze (H(1,1,k)); g = squeeze (G(1,1,k)); g0 = squeeze (G0(1,1,k));
%! assert (max (abs (h - g) ./ abs (g)) < 0.02);
%! assert (min (abs (h - g0) ./ abs (g0)) > 0.5);
%! assert (all (abs (h) < abs (g0)) && all (angle (h ./ g0) > 0.5));

%!test
%! % one shaker, stepped sine over the first coupled mode and the antiresonance at the
%! % structure's own first mode; dwelling longer near both (2 Hz wide) lets the
%! % transients of each step die out, and the estimate is then within 2 %
%! mdl = gfst_modal (diag ([1 2 1.5]), [400 -200 0; -200 500 -300; 0 -300 300] * 100, 3, 0.02);
%! sys1 = gfst_sscs (mdl, gfst_shaker (0.153, 6340.5, 2.056, gfst_db2gain (28.4), 'fa', 5), 3);
%! fs = 1024;
%! fc = gfst_coupled_modes (sys1);
%! [u, t, st] = gfst_signal_stepped_sine (fs, 4:0.2:16, 'modes', [fc(1) mdl.freq_hz(1)], ...
%!                                       'duration', [1.5 5], 'width', 2, 'settle', 0.7);
%! y = gfst_ss_simulate (gfst_sscs_ss (sys1), u, fs, 'hold', 'foh');
%! [H, f] = gfst_frf_stepped_sine (u, y, fs, st);
%! G = squeeze (gfst_force_frf (sys1, f));
%! assert (max (abs (squeeze (H) - G) ./ abs (G)) < 0.02);

%!test
%! % a zero-order hold seen from the samples delays the dynamics by half a sample:
%! % the estimate then matches the model only after that delay (so the virtual tests
%! % use the first-order hold)
%! sys = two_shaker_system (0);
%! fs = 1024;
%! u = gfst_signal_burst_random (fs, 8, 4, 'channels', 2, 'burst', 0.4, 'band', [0.5 100], 'seed', 3);
%! S = gfst_sscs_ss (sys);
%! yz = gfst_ss_simulate (S, u, fs);
%! [H, coh, f] = gfst_frf_estimate (u, yz, fs, struct ('nfft', 8 * fs, 'window', 'rect'));
%! k = find (f >= 20 & f <= 100);
%! % the discrete model of the ZOH system: C (zI - Ad)^-1 Bd + D
%! E = expm ([S.A S.B; zeros(2, size (S.A, 1) + 2)] / fs);
%! nx = size (S.A, 1); Ad = E(1:nx, 1:nx); Bd = E(1:nx, nx+1:end);
%! for q = k(1:20:end)'
%!   z = exp (2i * pi * f(q) / fs);
%!   Hd = S.C * ((z * eye (nx) - Ad) \ Bd) + S.D;
%!   assert (H(:,:,q), Hd(1:2, :), 2e-3 * norm (Hd(1:2, :)));
%! end
%! G = gfst_force_frf (sys, f(k));
%! e = squeeze (abs (H(1,1,k) - G(1,1,:)) ./ abs (G(1,1,:)));
%! assert (max (e) > 0.02);
