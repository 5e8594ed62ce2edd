function fe = gfst_fe_update_dof (fe)
% fe = gfst_fe_update_dof (fe): refresh fe.dof, one row [node, direction] per free
% DOF in the order of the rows of gfst_fe_matrices.
  nd = fe.ndof_node;
  nn = size (fe.nodes, 1);
  k = find (~fe.fixed(:)) - 1;   % DOF index (node - 1) nd + dir - 1
  fe.dof = [floor(k / nd) + 1, mod(k, nd) + 1];
end
