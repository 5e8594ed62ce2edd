% -*- texinfo -*-
% @deftypefn  {} {@var{mdl} =} gfst_modal_from_test (@var{freq_hz}, @var{zeta}, @var{shapes})
% @deftypefnx {} {@var{mdl} =} gfst_modal_from_test (@var{freq_hz}, @var{zeta}, [], 'residues', @var{A})
% @deftypefnx {} {[@var{mdl}, @var{gaf}] =} gfst_modal_from_test (@dots{}, 'aero', @var{cond})
% @deftypefnx {} {@dots{} =} gfst_modal_from_test (@dots{}, @var{name}, @var{value})
% Modal model from modes identified in a ground test at the measurement and excitation
% points, for p-k flutter with the condensed aerodynamic forces.
%
% @var{freq_hz} and @var{zeta} are the identified natural frequencies and damping ratios
% (zeta a scalar or one per mode).  The mass normalisation is an assumption the test
% must supply; two forms:
% @itemize
% @item @var{shapes} (n_points x n_modes, real): mode shapes at the points, scaled to the
% modal masses @code{'mq'} [1] (unit modal masses: shapes from the residues of a
% driving-point FRF, @code{phi_i = A_ij / sqrt(A_jj)}).  Options @code{'meas'} and
% @code{'exc'} say which rows are the measurement and the excitation points [all rows].
% @item @code{'residues'}, @var{A} (n_meas x n_exc x n_modes, real): the modal constants
% of the measured FRF, @code{H(w) = sum_r A(:,:,r) / (w_r^2 - w^2 + 2 i zeta_r w_r w)}
% (unit modal masses, proportional damping), as an FRF fit identifies them
% (@code{2 i w_d} times the residue at the pole).  Each A_r is split into
% @code{phi_m phi_e'} by its leading singular pair, equally scaled and with the largest
% entry of phi_m positive.  No driving point is needed: the flutter of the condensed
% system depends on the products phi_m phi_e' only (a scaling of one mode's phi_m by c
% and phi_e by 1/c is a similarity of the flutter matrix).  @code{mdl.rank1_err} is the
% part of each A_r beyond rank one (relative, Frobenius), a check on the identification.
% The rows of @code{mdl.Phi} are then @code{[phi_m; phi_e]}.
% @end itemize
% @var{mdl} is the struct of @code{gfst_modal_from_modes} with @code{meas} and @code{exc}
% (row indices of @code{mdl.Phi}).  With @code{'aero'} the result struct of
% @code{gfst_condensed_aero} at the same points, @var{gaf} holds the generalised
% condensed forces @code{Q(:,:,j) = Phi_e' Q_em(:,:,j) Phi_m} (with its @code{k},
% @code{b}, @code{mach}), so that @code{gfst_flutter_pk (mdl, gaf, V, rho)} runs.
% @seealso{gfst_modal_from_modes, gfst_flutter_pk, gfst_flutter_frf, gfst_tf_fit}
% @end deftypefn

