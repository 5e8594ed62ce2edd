function mdl = gfst_validate_modal (fn, argname, mdl)
% mdl = gfst_validate_modal (fn, argname, mdl): raise a gfst: error naming the field
% unless MDL is a modal model as gfst_modal or gfst_modal_from_modes return it: Mq
% symmetric positive definite, Cq and Kq symmetric of its size, Phi with one column per
% mode, all real and finite.  Returns MDL with full matrices.
  need = {'Phi', 'Mq', 'Cq', 'Kq'};
  gfst_validate_fields (fn, argname, mdl, need, 'gfst_modal');
  mdl = modal_matrices (fn, argname, mdl);
end

function s = modal_matrices (fn, a, s)
  for f = {'Mq', 'Cq', 'Kq', 'Phi'}
    s.(f{1}) = gfst_numeric (fn, [a '.' f{1}], s.(f{1}));
  end
  gfst_check (fn, [a '.Mq'], s.Mq, 'real', 'finite', 'nonempty', 'square', 'symmetric');
  nm = size (s.Mq, 1);
  gfst_check (fn, [a '.Cq'], s.Cq, 'real', 'finite', 'size', [nm nm], 'symmetric');
  gfst_check (fn, [a '.Kq'], s.Kq, 'real', 'finite', 'size', [nm nm], 'symmetric');
  gfst_check (fn, [a '.Phi'], s.Phi, 'real', 'finite', 'size', [NaN nm]);
  [~, p] = chol (s.Mq);
  if p ~= 0
    error ('gfst:notPositiveDefinite', '%s: %s.Mq must be positive definite', fn, a);
  end
end
