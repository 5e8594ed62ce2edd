function example_path ()
% Put gfst on the path for an example: octave/ of the source checkout next to
% examples/, or else the installed package (the examples ship in its doc/examples).
  here = fileparts (fileparts (mfilename ('fullpath')));   % examples/
  src = fullfile (here, '..', 'octave');
  if exist (fullfile (src, 'gfst_sscs.m'), 'file')
    addpath (src);
  elseif isempty (which ('gfst_sscs'))
    pkg load gfst
  end
end
