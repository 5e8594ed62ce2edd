function varargout = gfst_sscs_mex (varargin)
% Stub: runs only when gfst_sscs_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_sscs_mex');
end
