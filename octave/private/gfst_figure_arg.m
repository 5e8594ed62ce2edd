function h = gfst_figure_arg (fn, name, h)
% h = gfst_figure_arg (fn, name, h): the figure a plotting function draws into: a new
% invisible one when H is empty, else H itself, cleared, which must be the handle of
% an existing figure (a number that is not one would create that figure).  H is
% made the current figure without being shown (figure (h) would make it visible).
  if isempty (h)
    h = figure ('visible', 'off');
    return;
  end
  if ~(isscalar (h) && ~islogical (h) && ~ischar (h) && ishghandle (h) && strcmp (get (h, 'type'), 'figure'))
    error ('gfst:badValue', '%s: %s must be the handle of an existing figure (e.g. from figure)', fn, name);
  end
  set (0, 'currentfigure', h);
  clf (h);
end

%!test
%! f = figure ('visible', 'off');
%! plot (1:3);
%! assert (gfst_figure_arg ('f', 'h', f), f);
%! assert (isempty (get (f, 'children')));
%! assert (get (f, 'visible'), 'off');   % a hidden figure stays hidden
%! close (f);
%! g = gfst_figure_arg ('f', 'h', []);
%! assert (strcmp (get (g, 'visible'), 'off'));
%! close (g);
%!error <h must be the handle of an existing figure> gfst_figure_arg ('f', 'h', 99999)
%!error <h must be the handle of an existing figure> gfst_figure_arg ('f', 'h', 'a')
%!error <h must be the handle of an existing figure> gfst_figure_arg ('f', 'h', [1 2])
%!error <h must be the handle of an existing figure> gfst_figure_arg ('f', 'h', true)
