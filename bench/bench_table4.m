function bench_table4 ()
% make demo's Table 4 job (examples/gfst_table4.m) in a child octave-cli, as make demo runs
% it; its own timing line (wall clock, and the CPU time of the process) gives the row
% (issue 23: under 45 s).
  here = fileparts (mfilename ('fullpath'));
  oct = fullfile (OCTAVE_HOME (), 'bin', 'octave-cli');
  cmd = sprintf ('cd "%s" && "%s" --no-gui --norc --no-history gfst_table4.m 2>&1', ...
                 fullfile (here, '..', 'examples'), oct);
  t0 = tic;
  [st, out] = system (cmd);
  tw = toc (t0);
  tk = regexp (out, 'all ([0-9.]+) s, CPU ([0-9.]+) s', 'tokens', 'once');
  if st ~= 0 || isempty (tk)
    error ('bench_table4: gfst_table4.m failed (status %d):\n%s', st, out(max (1, end - 2000):end));
  end
  line = regexp (out, 'Time: model[^\n]*\n[^\n]*', 'match', 'once');
  fprintf ('%s\n(the child process: %.1f s; CPU %s s)\n', line, tw, tk{2});
  bench_row ('bench_table4: make demo''s Table 4 job (s)', str2double (tk{1}), 45, '<=');
end
