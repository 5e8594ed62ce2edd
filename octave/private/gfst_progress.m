function h = gfst_progress (what, varargin)
% Progress of long work, as one line on stdout that is rewritten in place:
%   "label: unit i/n (p%), about T s left", then "label: unit n/n (100%), done in T s".
%   h = gfst_progress ('start', label, n, on, unit)   label: the public function's name;
%                                   unit: what is counted ('speeds', 'k'; default 'steps');
%                                   on: the caller's 'progress' option; [] or omitted:
%                                   the session default, gfst_options ('progress')
%   h = gfst_progress ('update', h, i)          i of n done (returns h; need not be kept;
%                                   i > n raises n to i: an estimated n is never exceeded)
%   gfst_progress ('done', h)                   ends the line with the total time
% A caller does   h = gfst_progress ('start', 'gfst_dlm', nk, opt.progress, 'k');
%                 for j = 1:nk, ..., gfst_progress ('update', h, j); end
%                 gfst_progress ('done', h);
  switch what
    case 'start'
      if numel (varargin) < 2
        error ('gfst:badArgCount', 'gfst_progress: start needs a label and a count');
      end
      on = [];
      if numel (varargin) >= 3
        on = varargin{3};
      end
      if isempty (on)
        on = gfst_options ('progress');
      else
        gfst_check (varargin{1}, 'progress', on, 'logical');   % the caller's option
      end
      unit = 'steps';
      if numel (varargin) >= 4
        unit = varargin{4};
      end
      h = struct ('label', varargin{1}, 'unit', unit, 'n', varargin{2}, 'on', logical (on(1)), ...
                  't0', tic ());
      if h.on
        show (h, 0, '', false);
      end
    case 'update'
      h = varargin{1};
      if h.on
        i = varargin{2};
        h.n = max (h.n, i);   % more work than the caller expected: never above 100 %
        tail = '';
        if i > 0 && i < h.n
          tail = sprintf (', about %s left', secs (toc (h.t0) * (h.n - i) / i));
        end
        show (h, i, tail, false);
      end
    case 'done'
      h = varargin{1};
      if h.on
        show (h, h.n, sprintf (', done in %s', secs (toc (h.t0))), true);
      end
    otherwise
      error ('gfst:badValue', 'gfst_progress: unknown action ''%s''', what);
  end
end

function s = secs (t)
  if t < 10
    s = sprintf ('%.1f s', t);
  elseif t < 120
    s = sprintf ('%.0f s', t);
  else
    s = sprintf ('%.0f min', t / 60);
  end
end

function show (h, i, tail, last)
  if h.n > 0
    pct = 100 * i / h.n;
  else
    pct = 100;
  end
  % padded so that a shorter line overwrites a longer one
  fprintf ('\r%-60s', sprintf ('%s: %s %d/%d (%.0f%%)%s', h.label, h.unit, i, h.n, pct, tail));
  if last
    fprintf ('\n');
  end
  if exist ('OCTAVE_VERSION', 'builtin')
    fflush (stdout);
  end
end

%!test
%! out = evalc ('h = gfst_progress (''start'', ''gfst_dlm'', 4, true, ''k''); for i = 1:4, gfst_progress (''update'', h, i); end; gfst_progress (''done'', h);');
%! lines = strtrim (strsplit (out, char (13)));
%! assert (lines{2}, 'gfst_dlm: k 0/4 (0%)');
%! assert (~isempty (regexp (lines{4}, '^gfst_dlm: k 2/4 \(50%\), about [0-9.]+ s left$', 'once')));
%! assert (lines{6}, 'gfst_dlm: k 4/4 (100%)');
%! assert (numel (lines), 7);
%! assert (~isempty (regexp (lines{7}, '^gfst_dlm: k 4/4 \(100%\), done in [0-9.]+ s', 'once')));
%!test
%! % off: silent; omitted or []: the session default (gfst_options)
%! out = evalc ('h = gfst_progress (''start'', ''x'', 3, false); gfst_progress (''update'', h, 1); gfst_progress (''done'', h);');
%! assert (out, '');
%! old = gfst_options ('progress', false);
%! unwind_protect
%!   out = evalc ('h = gfst_progress (''start'', ''x'', 3); gfst_progress (''update'', h, 1); gfst_progress (''done'', h);');
%!   assert (out, '');
%!   gfst_options ('progress', true);
%!   out = evalc ('h = gfst_progress (''start'', ''x'', 3, []); gfst_progress (''done'', h);');
%!   assert (~isempty (strfind (out, 'x: steps 3/3 (100%), done in')));
%! unwind_protect_cleanup
%!   gfst_options ('progress', old);
%! end_unwind_protect
%!test
%! % a count beyond the expected total raises the total (the line never reads over 100 %)
%! out = evalc ('h = gfst_progress (''start'', ''x'', 2, true); h = gfst_progress (''update'', h, 3); gfst_progress (''done'', h);');
%! assert (~isempty (strfind (out, 'x: steps 3/3 (100%)')));
%! assert (isempty (strfind (out, '150%')));
%!error <gfst_progress: unknown action> gfst_progress ('stop', 1)
%!error <start needs a label> gfst_progress ('start', 'x')
%!error <f: progress must be true or false> gfst_progress ('start', 'f', 3, NaN)
