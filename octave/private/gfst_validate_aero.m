function aero = gfst_validate_aero (fn, argname, aero)
% aero = gfst_validate_aero (fn, argname, aero): raise a gfst: error naming the field
% unless AERO is a mesh made by gfst_aero_mesh.  Every field is derived from
% aero.panels: the mesh is rebuilt from it (checking the panels as gfst_aero_mesh
% does), and a stored field that differs from the rebuilt one (edited after
% gfst_aero_mesh, so stale) raises gfst:badValue.  Returns the rebuilt mesh.
  if ~isstruct (aero) || ~isscalar (aero) || ~isfield (aero, 'panels')
    error ('gfst:badType', '%s: %s must be a mesh from gfst_aero_mesh', fn, argname);
  end
  fresh = gfst_aero_build (fn, [argname '.panels'], aero.panels);
  f = fieldnames (fresh);
  for i = 1:numel (f)
    if isfield (aero, f{i}) && ~same (aero.(f{i}), fresh.(f{i}))
      error ('gfst:badValue', ['%s: %s.%s does not match %s.panels (it was changed after ' ...
             'gfst_aero_mesh: change the panels and call gfst_aero_mesh again)'], fn, argname, f{i}, argname);
    end
  end
  aero = fresh;
end

function t = same (a, b)
  if isnumeric (a) && isnumeric (b)
    t = isequal (size (a), size (b)) && all (abs (double (a(:)) - b(:)) <= 1e-12 * max (1, abs (b(:))));
  elseif iscell (a) && iscell (b)
    t = isequal (size (a), size (b)) && all (cellfun (@same, a(:), b(:)));
  else
    t = isequaln (a, b);
  end
end
