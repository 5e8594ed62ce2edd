% The GFST loop of the paper's plate (examples/paper_plate_loop.m, as make demo runs
% it) with shakers 10 times heavier, where the uncontrolled loop is far off: controller
% 1 (decoupling, 10-60 Hz, the lowest order that fits the virtual stepped-sine FRF to
% 1 % RMS with a stable controller) and controller 2 (45-55 Hz, order 2) flutter within
% 1 % of the ideal loop and remove at least 80 % of the uncontrolled loop's error
% (issue 11's targets; the paper's shakers and x5 are rows of gfst_table4.m).
function test_loop_plate ()
end

%!test
%! here = fileparts (which ('test_loop_plate'));
%! addpath (fullfile (here, '..', '..', 'examples'));
%! L = paper_plate_loop ();
%! s = gfst_sscs (L.mdl, L.shakers (10), L.exc);
%! [H, f] = plate_identify_frf (s, L.test);
%! for q = 5:10
%!   fit = gfst_tf_fit (f, H, [10 60], q);
%!   c1 = gfst_ctrl_decoupling (fit);
%!   if c1.stable && fit.rms <= 0.01
%!     break;
%!   end
%! end
%! c2 = gfst_ctrl_decoupling (gfst_tf_fit (f, H, [45 55], 2));
%! ideal = gfst_loop_flutter (L.ideal, L.Vb, 'method', 'eig');
%! w = warning ('off', 'gfst:noSignChange');
%! r1 = gfst_loop_flutter (gfst_loop (s, L.meas, L.rfa, c1, L.opts{:}), L.Vb, 'method', 'eig');
%! r2 = gfst_loop_flutter (gfst_loop (s, L.meas, L.rfa, c2, L.opts{:}), L.Vb, 'method', 'eig');
%! r0 = gfst_loop_flutter (gfst_loop (s, L.meas, L.rfa, 'open', L.opts{:}), L.Vb, 'method', 'eig');
%! warning (w);
%! e0 = r0.Vf / ideal.Vf - 1;
%! e1 = r1.Vf / ideal.Vf - 1;
%! e2 = r2.Vf / ideal.Vf - 1;
%! assert (abs (e0) > 0.05);                      % the heavy shakers do load the plate
%! assert (abs (e1) < 0.01 && abs (e2) < 0.01);
%! assert (abs (e1) < 0.2 * abs (e0) && abs (e2) < 0.2 * abs (e0));
%! % and the ideal loop is the condensed forces' p-k flutter (independent assembly)
%! assert (ideal.Vf, L.pkc.Vf, 1e-3 * L.pkc.Vf);
