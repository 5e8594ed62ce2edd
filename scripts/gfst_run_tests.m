function gfst_run_tests(logfile, shard, nshards)
% Run the %!test/%!error blocks of every gfst Octave file (octave/*.m and
% tests/octave/*.m, and octave/private/*.m run from inside that folder) in shard SHARD
% of NSHARDS; print "octave: N passed, N failed".
  root = fileparts(fileparts(mfilename('fullpath')));
  addpath(fullfile(root, 'octave'));
  addpath(fullfile(root, 'tests', 'octave'));
  files = [dir(fullfile(root, 'octave', '*.m')); dir(fullfile(root, 'tests', 'octave', '*.m')); ...
           dir(fullfile(root, 'octave', 'private', '*.m'))];
  here = pwd;
  fid = fopen(logfile, 'w');
  warning ('off', 'Octave:gnuplot-graphics');
  npass = 0; nfail = 0;
  for i = shard:nshards:numel(files)
    f = fullfile(files(i).folder, files(i).name);
    txt = fileread(f);
    if isempty(regexp(txt, '^%!', 'once', 'lineanchors'))
      continue;
    end
    fprintf(fid, '>>> %s\n', f);
    t0 = tic;
    try
      if strcmp(fileparts(files(i).folder), fullfile(root, 'octave'))
        cd(files(i).folder);   % private helpers are visible only from their folder
      end
      [n, nmax] = test(f, 'quiet', fid);
      cd(here);
    catch err
      cd(here);
      fprintf(fid, '!!! %s: %s\n', f, err.message);
      n = 0; nmax = 1;
    end
    npass = npass + n;
    nfail = nfail + (nmax - n);
    status = 'ok';
    if n < nmax
      status = 'FAIL';
    end
    printf('  %-4s %3d/%-3d %6.1fs  %s\n', status, n, nmax, toc(t0), files(i).name);
    close all;
  end
  fclose(fid);
  printf('octave: %d passed, %d failed\n', npass, nfail);
end
