% -*- texinfo -*-
% @deftypefn {} {} gfst_save_plot (@var{h}, @var{file})
% @deftypefnx {} {} gfst_save_plot (@var{h}, @var{file}, @var{size_px})
% Write figure @var{h} to the PNG file @var{file}, creating its folder.
%
% Works headless with @code{octave-cli} (gnuplot's pngcairo terminal) and with
% the Qt toolkit.  @var{size_px} is @code{[width height]} in pixels (default
% @code{[900 600]}).
% @seealso{print}
% @end deftypefn

function gfst_save_plot (h, file, size_px, varargin)
  if nargin < 2 || nargin > 3
    gfst_usage ('gfst_save_plot');
  end
  if nargin < 3
    size_px = [900 600];
  end
  if ~(isa (h, 'double') && isreal (h) && isscalar (h) && ishghandle (h) && strcmp (get (h, 'type'), 'figure'))
    error ('gfst:badValue', 'gfst_save_plot: h must be a figure handle');
  end
  gfst_check ('gfst_save_plot', 'file', file, 'string', 'nonempty');
  % bounded: gnuplot dies on huge canvases and leaves Octave waiting for good
  size_px = gfst_check ('gfst_save_plot', 'size_px', size_px, 'real', 'finite', 'integer', 'numel', 2, ...
                        'range', [16 8000]);
  d = fileparts (file);
  if ~isempty (d) && ~exist (d, 'dir')
    mkdir (d);
  end
  res = sprintf ('-S%d,%d', size_px(1), size_px(2));
  if exist ('OCTAVE_VERSION', 'builtin') && strcmp (graphics_toolkit (h), 'gnuplot')
    % gnuplot's pngcairo renders Octave's default 10 pt fonts large: scale them down
    obj = findall (h, '-property', 'fontsize');
    fs = get (obj, 'fontsize');
    if iscell (fs)
      fs = cell2mat (fs);
    end
    set (obj, {'fontsize'}, num2cell (0.6 * fs(:)));
    print (h, file, '-dpngcairo', res);
    set (obj, {'fontsize'}, num2cell (fs(:)));
  else
    print (h, file, '-dpng', res);
  end
end

%!test
%! f = [tempname() '.png'];
%! h = figure ('visible', 'off');
%! plot (1:10, (1:10).^2);
%! gfst_save_plot (h, f, [320 240]);
%! close (h);
%! info = dir (f);
%! assert (info.bytes > 1000);
%! fid = fopen (f, 'r'); sig = fread (fid, 8, 'uint8')'; fclose (fid);
%! assert (sig, [137 80 78 71 13 10 26 10]);
%! delete (f);

%!error <h must be a figure handle> gfst_save_plot (-12345, 'x.png')
%!error <size_px must lie in \[16, 8000\]> gfst_save_plot (figure ('visible', 'off'), 'x.png', [1e6 1e6])
