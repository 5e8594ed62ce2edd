function varargout = gfst_spline_mex (varargin)
% Stub: runs only when gfst_spline_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_spline_mex');
end
