% -*- texinfo -*-
% @deftypefn  {} {@var{A} =} gfst_dlm (@var{aero}, @var{mach}, @var{k}, @var{b})
% @deftypefnx {} {@var{A} =} gfst_dlm (@dots{}, 'sym', @var{s})
% @deftypefnx {} {@var{A} =} gfst_dlm (@dots{}, @var{name}, @var{value})
% @deftypefnx {} {[@var{A}, @var{info}] =} gfst_dlm (@dots{})
% Doublet-lattice matrices: lifting pressure from normalwash, per reduced frequency.
%
% @var{aero} comes from @code{gfst_aero_mesh}; @var{mach} is the Mach number,
% 0 <= @var{mach} < 1; @var{k} a vector of reduced frequencies k = omega b / V >= 0 with the
% reference semichord @var{b}.  The result @var{A} (nbox x nbox x numel (k), complex) maps the
% normalwash at the boxes' control points to their lifting pressure coefficients:
% @code{dCp = A(:,:,j) * w / V}.
%
% Sign conventions:
% @itemize
% @item Normalwash w: the fluid's perturbation velocity along the box normal
% (@code{aero.normals}), not the downwash (which is -w on an upward-facing box).  For a
% surface displaced h along its normal, h(t) = h e^(i omega t):
% @code{w / V = dh/dx + 1i * (k / b) * h}.  A flat plate at incidence alpha (nose up) has
% @code{w / V = -alpha}; for it @code{dCp = A * (-alpha)} is positive.
% @item dCp = (p_lower - p_upper) / q: positive when it pushes along the normal (lift for
% an upward normal).  Box forces along the normals are @code{q * aero.area .* dCp}, at
% @code{aero.load_points}.
% @end itemize
%
% Method: the steady part is a horseshoe vortex lattice (bound vortex on the 1/4-chord
% line, trailing legs along +x, Biot-Savart in Prandtl-Glauert stretched coordinates); the
% oscillatory increment integrates the kernel of Rodden, Taylor and McIntosh (J. Aircraft
% 35(5), 1998) across each box with their quartic approximation (5 points per doublet line)
% and Desmarais' 12-term approximation of the kernel integrals (AIAA 82-0687, 1982).
%
% Options (name, value):
% @table @code
% @item 'sym'
% image about y = 0: 'none' (default, 0), 'symmetric' (1) or 'antisymmetric' (-1).
% With an image, all boxes must lie at y >= 0 and the result is the half model.
% @item 'scheme'
% 'quartic' (default) or 'parabolic' (3 points, Albano and Rodden 1969)
% @item 'approx'
% 'desmarais' (default) or 'laschka' (11 terms, 1963)
% @item 'threads'
% the number of OpenMP threads; 0 (default): as many as the machine has.
% Here they share out the matrix build; the result does not depend on their number.
% @item 'output'
% 'dcp' (default): A as above; 'aic': the AIC D itself, @code{w / V = D * dCp};
% 'lu': D's LU factors from LAPACK zgetrf (for timing; pivots are not returned)
% @item 'progress'
% true: print one updating line on the progress over k, with the time left
% (default: @code{gfst_options ('progress')})
% @end table
% @var{info} has the C wall-clock times @code{t_aic} (matrix build) and @code{t_solve}
% (inversion or factorisation) in seconds, and the fields of an aerodynamic result:
% @code{Q} (= @var{A}), @code{k} (column), @code{b} and @code{mach}.
%
% Example: lift-curve slope of a rectangular wing of aspect ratio 4
% @example
% p = struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 2 0], 'c4', 1, 'nspan', 10, 'nchord', 6);
% aero = gfst_aero_mesh (p);
% A = gfst_dlm (aero, 0, 0, 0.5, 'sym', 'symmetric');
% CLa = sum (aero.area .* (A * -ones (aero.nbox, 1))) / sum (aero.area)   % w/V = -alpha: about 3.7
% @end example
% @seealso{gfst_aero_mesh, gfst_gaf, gfst_condensed_aero, gfst_dlm_kernel}
% @end deftypefn

function [A, info] = gfst_dlm (aero, mach, k, b, varargin)
  fn = 'gfst_dlm';
  if nargin < 4
    gfst_usage ('gfst_dlm');
  end
  aero = gfst_validate_aero (fn, 'aero', aero);
  gfst_check (fn, 'mach', mach, 'real', 'finite', 'scalar', 'nonnegative');
  if mach >= 1
    error ('gfst:outOfRange', '%s: mach must be below 1 (subsonic DLM)', fn);
  end
  gfst_check (fn, 'k', k, 'real', 'finite', 'vector', 'nonempty', 'nonnegative');
  gfst_check (fn, 'b', b, 'real', 'finite', 'scalar', 'positive');
  gfst_mem_check (fn, sprintf ('the AIC inverses (%d boxes squared x %d k)', aero.nbox, numel (k)), 16 * aero.nbox^2 * (numel (k) + 2));
  [opt, c] = gfst_dlm_opts_check (fn, gfst_opts (fn, gfst_dlm_opts_check ('defaults', 'output'), varargin));
  [A, t] = gfst_dlm_by_k (fn, @(kk) gfst_dlm_mex (aero.panel_data, aero.span_div, aero.chord_div, ...
                         mach, kk, b, c), k, opt.progress);
  info = struct ('t_aic', t(1), 't_solve', t(2));
  info = gfst_aero_result ('make', A, k, b, mach, info);