function [mdl, gaf] = gfst_modal_from_test (freq_hz, zeta, shapes, varargin)
  fn = 'gfst_modal_from_test';
  if nargin < 3
    gfst_usage (fn);
  end
  o = gfst_opts (fn, struct ('mq', [], 'meas', [], 'exc', [], 'residues', [], 'aero', []), varargin);
  freq_hz = gfst_check (fn, 'freq_hz', freq_hz, 'real', 'finite', 'nonempty', 'vector', 'positive');
  nm = numel (freq_hz);
  rank1_err = [];
  if isempty (o.residues)
    shapes = gfst_check (fn, 'shapes', shapes, 'real', 'finite', 'nonempty', 'size', [NaN nm]);
    np = size (shapes, 1);
    meas = rows_arg (fn, 'meas', o.meas, np);
    exc = rows_arg (fn, 'exc', o.exc, np);
    Phi = shapes;
  else
    if ~isempty (shapes)
      error ('gfst:badValue', '%s: give either shapes or ''residues'', not both', fn);
    end
    if ~isempty (o.meas) || ~isempty (o.exc)
      error ('gfst:badValue', '%s: meas and exc come from the size of ''residues'' (its rows and columns)', fn);
    end
    A = gfst_check (fn, 'residues', o.residues, 'real', 'finite', 'nonempty');
    if ndims (A) > 3 || size (A, 3) ~= nm
      error ('gfst:badSize', '%s: residues must be n_meas x n_exc x numel(freq_hz) (%d), it is %s', ...
             fn, nm, mat2str (size (A)));
    end
    [nme, nex, ~] = size (A);
    Pm = zeros (nme, nm);
    Pe = zeros (nex, nm);
    rank1_err = zeros (nm, 1);
    for r = 1:nm
      [U, S, W] = svd (A(:,:,r));
      s = diag (S);
      if s(1) == 0
        error ('gfst:badValue', '%s: residues(:,:,%d) must not be zero', fn, r);
      end
      [~, i] = max (abs (U(:,1)));
      sg = sign (U(i,1));
      Pm(:,r) = sg * sqrt (s(1)) * U(:,1);
      Pe(:,r) = sg * sqrt (s(1)) * W(:,1);
      if ~isfinite (s(1))
        error ('gfst:notFinite', '%s: residues(:,:,%d) overflows in its singular values', fn, r);
      end
      rank1_err(r) = norm (s(2:end) / s(1)) / norm (s / s(1));
    end
    Phi = [Pm; Pe];
    meas = 1:nme;
    exc = nme + (1:nex);
  end
  mq = o.mq;
  if isempty (mq)
    mq = ones (nm, 1);
  end
  mdl = gfst_modal_from_modes (freq_hz, zeta, Phi, mq);
  mdl.meas = meas(:).';
  mdl.exc = exc(:).';
  if ~isempty (rank1_err)
    mdl.rank1_err = rank1_err;
  end
  if nargout > 1
    if isempty (o.aero)
      error ('gfst:badValue', '%s: the second output needs the condensed forces (option ''aero'')', fn);
    end
    [k, Q, b, mach] = gfst_aero_result ('unpack', fn, 'aero', o.aero);
    Q = gfst_check (fn, 'aero.Q', Q, 'numeric', 'finite', 'nonempty');
    k = gfst_check (fn, 'aero.k', k, 'real', 'finite', 'vector', 'nonnegative');
    b = gfst_check (fn, 'aero.b', b, 'real', 'finite', 'scalar', 'positive');
    if size (Q, 3) ~= numel (k)
      error ('gfst:badSize', '%s: aero.Q must have one page per aero.k (%d), it has %d', fn, numel (k), size (Q, 3));
    end
    if size (Q, 1) ~= numel (exc) || size (Q, 2) ~= numel (meas) || ndims (Q) > 3
      error ('gfst:badSize', '%s: aero.Q must be n_exc x n_meas = %d x %d (the points of the modes), it is %s', ...
             fn, numel (exc), numel (meas), mat2str (size (Q)));
    end
    Pm = mdl.Phi(mdl.meas, :);
    Pe = mdl.Phi(mdl.exc, :);
    Qh = zeros (nm, nm, size (Q, 3));
    for j = 1:size (Q, 3)
      Qh(:,:,j) = Pe' * Q(:,:,j) * Pm;
    end
    gaf = gfst_aero_result ('make', Qh, k, b, mach);
  end
end

function idx = rows_arg (fn, name, idx, np)
  if isempty (idx)
    idx = 1:np;
    return;
  end
  idx = gfst_check (fn, name, idx, 'real', 'vector', 'integer', 'range', [1 np]);
end

