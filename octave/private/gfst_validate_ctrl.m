function s = gfst_validate_ctrl (fn, argname, s, n)
% s = gfst_validate_ctrl (fn, argname, s [, n]): raise a gfst: error naming
% ARGNAME.field of function FN unless S is a force controller: a scalar struct with real
% finite A (nx x nx), B (nx x n), C (n x nx) and D (n x n), input f_e and output u_c
% (n each), as gfst_ctrl_decoupling, gfst_ctrl_inverse_fit and gfst_ctrl_model_inverse
% make it, or a control-package ss/tf/zpk object (returned as such a struct, its sample
% time in field Ts).  N, when given, is the number of shakers it must serve.
% Optional fields, when present: poles (numeric vector), stable (logical scalar), type
% (string).  gfst:badType for a wrong kind of value, gfst:badValue for a wrong size or
% a missing field.
  if isa (s, 'lti')
    [A, B, C, D, info] = gfst_ss_arg (fn, argname, s);
    s = struct ('A', A, 'B', B, 'C', C, 'D', D, 'Ts', info.Ts, 'poles', [], 'stable', [], ...
                'type', 'control', 'inputs', {info.inputs}, 'outputs', {info.outputs});
    if info.Ts > 0
      s.poles = eig (A);
      s.stable = all (abs (s.poles) < 1);
    else
      s.poles = eig (A);
      s.stable = all (real (s.poles) < 0);
    end
  end
  if ~(isstruct (s) && isscalar (s))
    error ('gfst:badType', '%s: %s must be a controller struct with fields A, B, C, D', fn, argname);
  end
  for f = {'A', 'B', 'C', 'D'}
    if ~isfield (s, f{1})
      error ('gfst:badValue', '%s: %s has no field ''%s'' (a controller needs A, B, C, D)', ...
             fn, argname, f{1});
    end
    x = s.(f{1});
    if ~(isnumeric (x) && isreal (x) && ndims (x) == 2)
      error ('gfst:badType', '%s: %s.%s must be a real matrix', fn, argname, f{1});
    end
    if ~all (isfinite (x(:)))
      error ('gfst:badValue', '%s: %s.%s must be finite (no NaN or Inf)', fn, argname, f{1});
    end
  end
  if nargin > 3 && size (s.D, 1) ~= n
    error ('gfst:badValue', '%s: %s.D must be %d x %d: one f_e and u_c per shaker (it is %d x %d)', ...
           fn, argname, n, n, size (s.D, 1), size (s.D, 2));
  end
  n = size (s.D, 1);
  if n < 1 || size (s.D, 2) ~= n
    error ('gfst:badValue', '%s: %s.D must be square, n x n (f_e to u_c), not %d x %d', ...
           fn, argname, size (s.D, 1), size (s.D, 2));
  end
  nx = size (s.A, 1);
  if size (s.A, 2) ~= nx
    error ('gfst:badValue', '%s: %s.A must be square (it is %d x %d)', fn, argname, nx, size (s.A, 2));
  end
  if nx > 0 && ~isequal (size (s.B), [nx n])
    error ('gfst:badValue', '%s: %s.B must be %d x %d (it is %d x %d)', fn, argname, nx, n, ...
           size (s.B, 1), size (s.B, 2));
  end
  if nx > 0 && ~isequal (size (s.C), [n nx])
    error ('gfst:badValue', '%s: %s.C must be %d x %d (it is %d x %d)', fn, argname, n, nx, ...
           size (s.C, 1), size (s.C, 2));
  end
  if isfield (s, 'poles') && ~(isnumeric (s.poles) && (isvector (s.poles) || isempty (s.poles)))
    error ('gfst:badType', '%s: %s.poles must be a numeric vector', fn, argname);
  end
  if isfield (s, 'stable') && ~((islogical (s.stable) || isnumeric (s.stable)) && isscalar (s.stable))
    error ('gfst:badType', '%s: %s.stable must be a logical scalar', fn, argname);
  end
  if isfield (s, 'type') && ~(ischar (s.type) && (isrow (s.type) || isempty (s.type)))
    error ('gfst:badType', '%s: %s.type must be a string', fn, argname);
  end
end

%!test
%! c = struct ('A', -1, 'B', [1 0], 'C', [1; 2], 'D', eye (2), 'poles', -1, 'stable', true, 'type', 'x');
%! gfst_validate_ctrl ('f', 'ctrl', c);
%! gfst_validate_ctrl ('f', 'ctrl', struct ('A', [], 'B', [], 'C', [], 'D', 2));

%!test
%! % a control-package object becomes a controller struct with the same response
%! if ~isempty (pkg ('list', 'control'))
%!   pkg load control
%!   c = gfst_validate_ctrl ('f', 'ctrl', tf (3, [1 2]));
%!   assert (c.C * ((1i * 5 - c.A) \ c.B) + c.D, 3 / (5i + 2), 1e-12);
%!   assert ([c.Ts c.stable], [0 1]);
%! else
%!   disp ('control package not installed: ss/tf controllers not tested');
%! end

%!error <f: ctrl must be a controller struct> gfst_validate_ctrl ('f', 'ctrl', 3)
%!error <ctrl.D must be 3 x 3: one f_e and u_c per shaker> gfst_validate_ctrl ('f', 'ctrl', struct ('A', 1, 'B', 1, 'C', 1, 'D', 1), 3)
%!error <ctrl has no field 'C'> gfst_validate_ctrl ('f', 'ctrl', struct ('A', 1, 'B', 1, 'D', 1))
%!error id=gfst:badType gfst_validate_ctrl ('f', 'ctrl', struct ('A', 1i, 'B', 1, 'C', 1, 'D', 1))
%!error <ctrl.D must be square> gfst_validate_ctrl ('f', 'ctrl', struct ('A', 1, 'B', 1, 'C', 1, 'D', [1 2]))
%!error <k.B must be 1 x 2> gfst_validate_ctrl ('f', 'k', struct ('A', 1, 'B', 1, 'C', [1; 1], 'D', eye (2)))
%!error <ctrl.C must be 2 x 1> gfst_validate_ctrl ('f', 'ctrl', struct ('A', 1, 'B', [1 1], 'C', 1, 'D', eye (2)))
%!error <ctrl.A must be finite> gfst_validate_ctrl ('f', 'ctrl', struct ('A', NaN, 'B', 1, 'C', 1, 'D', 1))
%!error <ctrl.stable must be a logical> gfst_validate_ctrl ('f', 'ctrl', struct ('A', 1, 'B', 1, 'C', 1, 'D', 1, 'stable', [1 1]))
