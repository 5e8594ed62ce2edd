function varargout = gfst_frf_mex (varargin)
% Stub: runs only when gfst_frf_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_frf_mex');
end
