% -*- texinfo -*-
% @deftypefn {} {@var{h} =} gfst_plot_vg (@var{fl})
% @deftypefnx {} {@var{h} =} gfst_plot_vg (@var{fl}, @var{h})
% @deftypefnx {} {@var{h} =} gfst_plot_vg (@dots{}, 'vunit', @var{unit})
% @deftypefnx {} {@var{h} =} gfst_plot_vg (@dots{}, 'method', @var{name})
% V-g and V-f diagrams of a flutter solution from @code{gfst_flutter_pk} or
% @code{gfst_flutter_ss}: damping @code{g = 2 real(s)/abs(s)} (top) and frequency
% in Hz (bottom) against velocity, one line per mode, with the flutter point
% marked when there is one (circle), and the divergence speed (square) when it
% lies in the range.  Plots into figure @var{h} (default: a new invisible
% figure) and returns its handle; save it with @code{gfst_save_plot}.  The velocity axis
% is labelled in @var{unit} (default @code{'m/s'}, the SI units of the flutter functions);
% the damping g is dimensionless.  The titles name the method: @var{name} (e.g.
% @code{'state space, MS 6 lags'}), by default @code{'p-k'} for a result of
% @code{gfst_flutter_pk} and @code{'state space'} for one of @code{gfst_flutter_ss}.
% The flutter and divergence markers are in the legend; the damping axis spans every
% mode's curve (none is clipped).
% @seealso{gfst_flutter_pk, gfst_flutter_ss, gfst_save_plot}
% @end deftypefn

