% -*- texinfo -*-
% @deftypefn {} {@var{d} =} gfst_diagram ()
% @deftypefnx {} {@var{types} =} gfst_diagram ('types')
% An empty block diagram; or the built-in block types as an n x 2 cell
% @{name, help@} (the table below).
%
% Add blocks with @code{gfst_block}, wire them with @code{gfst_connect}, run
% with @code{gfst_simulate} and linearise with @code{gfst_linearize}.  The
% diagram is a plain struct: @code{blocks} (struct array with fields
% @code{name}, @code{type}, @code{params}) and @code{links} (n x 2 cell of
% port names).  Everything runs in C, so the same diagram can be built with
% the C API (@file{include/gfst/blocks.h}) on a real-time target.
%
% Block types and their parameters (defaults in brackets; the table is written
% from the registry of the C engine, @file{blocks/registry.c}, by @code{make contents}):
% @table @code
% @item constant
% value [1]
% @item step
% time [0], initial [0], final [1]
% @item sine
% amplitude [1], frequency (Hz) [1], phase (rad) [0], bias [0]
% @item chirp
% amplitude [1], f0 [0], f1 [10], t1 (time to reach f1) [1], phase [0]
% @item white_noise
% variance [1], seed [0], sample_time [dt]: Gaussian samples held over sample_time,
% band-limited to 1/(2 sample_time); one generator per block
% @item gain
% K: a matrix (y = K u) or a scalar (elementwise)
% @item sum
% signs ['++'], e.g. '+-'
% @item product
% ops ['**'], '*' multiplies, '/' divides (elementwise)
% @item mux
% inputs [2]
% @item demux
% widths (the output widths)
% @item saturation
% lower [-1], upper [1]
% @item state_space
% A, B, C, D, x0
% @item transfer_function
% num, den (descending powers of s); for MIMO cell arrays @{ny x nu@}
% @item discrete_state_space
% A, B, C, D, x0, sample_time [dt]
% @item discrete_transfer_function
% num, den (as for @code{filter}), sample_time [dt]
% @item zero_order_hold
% sample_time
% @item transport_delay
% delay (at least dt), initial [0]
% @item sscs
% Mq, Cq, Kq, Phi_e (the modal model, shaker rows), m, c, k, gain, fa (the shakers,
% one each), Phi_m (measurement rows): input u_c, outputs f_er, z_m, zdot_m, zddot_m
% (@code{gfst_sscs}, Eq. 16-18)
% @item rfa_aero
% A0, A1, A2, D, E, R (an RFA from @code{gfst_rfa}), b, rho, V: inputs z_m, zdot_m,
% zddot_m, output f_e (Eq. 33 at q = rho V^2 / 2)
% @item logger
% decimation [1]: @code{r.<name>} of @code{gfst_simulate}
% @end table
% From Octave, @code{state_space} and @code{discrete_state_space} blocks also take
% @code{'sys'}: any gfst state-space struct (fields A, B, C, D) or a control-package
% @code{ss} / @code{tf} object, whose sample time sets @code{sample_time}
% (@code{gfst_block}).
% Ports are named @code{in1}, @code{in2}, ... and @code{out1}, ... (single-port
% blocks also @code{u} and @code{y}); vector parameters make vector signals.
%
% Example:
% @example
% d = gfst_diagram ();
% d = gfst_block (d, 'r', 'step');
% d = gfst_block (d, 'p', 'transfer_function', 'num', 1, 'den', [1 1]);
% d = gfst_block (d, 'log', 'logger');
% d = gfst_connect (d, 'r', 'p');
% d = gfst_connect (d, 'p', 'log');
% r = gfst_simulate (d, 5, 1e-3);
% plot (r.t, r.log)
% @end example
% @seealso{gfst_block, gfst_connect, gfst_simulate, gfst_linearize, gfst_set_param}
% @end deftypefn

function d = gfst_diagram (varargin)
  if nargin > 1
    gfst_usage ('gfst_diagram');
  end
  if nargin == 1
    what = varargin{1};
    if ~(ischar (what) && strcmp (what, 'types'))
      error ('gfst:badValue', 'gfst_diagram: the only argument accepted is ''types''');
    end
    d = gfst_blocks_mex ('types');
    return;
  end
  d.blocks = struct ('name', {}, 'type', {}, 'params', {});
  d.links = cell (0, 2);
end

%!test
%! d = gfst_diagram ();
%! assert (numel (d.blocks), 0);
%! assert (size (d.links), [0 2]);

%!test
%! % the help table lists exactly the engine's registered types, with their help
%! % (make contents writes it: scripts/gfst_blocks_help.m)
%! reg = gfst_diagram ('types');
%! txt = strtrim (strsplit (get_help_text ('gfst_diagram'), char (10)));
%! i0 = find (strncmp (txt, '@table', 6), 1);
%! i1 = find (strncmp (txt, '@end table', 10), 1);
%! items = {};
%! helps = {};
%! for i = i0 + 1:i1 - 1
%!   if strncmp (txt{i}, '@item ', 6)
%!     items{end + 1} = strtrim (txt{i}(7:end));
%!     helps{end + 1} = '';
%!   else
%!     helps{end} = strtrim ([helps{end} ' ' txt{i}]);
%!   end
%! end
%! assert (items(:), reg(:, 1));
%! assert (helps(:), reg(:, 2));

%!error <wrong number of arguments> gfst_diagram (1, 2)
%!error <only argument accepted is 'types'> gfst_diagram ('blocks')
