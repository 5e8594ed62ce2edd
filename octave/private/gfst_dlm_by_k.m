function [A, t] = gfst_dlm_by_k (label, call, k, progress)
% [A, t] = gfst_dlm_by_k (label, call, k, progress): A = call (k) (the DLM MEX over all
% reduced frequencies k at once, results along dimension 3, C times t summed).  With
% PROGRESS, the k go in up to 10 groups with a progress line after each (the steady part
% and the geometry, shared by all k of one call, are then computed once per group).
  k = k(:)';
  nk = numel (k);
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
  h = gfst_progress ('start', label, nk, true);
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
