function fe = gfst_validate_fe (fn, argname, fe)
% fe = gfst_validate_fe (fn, argname, fe): raise a gfst: error naming the field unless
% FE is a model made by gfst_fe_plate or gfst_fe_beam (and edited by gfst_fe_clamp,
% gfst_fe_mass, gfst_fe_spring): kind, nodes, elems, properties, fixed DOFs, masses and
% springs of consistent sizes, real and finite.  The derived fields are recomputed from
% their sources: prop from t, E, nu, rho (plate) or section and material (beam), length
% from the nodes, dof from fixed; kind_code and ndof_node must agree with kind.
  need = {'kind_code', 'nodes', 'elems', 'ndof_node', 'prop', 'fixed', 'masses', 'springs'};
  if ~isstruct (fe) || ~isscalar (fe) || ~all (isfield (fe, need))
    error ('gfst:badType', '%s: %s must be a model made by gfst_fe_plate or gfst_fe_beam', fn, argname);
  end
  a = @(f) [argname '.' f];
  code = fe.kind_code;
  if ~(isnumeric (code) && isscalar (code) && any (code == [1 2 3]))
    error ('gfst:badValue', '%s: %s must be 1 (plate), 2 (planar beam) or 3 (frame)', fn, a ('kind_code'));
  end
  code = double (code);
  kinds = {'plate', 'planar', 'frame'};
  nds = [3 2 6];
  ncol = [2 3 3];
  nper = [4 2 2];
  if isfield (fe, 'kind') && ~(ischar (fe.kind) && strcmp (fe.kind, kinds{code}))
    error ('gfst:badValue', '%s: %s must be ''%s'' (as kind_code %d says)', fn, a ('kind'), kinds{code}, code);
  end
  fe.kind_code = code;
  nd = gfst_numeric (fn, a ('ndof_node'), fe.ndof_node);
  if ~(isscalar (nd) && nd == nds(code))
    error ('gfst:badValue', '%s: %s must be %d for a %s model', fn, a ('ndof_node'), nds(code), kinds{code});
  end
  fe.ndof_node = nd;
  % each check one cheap test on valid input; gfst_check only to word the error
  nodes = gfst_numeric (fn, a ('nodes'), fe.nodes);
  if ~(isreal (nodes) && ndims (nodes) == 2 && columns (nodes) == ncol(code) && allfinite (nodes))
    gfst_check (fn, a ('nodes'), nodes, 'real', 'finite', 'size', [NaN ncol(code)]);
  end
  nn = size (nodes, 1);
  if nn < 2
    error ('gfst:badSize', '%s: %s must hold at least 2 nodes', fn, a ('nodes'));
  end
  fe.nodes = nodes;
  el = gfst_numeric (fn, a ('elems'), fe.elems);
  if ~(isreal (el) && ndims (el) == 2 && columns (el) == nper(code) && ~isempty (el) && ...
       all (el(:) - round (el(:)) == 0) && min (el(:)) >= 1 && max (el(:)) <= nn)
    gfst_check (fn, a ('elems'), el, 'real', 'finite', 'nonempty', 'size', [NaN nper(code)], ...
                'integer', 'range', [1 nn]);
  end
  fe.elems = el;
  if code == 1 && isfield (fe, 'corners')
    fe.corners = mesh_sources (fn, a, fe);
  end
  names = {{'w', 'rx', 'ry'}, {'w', 'theta'}, {'ux', 'uy', 'uz', 'rx', 'ry', 'rz'}};
  fe.dof_names = names{code};
  fe.prop = properties (fn, a, fe, code);
  if code > 1
    fe.length = norm (nodes(end, :) - nodes(1, :));
    if ~(fe.length > 0)
      error ('gfst:badValue', '%s: %s must not start and end at one point', fn, a ('nodes'));
    end
  end
  fx = fe.fixed;
  if ~(islogical (fx) || isnumeric (fx)) || ~isvector (fx) || numel (fx) ~= nd * nn || ...
     ~all (fx(:) == 0 | fx(:) == 1)
    error ('gfst:badValue', '%s: %s must be a logical vector with one entry per DOF (%d)', ...
           fn, a ('fixed'), nd * nn);
  end
  fe.fixed = logical (fx(:));
  ms = gfst_numeric (fn, a ('masses'), fe.masses);
  if isempty (ms)
    ms = zeros (0, 7);
  end
  if ~(isempty (ms) && columns (ms) == 7)
    gfst_check (fn, a ('masses'), ms, 'real', 'finite', 'size', [NaN 7]);
    gfst_check (fn, [a('masses') ' (mass and inertias, columns 4 to 7)'], ms(:, 4:7), 'nonnegative');
  end
  fe.masses = ms;
  sp = gfst_numeric (fn, a ('springs'), fe.springs);
  if isempty (sp)
    sp = zeros (0, 3);
  end
  if ~(isempty (sp) && columns (sp) == 3)
    gfst_check (fn, a ('springs'), sp, 'real', 'finite', 'size', [NaN 3]);
    gfst_check (fn, [a('springs') ' (node, column 1)'], sp(:, 1), 'integer', 'range', [1 nn]);
    gfst_check (fn, [a('springs') ' (direction, column 2)'], sp(:, 2), 'integer', 'range', [1 nd]);
    gfst_check (fn, [a('springs') ' (stiffness, column 3)'], sp(:, 3), 'nonnegative');
  end
  fe.springs = sp;
  fe = gfst_fe_update_dof (fe);
