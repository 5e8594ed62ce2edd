function gfst_badinput_child (fi, start, stride, outfile)
% gfst_badinput_child (fi, start, stride, outfile): run the bad-input cases
% start, start + stride, ... of function number FI of gfst_badinput_calls and append
% one line per case to OUTFILE: 'S i' before it runs, then
% 'R i <class> <seconds> <error id> <message>' (tab separated).  Classes: gfst (an
% error with a gfst: id), other (any other error), nonfinite (no error, NaN or Inf in
% an output where the valid call has none), accepted (no error, finite outputs).
% A case that never gets its R line hung or crashed the process (the parent decides).
  warning ('off', 'all');
  [calls, F] = gfst_badinput_calls ();
  c = calls(fi);
  args = eval (c.args);
  cases = gfst_badinput_cases (args);
  o = cell (1, c.nout);
  [o{:}] = feval (c.fn, args{:});
  base = [nonfinite_paths(o, 'out'), c.nan_ok];
  figs = F.fig;
  plots = ~isempty (strfind (c.fn, 'plot'));
  fid = fopen (outfile, 'a');
  for i = start:stride:rows (cases)
    fprintf (fid, 'S %d\n', i);
    fflush (fid);
    fprintf (stderr, '@@case %d\n', i);
    fflush (stderr);
    a = cases{i, 2};
    if plots
      % a scratch current figure, so that a failed case cannot spoil the next
      figure ('visible', 'off');
    end
    o = cell (1, c.nout);
    t0 = tic;
    id = '';
    msg = '';
    try
      [o{:}] = feval (c.fn, a{:});
      bad = setdiff (nonfinite_paths (o, 'out'), base);
      if isempty (bad)
        cls = 'accepted';
      else
        cls = 'nonfinite';
        msg = strjoin (bad, ' ');
      end
    catch err
      id = err.identifier;
      msg = err.message;
      if strncmp (id, 'gfst:', 5)
        cls = 'gfst';
      else
        cls = 'other';
      end
    end
    dt = toc (t0);
    msg = regexprep (msg, '[\t\n\r]', ' ');
    if numel (msg) > 300
      msg = [msg(1:300) '...'];
    end
    fprintf (fid, 'R %d\t%s\t%.3f\t%s\t%s\t%s\n', i, cls, dt, cases{i, 1}, id, msg);
    fflush (fid);
    h = get (0, 'children');
    delete (h(~ismember (h, figs)));
  end
  fprintf (fid, 'E\n');
  fclose (fid);
end

function p = nonfinite_paths (x, name)
% names of the numeric parts of X holding NaN or Inf
  p = {};
  if isnumeric (x)
    if ~all (isfinite (x(:)))
      p = {name};
    end
  elseif isstruct (x)
    f = fieldnames (x);
    for e = 1:numel (x)
      for q = 1:numel (f)
        p = [p, nonfinite_paths(x(e).(f{q}), [name '.' f{q}])];
      end
    end
  elseif iscell (x)
    for e = 1:numel (x)
      p = [p, nonfinite_paths(x{e}, sprintf ('%s{%d}', name, e))];
    end
  end
end
