% gfst_flutter_frf on the GFST loop of the paper's plate (examples/paper_plate_loop.m):
% with the exact structural FRF at the points it equals the ideal loop's flutter (the
% determinant route against the eigenvalue route), with the coupled FRF per drive (shakers
% attached) the flutter of the loop without control, and the FRF per sensed force f_er
% (what force sensors measure with the shakers attached) gives the ideal loop again
% (issue 26's targets, 1e-4 in V and f).
function test_flutter_frf_plate ()
end

%!test
%! here = fileparts (which ('test_flutter_frf_plate'));
%! addpath (fullfile (here, '..', '..', 'examples'));
%! L = paper_plate_loop ();
%! [~, ne] = gfst_fe_dof (L.fe, L.P.xy_exc);
%! [~, nm] = gfst_fe_dof (L.fe, L.P.xy_meas);
%! [~, cond] = gfst_condensed_aero (L.aero, L.P.mach, L.k, L.P.b, L.fe.nodes(nm, 1:2), ...
%!                                  L.fe.nodes(ne, 1:2), 'sym', L.P.sym);
%! f = (1:0.1:60)';                      % the band of the paper's stepped sine
%! V = 400:25:700;
%! Pm = L.mdl.Phi(L.meas, :);
%! Pe = L.mdl.Phi(L.exc, :);
%! Hs = zeros (numel (L.meas), numel (L.exc), numel (f));
%! for j = 1:numel (f)
%!   s = 2i*pi * f(j);
%!   Hs(:,:,j) = Pm * ((s^2 * L.mdl.Mq + s * L.mdl.Cq + L.mdl.Kq) \ Pe');
%! end
%! ideal = gfst_loop_flutter (L.ideal, L.Vb, 'method', 'eig');
%! r = gfst_flutter_frf (f, Hs, cond, V, L.P.rho_air, 'rfa', L.rfa);
%! assert (r.Vf, ideal.Vf, 1e-4 * ideal.Vf);
%! assert (r.ff, ideal.ff, 1e-4 * ideal.ff);
%! % splines in k: the condensed forces' p-k
%! r = gfst_flutter_frf (f, Hs, cond, V, L.P.rho_air);
%! assert (r.Vf, L.pkc.Vf, 1e-4 * L.pkc.Vf);
%! assert (r.ff, L.pkc.ff, 1e-4 * L.pkc.ff);
%! % shakers attached, no control (u_c = f_e): the coupled FRF z_m / u_c = Hs G_u
%! G = gfst_force_frf (L.sys, f);
%! Hc = Hs;
%! for j = 1:numel (f)
%!   s = 2i*pi * f(j);
%!   Hc(:,:,j) = Pm * ((s^2 * L.sys.Mc + s * L.sys.Cc + L.sys.Kc) \ Pe') * diag (L.sys.gain .* s ./ (s + 2*pi * L.sys.fa));
%! end
%! for j = 1:5:numel (f)
%!   assert (Hc(:,:,j), Hs(:,:,j) * G(:,:,j), 1e-9 * norm (Hc(:,:,j)));
%! end
%! open = gfst_loop_flutter (gfst_loop (L.sys, L.meas, L.rfa, 'open', L.opts{:}), L.Vb, 'method', 'eig');
%! r = gfst_flutter_frf (f, Hc, cond, V, L.P.rho_air, 'rfa', L.rfa);
%! assert (r.Vf, open.Vf, 1e-4 * open.Vf);
%! assert (r.ff, open.ff, 1e-4 * open.ff);
%! assert (abs (open.Vf / ideal.Vf - 1) > 1e-3);   % the shakers do move it
%! % per sensed force: one run per shaker, z_m and f_er per run, H = Z / F (multi-reference)
%! Hf = Hs;
%! for j = 1:numel (f)
%!   Hf(:,:,j) = Hc(:,:,j) / G(:,:,j);
%! end
%! r = gfst_flutter_frf (f, Hf, cond, V, L.P.rho_air, 'rfa', L.rfa);
%! assert (r.Vf, ideal.Vf, 1e-4 * ideal.Vf);
%! assert (r.ff, ideal.ff, 1e-4 * ideal.ff);
