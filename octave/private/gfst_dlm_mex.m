function varargout = gfst_dlm_mex (varargin)
% Stub: runs only when gfst_dlm_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_dlm_mex');
end
