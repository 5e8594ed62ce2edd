function varargout = gfst_ctrl_mex (varargin)
% Stub: runs only when gfst_ctrl_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_ctrl_mex');
end
