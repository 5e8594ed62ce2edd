function h = plot_fig17 (f, g, fe, g1, g2, band1, band2, order1, order2, file)
% Figure 17: the measured G21 (over f) and its two fits (over fe), magnitude and phase.
% The phases are unwrapped each and matched to the measured one at each fit's band
% centre (phase_match), so that curves that agree lie on each other.
  h = figure ('visible', 'off');
  subplot (2, 1, 1);
  hm = semilogy (f, abs (g), 'k-', fe, abs (g1), 'b--', fe, abs (g2), 'r-.');
  set (hm(1), 'linewidth', 2);
  hold on;
  hb = [plot_band_lines(band1, 'b'), plot_band_lines(band2, 'r')];
  grid on;
  ylabel ('|G_{21}| (N/V)');
  xlabel ('frequency (Hz)');
  title ('Figure 17: G_{21} = f_{er2}/u_{c1}, measured and fitted (vector fitting)');
  legend ([hm(:); hb(1); hb(3)], ...
          {'measured (virtual stepped sine)', sprintf('fit 1 (%g-%g Hz, order %d)', band1, order1), ...
           sprintf('fit 2 (%g-%g Hz, order %d)', band2, order2), 'band of fit 1', 'band of fit 2'}, ...
          'location', 'southeast');
  subplot (2, 1, 2);
  pm = phase_deg (g);
  p1 = phase_match (phase_deg (g1), fe, pm, f, mean (band1));
  p2 = phase_match (phase_deg (g2), fe, pm, f, mean (band2));
  plot (f, pm, 'k-', 'linewidth', 2, fe, p1, 'b--', fe, p2, 'r-.');
  hold on;
  plot_band_lines (band1, 'b');
  plot_band_lines (band2, 'r');
  grid on;
  ylabel ('phase of G_{21} (deg, unwrapped)');
  xlabel ('frequency (Hz)');
  title ('phase: one unwrapping for the measured and the fitted curves');
  if nargin > 9 && ~isempty (file)
    gfst_save_plot (h, file, [900 700]);
  end
end