function h = gfst_plot_vg (fl, varargin)
  fn = 'gfst_plot_vg';
  if nargin < 1
    gfst_usage ('gfst_plot_vg');
  end
  h = [];
  if mod (numel (varargin), 2) == 1
    h = varargin{1};
    varargin(1) = [];
  end
  o = gfst_opts (fn, struct ('vunit', 'm/s', 'method', ''), varargin);
  gfst_check (fn, 'vunit', o.vunit, 'string');
  gfst_check (fn, 'fl', fl, 'struct');
  need = {'V', 'damping', 'freq_hz', 'Vf', 'ff'};
  for i = 1:numel (need)
    if ~isfield (fl, need{i})
      error ('gfst:badValue', '%s: fl has no field ''%s''', fn, need{i});
    end
  end
  if ~isscalar (fl)
    error ('gfst:badSize', '%s: fl must be one flutter result (from gfst_flutter_pk or gfst_flutter_ss)', fn);
  end
  if isempty (o.method)
    o.method = 'p-k';
    if isfield (fl, 'method') && ischar (fl.method) && strcmp (fl.method, 'ss')   % gfst_flutter_ss
      o.method = 'state space';
    end
  end
  gfst_check (fn, 'method', o.method, 'string');
  fl.V = gfst_check (fn, 'fl.V', fl.V, 'real', 'finite', 'vector', 'nonempty', 'positive', 'increasing');
  fl.damping = gfst_check (fn, 'fl.damping', fl.damping, 'real');
  fl.freq_hz = gfst_check (fn, 'fl.freq_hz', fl.freq_hz, 'real');
  fl.Vf = gfst_check (fn, 'fl.Vf', fl.Vf, 'real', 'scalar');
  fl.ff = gfst_check (fn, 'fl.ff', fl.ff, 'real', 'scalar');
  if isfield (fl, 'divergence') && ~(isstruct (fl.divergence) && isscalar (fl.divergence) && ...
                                     isfield (fl.divergence, 'V') && isnumeric (fl.divergence.V) && ...
                                     isreal (fl.divergence.V) && isscalar (fl.divergence.V))
    error ('gfst:badValue', '%s: fl.divergence must be a struct with a scalar V', fn);
  end
  if ndims (fl.damping) ~= 2 || size (fl.damping, 2) ~= numel (fl.V) || ~isequal (size (fl.freq_hz), size (fl.damping))
    error ('gfst:badSize', '%s: fl.damping and fl.freq_hz must have one column per velocity', fn);
  end
  h = gfst_figure_arg (fn, 'h', h);
  nm = size (fl.damping, 1);
  names = arrayfun (@(j) sprintf ('mode %d', j), 1:nm, 'UniformOutput', false);
  fs = 7;   % gnuplot's PNG output enlarges the default size 10
  styles = {'-', '--', ':', '-.'};
  ax1 = subplot (2, 1, 1);
  hold on;
  hl = zeros (1, nm);
  for j = 1:nm   % past the colour order, modes change line style
    hl(j) = plot (fl.V, fl.damping(j,:), styles{mod (floor ((j-1) / 7), 4) + 1}, 'linewidth', 1.5, ...
                  'color', colour (j));
  end
  plot ([fl.V(1), fl.V(end)], [0 0], 'k:');
  if ~isnan (fl.Vf)
    hl(end+1) = plot (fl.Vf, 0, 'ko', 'markersize', 8, 'linewidth', 1.5);
    names{end+1} = sprintf ('flutter, %.4g %s', fl.Vf, o.vunit);
    ttl = sprintf ('%s V-g: flutter at V = %.4g %s, f = %.4g Hz', o.method, fl.Vf, o.vunit, fl.ff);
  else
    ttl = sprintf ('%s V-g: no flutter in the range', o.method);
  end
  if isfield (fl, 'divergence') && isstruct (fl.divergence) && isfield (fl.divergence, 'V') ...
     && fl.divergence.V >= fl.V(1) && fl.divergence.V <= fl.V(end)
    hl(end+1) = plot (fl.divergence.V, 0, 'ks', 'markersize', 8, 'linewidth', 1.5);
    names{end+1} = sprintf ('divergence, %.4g %s', fl.divergence.V, o.vunit);
    ttl = sprintf ('%s; divergence at %.4g %s', ttl, fl.divergence.V, o.vunit);
  end
  hold off;
  grid on;
  xlim ([fl.V(1), fl.V(end)]);
  ylim (span (fl.damping));
  set (ax1, 'fontsize', fs);
  title (ttl, 'fontsize', fs);
  ylabel ('damping g = 2 Re(s)/|s| (-)', 'fontsize', fs);
  xlabel (sprintf ('velocity V (%s)', o.vunit), 'fontsize', fs);
  legend (hl, names, 'location', 'southwest');
  ax2 = subplot (2, 1, 2);
  hold on;
  for j = 1:nm
    plot (fl.V, fl.freq_hz(j,:), styles{mod (floor ((j-1) / 7), 4) + 1}, 'linewidth', 1.5, ...
          'color', colour (j));
  end
  set (ax2, 'fontsize', fs);
  if ~isnan (fl.Vf)
    plot (fl.Vf, fl.ff, 'ko', 'markersize', 8);
  end
  hold off;
  grid on;
  xlim ([fl.V(1), fl.V(end)]);
  ylim (span ([fl.freq_hz(:); 0]));
  xlabel (sprintf ('velocity V (%s)', o.vunit), 'fontsize', fs);
  ylabel ('frequency f (Hz)', 'fontsize', fs);
  title (sprintf ('%s V-f', o.method), 'fontsize', fs);
end

function yl = span (y)
  % the finite range of y with a 5 % margin, so that no curve touches the frame
  y = y(isfinite (y));
  if isempty (y)
    yl = [-1 1];
    return;
  end
  lo = min (y(:));
  hi = max (y(:));
  d = max (hi - lo, 1e-3 * max (abs ([lo hi 1])));
  yl = [lo - 0.05 * d, hi + 0.05 * d];
end

function c = colour (j)
  co = get (0, 'defaultaxescolororder');
  c = co(mod (j-1, size (co, 1)) + 1, :);
end

