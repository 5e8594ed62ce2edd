function met = bench_row (name, value, target, kind)
% met = bench_row (name, value, target, kind): one row of the benchmark gate.
% NAME says what is measured and in which unit ('bench_blocks: diagram / Octave loop
% (x)'), VALUE is this run's figure, KIND is '>=' (a ratio or rate: at least TARGET)
% or '<=' (a time: at most TARGET).  Prints the row; when run_benchmarks.m runs the
% benches (environment GFST_BENCH_ROWS names a file), appends it there for the final
% table and the exit status.  A new row is one call at the end of a bench_*.m.
  switch kind
    case '>='
      met = value >= target;
    case '<='
      met = value <= target;
    otherwise
      error ('bench_row: kind must be ''>='' or ''<='' (got ''%s'')', kind);
  end
  if met
    verdict = 'met';
  else
    verdict = 'NOT met';
  end
  fprintf ('  [gate] %s: %.4g (target %s %g): %s\n', name, value, kind, target, verdict);
  file = getenv ('GFST_BENCH_ROWS');
  if ~isempty (file)
    fid = fopen (file, 'a');
    fprintf (fid, '%s\t%.6g\t%s\t%.6g\t%d\n', name, value, kind, target, met);
    fclose (fid);
  end
end
