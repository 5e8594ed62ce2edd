function h = plot_fig18 (fe, E1, E2, band1, band2, ch, file)
% Figure 18: the control effect E = f_er/f_e of the two controllers on channel ch, as
% errors an engineer can read down to 0.01 %: | |E_cc| - 1 | in %, the phase error of
% E_cc in degrees and the largest off-diagonal |E_cj| (j ~= ch) in %, each on a log axis,
% with each controller's band as solid lines (in the legend).
  h = figure ('visible', 'off');
  e = {squeeze(E1(ch, ch, :)), squeeze(E2(ch, ch, :))};
  off = cell (1, 2);
  Es = {E1, E2};
  for q = 1:2
    o = abs (Es{q}(ch, [1:ch-1, ch+1:end], :));
    off{q} = squeeze (max (o, [], 2));
  end
  col = {'b', 'r'};
  band = {band1, band2};
  what = {@(x) 100 * abs (abs (x) - 1), @(x) abs (180 / pi * angle (x)), @(x) 100 * x};
  yl = {sprintf('| |E_{%d%d}| - 1 | (%%)', ch, ch), sprintf('| phase of E_{%d%d} | (deg)', ch, ch), ...
        sprintf('max_{j~=%d} |E_{%dj}| (%%)', ch, ch)};
  ttl = {sprintf('Figure 18: control effect E = f_{er}/f_e of channel %d, magnitude error', ch), ...
         'phase error', 'cross-coupling into the channel (off-diagonal terms)'};
  for p = 1:3
    subplot (3, 1, p);
    hl = zeros (1, 4);
    for q = 1:2
      y = what{p} (ifelse (p == 3, off{q}, e{q}));
      hl(q) = semilogy (fe, max (y, 1e-4), [col{q} '-'], 'linewidth', 1.2);
      hold on;
    end
    ylim ([1e-3 1e3]);
    for q = 1:2
      b = plot_band_lines (band{q}, col{q});
      hl(2 + q) = b(1);
    end
    grid on;
    ylabel (yl{p});
    title (ttl{p});
    if p == 1
      legend (hl, {sprintf('controller 1 (fit %g-%g Hz)', band1), sprintf('controller 2 (fit %g-%g Hz)', band2), ...
                   'band of controller 1', 'band of controller 2'}, 'location', 'northeast');
    end
  end
  xlabel ('frequency (Hz)');
  if nargin > 6 && ~isempty (file)
    gfst_save_plot (h, file, [900 900]);
  end
end

function v = ifelse (c, a, b)
  if c
    v = a;
  else
    v = b;
  end
end
