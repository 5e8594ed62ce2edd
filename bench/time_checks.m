function t = time_checks (fh, n)
% t = time_checks (fh, n): best_time (fh, n) with octave/private on the path, so that
% fh can call the argument checkers (gfst_check, gfst_validate_*) by name: a benchmark
% times the checks of a call apart from the call.
  p = fullfile (fileparts (mfilename ('fullpath')), '..', 'octave', 'private');
  addpath (p);
  try
    t = best_time (fh, n);
  catch err
    rmpath (p);
    rethrow (err);
  end
  rmpath (p);
end
