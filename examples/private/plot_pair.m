function plot_pair (f, h, g, g0, name, k, nrow, flim)
  % magnitude and phase of test h vs model g (and the model without the amplifier corner g0)
  sel = f >= flim(1) & f <= flim(2);
  ax = subplot (nrow, 2, 2*k - 1);
  plot (f(sel), 20*log10 (abs (h(sel))), 'r-', 'linewidth', 2.5, ...
        f(sel), 20*log10 (abs (g(sel))), 'b--', 'linewidth', 1, ...
        f(sel), 20*log10 (abs (g0(sel))), 'k:');
  grid on; ylabel ('dB re 1 N/V'); title (sprintf ('|%s|', name));
  fsz = 5 + 3 * (nrow >= 4);   % gnuplot scales the fonts of large subplots up
  set (ax, 'fontsize', fsz);
  if k == 1
    lg = legend ('test (virtual)', 'model', 'model, no amplifier corner', 'location', 'southeast');
    set (lg, 'fontsize', fsz - 1);
  end
  ax = subplot (nrow, 2, 2*k);
  plot (f(sel), phase_deg (h(sel)), 'r-', 'linewidth', 2.5, ...
        f(sel), phase_deg (g(sel)), 'b--', 'linewidth', 1, ...
        f(sel), phase_deg (g0(sel)), 'k:');
  grid on; ylabel ('deg'); title (sprintf ('phase of %s', name));
  set (ax, 'fontsize', fsz);
  if k == nrow
    subplot (nrow, 2, 2*k - 1); xlabel ('frequency (Hz)');
    subplot (nrow, 2, 2*k); xlabel ('frequency (Hz)');
  end
end
