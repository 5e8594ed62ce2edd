function varargout = gfst_rfa_mex (varargin)
% Stub: runs only when gfst_rfa_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_rfa_mex');
end
