function varargout = gfst_uff_read_mex (varargin)
% Stub: runs only when gfst_uff_read_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_uff_read_mex');
end
