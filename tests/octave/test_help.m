function test_help ()
% Every public function's help (octave/gfst*.m) is Texinfo that makeinfo renders
% without an error (help gfst once printed "misplaced {" from a raw {name, help}).
end

%!test
%! root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
%! files = dir (fullfile (root, 'octave', 'gfst*.m'));
%! assert (numel (files) > 50);
%! names = cell (1, numel (files));
%! txt = cell (1, numel (files));
%! bad = {};
%! for i = 1:numel (files)
%!   [~, names{i}] = fileparts (files(i).name);
%!   [txt{i}, fmt] = get_help_text (names{i});
%!   if ~strcmp (fmt, 'texinfo')
%!     bad{end+1} = sprintf ('%s: help is %s, not Texinfo', names{i}, fmt);
%!   end
%! end
%! assert (isempty (bad), strjoin (bad, '; '));
%! % all in one makeinfo run; on an error, one per function to name it
%! [out, status] = __makeinfo__ (strjoin (txt, char (10)), 'plain text');
%! if status ~= 0
%!   for i = 1:numel (files)
%!     [~, st] = __makeinfo__ (txt{i}, 'plain text');
%!     if st ~= 0
%!       bad{end+1} = sprintf ('%s: makeinfo status %d', names{i}, st);
%!     end
%!   end
%! end
%! assert (isempty (bad), strjoin (bad, '; '));
%! assert (status, 0);
%! for i = 1:numel (files)
%!   assert (~isempty (strfind (out, names{i})), names{i});
%! end
%!test
%! % the raw-text guard of scripts/gfst_contents.m: braces and @ escaped
%! [out, status] = __makeinfo__ ('a cell @{name, help@} @@ x', 'plain text');
%! assert (status, 0);
%! assert (~isempty (strfind (out, 'a cell {name, help} @ x')));
