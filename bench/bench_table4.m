function bench_table4 ()
% make demo's Table 4 job (examples/gfst_table4.m) in a child octave-cli, as make demo runs
% it; its own timing line (wall clock, and the CPU time of the process) gives the rows.
% ---- gate rows (issue 23): 'ROW table4_demo <s> s target < 45', and table4_demo_cpu ---------
  here = fileparts (mfilename ('fullpath'));
  oct = fullfile (OCTAVE_HOME (), 'bin', 'octave-cli');
  cmd = sprintf ('cd "%s" && "%s" --no-gui --norc --no-history gfst_table4.m 2>&1', ...
                 fullfile (here, '..', 'examples'), oct);
  t0 = tic;
  [st, out] = system (cmd);
  tw = toc (t0);
  tk = regexp (out, 'sampled study [0-9.]+ s, all ([0-9.]+) s, CPU ([0-9.]+) s', 'tokens', 'once');
  if st ~= 0 || isempty (tk)
    fprintf ('gfst_table4.m failed (status %d):\n%s\n', st, out(max (1, end - 2000):end));
    fprintf ('ROW table4_demo NaN s target < 45\n');
    fprintf ('ROW table4_demo_cpu NaN s target < 45\n');
    return;
  end
  line = regexp (out, 'Time: model[^\n]*\n[^\n]*', 'match', 'once');
  fprintf ('%s\n(the child process: %.1f s)\n', line, tw);
  fprintf ('ROW table4_demo %s s target < 45\n', tk{1});
  fprintf ('ROW table4_demo_cpu %s s target < 45\n', tk{2});
end
