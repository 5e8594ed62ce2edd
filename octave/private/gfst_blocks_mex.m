function varargout = gfst_blocks_mex (varargin)
% Stub: runs only when gfst_blocks_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_blocks_mex');
end
