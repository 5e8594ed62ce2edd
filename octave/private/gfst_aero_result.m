function varargout = gfst_aero_result (op, varargin)
% r = gfst_aero_result ('make', Q, k, b, mach [, r0]): the aerodynamic result struct
% that gfst_gaf, gfst_dlm and gfst_condensed_aero return (fields Q, k (column), b,
% mach), added to the fields of r0 if given.
% [k, Q, b, mach] = gfst_aero_result ('unpack', fn, argname, r): its fields, after
% checking that r is such a struct (gfst:badType naming argname otherwise), that r.b
% is a positive finite scalar and r.mach, when present, a Mach number in [0, 1)
% (NaN when absent).
  switch op
    case 'make'
      [Q, k, b, mach] = varargin{1:4};
      r = struct ();
      if numel (varargin) > 4
        r = varargin{5};
      end
      r.Q = Q;
      r.k = k(:);
      r.b = b;
      r.mach = mach;
      varargout{1} = r;
    case 'unpack'
      [fn, argname, r] = varargin{:};
      if ~isstruct (r) || ~isscalar (r) || ~isfield (r, 'Q') || ~isfield (r, 'k') || ~isfield (r, 'b')
        error ('gfst:badType', ...
               '%s: %s must be an aerodynamic result with fields Q, k and b (gfst_gaf, gfst_dlm, gfst_condensed_aero)', ...
               fn, argname);
      end
      gfst_check (fn, [argname '.b'], r.b, 'real', 'finite', 'scalar', 'positive');
      mach = NaN;
      if isfield (r, 'mach')
        mach = r.mach;
        gfst_check (fn, [argname '.mach'], mach, 'real', 'finite', 'scalar', 'nonnegative');
        if mach >= 1
          error ('gfst:outOfRange', '%s: %s.mach must be subsonic, in [0, 1) (it is %g)', fn, argname, mach);
        end
        mach = double (mach);
      end
      varargout = {r.k, r.Q, r.b, mach};
  end
end
