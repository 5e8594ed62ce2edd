function varargout = gfst_aero_mesh_mex (varargin)
% Stub: runs only when gfst_aero_mesh_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_aero_mesh_mex');
end
