function gfst_validate_fields (fn, argname, s, need, maker)
% gfst_validate_fields (fn, argname, s, need, maker): raise gfst:badType unless S is
% one struct, gfst:badValue naming the first field of NEED it lacks (MAKER, the
% function that builds such structs, is named in the message).
  if ~isstruct (s) || ~isscalar (s)
    error ('gfst:badType', '%s: %s must be the struct returned by %s', fn, argname, maker);
  end
  for i = 1:numel (need)
    if ~isfield (s, need{i})
      error ('gfst:badValue', '%s: %s has no field ''%s'' (make it with %s)', fn, argname, need{i}, maker);
    end
  end
end
