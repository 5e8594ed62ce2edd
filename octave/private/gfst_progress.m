function h = gfst_progress (what, varargin)
% Progress of long work, as one line on stdout that is rewritten in place.
%   h = gfst_progress ('start', label, n, on)   on: the caller's 'progress' option
%                                               (default false: h prints nothing)
%   h = gfst_progress ('update', h, i)          i of n done (returns h; need not be kept)
%   gfst_progress ('done', h)                   ends the line with the total time
% A caller does   h = gfst_progress ('start', 'DLM', nk, opt.progress);
%                 for j = 1:nk, ..., gfst_progress ('update', h, j); end
%                 gfst_progress ('done', h);
  switch what
    case 'start'
      if numel (varargin) < 2
        error ('gfst:badArgCount', 'gfst_progress: start needs a label and a count');
      end
      on = numel (varargin) >= 3 && ~isempty (varargin{3}) && logical (varargin{3}(1));
      h = struct ('label', varargin{1}, 'n', varargin{2}, 'on', on, 't0', tic ());
      if on
        show (h, 0, '');
      end
    case 'update'
      h = varargin{1};
      if h.on
        show (h, varargin{2}, '');
      end
    case 'done'
      h = varargin{1};
      if h.on
        show (h, h.n, sprintf (', done in %.1f s\n', toc (h.t0)));
      end
    otherwise
      error ('gfst:badValue', 'gfst_progress: unknown action ''%s''', what);
  end
end

function show (h, i, tail)
  if h.n > 0
    pct = 100 * i / h.n;
  else
    pct = 100;
  end
  fprintf ('\r%s: %d/%d (%3.0f%%)%s', h.label, i, h.n, pct, tail);
  if exist ('OCTAVE_VERSION', 'builtin')
    fflush (stdout);
  end
end

%!test
%! out = evalc ('h = gfst_progress (''start'', ''DLM'', 4, true); for i = 1:4, gfst_progress (''update'', h, i); end; gfst_progress (''done'', h);');
%! lines = strsplit (out, char (13));
%! assert (lines{2}, 'DLM: 0/4 (  0%)');
%! assert (lines{4}, 'DLM: 2/4 ( 50%)');
%! assert (numel (lines), 7);
%! assert (~isempty (regexp (lines{7}, '^DLM: 4/4 \(100%\), done in [0-9.]+ s\n$', 'once')));
%!test
%! out = evalc ('h = gfst_progress (''start'', ''x'', 3); gfst_progress (''update'', h, 1); gfst_progress (''done'', h);');
%! assert (out, '');
%! out = evalc ('h = gfst_progress (''start'', ''x'', 3, false); gfst_progress (''update'', h, 1); gfst_progress (''done'', h);');
%! assert (out, '');
%!error <gfst_progress: unknown action> gfst_progress ('stop', 1)
%!error <start needs a label> gfst_progress ('start', 'x')
