% Run every bench/bench_*.m in turn (make bench) and gate on their targets.  Each
% prints its own timings and ratios against the plain Octave way of doing the same
% work, and reports its gated figures by bench_row (name, value, target, kind);
% this script ends with the table of every row (value, target, met) and exits
% non-zero when a target is missed or a bench fails.  Keep the whole under 5 min.
here = fileparts (mfilename ('fullpath'));
if isempty (here)
  here = pwd ();
end
addpath (fullfile (here, '..', 'octave'));
addpath (here);
rows_file = [tempname() '.tsv'];
setenv ('GFST_BENCH_ROWS', rows_file);
files = dir (fullfile (here, 'bench_*.m'));
files = files(~strcmp ({files.name}, 'bench_row.m'));
failed = {};
t_all = tic;
for i = 1:numel (files)
  [~, name] = fileparts (files(i).name);
  fprintf ('\n==== %s\n', name);
  t0 = tic;
  try
    feval (name);
  catch err
    fprintf ('%s failed: %s\n', name, err.message);
    failed{end + 1} = name;
  end
  fprintf ('(%s: %.0f s)\n', name, toc (t0));
end
setenv ('GFST_BENCH_ROWS', '');
names = {};  vals = [];  kinds = {};  targets = [];  met = [];
if exist (rows_file, 'file')
  L = strsplit (fileread (rows_file), "\n");
  L = L(~cellfun ('isempty', L));
  for i = 1:numel (L)
    f = strsplit (L{i}, "\t");
    names{end + 1} = f{1};
    vals(end + 1) = str2double (f{2});
    kinds{end + 1} = f{3};
    targets(end + 1) = str2double (f{4});
    met(end + 1) = str2double (f{5});
  end
  delete (rows_file);
end
w = max ([cellfun('length', names), 3]);
fprintf ('\n==== benchmark gate (%d rows, %.0f s in all)\n', numel (names), toc (t_all));
fprintf ('%-*s  %10s  %12s  %s\n', w, 'row', 'value', 'target', 'met');
for i = 1:numel (names)
  v = {'NOT met', 'met'};
  fprintf ('%-*s  %10.4g  %2s %9.4g  %s\n', w, names{i}, vals(i), kinds{i}, targets(i), v{met(i) + 1});
end
nmiss = sum (~met);
for i = 1:numel (failed)
  fprintf ('%s failed (no rows from it)\n', failed{i});
end
if nmiss > 0 || ~isempty (failed)
  fprintf ('gate: %d of %d targets missed, %d benches failed\n', nmiss, numel (names), numel (failed));
  exit (1);
end
fprintf ('gate: all %d targets met\n', numel (names));