end

function c = mesh_sources (fn, a, fe)
% the plate's outline (gfst_fe_clamp finds edges by it); the nodes may be moved from
% the generated mesh (distorted meshes), so they are not compared with it
  c = gfst_numeric (fn, a ('corners'), fe.corners);
  gfst_check (fn, a ('corners'), c, 'real', 'finite', 'size', [4 2]);
  for f = {'nx', 'ny'}
    if isfield (fe, f{1})
      gfst_check (fn, a (f{1}), fe.(f{1}), 'real', 'finite', 'scalar', 'integer', 'positive');
    end
  end
end

function p = properties (fn, a, fe, code)
% prop recomputed from its sources when the model has them, else checked as it is
  if code == 1 && all (isfield (fe, {'t', 'E', 'nu', 'rho'}))
    v = cell (1, 4);
    f = {'t', 'E', 'nu', 'rho'};
    for i = 1:4
      v{i} = gfst_numeric (fn, a (f{i}), fe.(f{i}));
      if ~(isscalar (v{i}) && isreal (v{i}) && isfinite (v{i}))
        gfst_check (fn, a (f{i}), v{i}, 'real', 'finite', 'scalar');
      end
    end
    p = [v{:}];
  elseif code > 1 && all (isfield (fe, {'section', 'material'}))
    p = zeros (1, 7);
    f = {'section', 'A'; 'section', 'Iy'; 'section', 'Iz'; 'section', 'J'; ...
         'material', 'E'; 'material', 'G'; 'material', 'rho'};
    use = true (1, 7);
    if code == 2
      use([3 4 6]) = false;
    end
    for i = find (use)
      s = fe.(f{i, 1});
      nm = a ([f{i, 1} '.' f{i, 2}]);
      if ~isstruct (s) || ~isscalar (s) || ~isfield (s, f{i, 2})
        error ('gfst:badValue', '%s: %s is missing', fn, nm);
      end
      v = gfst_numeric (fn, nm, s.(f{i, 2}));
      gfst_check (fn, nm, v, 'real', 'finite', 'scalar', 'positive');
      p(i) = v;
    end
  else
    p = gfst_numeric (fn, a ('prop'), fe.prop);
    gfst_check (fn, a ('prop'), p, 'real', 'finite', 'numel', 4 + 3 * (code > 1));
    p = p(:)';
  end
  if code == 1
    gfst_check (fn, a ('t'), p(1), 'positive');
    gfst_check (fn, a ('E'), p(2), 'positive');
    if ~(p(3) > -1 && p(3) < 0.5)
      error ('gfst:outOfRange', '%s: %s must lie in (-1, 0.5)', fn, a ('nu'));
    end
    gfst_check (fn, a ('rho'), p(4), 'positive');
  else
    gfst_check (fn, a ('prop'), p([1 2 5 7]), 'positive');
    if code == 3
      gfst_check (fn, a ('prop'), p([3 4 6]), 'positive');
    end
  end
end

function ok = allfinite (x)   % a finite sum first: one pass on valid data
  s = sum (x(:));
  ok = isfinite (s) || all (isfinite (x(:)));
end

