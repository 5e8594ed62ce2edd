function [opt, c] = gfst_dlm_opts_check (fn, opt, varargin)
% d = gfst_dlm_opts_check ('defaults', extra...): the DLM options' defaults for gfst_opts
%   (sym, scheme, approx, threads, progress), plus those named: 'output' ('dcp'),
%   'spline' ('ips').
% [opt, c] = gfst_dlm_opts_check (fn, opt): checks the values of the options parsed by
%   gfst_opts (the symbolic names 'symmetric' etc., or their C codes), lower-cases the
%   names, sets an empty progress to the session default gfst_options ('progress'); c is
%   the options struct of the DLM MEX gateways (sym, scheme, approx, threads and, when
%   opt has it, output, as the C library's codes).
  if strcmp (fn, 'defaults')
    extra = {};
    if nargin > 1
      extra = [{opt}, varargin];
    end
    opt = struct ('sym', 'none', 'scheme', 'quartic', 'approx', 'desmarais', 'threads', 0, ...
                  'progress', []);
    for i = 1:numel (extra)
      switch extra{i}
        case 'output'
          opt.output = 'dcp';
        case 'spline'
          opt.spline = 'ips';
      end
    end
    return;
  end
  c = struct ();
  [opt.sym, c.sym] = pick (fn, 'sym', opt.sym, {'none', 'symmetric', 'antisymmetric'}, [0 1 -1]);
  [opt.scheme, c.scheme] = pick (fn, 'scheme', opt.scheme, {'quartic', 'parabolic'}, [0 1]);
  [opt.approx, c.approx] = pick (fn, 'approx', opt.approx, {'desmarais', 'laschka'}, [0 1]);
  gfst_check (fn, 'threads', opt.threads, 'real', 'scalar', 'integer', 'range', [0 64]);
  c.threads = double (opt.threads);
  if isfield (opt, 'output')
    [opt.output, c.output] = pick (fn, 'output', opt.output, {'dcp', 'aic', 'lu'}, [0 1 2]);
  end
  if isfield (opt, 'spline')
    if ~ischar (opt.spline) || ~isrow (opt.spline) || ~any (strcmpi (opt.spline, {'ips', 'beam'}))
      error ('gfst:badValue', '%s: spline must be ''ips'' or ''beam''', fn);
    end
    opt.spline = lower (opt.spline);
  end
  if isempty (opt.progress)
    opt.progress = gfst_options ('progress');   % the session default
  else
    gfst_check (fn, 'progress', opt.progress, 'logical');
    opt.progress = logical (opt.progress);
  end
end

function [name, code] = pick (fn, what, val, names, codes)
  % a name (any case) or its code
  if ischar (val) && isrow (val)
    j = find (strcmpi (val, names));
  elseif isnumeric (val) && isscalar (val)
    j = find (val == codes);
  else
    j = [];
  end
  if isempty (j)
    error ('gfst:badValue', '%s: %s must be one of: %s', fn, what, strjoin (names, ', '));
  end
  name = names{j};
  code = codes(j);
end

%!test
%! % names and codes give the same C options; the defaults are the C library's
%! d = gfst_dlm_opts_check ('defaults', 'output', 'spline');
%! [o, c] = gfst_dlm_opts_check ('f', d);
%! assert (c, struct ('sym', 0, 'scheme', 0, 'approx', 0, 'threads', 0, 'output', 0));
%! assert ({o.sym, o.spline, o.output}, {'none', 'ips', 'dcp'});
%! d.sym = 'Antisymmetric'; d.scheme = 1; d.approx = 'laschka'; d.output = 'lu'; d.threads = 2;
%! [o, c] = gfst_dlm_opts_check ('f', d);
%! assert ([c.sym c.scheme c.approx c.output c.threads], [-1 1 1 2 2]);
%! assert ({o.sym, o.scheme, o.approx}, {'antisymmetric', 'parabolic', 'laschka'});
%! d.progress = true;
%! o = gfst_dlm_opts_check ('f', d);
%! assert (o.progress, true);

%!test
%! % the DLM gateways read the options struct by field name and refuse unknown fields
%! p = [0 0 0 1 0 1 0 1 2 2];
%! A0 = gfst_dlm_mex (p, {}, {}, 0, 0.5, 1, struct ());
%! A1 = gfst_dlm_mex (p, {}, {}, 0, 0.5, 1, struct ('sym', 0, 'threads', 1, 'output', 0));
%! assert (A1, A0, 0);
%! D = gfst_dlm_mex (p, {}, {}, 0, 0.5, 1, struct ('output', 1));
%! assert (inv (D), A0, 1e-12 * norm (A0, 1));
%! fail ('gfst_dlm_mex (p, {}, {}, 0, 0.5, 1, struct (''symm'', 1))', 'unknown option ''symm''');
%! fail ('gfst_dlm_forces_mex (p, {}, {}, 0, 0.5, 1, struct (''output'', 1), ones (4, 1), zeros (4, 1), ones (4, 1))', 'unknown option ''output''');

%!error <sym must be one of: none, symmetric, antisymmetric> gfst_dlm_opts_check ('f', setfield (gfst_dlm_opts_check ('defaults'), 'sym', 'left'))
%!error <scheme must be one of> gfst_dlm_opts_check ('f', setfield (gfst_dlm_opts_check ('defaults'), 'scheme', 2))
%!error <spline must be> gfst_dlm_opts_check ('f', setfield (gfst_dlm_opts_check ('defaults', 'spline'), 'spline', 'x'))
%!error <threads must> gfst_dlm_opts_check ('f', setfield (gfst_dlm_opts_check ('defaults'), 'threads', -1))
