function gfst_loop_rfa_arg(fn, argname, rfa, nr, nc)
% Check an RFA struct (A0, A1, A2, D, E, R) of an nr x nc condensed force matrix.
  if ~(isstruct(rfa) && isscalar(rfa))
    error('gfst:badType', '%s: %s must be an RFA struct from gfst_rfa', fn, argname);
  end
  for f = {'A0', 'A1', 'A2', 'D', 'E', 'R'}
    if ~isfield(rfa, f{1})
      error('gfst:badValue', '%s: %s has no field ''%s'' (make it with gfst_rfa)', fn, argname, f{1});
    end
  end
  for f = {'A0', 'A1', 'A2'}
    gfst_check(fn, [argname '.' f{1}], rfa.(f{1}), 'real', 'finite', 'size', [nr nc]);
  end
  ns = size(rfa.D, 2);
  gfst_check(fn, [argname '.D'], rfa.D, 'real', 'finite', 'size', [nr ns]);
  gfst_check(fn, [argname '.E'], rfa.E, 'real', 'finite', 'size', [ns nc]);
  gfst_check(fn, [argname '.R'], rfa.R, 'real', 'finite', 'size', [ns ns]);
end
