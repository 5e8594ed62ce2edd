function varargout = gfst_dlsim_mex (varargin)
% Stub: runs only when gfst_dlsim_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_dlsim_mex');
end
