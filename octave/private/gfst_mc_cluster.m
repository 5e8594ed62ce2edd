function out = gfst_mc_cluster (fun, n, conn)
% out = gfst_mc_cluster (fun, n, conn): out{i} = fun (i) for i = 1:n (a 1 x n cell, in
% order) over a cluster of machines, through the parallel package's own cluster functions:
% netcellfun over the servers of conn (pconnect; pserver on each machine).  The package
% schedules the calls and runs each server's share in its local processes (network_set
% 'nlocaljobs').  Before calling fun each server adds gfst's directory to its path, so
% gfst must lie at the same place on every machine (a shared file system) and fun must be
% an anonymous function calling public functions only.  Errors propagate.
  if ~strcmp (class (conn), 'pconnections')
    error ('gfst:badType', 'gfst_mc_cluster: cluster must be the connections of pconnect (parallel package)');
  end
  pkg ('load', 'parallel');
  here = fileparts (fileparts (mfilename ('fullpath')));   % octave/, the parent of private/
  % the cell's elements are evaluated in order: the path first, then fun on that path
  job = @(i) {addpath(here), fun(i)}{2};
  out = netcellfun (conn, job, num2cell (1:n), 'UniformOutput', false, 'VerboseLevel', 0);
  out = reshape (out, 1, []);
end
