function gfst_loop_ctrl_arg(fn, argname, ctrl, n)
% Check a controller state space (fields A, B, C, D; f_e (n) -> u_c (n)).
% (Stands in for gfst_validate_ctrl of the controllers' branch until it is merged.)
  if ~(isstruct(ctrl) && isscalar(ctrl))
    error('gfst:badType', '%s: %s must be a controller struct (A, B, C, D), ''ideal'' or ''open''', fn, argname);
  end
  for f = {'A', 'B', 'C', 'D'}
    if ~isfield(ctrl, f{1})
      error('gfst:badValue', '%s: %s has no field ''%s''', fn, argname, f{1});
    end
  end
  nx = size(ctrl.A, 1);
  gfst_check(fn, [argname '.A'], ctrl.A, 'real', 'finite', 'size', [nx nx]);
  gfst_check(fn, [argname '.B'], ctrl.B, 'real', 'finite', 'size', [nx n]);
  gfst_check(fn, [argname '.C'], ctrl.C, 'real', 'finite', 'size', [n nx]);
  gfst_check(fn, [argname '.D'], ctrl.D, 'real', 'finite', 'size', [n n]);
end
