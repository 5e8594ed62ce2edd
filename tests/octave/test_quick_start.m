function test_quick_start ()
% examples/quick_start.m runs, its controlled loop flutters where the ideal loop does,
% and README.md's "A taste" is its code (from the line after example_path).
end

%!test
%! root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
%! src = strsplit (fileread (fullfile (root, 'examples', 'quick_start.m')), char (10));
%! i0 = find (strncmp (src, 'example_path', 12), 1);
%! code = strtrim (src(i0+1:end));
%! code = code(~cellfun (@isempty, code));
%! readme = fileread (fullfile (root, 'README.md'));
%! blk = regexp (readme, '## A taste.*?```\n(.*?)```', 'tokens', 'once');
%! assert (~isempty (blk), 'README.md has no code block under "## A taste"');
%! snip = strtrim (strsplit (blk{1}, char (10)));
%! snip = snip(~cellfun (@isempty, snip));
%! assert (numel (snip), numel (code), 'README "A taste" and examples/quick_start.m differ in length');
%! for i = 1:numel (code)
%!   assert (snip{i}, code{i});
%! end
%!test
%! root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
%! here = pwd ();
%! unwind_protect
%!   out = evalc ('run (fullfile (root, ''examples'', ''quick_start.m''))');
%! unwind_protect_cleanup
%!   cd (here);
%! end_unwind_protect
%! assert (~isempty (strfind (out, 'flutter: ideal loop')));
%! % the decoupling controller fitted over 10-60 Hz reproduces the ideal loop's flutter
%! assert (ri.Vf > 200 && ri.Vf < 900);
%! assert (abs (rc.Vf / ri.Vf - 1) < 0.01);
%! assert (abs (rc.ff / ri.ff - 1) < 0.01);
%! % the ideal loop's frequency is that of the plate's coupled bending-torsion flutter
%! assert (ri.ff > mdl.freq_hz(1) && ri.ff < mdl.freq_hz(3));
