function gfst_mex_missing (name)
% Raise gfst:mexMissing for the MEX file NAME that is not built.  Each
% octave/private/gfst_<x>_mex.m is a stub calling this: Octave prefers NAME.mex
% over NAME.m in the same folder, so the stub runs only when the MEX file is missing.
  root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
  if exist (fullfile (root, 'Makefile'), 'file') && exist (fullfile (root, 'mex'), 'dir')
    how = sprintf ('run "make" (or "make mex") in %s', root);   % a source checkout
  else
    how = 'reinstall the package with "pkg install gfst-VERSION.tar.gz" (it compiles them)';
  end
  error ('gfst:mexMissing', ['gfst: the MEX file %s is not built (gfst''s compiled ' ...
         'part is missing): %s'], name, how);
end

%!error <gfst: the MEX file gfst_x_mex is not built> gfst_mex_missing ('gfst_x_mex')
%!test
%! try
%!   gfst_mex_missing ('gfst_x_mex');
%! catch err
%!   assert (err.identifier, 'gfst:mexMissing');
%!   assert (~isempty (strfind (err.message, 'make')));
%! end