%!test
%! fl.V = 1:5;
%! fl.damping = [-0.1 -0.05 0 0.05 0.1; -0.2 -0.3 -0.4 -0.5 -0.6];
%! fl.freq_hz = [1 1.1 1.2 1.3 1.4; 3 2.9 2.8 2.7 2.6];
%! fl.Vf = 3; fl.ff = 1.2;
%! h = gfst_plot_vg (fl);
%! ax = findobj (h, 'type', 'axes', '-not', 'tag', 'legend');
%! assert (numel (ax), 2);
%! % the plotted mode lines carry the damping and frequency rows
%! yd = get (findobj (ax(end), 'type', 'line'), 'ydata');
%! assert (any (cellfun (@(y) isequal (y, fl.damping(2,:)), yd)));
%! assert (get (get (ax(1), 'xlabel'), 'string'), 'velocity V (m/s)');
%! assert (get (get (ax(end), 'ylabel'), 'string'), 'damping g = 2 Re(s)/|s| (-)');
%! h2 = gfst_plot_vg (fl, 'vunit', 'kt');
%! a2 = findobj (h2, 'type', 'axes', '-not', 'tag', 'legend');
%! assert (get (get (a2(1), 'xlabel'), 'string'), 'velocity V (kt)');
%! close (h2);
%! f = [tempname() '.png'];
%! gfst_save_plot (h, f, [400 300]);
%! assert (exist (f, 'file') == 2);
%! delete (f);
%! close (h);
%!test
%! % the method in both titles; flutter and divergence markers in the legend; no mode
%! % clipped: the damping axis holds every curve
%! fl = struct ('V', 1:5, 'damping', [-0.1 -0.05 0 0.05 0.1; -2 -3 -4 -5 -6], ...
%!              'freq_hz', [1 1.1 1.2 1.3 1.4; 3 2.9 2.8 2.7 2.6], 'Vf', 3, 'ff', 1.2, ...
%!              'divergence', struct ('V', 4.5));
%! h = gfst_plot_vg (fl, 'method', 'state space, MS 4 lags');
%! ax = findobj (h, 'type', 'axes', '-not', 'tag', 'legend');
%! t = cellfun (@(a) get (get (a, 'title'), 'string'), num2cell (ax), 'UniformOutput', false);
%! assert (all (strncmp (t, 'state space, MS 4 lags V-', 24)));
%! yl = get (ax(end), 'ylim');
%! assert (yl(1) < -6 && yl(2) > 0.1);
%! lg = findobj (h, 'type', 'axes', 'tag', 'legend');
%! s = get (lg(end), 'string');
%! assert (any (strncmp (s, 'flutter', 7)) && any (strncmp (s, 'divergence', 10)));
%! close (h);
%! % results of gfst_flutter_pk and gfst_flutter_ss (fl.method 'pk', 'ss') by default
%! fl.method = 'pk';
%! h = gfst_plot_vg (fl);
%! ax = findobj (h, 'type', 'axes', '-not', 'tag', 'legend');
%! assert (strncmp (get (get (ax(end), 'title'), 'string'), 'p-k V-g', 7));
%! close (h);
%! fl.method = 'ss';
%! h = gfst_plot_vg (fl);
%! ax = findobj (h, 'type', 'axes', '-not', 'tag', 'legend');
%! assert (strncmp (get (get (ax(end), 'title'), 'string'), 'state space V-g', 15));
%! close (h);

%!error <unknown option 'unit'> gfst_plot_vg (struct ('V', 1), 'unit', 'kt')
%!error <fl has no field> gfst_plot_vg (struct ('V', 1))
%!error <one column per velocity> gfst_plot_vg (struct ('V', 1:3, 'damping', ones (2, 2), 'freq_hz', ones (2, 2), 'Vf', NaN, 'ff', NaN))
%!error <h must be the handle of an existing figure> gfst_plot_vg (gfst_flutter_pk (eye (2), zeros (2), diag ([1 4]), [0 1], zeros (2,2,2), [1 2], 1, 1), 99999)
%!error <fl must be one flutter result> gfst_plot_vg (repmat (gfst_flutter_pk (eye (2), zeros (2), diag ([1 4]), [0 1], zeros (2,2,2), [1 2], 1, 1), 1, 2))
%!error <fl.V must be positive> gfst_plot_vg (setfield (gfst_flutter_pk (eye (2), zeros (2), diag ([1 4]), [0 1], zeros (2,2,2), [1 2], 1, 1), 'V', [-1 -2]))
%!error <fl.V must be strictly increasing> gfst_plot_vg (setfield (gfst_flutter_pk (eye (2), zeros (2), diag ([1 4]), [0 1], zeros (2,2,2), [1 2], 1, 1), 'V', [1 1]))

