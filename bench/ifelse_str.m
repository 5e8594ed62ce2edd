function s = ifelse_str (c, a, b)
% s = ifelse_str (c, a, b): a if c, else b (the benches' one copy; examples/private has its own).
  if c
    s = a;
  else
    s = b;
  end
end
