function ok = gfst_blocks_help (mode)
% gfst_blocks_help ('write'): rewrite the block-type table of octave/gfst_diagram.m's help
% (@table ... @end table) from the C registry (blocks/registry.c, gfst_diagram ('types')),
% so that a new block type needs only its registry line.  make contents runs it.
% ok = gfst_blocks_help ('check'): true when the help already is what 'write' makes.
  root = fileparts (fileparts (mfilename ('fullpath')));
  addpath (fullfile (root, 'octave'));
  target = fullfile (root, 'octave', 'gfst_diagram.m');
  old = fileread (target);
  i0 = strfind (old, '% @table @code');
  i1 = strfind (old, '% @end table');
  if numel (i0) ~= 1 || numel (i1) ~= 1
    error ('gfst:internal', 'gfst_blocks_help: octave/gfst_diagram.m needs one @table @code');
  end
  reg = gfst_diagram ('types');
  tab = sprintf ('%% @table @code\n');
  for i = 1:rows (reg)
    tab = [tab, sprintf('%% @item %s\n', reg{i, 1}), wrap(reg{i, 2}, 84)];
  end
  txt = [old(1:i0 - 1), tab, old(i1:end)];
  ok = strcmp (txt, old);
  if strcmp (mode, 'write') && ~ok
    fid = fopen (target, 'w');
    fputs (fid, txt);
    fclose (fid);
    ok = true;
  elseif ~ok
    printf ('octave/gfst_diagram.m: the block-type table is not the registry''s: make contents\n');
  end
end

% Comment lines '% ...' of at most n characters, broken at spaces.
function s = wrap (txt, n)
  s = '';
  words = strsplit (txt, ' ');
  line = '%';
  for w = words
    if numel (line) + 1 + numel (w{1}) > n && numel (line) > 1
      s = [s, line, "\n"];
      line = '%';
    end
    line = [line, ' ', w{1}];
  end
  s = [s, line, "\n"];
end
