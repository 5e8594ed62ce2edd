function varargout = gfst_decay_fit_mex (varargin)
% Stub: runs only when gfst_decay_fit_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_decay_fit_mex');
end
