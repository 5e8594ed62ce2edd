% Shaker identification from free decay (paper section 3.1.2, Eq. 26-28), on records
% synthesised from the paper's Table 1 shakers: the back-EMF of the released moving body
% (proportional to its velocity), without and with an added mass, with an offset, sensor
% noise and a release transient.  Prints identified vs Table 1 values and plots one fit.
% Run from examples/:  octave-cli --no-history shaker_identification.m

% ---- Assumed values (the paper gives only Table 1's results) -------------------------
names = {'TIRA S511-M', 'TIRA TV 51110-M'};
m_c = [0.153 0.238]; k_c = [6340.5 8439.8]; c_c = [2.056 3.048];   % Table 1
dm = 0.100;                 % added mass on the rod, kg (assumed)
fs = 2048; T = 1.5;         % back-EMF sampling and record length (assumed)
x0 = 2e-3;                  % initial displacement when released, m (assumed)
emf_per_velocity = 20;      % back-EMF constant, V s/m (assumed; it cancels out)
offset = 0.05;              % amplifier output offset, V (assumed)
snr_db = [30 40];           % sensor noise below the oscillation's power
n_transient = 4;            % samples of release transient (hand contact)
% -----------------------------------------------------------------------------------

example_path ();   % ../octave, or the installed package
warning ('off', 'Octave:gnuplot-graphics');
t = (0:1/fs:T)';

fprintf ('Shaker identification from free decay (dm = %.0f g, %g Hz, %g s records)\n\n', 1000 * dm, fs, T);
fprintf ('  %-16s %5s | %8s %8s %7s | %8s %8s %7s | %6s %6s %6s\n', 'shaker', 'SNR', ...
         'm (kg)', 'k (N/m)', 'c (Ns/m)', 'f1 (Hz)', 'f2 (Hz)', 'zeta', 'dm %', 'dk %', 'dc %');
for s = 1:2
  fprintf ('  %-16s %5s | %8.4f %8.1f %7.3f | %8.3f %8.3f %7.4f |\n', names{s}, 'Tab.1', ...
           m_c(s), k_c(s), c_c(s), sqrt (k_c(s) / m_c(s)) / (2*pi), ...
           sqrt (k_c(s) / (m_c(s) + dm)) / (2*pi), c_c(s) / (2 * sqrt (k_c(s) * m_c(s))));
  for q = 1:numel (snr_db)
    y1 = emf_record (m_c(s), k_c(s), c_c(s), t, x0, emf_per_velocity, offset, snr_db(q), 10 * s + q);
    y2 = emf_record (m_c(s) + dm, k_c(s), c_c(s), t, x0, emf_per_velocity, offset, snr_db(q), 20 * s + q);
    alt = (-1) .^ (0:n_transient-1)';
    y1(1:n_transient) = offset + 0.5 * max (abs (y1)) * alt;
    id = gfst_shaker_identify (t, y1, y2, dm);
    fprintf ('  %-16s %2g dB | %8.4f %8.1f %7.3f | %8.3f %8.3f %7.4f | %6.2f %6.2f %6.2f\n', ...
             '', snr_db(q), id.m, id.k, id.c, id.f1, id.f2, id.zeta, 100 * (id.m / m_c(s) - 1), ...
             100 * (id.k / k_c(s) - 1), 100 * (id.c / c_c(s) - 1));
    if s == 1 && q == 1
      keep = struct ('y', y1, 'r', id.resid_free, 'skip', id.fit(1).skip, 'fit', id.fit(1));
    end
  end
end

h = figure ('visible', 'off');
subplot (2, 1, 1);
plot (t, keep.y, 'r-', t, keep.y - keep.r, 'b--', t(1:keep.skip), keep.y(1:keep.skip), 'ko');
grid on; xlim ([0 0.6]); ylabel ('back-EMF (V)');
title (sprintf ('%s, 30 dB SNR: %.3f Hz, zeta %.4f, %d samples skipped', ...
                names{1}, keep.fit.f_hz, keep.fit.zeta, keep.skip));
legend ('record', 'damped sinusoid + offset fit', 'skipped', 'location', 'northeast');
subplot (2, 1, 2);
plot (t(keep.skip+1:end), keep.r(keep.skip+1:end), 'k-');
grid on; xlim ([0 0.6]); xlabel ('time (s)'); ylabel ('residual (V)');
gfst_save_plot (h, '../out/shaker_identification.png', [900 600]);
close (h);
fprintf ('\nPlot: ../out/shaker_identification.png\n');
