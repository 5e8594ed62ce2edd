function v = gfst_algebraic_opt(fn, val)
% The 'algebraic' option of gfst_simulate and gfst_linearize: 'error' -> 0, 'solve' -> 1.
  if ~(ischar(val) && any(strcmp(val, {'error', 'solve'})))
    error('gfst:badValue', '%s: algebraic must be ''error'' or ''solve''', fn);
  end
  v = double(strcmp(val, 'solve'));
end