end

%!shared aero, rect
%! rect = @(ar, ns, nc) struct ('p1', [0 0 0], 'c1', 1, 'p4', [0 ar/2 0], 'c4', 1, 'nspan', ns, 'nchord', nc);
%! aero = gfst_aero_mesh (rect (4, 8, 4));

%!test
%! % the output is the inverse of the AIC
%! A = gfst_dlm (aero, 0.5, [0 0.4], 0.5, 'sym', 'symmetric');
%! D = gfst_dlm (aero, 0.5, [0 0.4], 0.5, 'sym', 'symmetric', 'output', 'aic');
%! assert (size (A), [32 32 2]);
%! assert (A(:,:,2) * D(:,:,2), eye (32), 1e-10);
%! assert (isreal (D(:,:,1)) || max (abs (imag (vec (D(:,:,1))))) == 0);

%!test
%! % k -> 0 tends continuously to the steady vortex lattice (increment vanishes as k)
%! D0 = gfst_dlm (aero, 0.3, 0, 0.5, 'output', 'aic');
%! D1 = gfst_dlm (aero, 0.3, 1e-5, 0.5, 'output', 'aic');
%! assert (max (abs (D1(:) - D0(:))) < 1e-4 * max (abs (D0(:))));

%!test
%! % 'lu': the factors of the AIC (|det| from the diagonal of U), with C timings
%! D = gfst_dlm (aero, 0.5, 0.4, 0.5, 'sym', 1, 'output', 'aic');
%! [F, info] = gfst_dlm (aero, 0.5, 0.4, 0.5, 'sym', 1, 'output', 'lu');
%! assert (sum (log (abs (diag (F)))), log (abs (det (D))), 1e-9);
%! assert (info.t_aic >= 0 && info.t_solve >= 0);

%!test
%! % info is an aerodynamic result: the matrices with their k, b and Mach
%! [A, info] = gfst_dlm (aero, 0.5, [0.2 0.4], 0.5);
%! assert (info.Q, A);
%! assert (info.k, [0.2; 0.4]);
%! assert ([info.b info.mach], [0.5 0.5]);

%!test
%! % two OpenMP threads give the same matrix as one
%! A1 = gfst_dlm (aero, 0.4, [0.1 1], 0.5, 'threads', 1, 'output', 'aic');
%! A2 = gfst_dlm (aero, 0.4, [0.1 1], 0.5, 'threads', 2, 'output', 'aic');
%! assert (A2, A1, 0);

%!test
%! % 'progress': the same matrices, computed in groups of k, and the C times summed
%! k = [0 0.2 0.5];
%! D0 = gfst_dlm (aero, 0.4, k, 0.5, 'output', 'aic');
%! out = evalc ('[D1, info] = gfst_dlm (aero, 0.4, k, 0.5, ''output'', ''aic'', ''progress'', true);');
%! assert (D1, D0, 1e-13 * max (abs (D0(:))));
%! assert (info.t_aic > 0);
%! lines = strtrim (strsplit (out, char (13)));
%! assert (lines{2}, 'gfst_dlm: k 0/3 (0%)');
%! assert (~isempty (regexp (lines{3}, '^gfst_dlm: k 1/3 \(33%\), about [0-9.]+ s left$', 'once')));
%!error <mach must be below 1> gfst_dlm (aero, 1, 0, 1)
%!error <k must not be negative> gfst_dlm (aero, 0, -1, 1)
%!error <b must be positive> gfst_dlm (aero, 0, 0, 0)
%!error <sym must be one of> gfst_dlm (aero, 0, 0, 1, 'sym', 'left')
%!error <unknown option> gfst_dlm (aero, 0, 0, 1, 'foo', 1)
%!error <aero must be a mesh> gfst_dlm (struct ('a', 1), 0, 0, 1)
%!error <all boxes must lie at y> gfst_dlm (gfst_aero_mesh (struct ('p1', [0 -1 0], 'c1', 1, 'p4', [0 1 0], 'c4', 1, 'nspan', 2, 'nchord', 1)), 0, 0, 1, 'sym', 1)
