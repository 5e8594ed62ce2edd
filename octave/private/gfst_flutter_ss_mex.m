function varargout = gfst_flutter_ss_mex (varargin)
% Stub: runs only when gfst_flutter_ss_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_flutter_ss_mex');
end
