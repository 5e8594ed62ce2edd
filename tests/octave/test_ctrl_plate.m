% Force controllers on the plate of examples/paper_plate.m (8 modes, three shakers,
% amplifier corners on, gains 1): the 3 x 3 force FRF from three single-channel virtual
% stepped sines with 1 % sensor noise, fitted over the paper's bands (section 4.5).
% The issue's targets: controller 1 (10-60 Hz) and controller 2 (35-45 Hz) within 5 %,
% 3 deg and 5 % off-diagonal in their bands, controller 2 far off outside, and the
% stability each controller reports checked against the fit's transmission zeros.
function test_ctrl_plate ()
end

%!function [sys, H, f] = plate_test ()
%! here = fileparts (which ('test_ctrl_plate'));
%! addpath (fullfile (here, '..', '..', 'examples'));
%! P = paper_plate ();
%! fe = gfst_fe_plate (P.corners, P.thick, P.E, P.nu, P.rho, P.nx, P.ny);
%! fe = gfst_fe_clamp (fe, 'edge', 1);
%! [exc, node] = gfst_fe_dof (fe, P.xy_exc);
%! fe = gfst_fe_mass (fe, fe.nodes(node, :), P.m_sensor);
%! [M, K] = gfst_fe_matrices (fe);
%! mdl = gfst_modal (M, K, P.nmodes, P.zeta);
%! sys = gfst_sscs (mdl, gfst_shaker (P.m_c, P.k_c, P.c_c, [1 1 1], 'fa', P.fa), exc);
%! fcm = gfst_coupled_modes (sys);
%! ss = gfst_sscs_ss (sys);
%! fs = 1024;
%! % 0.5 Hz steps of 0.5-1.5 s (the paper: 0.1 Hz, 1-3 s) to keep the test short
%! u = cell (1, 3); y = cell (1, 3);
%! for r = 1:3
%!   [u{r}, ~, steps] = gfst_signal_stepped_sine (fs, 5:0.5:60, 'modes', fcm(fcm < 60), ...
%!                      'duration', [0.5 1.5], 'channels', 3, 'active', r);
%!   y{r} = gfst_ss_simulate (ss, u{r}, fs, 'hold', 'foh');
%!   st = randn ('state'); randn ('state', 40 + r);
%!   y{r} = y{r} + 0.01 * randn (size (y{r})) .* sqrt (mean (y{r}.^2));
%!   randn ('state', st);
%! end
%! [H, f] = gfst_frf_stepped_sine (u, y, fs, steps);
%!endfunction

%!function z = tzeros (fit)
%! % transmission zeros from the Rosenbrock pencil (plain Octave, independent of C)
%! nx = size (fit.A, 1); n = size (fit.D, 1);
%! z = eig ([fit.A fit.B; fit.C fit.D], blkdiag (eye (nx), zeros (n)));
%! z = z(isfinite (z));
%!endfunction

%!shared sys, H, f, fe
%! [sys, H, f] = plate_test ();
%! fe = linspace (5, 60, 551)';

%!test
%! % the virtual test: the measured FRF is the model's to within the noise
%! G = gfst_force_frf (sys, f);
%! assert (sqrt (sum (abs (H(:) - G(:)).^2) / sum (abs (G(:)).^2)) < 0.01);

%!test
%! % controller 1: decoupling, fitted over 10-60 Hz, order 5 (below the plant's 19 states)
%! fit = gfst_tf_fit (f, H, [10 60], 5);
%! c = gfst_ctrl_decoupling (fit);
%! [~, m] = gfst_ctrl_effect (sys, c, fe, [10 60]);
%! assert (c.stable);
%! assert (m.mag_err <= 0.05 && m.phase_err_deg <= 3 && m.offdiag <= 0.05);
%! % and the plant is not the fit: the error is not zero
%! assert (m.mag_err > 1e-4);

%!test
%! % controller 2: decoupling over 35-45 Hz, order 2: good inside, far off outside
%! fit = gfst_tf_fit (f, H, [35 45], 2);
%! c = gfst_ctrl_decoupling (fit);
%! [~, m] = gfst_ctrl_effect (sys, c, fe, [35 45]);
%! assert (m.mag_err <= 0.05 && m.phase_err_deg <= 3 && m.offdiag <= 0.05);
%! out = fe < 35 | fe > 45;
%! [~, mo] = gfst_ctrl_effect (sys, c, fe(out));
%! % far off: several times the in-band bounds (the plate of paper_plate.m gives 50-100 %)
%! assert (mo.mag_err > 0.2 && mo.offdiag > 0.1);

%!test
%! % controllers reported unstable where they are: the decoupling controller's poles are
%! % the fit's transmission zeros; over orders 2-8 and both bands some are unstable
%! nunst = 0;
%! for b = {[10 60], [35 45]}
%!   for N = 2:8
%!     fit = gfst_tf_fit (f, H, b{1}, N);
%!     c = gfst_ctrl_decoupling (fit);
%!     z = tzeros (fit);
%!     assert (c.stable, all (real (z) < 0));
%!     assert (sort (abs (c.poles)), sort (abs (z)), 1e-6 * max (abs (z)));
%!     nunst = nunst + ~c.stable;
%!   end
%! end
%! assert (nunst >= 1);

%!test
%! % the inverse-fit controllers are stable by construction, the model-based one is exact
%! % up to its high-pass s / (s + 2 pi fc)
%! Hi = zeros (size (H));
%! for k = 1:numel (f)
%!   Hi(:, :, k) = inv (H(:, :, k));
%! end
%! bands = {[10 60], [35 45]};
%! orders = [5 2];
%! for q = 1:2
%!   c = gfst_ctrl_inverse_fit (f, Hi, bands{q}, orders(q));
%!   assert (c.stable);
%!   [~, m] = gfst_ctrl_effect (sys, c, fe, bands{q});
%!   assert (m.mag_err <= 0.05 && m.phase_err_deg <= 3 && m.offdiag <= 0.05);
%! end
%! c = gfst_ctrl_model_inverse (sys);
%! [E, m] = gfst_ctrl_effect (sys, c, fe);
%! s = 2i*pi*fe;
%! hp = s ./ (s + 2*pi*c.corner);
%! assert (squeeze (E(2, 2, :)), hp, 1e-9);
%! assert (m.offdiag < 1e-9 && c.stable);
