function aero = gfst_aero_build (fn, name, panels)
% aero = gfst_aero_build (fn, name, panels): the mesh of gfst_aero_mesh from PANELS
% (argument NAME of function FN, named in errors).
  gfst_check (fn, name, panels, 'struct', 'nonempty');
  need = {'p1', 'c1', 'p4', 'c4', 'nspan', 'nchord'};
  for i = 1:numel (need)
    if ~isfield (panels, need{i})
      error ('gfst:badValue', '%s: %s must have a field ''%s''', fn, name, need{i});
    end
  end
  np = numel (panels);
  pd = zeros (np, 10);
  sdiv = cell (1, np);
  cdiv = cell (1, np);
  for p = 1:np
    P = panels(p);
    nm = sprintf ('%s(%d)', name, p);
    gfst_check (fn, [nm '.p1'], P.p1, 'real', 'finite', 'numel', 3);
    gfst_check (fn, [nm '.p4'], P.p4, 'real', 'finite', 'numel', 3);
    gfst_check (fn, [nm '.c1'], P.c1, 'real', 'finite', 'scalar', 'positive');
    gfst_check (fn, [nm '.c4'], P.c4, 'real', 'finite', 'scalar', 'positive');
    gfst_check (fn, [nm '.nspan'], P.nspan, 'real', 'scalar', 'integer', 'positive');
    gfst_check (fn, [nm '.nchord'], P.nchord, 'real', 'scalar', 'integer', 'positive');
    pd(p, :) = [P.p1(:)' P.c1 P.p4(:)' P.c4 P.nspan P.nchord];
    sdiv{p} = division (fn, P, 'span_div', P.nspan, nm);
    cdiv{p} = division (fn, P, 'chord_div', P.nchord, nm);
  end
  nb = sum (pd(:, 9) .* pd(:, 10));
  gfst_mem_check (fn, sprintf ('a mesh of %g boxes', nb), 8 * 24 * nb);
  [area, ld, ctrl, nrm, chord, ea, eb, dih] = gfst_aero_mesh_mex (pd, sdiv, cdiv);
  aero.nbox = numel (area);
  aero.area = area;
  aero.load_points = ld;
  aero.control_points = ctrl;
  aero.normals = nrm;
  aero.chords = chord;
  aero.dihedral = dih;
  aero.edge_a = ea;
  aero.edge_b = eb;
  aero.panels = panels;
  aero.panel_box = 1 + [0; cumsum(pd(:, 9) .* pd(:, 10))];
  aero.panel_box = aero.panel_box(1:np);
  aero.panel_data = pd;
  aero.span_div = sdiv;
  aero.chord_div = cdiv;
end

function d = division (fn, P, field, n, nm)
  d = [];
  if isfield (P, field) && ~isempty (P.(field))
    d = P.(field);
    gfst_check (fn, [nm '.' field], d, 'real', 'finite', 'vector', 'numel', n + 1, 'increasing');
    if abs (d(1)) > 1e-12 || abs (d(end) - 1) > 1e-12
      error ('gfst:badValue', '%s: %s.%s must run from 0 to 1', fn, nm, field);
    end
    d = d(:)';
  end
end

