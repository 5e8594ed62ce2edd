function test_help ()
% Every public function's help (octave/gfst*.m) is Texinfo that makeinfo renders
% without an error (help gfst once printed "misplaced {" from a raw {name, help}).
end

%!test
%! root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
%! files = dir (fullfile (root, 'octave', 'gfst*.m'));
%! assert (numel (files) > 50);
%! bad = {};
%! for i = 1:numel (files)
%!   [~, name] = fileparts (files(i).name);
%!   [txt, fmt] = get_help_text (name);
%!   if ~strcmp (fmt, 'texinfo')
%!     bad{end+1} = sprintf ('%s: help is %s, not Texinfo', name, fmt);
%!     continue;
%!   end
%!   [out, status] = __makeinfo__ (txt, 'plain text');
%!   if status ~= 0 || isempty (strfind (out, name))
%!     bad{end+1} = sprintf ('%s: makeinfo status %d', name, status);
%!   end
%! end
%! assert (isempty (bad), strjoin (bad, '; '));
%!test
%! % the raw-text guard of scripts/gfst_contents.m: braces and @ escaped
%! [out, status] = __makeinfo__ ('a cell @{name, help@} @@ x', 'plain text');
%! assert (status, 0);
%! assert (~isempty (strfind (out, 'a cell {name, help} @ x')));
