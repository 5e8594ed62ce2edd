% -*- texinfo -*-
% @deftypefn {} {@var{sys} =} gfst_sscs (@var{mdl}, @var{sh}, @var{exc})
% Shaker-structure coupling system (paper section 2, Eq. 7-11).
%
% @var{mdl} is a modal model (@code{gfst_modal} or @code{gfst_modal_from_modes}),
% @var{sh} the shakers (@code{gfst_shaker}, one entry per shaker) and @var{exc}(i) the
% row of @code{mdl.Phi} (the DOF) where shaker i is attached.  Each shaker's moving
% body is rigidly joined to the structure there, so its mass, stiffness and damping add
% to the structure's (Eq. 10/11):
% @example
% Mc = Mq + Phi_e' * diag(m) * Phi_e,  Cc = Cq + Phi_e' * diag(c) * Phi_e,
% Kc = Kq + Phi_e' * diag(k) * Phi_e,  Phi_e = Phi(exc,:)
% @end example
%
% @var{sys} holds @code{Mc}, @code{Cc}, @code{Kc}, @code{Mq}, @code{Cq}, @code{Kq},
% @code{Phi}, @code{Phi_e}, @code{exc}, the shaker vectors @code{m}, @code{k}, @code{c},
% @code{gain}, @code{fa}, and @code{n} (shakers) and @code{nmodes}.  Pass it to
% @code{gfst_coupled_modes}, @code{gfst_force_frf}, @code{gfst_inverse_frf} and
% @code{gfst_sscs_ss}.
% @seealso{gfst_modal, gfst_shaker, gfst_coupled_modes, gfst_force_frf}
% @end deftypefn

function sys = gfst_sscs (mdl, sh, exc, varargin)
  fn = 'gfst_sscs';
  if nargin ~= 3
    gfst_usage ('gfst_sscs');
  end
  mdl = gfst_validate_modal (fn, 'mdl', mdl);
  sh = gfst_validate_shaker (fn, 'sh', sh);
  nm = size (mdl.Mq, 1);
  n = numel (sh);
  ndof = size (mdl.Phi, 1);
  exc = gfst_numeric (fn, 'exc', exc);
  gfst_check (fn, 'exc', exc, 'real', 'finite', 'nonempty', 'vector', 'integer', 'numel', n, 'range', [1 ndof]);
  if numel (unique (exc)) ~= numel (exc)
    error ('gfst:badValue', '%s: exc must not repeat a DOF (two shakers on one point)', fn);
  end
  sys.Mq = full (mdl.Mq);
  sys.Cq = full (mdl.Cq);
  sys.Kq = full (mdl.Kq);
  sys.Phi = mdl.Phi;
  sys.exc = exc(:)';
  sys.Phi_e = full (mdl.Phi(exc, :));
  sys.m = [sh.m];
  sys.k = [sh.k];
  sys.c = [sh.c];
  sys.gain = [sh.gain];
  sys.fa = [sh.fa];
  sys.n = n;
  sys.nmodes = nm;
  % C checks definiteness and signs, and builds Eq. 10/11.
  [sys.Mc, sys.Cc, sys.Kc] = gfst_sscs_mex ('matrices', sys);
  gfst_finite_out (fn, 'sys.Mc', sys.Mc);
  gfst_finite_out (fn, 'sys.Cc', sys.Cc);
  gfst_finite_out (fn, 'sys.Kc', sys.Kc);
end

%!shared mdl, sh
%! M = diag ([1 2 1.5]);
%! K = [400 -200 0; -200 500 -300; 0 -300 300];
%! mdl = gfst_modal (M, K, 3, 0.01);
%! sh = gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7]);

%!test
%! sys = gfst_sscs (mdl, sh, [3 1]);
%! Pe = mdl.Phi([3 1], :);
%! assert (sys.Mc, mdl.Mq + Pe' * diag ([0.1 0.2]) * Pe, 1e-13);
%! assert (sys.Kc, mdl.Kq + Pe' * diag ([50 80]) * Pe, 1e-10);
%! assert (sys.Cc, mdl.Cq + Pe' * diag ([0.5 0.7]) * Pe, 1e-13);
%! assert (sys.n, 2);

%!error <exc must lie in> gfst_sscs (mdl, sh, [4 1])
%!error <exc must not repeat> gfst_sscs (mdl, sh, [2 2])
%!error <exc must have 2 elements> gfst_sscs (mdl, sh, 2)
%!error <exc must hold integers> gfst_sscs (mdl, sh, [1.5 2])
%!error <mdl has no field> gfst_sscs (struct ('Phi', 1), sh, [1 2])
%!error <sh has no field> gfst_sscs (mdl, struct ('m', 1), 1)
%!error <mdl.Mq must be symmetric> gfst_sscs (setfield (mdl, 'Mq', [1 2 0; 0 1 0; 0 0 1]), sh, [1 2])
%!error <Mq must be positive definite> gfst_sscs (setfield (mdl, 'Mq', -eye (3)), sh, [1 2])
%!error <mdl.Kq must be finite> gfst_sscs (setfield (mdl, 'Kq', NaN (3)), sh, [1 2])
%!error <sh\(1\).m must not be negative> gfst_sscs (mdl, setfield (sh, {1}, 'm', -1), [1 2])
