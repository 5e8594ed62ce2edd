function sys = gfst_validate_sys (fn, argname, sys)
% sys = gfst_validate_sys (fn, argname, sys): raise a gfst: error naming the field
% unless SYS is a shaker-structure system as gfst_sscs returns it.  Checks the sources
% (modal matrices, exc, the shaker vectors m, k, c, gain, fa) and recomputes the derived
% fields (Phi_e, n, nmodes and the coupled Mc, Cc, Kc of Eq. 10/11), so that editing a
% source field (e.g. sys.k) never leaves them stale.
  need = {'Mq', 'Cq', 'Kq', 'Phi', 'exc', 'm', 'k', 'c', 'gain', 'fa'};
  gfst_validate_fields (fn, argname, sys, need, 'gfst_sscs');
  sys = gfst_validate_modal (fn, argname, sys);
  ndof = size (sys.Phi, 1);
  exc = gfst_numeric (fn, [argname '.exc'], sys.exc);
  gfst_check (fn, [argname '.exc'], exc, 'real', 'finite', 'nonempty', 'vector', 'integer', 'range', [1 ndof]);
  if numel (unique (exc)) ~= numel (exc)
    error ('gfst:badValue', '%s: %s.exc must not repeat a DOF', fn, argname);
  end
  n = numel (exc);
  sys.exc = exc(:)';
  for f = {'m', 'k', 'c', 'gain', 'fa'}
    a = [argname '.' f{1}];
    v = gfst_numeric (fn, a, sys.(f{1}));
    gfst_check (fn, a, v, 'real', 'finite', 'vector', 'numel', n);
    sys.(f{1}) = v(:)';
  end
  gfst_shaker_values (fn, argname, sys.m, sys.k, sys.c, sys.gain, sys.fa);
  sys.Phi_e = sys.Phi(sys.exc, :);
  sys.n = n;
  sys.nmodes = size (sys.Mq, 1);
  [sys.Mc, sys.Cc, sys.Kc] = gfst_sscs_mex ('matrices', sys);
  gfst_finite_out (fn, [argname '.Mc'], sys.Mc);
  gfst_finite_out (fn, [argname '.Cc'], sys.Cc);
  gfst_finite_out (fn, [argname '.Kc'], sys.Kc);
end
