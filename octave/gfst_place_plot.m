% -*- texinfo -*-
% @deftypefn  {} {@var{h} =} gfst_place_plot (@var{prob}, @var{sel})
% @deftypefnx {} {@var{h} =} gfst_place_plot (@var{prob}, @var{sel}, @var{info})
% @deftypefnx {} {@var{h} =} gfst_place_plot (@dots{}, @var{h})
% The planform of a placement problem (@code{gfst_place_problem}) with its aerodynamic
% boxes, the candidates (dots), and the chosen measurement (circles, numbered) and
% excitation points (triangles, numbered) of @var{sel} (@code{gfst_place_points}), as in
% the paper's Figure 15.  With @var{info} (the second output of
% @code{gfst_place_points}), a second panel shows the best and mean objective per
% generation.  Plots into figure @var{h} (default: a new invisible figure) and returns its
% handle; save it with @code{gfst_save_plot}.
% @seealso{gfst_place_points, gfst_place_problem, gfst_save_plot}
% @end deftypefn

function h = gfst_place_plot (prob, sel, info, h)
  fn = 'gfst_place_plot';
  if nargin < 2 || nargin > 4
    gfst_usage ('gfst_place_plot');
  end
  prob = gfst_validate_place (fn, 'prob', prob);
  nc = size (prob.cand, 1);
  if ~isstruct (sel) || ~all (isfield (sel, {'meas', 'exc'}))
    error ('gfst:badType', '%s: sel must be a selection from gfst_place_points (fields meas, exc)', fn);
  end
  gfst_check (fn, 'sel.meas', sel.meas, 'real', 'vector', 'nonempty', 'integer', 'range', [1 nc]);
  gfst_check (fn, 'sel.exc', sel.exc, 'real', 'vector', 'nonempty', 'integer', 'range', [1 nc]);
  if isfield (sel, 'J')
    gfst_check (fn, 'sel.J', sel.J, 'real', 'scalar');
  end
  if nargin < 3
    info = [];
  end
  if ~isempty (info)
    if ~(isstruct (info) && isscalar (info) && isfield (info, 'history'))
      error ('gfst:badType', '%s: info must be the second output of gfst_place_points (field history)', fn);
    end
    gfst_check (fn, 'info.history', info.history, 'real', 'finite', 'nonempty', 'size', [NaN 2]);
    info.history = double (full (info.history));
    if ~isfield (info, 'evaluations')
      error ('gfst:badType', '%s: info must be the second output of gfst_place_points (field evaluations)', fn);
    end
    info.evaluations = gfst_check (fn, 'info.evaluations', info.evaluations, 'real', 'finite', 'scalar', 'integer', 'nonnegative');
  end
  if nargin < 4
    h = [];
  end
  h = gfst_figure_arg (fn, 'h', h);
  fs = 7;
  if ~isempty (info)
    ax = subplot (1, 2, 1);
  else
    ax = gca ();
  end
  hold on;
  box_lines (prob.aero);
  if ~isempty (prob.outline)
    o = prob.outline([1:end 1], :);
    plot (o(:, 2), o(:, 1), 'k-', 'linewidth', 1.5);
  end
  c = prob.cand;
  plot (c(:, 2), c(:, 1), '.', 'color', [0.6 0.6 0.6], 'markersize', 4);
  m = c(sel.meas, :);
  e = c(sel.exc, :);
  plot (m(:, 2), m(:, 1), 'bo', 'markersize', 7, 'linewidth', 1.5);
  plot (e(:, 2), e(:, 1), 'r^', 'markersize', 8, 'linewidth', 1.5, 'markerfacecolor', 'r');
  for i = 1:rows (m)
    text (m(i, 2), m(i, 1), sprintf ('  M%d', i), 'color', 'b', 'fontsize', fs);
  end
  for i = 1:rows (e)
    text (e(i, 2), e(i, 1), sprintf ('  E%d', i), 'color', 'r', 'fontsize', fs, ...
          'verticalalignment', 'top');
  end
  hold off;
  axis equal;
  set (ax, 'ydir', 'reverse', 'fontsize', fs);   % flow (x) downwards, span (y) to the right
  xlabel ('y (span)', 'fontsize', fs);
  ylabel ('x (flow)', 'fontsize', fs);
  ttl = sprintf ('%d measurement (o), %d excitation points', rows (m), rows (e));
  if isfield (sel, 'J')
    ttl = sprintf ('%s, J = %.4g', ttl, sel.J);
  end
  title (ttl, 'fontsize', fs);
  if ~isempty (info)
    ax2 = subplot (1, 2, 2);
    g = 0:rows (info.history) - 1;
    semilogy (g, info.history(:, 1), 'b-', g, info.history(:, 2), 'r--', 'linewidth', 1.5);
    grid on;
    set (ax2, 'fontsize', fs);
    xlabel ('generation', 'fontsize', fs);
    ylabel ('J', 'fontsize', fs);
    legend ({'best', 'mean'}, 'location', 'northeast');
    title (sprintf ('genetic algorithm: %d evaluations', info.evaluations), 'fontsize', fs);
  end
