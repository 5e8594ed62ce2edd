function varargout = gfst_place_objective_mex (varargin)
% Stub: runs only when gfst_place_objective_mex.mex is not built (a .mex file takes precedence).
  gfst_mex_missing ('gfst_place_objective_mex');
end
