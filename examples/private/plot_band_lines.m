function hl = plot_band_lines (b, c)
% hl = plot_band_lines (b, c): solid vertical lines of colour c at the band edges
% b = [f1 f2] over the current axes' y range (hold on); their handles, for a legend.
  yl = ylim ();
  hl = plot ([b(1) b(1)], yl, [c '-'], [b(2) b(2)], yl, [c '-'], 'linewidth', 0.5)';
  ylim (yl);
end