end

function box_lines (aero)
% the box edges of every panel, from its corners and divisions
  for p = 1:numel (aero.panels)
    P = aero.panels(p);
    sd = linspace (0, 1, P.nspan + 1);
    cd = linspace (0, 1, P.nchord + 1);
    if isfield (P, 'span_div') && ~isempty (P.span_div)
      sd = P.span_div(:)';
    end
    if isfield (P, 'chord_div') && ~isempty (P.chord_div)
      cd = P.chord_div(:)';
    end
    le = P.p1(:)' + sd(:) * (P.p4(:)' - P.p1(:)');   % leading-edge points of the strip ends
    ch = P.c1 + sd(:) * (P.c4 - P.c1);
    for i = 1:numel (sd)
      plot (le(i, 2) * [1 1], le(i, 1) + [0 ch(i)], '-', 'color', [0.75 0.75 0.9]);
    end
    for j = 1:numel (cd)
      plot (le(:, 2), le(:, 1) + cd(j) * ch, '-', 'color', [0.75 0.75 0.9]);
    end
  end
end

%!test
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 6, 3), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 3, 0.01);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 4, 'nchord', 3));
%! prob = gfst_place_problem (fe, mdl, aero);
%! [sel, info] = gfst_place_points (prob, 4, 3, 'generations', 5);
%! h = gfst_place_plot (prob, sel, info);
%! % the chosen points are drawn where the candidates are (x downwards, y across)
%! ln = findobj (h, 'type', 'line', 'marker', '^');
%! assert (sort (get (ln, 'ydata')(:)), sort (prob.cand(sel.exc, 1)));
%! assert (sort (get (ln, 'xdata')(:)), sort (prob.cand(sel.exc, 2)));
%! ax = findobj (h, 'type', 'axes', '-not', 'tag', 'legend');
%! assert (numel (ax), 2);
%! best = findobj (h, 'type', 'line', 'linestyle', '-', 'color', [0 0 1]);
%! yd = get (best, 'ydata');
%! if iscell (yd), yd = yd(cellfun (@numel, yd) == rows (info.history)); yd = yd{1}; end
%! assert (yd(:), info.history(:, 1));
%! close (h);
%! h = gfst_place_plot (prob, sel);
%! assert (numel (findobj (h, 'type', 'axes', '-not', 'tag', 'legend')), 1);
%! close (h);

%!error <sel must be a selection> gfst_place_plot (gfst_place_problem (gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 1; 0 1], 0.01, 7e10, 0.3, 2700, 2, 2), 'edge', 1), struct ('Phi', ones (18, 1)), gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 2, 'nchord', 2))), 1)
%!error <prob must be a placement problem> gfst_place_plot (struct (), struct ('meas', 1, 'exc', 1))
%!test
%! % a damaged info or a number that is no figure: errors naming the argument
%! fe = gfst_fe_clamp (gfst_fe_plate ([0 0; 1 0; 1 0.5; 0.5 0.5], 0.008, 71e9, 0.33, 2700, 4, 2), 'edge', 1);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, 2, 0.01);
%! aero = gfst_aero_mesh (struct ('p1', [0 0 0], 'c1', 1, 'p4', [0.5 0.5 0], 'c4', 0.5, 'nspan', 2, 'nchord', 2));
%! prob = gfst_place_problem (fe, mdl, aero);
%! sel = struct ('meas', [1 2 3], 'exc', [4 5]);
%! fail ('gfst_place_plot (prob, sel, [], 99999)', 'h must be the handle of an existing figure');
%! fail ('gfst_place_plot (prob, sel, struct (''history'', {{1, 2}}, ''evaluations'', 1))', 'info.history must be');
%! fail ('gfst_place_plot (prob, sel, struct (''history'', [1 2 3], ''evaluations'', 1))', 'info.history must be');
%! fail ('gfst_place_plot (prob, sel, struct (''history'', [1 2]))', 'field evaluations');
%! fail ('gfst_place_plot (prob, sel, struct (''history'', [1 2], ''evaluations'', ''x''))', 'info.evaluations must be');
