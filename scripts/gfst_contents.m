function ok = gfst_contents (mode)
% gfst_contents ('write'): write octave/gfst.m (the overview shown by help gfst) from
% INDEX, with each function's first help sentence.
% ok = gfst_contents ('check'): true when every octave/gfst_*.m is in INDEX, every INDEX
% entry exists, the version in DESCRIPTION is GFST_VERSION of include/gfst/gfst.h, and
% octave/gfst.m is what 'write' would make; prints what is wrong.
  root = fileparts (fileparts (mfilename ('fullpath')));
  addpath (fullfile (root, 'octave'));
  [cats, names] = read_index (fullfile (root, 'INDEX'));
  ver = header_version (fullfile (root, 'include', 'gfst', 'gfst.h'));
  txt = overview (cats, names, ver);
  target = fullfile (root, 'octave', 'gfst.m');
  if strcmp (mode, 'write')
    fid = fopen (target, 'w');
    fputs (fid, txt);
    fclose (fid);
    ok = true;
    return;
  end
  ok = true;
  listed = [names{:}];
  files = dir (fullfile (root, 'octave', 'gfst*.m'));
  have = regexprep ({files.name}, '\.m$', '');
  for f = setdiff (have, listed)
    printf ('INDEX: %s is missing: add it under its category in INDEX, then make contents\n', f{1});
    ok = false;
  end
  for f = setdiff (listed, have)
    printf ('INDEX: %s is listed but octave/%s.m does not exist\n', f{1}, f{1});
    ok = false;
  end
  [~, dup] = unique (listed);
  for f = listed(setdiff (1:numel (listed), dup))
    printf ('INDEX: %s is listed twice\n', f{1});
    ok = false;
  end
  d = fileread (fullfile (root, 'DESCRIPTION'));
  dv = regexp (d, '^Version:\s*(\S+)', 'tokens', 'once', 'lineanchors');
  if isempty (dv) || ~strcmp (dv{1}, ver)
    printf ('DESCRIPTION: Version must be %s (GFST_VERSION in include/gfst/gfst.h)\n', ver);
    ok = false;
  end
  if ~exist (target, 'file') || ~strcmp (fileread (target), txt)
    printf ('octave/gfst.m is out of date with INDEX: run make contents\n');
    ok = false;
  end
end

function [cats, names] = read_index (file)
  lines = strsplit (fileread (file), char (10));
  cats = {};
  names = {};
  for i = 2:numel (lines)
    L = lines{i};
    if isempty (strtrim (L))
      continue;
    elseif L(1) == ' '
      names{end} = [names{end}, strsplit(strtrim (L))];
    else
      cats{end+1} = strtrim (L);
      names{end+1} = {};
    end
  end
end

function v = header_version (file)
  t = regexp (fileread (file), '#define GFST_VERSION "([^"]+)"', 'tokens', 'once');
  v = t{1};
end

function txt = overview (cats, names, ver)
  L = {'% -*- texinfo -*-', ...
       '% @deftypefn  {} {} gfst', ...
       '% @deftypefnx {} {@var{v} =} gfst ()', ...
       sprintf('%% gfst %s: the ground flutter simulation test in Octave, over the C library', ver), ...
       '% libgfst.  Without an output, print this list of the functions by area; @var{v} is', ...
       '% the version.  Each function has its own help (@code{help gfst_sscs}).', ...
       '% (This text is made from the package''s INDEX by @code{make contents}.)', '%'};
  for c = 1:numel (cats)
    if strcmp (cats{c}, 'Overview')
      continue;
    end
    L{end+1} = sprintf ('%% @strong{%s}', cats{c});
    L{end+1} = '% @table @code';
    for f = names{c}
      s = get_first_help_sentence (f{1}, 300);
      s = regexprep (strtrim (s), '\s+', ' ');
      s = regexprep (s, '([@{}])', '@$1');   % plain text into Texinfo
      L{end+1} = sprintf ('%% @item %s', f{1});
      L{end+1} = sprintf ('%% %s', s);
    end
    L{end+1} = '% @end table';
    L{end+1} = '%';
  end
  L{end} = '% @seealso{gfst_sscs, gfst_dlm, gfst_diagram}';
  L{end+1} = '% @end deftypefn';
  L{end+1} = '';
  L{end+1} = 'function v = gfst ()';
  L{end+1} = '  if nargout == 0';
  L{end+1} = '    help gfst';
  L{end+1} = '  else';
  L{end+1} = sprintf ('    v = ''%s'';', ver);
  L{end+1} = '  end';
  L{end+1} = 'end';
  L{end+1} = '';
  L{end+1} = '%!test';
  L{end+1} = '%! % every function the overview lists is a function on the path';
  L{end+1} = '%! names = regexp (evalc (''help gfst''), ''gfst_[a-z0-9_]+'', ''match'');';
  L{end+1} = '%! assert (numel (unique (names)) > 40);';
  L{end+1} = '%! for f = unique (names)';
  L{end+1} = '%!   assert (exist (f{1}), 2, f{1});';
  L{end+1} = '%! end';
  L{end+1} = sprintf ('%%!assert (gfst (), ''%s'')', ver);
  L{end+1} = '%!error <called with too many inputs> gfst (1)';
  txt = [strjoin(L, char(10)), char(10)];
end
