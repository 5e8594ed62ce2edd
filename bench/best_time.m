function t = best_time (fh, n)
% t = best_time (fh, n): the best wall-clock time of n calls of fh (the machine is
% shared: the minimum is the least disturbed run).
  t = inf;
  for i = 1:n
    t0 = tic;
    fh ();
    t = min (t, toc (t0));
  end
end
