function counts = gfst_badinput_run (varargin)
% counts = gfst_badinput_run ('name', value, ...): the bad-input matrix.  Runs the
% cases of every function of gfst_badinput_calls in child octave-cli processes
% (address space limited with ulimit -v, one case at a time under a timeout), prints
% a table by class and returns the counts (functions x classes).
% Options: 'jobs' (parallel children, 2), 'timeout' (s per case, 10, multiplied by the load
% average per core when it is above 1), 'mem_mb' (the
% children's address space, 3000), 'stride' (run every stride-th case, 1 = all),
% 'only' (cell of function names), 'out' (folder for the logs, build/badinput),
% 'octave' (the child command, octave-cli), 'root' (the tree whose octave/ folder is
% tested, default this one; e.g. build/asan-mex/root for sanitized MEX files).
% Classes: gfst (clean gfst: error), other (any other error), nonfinite (silent NaN or
% Inf), accepted (finite result), hang (timeout), crash (the child died).
  o = struct ('jobs', 2, 'timeout', 10, 'mem_mb', 3000, 'stride', 1, 'only', {{}}, ...
              'out', '', 'octave', 'octave-cli', 'root', '');
  for i = 1:2:numel (varargin)
    o.(varargin{i}) = varargin{i+1};
  end
  here = fileparts (mfilename ('fullpath'));
  root = fileparts (fileparts (here));
  if ~isempty (o.root)
    root = make_absolute_filename (o.root);
  end
  if isempty (o.out)
    o.out = fullfile (root, 'build', 'badinput');
  end
  o.out = make_absolute_filename (o.out);
  if ~exist (fullfile (o.out, 'cwd'), 'dir')
    mkdir (fullfile (o.out, 'cwd'));   % the children's working folder (files the cases write)
  end
  addpath (fullfile (root, 'octave'));
  addpath (here);
  warning ('off', 'all');
  calls = gfst_badinput_calls ();
  close all;
  sel = 1:numel (calls);
  if ~isempty (o.only)
    sel = find (ismember ({calls.fn}, o.only));
  end
  % number of cases per function (generated here from the same valid calls)
  [calls, F] = gfst_badinput_calls ();
  ncase = zeros (1, numel (calls));
  labels = cell (1, numel (calls));
  for fi = sel
    cs = gfst_badinput_cases (eval (calls(fi).args));
    ncase(fi) = rows (cs);
    labels{fi} = cs(:, 1);
  end
  close all;
  classes = {'gfst', 'other', 'nonfinite', 'accepted', 'hang', 'crash'};
  res = cell (1, numel (calls));   % per function: n x 1 class index, labels, messages
  queue = sel;
  slots = struct ('pid', {}, 'fi', {}, 'file', {}, 'errfile', {}, 'pos', {}, 'last', {}, 'since', {});
  t_all = tic;
  while ~isempty (queue) || ~isempty (slots)
    while numel (slots) < o.jobs && ~isempty (queue)
      fi = queue(1); queue(1) = [];
      res{fi} = struct ('cls', zeros (ncase(fi), 1), 'label', {cell(ncase(fi), 1)}, ...
                        'msg', {cell(ncase(fi), 1)}, 'stderr', {cell(ncase(fi), 1)});
      res{fi}.label = labels{fi};
      file = fullfile (o.out, sprintf ('%s.log', calls(fi).fn));
      for f = {file, [file '.err']}
        if exist (f{1}, 'file')
          delete (f{1});
        end
      end
      s = struct ('pid', 0, 'fi', fi, 'file', file, 'errfile', [file '.err'], 'pos', 0, 'last', 0, 'since', 0);
      s = launch (s, 1, o, root, here);
      slots(end+1) = s;
    end
    pause (0.05);
    k = 1;
    while k <= numel (slots)
      s = slots(k);
      [s, res{s.fi}, done] = poll (s, res{s.fi}, o, root, here, ncase(s.fi));
      if done
        slots(k) = [];
      else
        slots(k) = s;
        k = k + 1;
      end
    end
  end
  counts = zeros (numel (sel), numel (classes));
  fid = fopen (fullfile (o.out, 'cases.tsv'), 'w');
  for j = 1:numel (sel)
    fi = sel(j);
    r = res{fi};
    run = find (r.cls > 0);
    counts(j, :) = accumarray (r.cls(run), 1, [numel(classes) 1])';
    for i = run'
      fprintf (fid, '%s\t%d\t%s\t%s\t%s\t%s\n', calls(fi).fn, i, classes{r.cls(i)}, r.label{i}, r.msg{i}, r.stderr{i});
    end
  end
  fclose (fid);
  printf ('%-26s', 'function');
  printf ('%10s', classes{:});
  printf ('%8s\n', 'stderr');
  for j = 1:numel (sel)
    r = res{sel(j)};
    printf ('%-26s', calls(sel(j)).fn);
    printf ('%10d', counts(j, :));
    printf ('%8d\n', sum (~cellfun (@isempty, r.stderr)));
  end
  printf ('%-26s', 'total');
  printf ('%10d', sum (counts, 1));
  nerr = sum (cellfun (@(r) sum (~cellfun (@isempty, r.stderr)), res(sel)));
  printf ('%8d\n', nerr);
  printf ('%d cases of %d functions in %.0f s (stride %d); details in %s\n', sum (counts(:)), ...
          numel (sel), toc (t_all), o.stride, fullfile (o.out, 'cases.tsv'));
end

function s = launch (s, start, o, root, here)
  ev = sprintf ('addpath(''%s''); addpath(''%s''); gfst_badinput_child(%d, %d, %d, ''%s'')', ...
                fullfile (root, 'octave'), here, s.fi, start, o.stride, s.file);
  lim = '';
  if isfinite (o.mem_mb)   % Inf: no limit (AddressSanitizer reserves terabytes of address space)
    lim = sprintf ('ulimit -v %d && ', o.mem_mb * 1024);
  end
  cmd = sprintf (['cd ''%s'' && %sOMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 exec setsid %s ' ...
                  '--no-gui --norc --no-history --eval "%s" >> %s 2>&1'], ...
                 fullfile (o.out, 'cwd'), lim, o.octave, ev, s.errfile);
  s.pid = system (cmd, false, 'async');
  s.last = 0;
  s.since = tic;
end

function [s, r, done] = poll (s, r, o, root, here, n)
  done = false;
  [pid, status] = waitpid (s.pid, WNOHANG);
  exited = pid == s.pid;
  lines = read_new (s);
  for j = 1:numel (lines)
    L = lines{j};
    if strncmp (L, 'S ', 2)
      s.last = str2double (L(3:end));
      s.since = tic;
    elseif strncmp (L, 'R ', 2)
      f = strsplit (L(3:end), "\t");
      i = str2double (f{1});
      r.cls(i) = find (strcmp (f{2}, {'gfst', 'other', 'nonfinite', 'accepted'}));
      r.label{i} = f{4};
      r.msg{i} = strjoin (f(5:end), ' ');
      s.last = 0;
    elseif strcmp (L, 'E')
      done = true;
    end
  end
  s.pos = s.pos + sum (cellfun (@numel, lines) + 1);
  tlim = o.timeout * load_factor ();
  if ~done && ~exited && s.last > 0 && toc (s.since) > tlim
    kill (-s.pid, 9);
    waitpid (s.pid);
    r = mark (r, s.last, 5, sprintf ('no result in %g s (%g s, scaled by the load)', tlim, o.timeout));
    exited = true;
    status = 0;
  elseif exited && ~done
    if s.last > 0
      r = mark (r, s.last, 6, sprintf ('child died (status %d)', status));
    end
  end
  if done || exited
    r = stderr_lines (r, s.errfile);
  end
  if exited && ~done
    next = s.last + o.stride;
    if s.last == 0 || next > n
      done = true;
      if s.last == 0 && all (r.cls == 0)
        r = mark (r, 1, 6, sprintf ('child failed before the first case (status %d): see %s', status, s.errfile));
      end
    else
      s.pos = file_size (s.file);
      s = launch (s, next, o, root, here);
    end
  end
  if done
    waitpid (s.pid);
  end
end

function r = mark (r, i, cls, msg)
  r.cls(i) = cls;
  r.msg{i} = msg;
end

function lines = read_new (s)
  lines = {};
  if ~exist (s.file, 'file')
    return;
  end
  fid = fopen (s.file, 'r');
  fseek (fid, s.pos, 'bof');
  txt = fread (fid, Inf, 'char=>char')';
  fclose (fid);
  nl = find (txt == "\n", 1, 'last');
  if isempty (nl)
    return;
  end
  lines = strsplit (txt(1:nl-1), "\n");
end

function n = file_size (f)
  d = dir (f);
  n = d.bytes;
end

function r = stderr_lines (r, errfile)
% anything a case printed to stderr (e.g. LAPACK's XERBLA), attributed by the markers
  if ~exist (errfile, 'file')
    return;
  end
  txt = strsplit (fileread (errfile), "\n");
  i = 0;
  for j = 1:numel (txt)
    t = strtrim (txt{j});
    m = regexp (t, '^@@case (\d+)$', 'tokens', 'once');
    if ~isempty (m)
      i = str2double (m{1});
    elseif i > 0 && ~isempty (t) && i <= numel (r.stderr)
      r.stderr{i} = strtrim ([r.stderr{i} ' ' t]);
    end
  end
end

% A case's time limit grows with the machine's load (the 1-minute load average per core,
% at least 1): on a shared machine a case that takes 2 s alone takes 2 load times as long.
function f = load_factor ()
  f = 1;
  if ~exist ('/proc/loadavg', 'file')
    return;
  end
  txt = fileread ('/proc/loadavg');
  la = sscanf (txt, '%f', 1);
  if ~isempty (la) && isfinite (la)
    f = max (1, la / nproc ());
  end
end
