function [A, t] = gfst_dlm_by_k (label, call, k, progress)
% [A, t] = gfst_dlm_by_k (label, call, k, progress): A = call (k) (the DLM MEX over all
% reduced frequencies k at once, results along dimension 3, C times t summed).  With
% PROGRESS, the k go in up to 10 groups with a progress line after each (the steady part
% and the geometry, shared by all k of one call, are then computed once per group).
  k = k(:)';
  nk = numel (k);
  % errors of the MEX file (e.g. mach >= 1) name the public function LABEL
  call = @(kk) named_call (label, call, kk, nargout);
  if ~progress
    if nargout > 1
      [A, t] = call (k);
    else
      A = call (k);
    end
    return;
  end
  ng = min (nk, 10);
  edges = round (linspace (0, nk, ng + 1));
  parts = cell (1, ng);
  t = 0;
  h = gfst_progress ('start', label, nk, true, 'k');
  for g = 1:ng
    idx = edges(g)+1:edges(g+1);
    if nargout > 1
      [parts{g}, tg] = call (k(idx));
      t = t + tg;
    else
      parts{g} = call (k(idx));
    end
    gfst_progress ('update', h, edges(g+1));
  end
  gfst_progress ('done', h);
  A = cat (3, parts{:});
end

function varargout = named_call (label, call, kk, nout)
  try
    [varargout{1:max (nout, 1)}] = call (kk);
  catch err
    msg = regexprep (err.message, '^gfst_dlm\w*: ', [label ': ']);
    error (err.identifier, '%s', msg);
  end
end
%!error <gfst_gaf: mach must lie in \[0, 1\), got 1.2> gfst_dlm_by_k ('gfst_gaf', @(k) error ('gfst:badValue', 'gfst_dlm_forces: mach must lie in [0, 1), got 1.2'), 0.1, false)
%!test
%! try
%!   gfst_dlm_by_k ('f', @(k) error ('gfst:badValue', 'gfst_dlm: x'), [0.1 0.2], true);
%! catch err
%!   assert (err.identifier, 'gfst:badValue');
%!   assert (err.message, 'f: x');
%! end
