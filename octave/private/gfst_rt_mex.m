function varargout = gfst_rt_mex (varargin)
% Stub: runs only when gfst_rt_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_rt_mex');
end
