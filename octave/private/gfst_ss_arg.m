function [A, B, C, D, info] = gfst_ss_arg (fn, argname, s, want)
% [A, B, C, D, info] = gfst_ss_arg (fn, argname, s): the matrices of a state space given
% as a gfst struct (fields A, B, C, D: gfst_sscs_ss, gfst_rfa_ss, gfst_linearize, a
% controller) or as an object of the control package (ss, tf, zpk; tf and zpk are
% realised by control's ss).  Raises gfst: errors naming ARGNAME of function FN.
% info: Ts (sample time, 0 when continuous), inputs and outputs (cell arrays of names,
% {} when the struct has none).  gfst_ss_arg (..., 'continuous') refuses a discrete model.
  if nargin < 4
    want = '';
  end
  info = struct ('Ts', 0, 'inputs', {{}}, 'outputs', {{}});
  if isa (s, 'lti')
    [A, B, C, D] = ssdata (s);
    if isa (s, 'tf') && numel (B) > 0 && (size (B, 2) > 1 || size (C, 1) > 1)
      % control realises each entry of a MIMO tf on its own: poles shared by the entries
      % are repeated, and the high-order polynomials of tf(ss) lose the poles' accuracy
      [~, den] = tfdata (s);
      order = max (cellfun (@numel, den(:))) - 1;
      if size (A, 1) > order
        warning ('gfst:tfRealisation', ['%s: %s is a %d x %d tf object, which ss realises with ' ...
                 '%d states (its entries have at most %d poles each), some of them spurious; ' ...
                 'pass the state space itself (an ss object or the struct, e.g. the controller ' ...
                 'rather than tf (gfst_to_ss (ctrl)))'], fn, argname, size (C, 1), size (B, 2), ...
                 size (A, 1), order);
      end
    end
    info.Ts = get (s, 'Ts');
    if info.Ts < 0
      info.Ts = 0;   % control marks an unspecified sample time by -1
      if ~isct (s)
        error ('gfst:badValue', '%s: %s is discrete with an unspecified sample time', fn, argname);
      end
    end
    info.inputs = get (s, 'inputname');
    info.outputs = get (s, 'outputname');
  elseif isstruct (s) && isscalar (s)
    for f = {'A', 'B', 'C', 'D'}
      if ~isfield (s, f{1})
        error ('gfst:badValue', '%s: %s has no field ''%s'' (a state space needs A, B, C, D)', ...
               fn, argname, f{1});
      end
    end
    A = s.A; B = s.B; C = s.C; D = s.D;
    if isfield (s, 'Ts')
      info.Ts = s.Ts;
    end
    if isfield (s, 'inputs') && iscellstr (s.inputs)
      info.inputs = s.inputs(:);
    end
    if isfield (s, 'outputs') && iscellstr (s.outputs)
      info.outputs = s.outputs(:);
    end
  else
    error ('gfst:badType', ['%s: %s must be a state space: a struct with fields A, B, C, D ', ...
           'or an ss or tf object of the control package'], fn, argname);
  end
  M = {A, B, C, D};
  nm = {'A', 'B', 'C', 'D'};
  for i = 1:4
    if ~(isnumeric (M{i}) || islogical (M{i}))
      error ('gfst:badType', '%s: %s.%s must be a real matrix', fn, argname, nm{i});
    end
  end
  A = full (double (A)); B = full (double (B)); C = full (double (C)); D = full (double (D));
  nx = size (A, 1);
  gfst_check (fn, [argname '.A'], A, 'real', 'finite', 'size', [nx nx]);
  nu = size (B, 2);
  if nx == 0
    nu = size (D, 2);
    B = zeros (0, nu);
  end
  gfst_check (fn, [argname '.B'], B, 'real', 'finite', 'size', [nx nu]);
  ny = size (C, 1);
  if nx == 0
    ny = size (D, 1);
    C = zeros (ny, 0);
  end
  gfst_check (fn, [argname '.C'], C, 'real', 'finite', 'size', [ny nx]);
  gfst_check (fn, [argname '.D'], D, 'real', 'finite', 'size', [ny nu]);
  gfst_check (fn, [argname '.Ts'], info.Ts, 'real', 'finite', 'scalar', 'nonnegative');
  if strcmp (want, 'continuous') && info.Ts > 0
    error ('gfst:unsupported', '%s: %s must be a continuous-time state space (its Ts is %g)', ...
           fn, argname, info.Ts);
  end
  info.inputs = names_or_empty (fn, [argname '.inputs'], info.inputs, nu, 'input');
  info.outputs = names_or_empty (fn, [argname '.outputs'], info.outputs, ny, 'output');
end

function c = names_or_empty (fn, name, c, n, what)
  c = c(:);
  if isempty (c) || all (cellfun (@isempty, c))
    c = {};
  elseif numel (c) ~= n
    error ('gfst:badSize', '%s: %s must hold one name per %s (%d), not %d', fn, name, what, n, numel (c));
  end
end

%!shared ctl
%! ctl = ~isempty (pkg ('list', 'control'));
%! if ctl
%!   pkg load control
%! else
%!   disp ('gfst_ss_arg: control package not installed, its tests are skipped');
%! end
%!test
%! s = struct ('A', -2, 'B', [1 0], 'C', [3; 4], 'D', [0 1; 0 0], 'inputs', {{'a', 'b'}}, 'outputs', {{'y', 'z'}});
%! [A, B, C, D, info] = gfst_ss_arg ('f', 's', s);
%! assert ({A, B, C, D}, {-2, [1 0], [3; 4], [0 1; 0 0]});
%! assert (info.Ts, 0);
%! assert (info.inputs, {'a'; 'b'});
%! assert (info.outputs, {'y'; 'z'});
%!error <s.inputs must hold one name per input \(2\), not 1> gfst_ss_arg ('f', 's', struct ('A', -2, 'B', [1 0], 'C', [3; 4], 'D', [0 1; 0 0], 'inputs', {{'a'}}))
%!test
%! [A, B, C, D, info] = gfst_ss_arg ('f', 's', struct ('A', [], 'B', [], 'C', [], 'D', 2));
%! assert (size (A), [0 0]); assert (size (B), [0 1]); assert (size (C), [1 0]); assert (D, 2);
%! assert (info.inputs, {});
%!test
%! if ctl
%!   % 1/(s^2 + 3 s + 2): any realisation has this frequency response and these poles
%!   [A, B, C, D] = gfst_ss_arg ('f', 'h', tf (1, [1 3 2]));
%!   w = 1.7;
%!   assert (C * ((1i * w * eye (2) - A) \ B) + D, 1 / ((1i * w)^2 + 3i * w + 2), 1e-12);
%!   assert (sort (eig (A)), [-2; -1], 1e-12);
%! end
%!test
%! if ctl
%!   o = ss ([-1 2; 0 -3], [1; 1], [1 0], 0.5, 'inputname', {'u'}, 'outputname', {'y'});
%!   [A, B, C, D, info] = gfst_ss_arg ('f', 'o', o);
%!   assert ({A, B, C, D}, {[-1 2; 0 -3], [1; 1], [1 0], 0.5});
%!   assert (info.inputs, {'u'}); assert (info.outputs, {'y'});
%!   [~, ~, ~, ~, info] = gfst_ss_arg ('f', 'o', ss (0.5, 1, 1, 0, 0.01));
%!   assert (info.Ts, 0.01);
%! end
%!test
%! if ctl
%!   try
%!     gfst_ss_arg ('f', 'o', ss (0.5, 1, 1, 0, 0.01), 'continuous');
%!     error ('no error');
%!   catch err
%!     assert (err.identifier, 'gfst:unsupported');
%!     assert (err.message, 'f: o must be a continuous-time state space (its Ts is 0.01)');
%!   end
%! end
%!error <f: s must be a state space> gfst_ss_arg ('f', 's', 3)
%!error <f: s has no field 'D'> gfst_ss_arg ('f', 's', struct ('A', 1, 'B', 1, 'C', 1))
%!error <f: s.C must be 1 x 2> gfst_ss_arg ('f', 's', struct ('A', eye (2), 'B', [1; 1], 'C', 1, 'D', 0))
%!error <f: s.A must be finite> gfst_ss_arg ('f', 's', struct ('A', NaN, 'B', 1, 'C', 1, 'D', 0))
%!test
%! if ctl
%!   % a 3 x 3 system of 15 states as tf: ss realises it with far more states (135 on
%!   % Octave 7.3, control 3.x): a warning
%!   randn ('state', 1);
%!   p = -20 * (1:5);
%!   G = ss (diag ([p, 1.3*p, 0.7*p]), randn (15, 3), randn (3, 15), eye (3));
%!   warning ('error', 'gfst:tfRealisation', 'local');
%!   try
%!     gfst_ss_arg ('f', 'ctrl', tf (G));
%!     error ('no warning');
%!   catch err
%!     assert (err.identifier, 'gfst:tfRealisation');
%!     assert (~isempty (strfind (err.message, 'ctrl is a 3 x 3 tf object')));
%!   end
%!   warning ('off', 'gfst:tfRealisation', 'local');
%!   [A, B, C, D] = gfst_ss_arg ('f', 'ctrl', tf (G));
%!   % the same frequency response all the same
%!   w = 2.3;
%!   H = C * ((1i*w*eye (size (A)) - A) \ B) + D;
%!   assert (H, G.c * ((1i*w*eye (15) - G.a) \ G.b) + eye (3), 1e-6 * norm (H));
%!   % an ss object: no warning
%!   lastwarn ('');
%!   gfst_ss_arg ('f', 'ctrl', G);
%!   assert (lastwarn (), '');
%! end
