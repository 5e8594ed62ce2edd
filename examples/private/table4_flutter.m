function r = table4_flutter (loop, Vb, with_time)
% r = table4_flutter (loop, Vb, with_time): the loop's flutter by its eigenvalues
% (r.e) and, when WITH_TIME, by simulation (r.t), both from gfst_loop_flutter in the
% bracket VB.  A bracket without a sign change gives NaN (no warning: the table says
% 'no flutter in the bracket' or 'unstable at every speed' from r.e.growth).
  if nargin < 3
    with_time = true;
  end
  w = warning ('off', 'gfst:noSignChange');
  r.e = gfst_loop_flutter (loop, Vb, 'method', 'eig');
  r.t = [];
  if with_time
    r.t = gfst_loop_flutter (loop, Vb, 'method', 'time');
  end
  warning (w);
end
