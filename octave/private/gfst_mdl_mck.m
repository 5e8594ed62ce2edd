function [Mhh, Chh, Khh] = gfst_mdl_mck (fn, mdl)
% [Mhh, Chh, Khh] = gfst_mdl_mck (fn, mdl): the modal matrices Mq, Cq (zero if absent)
% and Kq of a modal model (gfst_modal), gfst:badType naming mdl otherwise.
  if ~isstruct (mdl) || ~isscalar (mdl) || ~isfield (mdl, 'Mq') || ~isfield (mdl, 'Kq')
    error ('gfst:badType', '%s: mdl must be a modal model with fields Mq, Kq (and Cq), see gfst_modal', fn);
  end
  Mhh = mdl.Mq;
  Khh = mdl.Kq;
  if isfield (mdl, 'Cq')
    Chh = mdl.Cq;
  else
    Chh = zeros (size (Mhh));
  end
end
