function ctrl = gfst_ctrl_finish (ctrl, type)
% ctrl = gfst_ctrl_finish (ctrl, type): the fields every controller has besides A, B, C,
% D: poles (eigenvalues of A), stable (all in the left half plane), type, and the
% signal names inputs {'f_e1', ...} and outputs {'u_c1', ...}.
  ctrl.poles = eig (ctrl.A);
  ctrl.stable = all (real (ctrl.poles) < 0);
  ctrl.type = type;
  n = size (ctrl.D, 1);
  ctrl.inputs = arrayfun (@(i) sprintf ('f_e%d', i), (1:n)', 'UniformOutput', false);
  ctrl.outputs = arrayfun (@(i) sprintf ('u_c%d', i), (1:n)', 'UniformOutput', false);
end
