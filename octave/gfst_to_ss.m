% -*- texinfo -*-
% @deftypefn {} {@var{sys} =} gfst_to_ss (@var{s})
% A state-space object of the control package from a gfst state space.
%
% @var{s} is any gfst struct with fields @code{A}, @code{B}, @code{C}, @code{D}: from
% @code{gfst_sscs_ss}, @code{gfst_rfa_ss}, @code{gfst_linearize}, or a controller.  The
% object @var{sys} has the same matrices and takes the input and output names from
% @code{s.inputs} and @code{s.outputs} when the struct has them (@code{u1, u2, ...} and
% @code{y1, y2, ...} otherwise) and state names from @code{s.state_block} (the block of
% each state of a linearised diagram).  A field @code{Ts > 0} makes it discrete.
% Needs the control package (@code{pkg load control}); the other gfst functions take
% control's @code{ss} and @code{tf} objects wherever they take a state space.
%
% Example: the poles and the Bode plot of the coupled shaker-structure system
% @example
% G = gfst_to_ss (gfst_sscs_ss (sys));
% pole (G)
% bode (G(1, 1))
% @end example
% @seealso{gfst_sscs_ss, gfst_rfa_ss, gfst_linearize, gfst_ss_simulate}
% @end deftypefn

function sys = gfst_to_ss (s)
  fn = 'gfst_to_ss';
  if nargin ~= 1
    gfst_usage (fn);
  end
  if isa (s, 'lti')
    sys = ss (s);
    return;
  end
  [A, B, C, D, info] = gfst_ss_arg (fn, 's', s);
  if ~(exist ('ss', 'file') || exist ('ss', 'class'))
    error ('gfst:unsupported', '%s: needs the control package (pkg install -forge control; pkg load control)', fn);
  end
  ins = info.inputs;
  if isempty (ins)
    ins = arrayfun (@(i) sprintf ('u%d', i), (1:size (B, 2))', 'UniformOutput', false);
  end
  outs = info.outputs;
  if isempty (outs)
    outs = arrayfun (@(i) sprintf ('y%d', i), (1:size (C, 1))', 'UniformOutput', false);
  end
  args = {'inputname', ins, 'outputname', outs};
  if isfield (s, 'state_block') && iscellstr (s.state_block) && numel (s.state_block) == size (A, 1)
    args = [args, {'statename', s.state_block(:)}];
  end
  if info.Ts > 0
    sys = ss (A, B, C, D, info.Ts, args{:});
  else
    sys = ss (A, B, C, D, args{:});
  end
end

%!shared ctl, sys
%! ctl = ~isempty (pkg ('list', 'control'));
%! if ctl
%!   pkg load control
%! else
%!   disp ('gfst_to_ss: control package not installed, its tests are skipped');
%! end
%! M = diag ([1 2 1.5]); K = [400 -200 0; -200 500 -300; 0 -300 300];
%! sys = gfst_sscs (gfst_modal (M, K, 3, 0.02), gfst_shaker ([0.1 0.2], [50 80], [0.5 0.7], [3 5], 'fa', [2 0]), [3 1]);
%!test
%! % the control object's frequency response is the force FRF, with the names of gfst_sscs_ss
%! if ctl
%!   G = gfst_to_ss (gfst_sscs_ss (sys, 2));
%!   f = [0.5 3 12 40];
%!   H = freqresp (G, 2 * pi * f);
%!   F = gfst_force_frf (sys, f);
%!   assert (H(1:2,:,:), F, 1e-9 * max (abs (F(:))));
%!   assert (G.inputname, {'u_c1'; 'u_c2'});
%!   assert (G.outputname, {'f_er1'; 'f_er2'; 'z2'});
%!   % round trip through the argument helper of every gfst function
%!   r = gfst_sscs_ss (sys, 2);
%!   [A, B, C, D] = ssdata (G);
%!   assert ({A, B, C, D}, {r.A, r.B, r.C, r.D});
%! end
%!test
%! % an RFA state space: its signal names (z, zdot, zddot), and the response of Eq. 33 at one frequency
%! if ctl
%!   rfa = struct ('A0', [1 2; 0 1], 'A1', [0.5 0; 0 0.2], 'A2', 0.1 * eye (2), ...
%!                 'D', [1 0; 0 1], 'E', [0.3 0; 0 -0.2], 'R', diag ([-0.2 -0.6]));
%!   r = gfst_rfa_ss (rfa, 50, 0.5, 100);
%!   G = gfst_to_ss (r);
%!   assert (size (G), [2 6]);
%!   assert (G.inputname{6}, 'zddot2');
%!   w = 30;
%!   H = freqresp (G, w);
%!   assert (H, r.C * ((1i * w * eye (2) - r.A) \ r.B) + r.D, 1e-12);
%! end
%!test
%! % a linearised diagram: poles of the closed loop 2 / (s^2 + 3 s + 2), state names
%! if ctl
%!   d = gfst_diagram ();
%!   d = gfst_block (d, 'r', 'constant', 'value', 0);
%!   d = gfst_block (d, 'e', 'sum', 'signs', '+-');
%!   d = gfst_block (d, 'p', 'transfer_function', 'num', 2, 'den', [1 3 0]);
%!   d = gfst_block (d, 'y', 'logger');
%!   d = gfst_connect (d, 'r', 'e.1');
%!   d = gfst_connect (d, 'p', 'e.2');
%!   d = gfst_connect (d, 'e', 'p');
%!   d = gfst_connect (d, 'p', 'y');
%!   G = gfst_to_ss (gfst_linearize (d));
%!   assert (sort (pole (G)), [-2; -1], 1e-12);
%!   assert (dcgain (G), 1, 1e-12);
%!   assert (G.statename, {'p'; 'p'});
%!   % a discrete struct stays discrete
%!   Gd = gfst_to_ss (struct ('A', 0.5, 'B', 1, 'C', 1, 'D', 0, 'Ts', 0.01));
%!   assert (Gd.Ts, 0.01);
%!   assert (dcgain (Gd), 2, 1e-12);
%! end
%!test
%! % a control tf object comes back as its ss realisation (same response)
%! if ctl
%!   G = gfst_to_ss (tf (2, [1 4]));
%!   assert (isa (G, 'ss'));
%!   assert (dcgain (G), 0.5, 1e-12);
%! end
%!error <gfst_to_ss: s must be a state space> gfst_to_ss (3)
%!error <gfst_to_ss: s.B must be 2 x 1> gfst_to_ss (struct ('A', eye (2), 'B', 1, 'C', [1 1], 'D', 0))
%!error <wrong number of arguments> gfst_to_ss ()
