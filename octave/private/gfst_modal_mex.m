function varargout = gfst_modal_mex (varargin)
% Stub: runs only when gfst_modal_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_modal_mex');
end
