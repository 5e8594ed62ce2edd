function varargout = gfst_fe_assemble_mex (varargin)
% Stub: runs only when gfst_fe_assemble_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_fe_assemble_mex');
end
