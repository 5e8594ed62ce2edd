% -*- texinfo -*-
% @deftypefn  {} {@var{v} =} gfst_options (@var{name})
% @deftypefnx {} {@var{old} =} gfst_options (@var{name}, @var{value})
% @deftypefnx {} {@var{s} =} gfst_options ()
% Session-wide defaults of gfst's options.
%
% @table @code
% @item 'progress'
% true or false: whether long work (DLM over many reduced frequencies, p-k
% flutter, stepped-sine tests, RFA lag optimisation, point placement, loop flutter
% searches, Monte Carlo studies) prints a progress line,
% @code{label: what i/n (p%), about T s left}, rewritten in place.
% A function's own @code{'progress'} option overrides it for one call.  Default: on
% when Octave is interactive (the GUI, or a prompt), off in batch runs
% (@code{octave-cli script.m}, @code{--eval}); the environment variable
% @code{GFST_PROGRESS} (0 or 1) sets the default too.
% @end table
%
% With a @var{value}, the option is set and its previous value returned;
% @code{gfst_options ()} returns all of them in a struct.  The setting lasts for the
% session (until @code{clear all} or @code{clear functions}).
%
% Example: @code{gfst_options ('progress', false);} silences every progress line.
% @seealso{gfst_dlm, gfst_flutter_pk, gfst_flutter_frf_mc, gfst_model_error}
% @end deftypefn

function out = gfst_options (name, value)
  fn = 'gfst_options';
  persistent opts
  if isempty (opts)
    opts = struct ('progress', default_progress ());
  end
  if nargin == 0
    out = opts;
    return;
  end
  gfst_check (fn, 'name', name, 'string');
  if ~isfield (opts, name)
    error ('gfst:badValue', '%s: unknown option ''%s'' (known: %s)', fn, name, ...
           strjoin (fieldnames (opts)', ', '));
  end
  out = opts.(name);
  if nargin > 1
    if ~(isscalar (value) && (islogical (value) || isnumeric (value)) && any (value == [0 1]))
      error ('gfst:badValue', '%s: %s must be true or false', fn, name);
    end
    opts.(name) = logical (value);
  end
end

function on = default_progress ()
  env = getenv ('GFST_PROGRESS');
  if ~isempty (env)
    on = ~any (strcmp (env, {'0', 'false', 'off'}));
    return;
  end
  a = argv ();
  % a script run as 'octave-cli name.m' leaves argv empty and names itself the program
  batch = any (strcmp (a, '--eval')) || any (~cellfun (@isempty, regexp (a, '\.m$', 'once'))) || ...
          ~isempty (regexp (program_name (), '\.m$', 'once'));
  on = isguirunning () || ~batch;
end

%!test
%! old = gfst_options ('progress', true);
%! unwind_protect
%!   assert (gfst_options ('progress'), true);
%!   assert (gfst_options ('progress', false), true);
%!   assert (gfst_options ('progress'), false);
%!   s = gfst_options ();
%!   assert (s.progress, false);
%! unwind_protect_cleanup
%!   gfst_options ('progress', old);
%! end_unwind_protect
%!test
%! % the test runner is octave-cli with --eval: a batch run, progress off by default
%! if isempty (getenv ('GFST_PROGRESS')) && any (strcmp (argv (), '--eval'))
%!   clear gfst_options
%!   assert (gfst_options ('progress'), false);
%! end
%!error <unknown option 'speed'> gfst_options ('speed')
%!error <progress must be true or false> gfst_options ('progress', 2)
