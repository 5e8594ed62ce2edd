% -*- texinfo -*-
% @deftypefn  {} {@var{h} =} gfst_plot_nyquist (@var{res})
% @deftypefnx {} {@var{h} =} gfst_plot_nyquist (@var{res}, @var{h})
% @deftypefnx {} {@var{h} =} gfst_plot_nyquist (@dots{}, @var{name}, @var{value})
% Nyquist plot of the characteristic loci of @code{gfst_flutter_frf} and its flutter
% margin.
%
% Top: the loci (eigenvalues of @code{q_inf Q_em H} over the measured frequencies,
% ordered into curves by continuity; the mirror images of negative frequencies dotted)
% at the speeds of option @code{'V'} (the nearest of @code{res.V}; default three: V(1),
% the last speed below flutter and V(end)), with the critical point 1 (black +).  The
% view is the disc of radius @code{'radius'} [2] around 1.  Bottom: the margin (smallest
% distance of the loci to 1) against V, the flutter speed marked.  Plots into figure
% @var{h} (default: a new invisible figure) and returns its handle.
% @seealso{gfst_flutter_frf, gfst_save_plot}
% @end deftypefn

function h = gfst_plot_nyquist (res, varargin)
  fn = 'gfst_plot_nyquist';
  if nargin < 1
    gfst_usage (fn);
  end
  h = [];
  if mod (numel (varargin), 2) == 1
    h = varargin{1};
    varargin(1) = [];
  end
  o = gfst_opts (fn, struct ('V', [], 'radius', 2), varargin);
  gfst_check (fn, 'res', res, 'struct');
  if ~isscalar (res)
    error ('gfst:badSize', '%s: res must be one struct (a result of gfst_flutter_frf)', fn);
  end
  for fld = {'V', 'loci', 'margin', 'Vf', 'ff'}
    if ~isfield (res, fld{1})
      error ('gfst:badValue', '%s: res has no field ''%s'' (a result of gfst_flutter_frf)', fn, fld{1});
    end
  end
  nV = numel (res.V);
  if ndims (res.loci) > 3 || size (res.loci, 3) ~= nV || numel (res.margin) ~= nV
    error ('gfst:badSize', '%s: res.loci and res.margin must have one page/entry per speed res.V', fn);
  end
  if size (res.loci, 1) > size (res.loci, 2)
    error ('gfst:badSize', '%s: res.loci must be n_exc x nf x nV with fewer loci than frequencies', fn);
  end
  gfst_check (fn, 'res.V', res.V, 'real', 'finite', 'vector', 'nonempty');
  gfst_check (fn, 'res.Vf', res.Vf, 'real', 'scalar');
  gfst_check (fn, 'res.ff', res.ff, 'real', 'scalar');
  gfst_check (fn, 'res.loci', res.loci, 'numeric', 'finite');
  gfst_check (fn, 'res.margin', res.margin, 'real', 'finite');
  gfst_check (fn, 'radius', o.radius, 'real', 'finite', 'scalar', 'positive');
  if isempty (o.V)
    i = [1, nV];
    below = find (res.V < res.Vf, 1, 'last');   % empty when Vf is NaN
    if ~isempty (below)
      i = [1, below, nV];
    end
  else
    gfst_check (fn, 'V', o.V, 'real', 'finite', 'vector', 'positive');
    [~, i] = min (abs (res.V(:) - o.V(:).'), [], 1);
  end
  i = unique (i);
  h = gfst_figure_arg (fn, 'h', h);   % an existing figure only, kept hidden
  fs = 7;
  subplot (3, 1, [1 2]);
  hold on;
  names = {};
  lines = [];
  for j = 1:numel (i)
    lam = order_loci (res.loci(:, :, i(j)));
    c = colour (j);
    for m = 1:size (lam, 1)
      hl = plot (real (lam(m,:)), imag (lam(m,:)), '-', 'color', c, 'linewidth', 1.2);
      plot (real (lam(m,:)), -imag (lam(m,:)), ':', 'color', c);
    end
    lines(end+1) = hl;
    names{end+1} = sprintf ('V = %.4g', res.V(i(j)));
  end
  plot (1, 0, 'k+', 'markersize', 10, 'linewidth', 2);
  hold off;
  axis ([1 - o.radius, 1 + o.radius, -o.radius, o.radius]);
  axis ('square');
  grid on;
  legend (lines, names, 'location', 'northwest');
  xlabel ('Re \lambda', 'fontsize', fs);
  ylabel ('Im \lambda', 'fontsize', fs);
  title ('characteristic loci of q_\infty Q_{em} H; critical point 1', 'fontsize', fs);
  subplot (3, 1, 3);
  plot (res.V, res.margin, 'b-', 'linewidth', 1.5);
  hold on;
  if ~isnan (res.Vf)
    plot (res.Vf, 0, 'ko', 'markersize', 8);
    ttl = sprintf ('margin; flutter at V = %.4g, f = %.4g Hz', res.Vf, res.ff);
  else
    ttl = 'margin; no flutter in the range';
  end
  hold off;
  grid on;
  xlabel ('V', 'fontsize', fs);
  ylabel ('min |\lambda - 1|', 'fontsize', fs);
  title (ttl, 'fontsize', fs);
end

function c = colour (j)
  c = [0 0.447 0.741; 0.85 0.325 0.098; 0.466 0.674 0.188; 0.494 0.184 0.556; 0.929 0.694 0.125];
  c = c(mod (j - 1, size (c, 1)) + 1, :);
end

function lam = order_loci (lam)
  % each frequency's eigenvalues matched greedily to the previous frequency's
  [n, nq] = size (lam);
  for j = 2:nq
    prev = lam(:, j-1);
    cur = lam(:, j);
    out = cur;
    used = false (n, 1);
    for m = 1:n
      dist = abs (cur - prev(m));
      dist(used) = Inf;
      [~, p] = min (dist);
      out(m) = cur(p);
      used(p) = true;
    end
    lam(:, j) = out;
  end
end

%!test
%! % two uncoupled loci: circles through 0 (a 2 x 2 diagonal loop gain), ordered into curves
%! w = linspace (0.5, 2, 60);
%! lam = [1 ./ (1 - w.^2 + 0.2i*w); 0.5 ./ (4 - w.^2 + 0.4i*w)];
%! lam([1 2], 2:2:end) = lam([2 1], 2:2:end);      % eig's order may swap them
%! res = struct ('V', [1 2], 'loci', cat (3, lam, 2*lam), 'margin', [0.5 0.2], 'Vf', NaN, 'ff', NaN);
%! h = gfst_plot_nyquist (res, 'V', 2);
%! ax = get (findobj (h, 'type', 'line', 'marker', '+'), 'parent');
%! l = findobj (ax, 'type', 'line', 'linestyle', '-', 'linewidth', 1.2);
%! x = sortrows (cell2mat (get (l, 'xdata')));
%! lam0 = [1 ./ (1 - w.^2 + 0.2i*w); 0.5 ./ (4 - w.^2 + 0.4i*w)];
%! assert (x, sortrows (2 * real (lam0)), 1e-14);
%! close (h);

%!error <res has no field> gfst_plot_nyquist (struct ('V', 1))
%!error <one page/entry per speed> gfst_plot_nyquist (struct ('V', [1 2], 'loci', ones (2, 3), 'margin', [1 1], 'Vf', NaN, 'ff', NaN))
