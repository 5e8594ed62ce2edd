% -*- texinfo -*-
% @deftypefn  {} {@var{ctrl} =} gfst_ctrl_decoupling (@var{fit})
% @deftypefnx {} {@var{ctrl} =} gfst_ctrl_decoupling (@var{fit}, 'form', @var{form})
% Feed-forward decoupling force controller of the paper's Eq. 34 (as corrected in
% PAPER-NOTES) from a fit @var{fit} of the force FRF u_c -> f_er (@code{gfst_tf_fit}).
%
% Eq. 34 reads u_c = diag(G~)^-1 (f_e - offdiag(G~) u_c), i.e.
% @code{u_c_i = G~_ii^-1 (f_e_i - sum_(j~=i) G~_ij u_c_j)}; solved exactly it is
% @example
% u_c = G~(s)^-1 f_e
% @end example
% so that f_er = G_u u_c = G_u G~^-1 f_e, which is f_e where the fit G~ equals the
% plant G_u.  The inverse exists as a proper system because the fit is biproper:
% with G~ = (A, B, C, D), the controller is @code{(A - B D^-1 C, B D^-1, -D^-1 C, D^-1)}
% (C, over LAPACK).  Its poles are the zeros of G~, so it is unstable where the
% fit has zeros in the right half plane, as a fit over a narrow band may have:
% @code{ctrl.stable} says so.
%
% @var{form}:
% @table @code
% @item 'direct'
% (default) the exact inverse above, @code{order * n} states.
% @item 'loop'
% Eq. 34 as a literal block diagram: @code{ctrl.diag_inv} (the n inverses
% @code{1/G~_ii}, one block-diagonal state space) and @code{ctrl.offdiag}
% (G~ with its diagonal removed), each with fields A, B, C, D, with
% @code{u_c = diag_inv (f_e - offdiag u_c)}.  That loop is algebraic (both have
% feedthrough); @code{ctrl.A, B, C, D} is it closed (solved for u_c), which has the
% transfer function of the direct form but twice its states, and its @code{poles} and
% @code{stable} are those of this realisation (its extra, hidden modes included).
% @end table
%
% @var{ctrl} has @code{A}, @code{B}, @code{C}, @code{D} (input f_e, output u_c, n each:
% a @code{state_space} block of @code{gfst_block}), @code{poles} (eigenvalues of A),
% @code{stable}, @code{type} = 'decoupling', @code{inputs}/@code{outputs} (signal names
% f_e1.., u_c1..), @code{form}, @code{band} (the fit's) and
% @code{fit}.
%
% Indices: @code{fit.D(i,j)} and every G(i,j) of gfst are output i over input j
% (f_er_i / u_c_j); the paper's Eq. 30 is typeset transposed, so its G_cij is gfst's
% @code{G(j,i)}.
%
% Errors: @code{gfst:singular} when @code{fit.D} is singular (a @code{'strict'} fit
% has D = 0 and no proper inverse: fit it @code{'biproper'}); @code{gfst:badSize} when
% the fit is not square.
% @seealso{gfst_tf_fit, gfst_ctrl_effect, gfst_ctrl_inverse_fit, gfst_ctrl_model_inverse}
% @end deftypefn

function ctrl = gfst_ctrl_decoupling (fit, varargin)
  fn = 'gfst_ctrl_decoupling';
  if nargin < 1 || mod (numel (varargin), 2) ~= 0
    gfst_usage (fn, varargin);
  end
  fit = gfst_validate_fit (fn, 'fit', fit);
  o = gfst_opts (fn, struct ('form', 'direct'), varargin);
  gfst_check (fn, 'form', o.form, 'string');
  if ~any (strcmpi (o.form, {'direct', 'loop'}))
    error ('gfst:badValue', '%s: form must be ''direct'' or ''loop'' (got ''%s'')', fn, o.form);
  end
  n = size (fit.D, 1);
  if size (fit.D, 2) ~= n
    error ('gfst:badSize', '%s: fit must be square (as many inputs as outputs), it is %d x %d', ...
           fn, n, size (fit.D, 2));
  end
  rc = rcond (fit.D);
  if ~(rc >= 1e-12)
    error ('gfst:singular', ['%s: fit.D is singular (rcond %.3g): the fit has no proper inverse ', ...
           '(fit it with ''proper'', ''biproper'')'], fn, rc);
  end
  if strcmpi (o.form, 'direct')
    [A, B, C, D] = gfst_ctrl_mex ('ss', fn, fit.poles(:), fit.residues, fit.D);
    [ctrl.A, ctrl.B, ctrl.C, ctrl.D] = gfst_ctrl_mex ('inverse', fn, A, B, C, D);
  else
    ctrl = loop_form (fn, fit, n);
  end
  ctrl = gfst_ctrl_finish (ctrl, 'decoupling');
  ctrl.form = lower (o.form);
  ctrl.band = [];
  if isfield (fit, 'band')
    ctrl.band = fit.band;
  end
  ctrl.fit = fit;
end

function ctrl = loop_form (fn, fit, n)
  N = numel (fit.poles);
  p = fit.poles(:);
  % diag(G~)^-1: the inverse of each diagonal entry, block-diagonal
  Ad = zeros (n * N); Bd = zeros (n * N, n); Cd = zeros (n, n * N); Dd = zeros (n);
  for i = 1:n
    [a, b, c, d] = gfst_ctrl_mex ('ss', fn, p, fit.residues(i, i, :), fit.D(i, i));
    [a, b, c, d] = gfst_ctrl_mex ('inverse', fn, a, b, c, d);
    k = (i - 1) * N + (1:N);
    Ad(k, k) = a; Bd(k, i) = b; Cd(i, k) = c; Dd(i, i) = d;
  end
  % offdiag(G~): the fit with its diagonal entries removed
  R = fit.residues;
  Do = fit.D;
  for i = 1:n
    R(i, i, :) = 0;
    Do(i, i) = 0;
  end
  [Ao, Bo, Co, Do] = gfst_ctrl_mex ('ss', fn, p, R, Do);
  ctrl.diag_inv = struct ('A', Ad, 'B', Bd, 'C', Cd, 'D', Dd);
  ctrl.offdiag = struct ('A', Ao, 'B', Bo, 'C', Co, 'D', Do);
  % u = Cd xd + Dd (f - Co xo - Do u)  =>  u = Mi (Cd xd - Dd Co xo + Dd f), Mi = (I + Dd Do)^-1
  Mi = inv (eye (n) + Dd * Do);
  Cu = Mi * [Cd, -Dd * Co];
  Du = Mi * Dd;
  % xd' = Ad xd + Bd (f - Co xo - Do u),  xo' = Ao xo + Bo u
  nd = size (Ad, 1);
  no = size (Ao, 1);
  ctrl.A = [Ad, -Bd * Co; zeros(no, nd), Ao] + [-Bd * Do; Bo] * Cu;
  ctrl.B = [Bd; zeros(no, n)] + [-Bd * Do; Bo] * Du;
  ctrl.C = Cu;
  ctrl.D = Du;
end

%!shared fit, f
%! % a 2 x 2 biproper fit of an exactly rational system (6 poles)
%! p = [-4; -2 + 2i*pi*8; -2 - 2i*pi*8; -3 + 2i*pi*20; -3 - 2i*pi*20; -20];
%! R = zeros (2, 2, 6);
%! R(:, :, 1) = [3 -1; 0.5 2];
%! R(:, :, 2) = [10+4i, -3+2i; 1-1i, 8+6i]; R(:, :, 3) = conj (R(:, :, 2));
%! R(:, :, 4) = [-6+9i, 2i; -1, 5-5i]; R(:, :, 5) = conj (R(:, :, 4));
%! R(:, :, 6) = [4 1; -2 3];
%! D = [1.2 0.3; -0.2 0.9];
%! f = linspace (0.5, 40, 400)';
%! H = reshape (D(:) + reshape (R, 4, 6) * (1 ./ (2i*pi*f' - p)), 2, 2, []);
%! fit = gfst_tf_fit (f, H, [0.5 40], 6);

%!test
%! % gfst_tf_eval(fit) * ctrl = I at every frequency
%! ctrl = gfst_ctrl_decoupling (fit);
%! assert (ctrl.type, 'decoupling');
%! assert (size (ctrl.A), [12 12]);
%! ff = [0 0.1 3 7.9 21 39 200];
%! G = gfst_tf_eval (fit, ff);
%! for k = 1:numel (ff)
%!   s = 2i*pi*ff(k);
%!   Ck = ctrl.C * ((s * eye (12) - ctrl.A) \ ctrl.B) + ctrl.D;
%!   assert (G(:, :, k) * Ck, eye (2), 1e-10);
%! end
%! % its poles are the zeros of the fit: det G~ = 0 there
%! for k = 1:numel (ctrl.poles)
%!   Gz = fit.D + sum (fit.residues ./ reshape (ctrl.poles(k) - fit.poles, 1, 1, []), 3);
%!   assert (abs (det (Gz)) < 1e-8 * norm (Gz)^2);
%! end
%! assert (ctrl.stable, all (real (ctrl.poles) < 0));

%!test
%! % the literal loop of Eq. 34 closed equals the direct inverse
%! c1 = gfst_ctrl_decoupling (fit);
%! c2 = gfst_ctrl_decoupling (fit, 'form', 'loop');
%! assert (c2.form, 'loop');
%! assert (size (c2.A), [24 24]);
%! for fr = [0.7 8 15 33]
%!   s = 2i*pi*fr;
%!   H1 = c1.C * ((s * eye (12) - c1.A) \ c1.B) + c1.D;
%!   H2 = c2.C * ((s * eye (24) - c2.A) \ c2.B) + c2.D;
%!   assert (H2, H1, 1e-9 * norm (H1));
%!   % and each diagonal block is 1 / G~_ii
%!   Gii = diag (gfst_tf_eval (fit, fr));
%!   Kd = c2.diag_inv.C * ((s * eye (12) - c2.diag_inv.A) \ c2.diag_inv.B) + c2.diag_inv.D;
%!   assert (diag (Kd), 1 ./ Gii, 1e-10);
%!   Go = c2.offdiag.C * ((s * eye (12) - c2.offdiag.A) \ c2.offdiag.B) + c2.offdiag.D;
%!   G = gfst_tf_eval (fit, fr);
%!   assert (Go, G - diag (Gii), 1e-10);
%! end

%!test
%! % the controller runs as a state_space block: f_e -> ctrl -> fit -> f_er = f_e
%! c = gfst_ctrl_decoupling (fit);
%! d = gfst_diagram ();
%! d = gfst_block (d, 'fe', 'sine', 'amplitude', [1; 0.5], 'frequency', [3; 5]);
%! d = gfst_block (d, 'ctrl', 'state_space', 'A', c.A, 'B', c.B, 'C', c.C, 'D', c.D);
%! d = gfst_block (d, 'plant', 'state_space', 'A', fit.A, 'B', fit.B, 'C', fit.C, 'D', fit.D);
%! d = gfst_block (d, 'y', 'logger');
%! d = gfst_block (d, 'u', 'logger');
%! d = gfst_connect (d, 'fe', 'ctrl');
%! d = gfst_connect (d, 'ctrl', 'plant');
%! d = gfst_connect (d, 'plant', 'y');
%! d = gfst_connect (d, 'fe', 'u');
%! r = gfst_simulate (d, 0.5, 1e-4);
%! assert (r.y, r.u, 1e-8);

%!error <fit.D is singular> gfst_ctrl_decoupling (setfield (fit, 'D', zeros (2)))
%!error id=gfst:singular gfst_ctrl_decoupling (gfst_tf_fit (f, gfst_tf_eval (fit, f), [1 40], 4, 'proper', 'strict'))
%!error <fit must be square> gfst_ctrl_decoupling (struct ('poles', -1, 'residues', [1 2], 'D', [1 1]))
%!error <form must be 'direct' or 'loop'> gfst_ctrl_decoupling (fit, 'form', 'lop')
%!error <fit must be a fit struct> gfst_ctrl_decoupling (eye (2))
%!error id=gfst:badArgCount gfst_ctrl_decoupling ()
