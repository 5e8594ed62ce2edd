function plot_band_lines (b, c)
% plot_band_lines (b, c): dotted vertical lines of colour c at the band edges b = [f1 f2]
% over the current axes' y range (hold on).
  yl = ylim ();
  plot ([b(1) b(1)], yl, [c ':'], [b(2) b(2)], yl, [c ':']);
end
