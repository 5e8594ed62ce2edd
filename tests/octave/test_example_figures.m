function test_example_figures ()
% The examples' figures render headless (gnuplot) and are not blank: the fast examples
% (under 10 s) run whole; the plotting of the slower ones (plate_controllers' Figures
% 17-18; the V-g plots of plate_flutter and typical_section_flutter) runs on small inputs
% from a copy of examples/private.
end

%!test
%! root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
%! out = fullfile (root, 'out');
%! runs = {'teaching_sdof', {'teaching_sdof.png'}; ...
%!         'shaker_identification', {'shaker_identification.png'}; ...
%!         'blocks_shaker_loop', {'blocks_shaker_chirp.png'}; ...
%!         'beam_two_shakers', {'beam_fig8_single_shaker_frf.png', 'beam_fig9_double_shaker_frf.png'}};
%! here = pwd ();
%! for i = 1:size (runs, 1)
%!   for j = 1:numel (runs{i, 2})
%!     f = fullfile (out, runs{i, 2}{j});
%!     if exist (f, 'file')
%!       delete (f);
%!     end
%!   end
%!   unwind_protect
%!     example_run (fullfile (root, 'examples', [runs{i, 1} '.m']));   % its own workspace
%!   unwind_protect_cleanup
%!     cd (here);
%!     close all;
%!   end_unwind_protect
%!   for j = 1:numel (runs{i, 2})
%!     png_not_blank (fullfile (out, runs{i, 2}{j}));
%!   end
%! end

%!test
%! % Figures 17-18 and the V-g plots on small inputs, from a copy of examples/private
%! root = fileparts (fileparts (fileparts (mfilename ('fullpath'))));
%! tmp = tempname ();
%! mkdir (tmp); mkdir (fullfile (tmp, 'private'));
%! copyfile (fullfile (root, 'examples', 'private', '*.m'), fullfile (tmp, 'private'));
%! fid = fopen (fullfile (tmp, 'render.m'), 'w');
%! fprintf (fid, '%s\n', ...
%!   'f = (1:0.5:60)''; fe = (3:0.25:60)'';', ...
%!   'G = @(x) 2 ./ (1 - (x / 30).^2 + 0.1i * x / 30) .* exp (-2i * pi * x / 10);', ...
%!   'h17 = plot_fig17 (f, G (f), fe, G (fe), 1.01 * G (fe), [10 60], [20 50], 5, 7, fullfile (tmpd, ''f17.png''));', ...
%!   'ax = findobj (h17, ''type'', ''axes'', ''-not'', ''tag'', ''legend'');', ...
%!   'ln = findobj (ax(1), ''type'', ''line'', ''linestyle'', ''--'');', ...
%!   'pm = interp1 (f, 180 / pi * unwrap (angle (G (f))), fe);', ...
%!   'pfit = get (ln(1), ''ydata''); pfit = pfit(:);', ...
%!   'close (h17);', ...
%!   'E1 = repmat (eye (2), [1 1 numel(fe)]); E1(2, 2, :) = 1 + 0.001 * exp (1i * fe / 10); E1(2, 1, :) = 0.01;', ...
%!   'E2 = E1; E2(2, 2, :) = 1 + 0.05 * (fe / 60).^2;', ...
%!   'close (plot_fig18 (fe, E1, E2, [10 60], [20 50], 2, fullfile (tmpd, ''f18.png'')));', ...
%!   'fl = struct (''V'', 100:100:900, ''damping'', [-0.02 * (1:9) + 0.1; -0.01 * ones(1, 9)], ...', ...
%!   '  ''freq_hz'', [linspace(30, 50, 9); linspace(80, 60, 9)], ''Vf'', 500, ''ff'', 40);', ...
%!   'close (gfst_plot_vg (fl, ''method'', ''state space, MS 8 lags''));', ...
%!   'h = gfst_plot_vg (fl, ''method'', ''state space, MS 8 lags''); gfst_save_plot (h, fullfile (tmpd, ''vg.png'')); close (h);');
%! fclose (fid);
%! tmpd = tmp;
%! here = pwd ();
%! unwind_protect
%!   cd (tmp);
%!   render;
%! unwind_protect_cleanup
%!   cd (here);
%!   close all;
%! end_unwind_protect
%! % the fit's phase is drawn on the measured one (one unwrapping), not 360 deg away
%! assert (max (abs (pfit - pm)) < 1);   % degrees (pm interpolated linearly)
%! png_not_blank (fullfile (tmp, 'f17.png'));
%! png_not_blank (fullfile (tmp, 'f18.png'));
%! png_not_blank (fullfile (tmp, 'vg.png'));
%! confirm_recursive_rmdir (false, 'local');
%! rmdir (tmp, 's');
