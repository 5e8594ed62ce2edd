function [share, t_call, t_check] = validation_share (fh, nrep)
% [share, t_call, t_check] = validation_share (fh, nrep): the share of the argument
% checks in nrep calls of fh, by Octave's profiler: the inclusive time of the
% outermost calls of gfst_check, gfst_validate_*, gfst_finite_out and gfst_mem_check
% against the inclusive time of the call.  The profiler's overhead per function call
% counts against the checks (many small calls), so the share is an upper bound.
  if nargin < 2
    nrep = 3;
  end
  fh ();   % warm up (load MEX files, parse)
  profile off;
  profile clear;
  profile on;
  for r = 1:nrep
    fh ();
  end
  profile off;
  p = profile ('info');
  names = {p.FunctionTable.FunctionName};
  isval = ~cellfun ('isempty', regexp (names, '^(gfst_check|gfst_validate_\w+|gfst_finite_out|gfst_mem_check)$', 'once'));
  [t_call, t_check] = walk (p.Hierarchical, isval, names);
  share = t_check / t_call;
  t_call = t_call / nrep;
  t_check = t_check / nrep;
end

function [t_all, t_val] = walk (nodes, isval, names)
  t_all = 0;  t_val = 0;
  for i = 1:numel (nodes)
    if strcmp (names{nodes(i).Index}, 'profile')
      continue;
    end
    t_all = t_all + nodes(i).TotalTime;
    if isval(nodes(i).Index)
      t_val = t_val + nodes(i).TotalTime;
    elseif ~isempty (nodes(i).Children)
      [~, tv] = walk (nodes(i).Children, isval, names);
      t_val = t_val + tv;
    end
  end
end
