function o = gfst_cond_interp_check (fn, o, n_meas, n_exc)
% o = gfst_cond_interp_check (fn, o, n_meas, n_exc): check the interpolation options of a
% condensation (interp, zero_points, zero_slope, fe, mdl, modes, modes_exc) and fill the
% defaults of the modal one (modes: all of mdl; modes_exc: the first min (n_exc, numel
% (modes)) of modes; exc_weights, a field o may lack: 'flexibility' when modes_exc is longer
% than n_exc, else 'none').  n_exc may be [] (not known
% yet: modes_exc then stays as given).
  if ~ischar (o.interp) || ~any (strcmpi (o.interp, {'ips', 'beam', 'modal'}))
    error ('gfst:badValue', '%s: interp must be ''ips'', ''beam'' or ''modal''', fn);
  end
  o.interp = lower (o.interp);
  if ~(isscalar (o.zero_slope) && (islogical (o.zero_slope) || isnumeric (o.zero_slope)))
    error ('gfst:badType', '%s: zero_slope must be true or false', fn);
  end
  o.zero_slope = logical (o.zero_slope);
  if ~isfield (o, 'exc_weights')
    o.exc_weights = [];
  end
  if strcmp (o.interp, 'modal')
    if ~isempty (o.zero_points) || o.zero_slope
      error ('gfst:badValue', '%s: zero_points and zero_slope are for the splines (interp ''ips'' or ''beam''); the modal interpolation knows the clamp from its modes', fn);
    end
    if isempty (o.fe) || isempty (o.mdl)
      error ('gfst:badValue', '%s: interp ''modal'' needs the options fe and mdl (the FE model and its modes)', fn);
    end
    o.fe = gfst_validate_fe (fn, 'fe', o.fe);
    if o.fe.kind_code ~= 1
      error ('gfst:unsupported', '%s: fe must be a plate model (gfst_fe_plate) for interp ''modal'': the boxes need the streamwise slope', fn);
    end
    if ~isstruct (o.mdl) || ~isscalar (o.mdl) || ~isfield (o.mdl, 'Phi')
      error ('gfst:badType', '%s: mdl must be a modal model from gfst_modal (a struct with Phi)', fn);
    end
    o.mdl.Phi = gfst_check (fn, 'mdl.Phi', o.mdl.Phi, 'real', 'finite', 'nonempty');
    if size (o.mdl.Phi, 1) ~= size (o.fe.dof, 1)
      error ('gfst:badSize', '%s: mdl.Phi must have one row per free DOF of fe (%d)', fn, size (o.fe.dof, 1));
    end
    nall = size (o.mdl.Phi, 2);
    if isempty (o.modes)
      o.modes = 1:nall;
    end
    o.modes = mode_set (fn, 'modes', o.modes, nall);
    if isempty (o.modes_exc) && ~isempty (n_exc)
      o.modes_exc = o.modes(1:min (n_exc, numel (o.modes)));
    end
    if ~isempty (o.modes_exc)
      o.modes_exc = mode_set (fn, 'modes_exc', o.modes_exc, nall);
    end
    o.exc_weights = exc_weights (fn, o, n_exc);
  else
    if ~isempty (o.fe) || ~isempty (o.mdl) || ~isempty (o.modes) || ~isempty (o.modes_exc) ...
       || ~isempty (o.exc_weights)
      error ('gfst:badValue', '%s: fe, mdl, modes, modes_exc and exc_weights are for interp ''modal''', fn);
    end
    if o.zero_slope && isempty (o.zero_points)
      error ('gfst:badValue', '%s: zero_slope needs zero_points (the edge where the slope is zero)', fn);
    end
    if ~isempty (o.zero_points)
      o.zero_points = gfst_check (fn, 'zero_points', o.zero_points, 'real', 'finite', 'nonsparse');
      if ndims (o.zero_points) > 2 || size (o.zero_points, 2) < 2
        error ('gfst:badSize', '%s: zero_points must have 2 columns (x, y), one row per point', fn);
      end
      o.zero_points = o.zero_points(:, 1:2);
    end
  end
end

function m = mode_set (fn, name, m, nall)
  gfst_check (fn, name, m, 'real', 'vector', 'nonempty', 'integer', 'range', [1 nall]);
  if numel (unique (m)) ~= numel (m)
    error ('gfst:badValue', '%s: %s must not repeat a mode', fn, name);
  end
  m = double (m(:)');
end

function w = exc_weights (fn, o, n_exc)
% the shaker side's weights: 'none', 'flexibility' (gfst_cond_interp computes them) or one
% positive weight per mode of modes_exc; default 'flexibility' for more modes than
% shakers (the plain minimum-norm fit weighs all modes alike), else 'none'
  w = o.exc_weights;
  if isempty (w)
    if ~isempty (n_exc) && numel (o.modes_exc) > n_exc && isfield (o.mdl, 'freq_hz')
      w = 'flexibility';
    else
      w = 'none';
    end
    return;
  end
  if ischar (w)
    if ~any (strcmpi (w, {'none', 'flexibility'}))
      error ('gfst:badValue', '%s: exc_weights must be ''none'', ''flexibility'' or one positive weight per mode of modes_exc', fn);
    end
    w = lower (w);
    if strcmp (w, 'flexibility') && ~isfield (o.mdl, 'freq_hz')
      error ('gfst:badValue', '%s: exc_weights ''flexibility'' needs mdl.freq_hz (gfst_modal)', fn);
    end
    return;
  end
  gfst_check (fn, 'exc_weights', w, 'real', 'finite', 'vector', 'positive');
  if ~isempty (o.modes_exc) && numel (w) ~= numel (o.modes_exc)
    error ('gfst:badSize', '%s: exc_weights must have one weight per mode of modes_exc (%d)', fn, numel (o.modes_exc));
  end
  w = double (w(:)');
end
