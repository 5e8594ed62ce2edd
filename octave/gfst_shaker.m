% -*- texinfo -*-
% @deftypefn  {} {@var{sh} =} gfst_shaker (@var{m}, @var{k}, @var{c})
% @deftypefnx {} {@var{sh} =} gfst_shaker (@var{m}, @var{k}, @var{c}, @var{gain})
% @deftypefnx {} {@var{sh} =} gfst_shaker (@dots{}, 'fa', @var{fa_hz})
% Electrodynamic shakers as single-DOF moving bodies (paper Eq. 1-3).
%
% @var{m} moving mass [kg], @var{k} suspension stiffness [N/m] and @var{c} damping
% [N s/m] (all non-negative) are vectors with one entry per shaker (or scalars).  @var{gain} is the
% amplifier gain K_alpha K_beta in N/V (default 1; see @code{gfst_db2gain}).
% @var{fa_hz} is the amplifier's low-frequency corner of Eq. 2: the Lorentz force is
% @code{F_c = gain * s/(s + 2*pi*fa) * u_c}; 0 (the default) is a pure gain.
%
% @var{sh} is a 1 x n struct array with fields @code{m}, @code{k}, @code{c},
% @code{gain}, @code{fa}, @code{f_hz} (the free shaker's natural frequency) and
% @code{zeta}.  Concatenate shakers with @code{[sh1, sh2]}.  A body without a resonance
% is allowed: @var{m} = 0 is an ideal (massless) exciter, with @code{f_hz = Inf}; @var{k} = 0 a
% free moving body, with @code{f_hz = 0}; its @code{zeta} is NaN (undefined).
%
% Example (the paper's Table 1, beam gains):
% @example
% sh = gfst_shaker ([0.153 0.238], [6340.5 8439.8], [2.056 3.048], ...
%                   gfst_db2gain ([28.4 26.7]), 'fa', 5);
% @end example
% @seealso{gfst_db2gain, gfst_sscs, gfst_shaker_identify}
% @end deftypefn

function sh = gfst_shaker (m, k, c, varargin)
  fn = 'gfst_shaker';
  if nargin < 3
    gfst_usage ('gfst_shaker');
  end
  gain = 1;
  fa = 0;
  args = varargin;
  if ~isempty (args) && isnumeric (args{1})
    gain = args{1};
    args(1) = [];
  end
  o = gfst_opts (fn, struct ('fa', fa), args);
  fa = o.fa;
  names = {'m', 'k', 'c', 'gain', 'fa'};
  vals = {m, k, c, gain, fa};
  n = max (cellfun (@numel, vals));
  for i = 1:numel (vals)
    gfst_check (fn, names{i}, vals{i}, 'real', 'finite', 'nonempty', 'vector');
    if numel (vals{i}) ~= 1 && numel (vals{i}) ~= n
      error ('gfst:badSize', '%s: %s must be a scalar or have one entry per shaker (%d)', ...
             fn, names{i}, n);
    end
    vals{i} = vals{i}(:)' .* ones (1, n);
  end
  gfst_shaker_values (fn, '', vals{:});
  sh = struct ('m', num2cell (vals{1}), 'k', num2cell (vals{2}), 'c', num2cell (vals{3}), ...
               'gain', num2cell (vals{4}), 'fa', num2cell (vals{5}));
  sh = gfst_shaker_modes (sh);
end

%!test
%! sh = gfst_shaker ([0.153 0.238], [6340.5 8439.8], [2.056 3.048], gfst_db2gain ([28.4 26.7]));
%! assert (numel (sh), 2);
%! assert ([sh.m], [0.153 0.238]);
%! assert (sh(1).gain, 10^(28.4/20), 1e-12);
%! assert ([sh.fa], [0 0]);
%! assert (sh(1).f_hz, sqrt (6340.5 / 0.153) / (2*pi), 1e-12);
%! assert (sh(2).zeta, 3.048 / (2 * sqrt (8439.8 * 0.238)), 1e-14);

%!test
%! sh = gfst_shaker (0.1, 1000, 1, 'fa', 5);
%! assert (sh.gain, 1);
%! assert (sh.fa, 5);
%! both = [sh, gfst_shaker(0.2, 2000, 2, 3)];
%! assert ([both.gain], [1 3]);

%!error <m must not be negative> gfst_shaker (-1, 1, 1)
%!test
%! % an ideal exciter and a free body: defined by convention, no NaN frequency
%! sh = gfst_shaker ([0 0.2], [0 0], [0 1]);
%! assert ([sh.f_hz], [Inf 0]);
%! assert (isnan ([sh.zeta]), [true true]);
%!error <option names must be strings> gfst_shaker ([0.153 0.238], [6340.5 8439.8], [2.056 3.048], [3 5], ['fa'; 'fa'], [0 2])
%!error <gain must be positive> gfst_shaker (1, 1, 1, 0)
%!error <k must be a scalar or have one entry> gfst_shaker ([1 1 1], [1 1], 1)
%!error <unknown option> gfst_shaker (1, 1, 1, 'fb', 2)
%!error <c must be finite> gfst_shaker (1, 1, Inf)
%!error <fa must not be negative> gfst_shaker (1, 1, 1, 'fa', -1)
