function test_mex_stubs ()
% Every MEX gateway mex/gfst_*_mex.c has its stub octave/private/gfst_*_mex.m, which
% raises gfst:mexMissing naming what to run when the MEX file is not built.
end

%!test
%! root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
%! src = dir (fullfile (root, 'mex', 'gfst_*_mex.c'));
%! assert (numel (src) > 10);
%! for i = 1:numel (src)
%!   [~, name] = fileparts (src(i).name);
%!   stub = fullfile (root, 'octave', 'private', [name '.m']);
%!   assert (exist (stub, 'file') == 2, sprintf ('no stub %s', stub));
%!   assert (~isempty (strfind (fileread (stub), sprintf ('gfst_mex_missing (''%s'')', name))));
%! end
%!test
%! % a function whose MEX file is missing: a copy of octave/ without the .mex files
%! root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
%! tmp = tempname ();
%! mkdir (tmp);  mkdir (fullfile (tmp, 'private'));
%! copyfile (fullfile (root, 'octave', 'gfst_modal.m'), tmp);
%! copyfile (fullfile (root, 'octave', 'private', '*.m'), fullfile (tmp, 'private'));
%! old = path ();
%! unwind_protect
%!   addpath (tmp);
%!   try
%!     gfst_modal (eye (2), diag ([1 4]), 2);
%!     error ('no error');
%!   catch err
%!     assert (err.identifier, 'gfst:mexMissing');
%!     assert (~isempty (strfind (err.message, 'gfst_modal_mex is not built')));
%!   end
%! unwind_protect_cleanup
%!   path (old);
%!   confirm_recursive_rmdir (false, 'local');
%!   rmdir (tmp, 's');
%! end_unwind_protect
