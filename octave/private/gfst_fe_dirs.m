function d = gfst_fe_dirs (fn, fe, dirs)
% d = gfst_fe_dirs (fn, fe, dirs): direction indices from numbers or names
% (a string or a cell array of strings from fe.dof_names).
  if ischar (dirs)
    dirs = {dirs};
  end
  if iscell (dirs)
    d = zeros (1, numel (dirs));
    for i = 1:numel (dirs)
      if ~(ischar (dirs{i}) && isrow (dirs{i}))
        error ('gfst:badType', '%s: dir(s) must be DOF names (%s) as strings or a cell array of strings, or DOF indices', ...
               fn, strjoin (fe.dof_names, ', '));
      end
      k = find (strcmp (dirs{i}, fe.dof_names));
      if isempty (k)
        error ('gfst:badValue', '%s: dir(s) must name DOFs of this model (%s), not ''%s''', ...
               fn, strjoin (fe.dof_names, ', '), dirs{i});
      end
      d(i) = k;
    end
  else
    gfst_check (fn, 'dirs', dirs, 'real', 'vector', 'integer', 'range', [1 fe.ndof_node]);
    d = dirs(:)';
  end
end