%!shared M, K, C, Phi, mdl0, meas, exc, f, H, A
%! % a 4-dof chain; two points measured, two excited (other dofs)
%! M = diag ([1 2 1.5 1]);
%! K = [500 -200 0 0; -200 600 -300 0; 0 -300 700 -200; 0 0 -200 400];
%! mdl0 = gfst_modal (M, K, 4, 0.02);
%! meas = [1 3]; exc = [2 4];
%! Phi = mdl0.Phi;
%! % modal constants A_r = phi_m phi_e' (unit modal masses)
%! A = zeros (2, 2, 4);
%! for r = 1:4
%!   A(:,:,r) = Phi(meas, r) * Phi(exc, r)';
%! end

%!test
%! % shapes: the same model as gfst_modal_from_modes, with the point rows
%! mdl = gfst_modal_from_test (mdl0.freq_hz, 0.02, Phi, 'meas', meas, 'exc', exc);
%! assert (mdl.Kq, mdl0.Kq, 1e-9 * max (mdl0.Kq(:)));
%! assert ([mdl.meas mdl.exc], [meas exc]);

%!test
%! % residues: the FRF of the model from the split shapes equals the FRF the constants give,
%! % and p-k on the condensed forces is that of the FE modes (an arbitrary 'aerodynamic'
%! % matrix of a known k dependence: the products phi_m phi_e' are all that matter)
%! mdl = gfst_modal_from_test (mdl0.freq_hz, 0.02, [], 'residues', A);
%! assert (mdl.rank1_err < 1e-12);
%! w = 2*pi * 3.1;
%! Hm = mdl.Phi(mdl.meas,:) * ((-w^2 * mdl.Mq + 1i*w * mdl.Cq + mdl.Kq) \ mdl.Phi(mdl.exc,:)');
%! Hr = Phi(meas,:) * ((-w^2 * mdl0.Mq + 1i*w * mdl0.Cq + mdl0.Kq) \ Phi(exc,:)');
%! assert (Hm, Hr, 1e-12 * norm (Hr));
%! k = [0 0.1 0.3 1]';
%! Qem = zeros (2, 2, 4);
%! for j = 1:4
%!   Qem(:,:,j) = 40 * [1 -0.5; 0.3 0.8] + 60i * k(j) * [0.2 1; -1 0.1];
%! end
%! aero = struct ('Q', Qem, 'k', k, 'b', 0.3, 'mach', 0);
%! [mdl, gaf] = gfst_modal_from_test (mdl0.freq_hz, 0.02, [], 'residues', A, 'aero', aero);
%! Q0 = zeros (4, 4, 4);
%! for j = 1:4
%!   Q0(:,:,j) = Phi(exc,:)' * Qem(:,:,j) * Phi(meas,:);
%! end
%! V = linspace (1, 40, 40);
%! p1 = gfst_flutter_pk (mdl, gaf, V, 1);
%! p0 = gfst_flutter_pk (mdl0.Mq, mdl0.Cq, mdl0.Kq, k, Q0, V, 1, 0.3);
%! assert (sort (p1.s(:, end)), sort (p0.s(:, end)), 1e-8 * max (abs (p0.s(:, end))));

%!error <give either shapes or> gfst_modal_from_test (1, 0.01, 1, 'residues', 1)
%!error <residues must be n_meas x n_exc x numel> gfst_modal_from_test ([1 2], 0.01, [], 'residues', ones (2, 2, 3))
%!error <shapes must be n x 2> gfst_modal_from_test ([1 2], 0.01, ones (3, 3))
%!error <meas must lie in \[1, 3\]> gfst_modal_from_test ([1 2], 0.01, ones (3, 2), 'meas', 4)
%!error <aero.Q must be n_exc x n_meas> [~, g] = gfst_modal_from_test ([1 2], 0.01, ones (3, 2), 'aero', struct ('Q', ones (2, 2, 2), 'k', [0 1], 'b', 1))
%!error <needs the condensed forces> [~, g] = gfst_modal_from_test ([1 2], 0.01, ones (3, 2))
