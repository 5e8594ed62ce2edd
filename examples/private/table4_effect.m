function [em, ep] = table4_effect (f, H, c, band)
% [em, ep] = table4_effect (f, H, c, band): the control effect E = H C of controller C
% on the MEASURED FRF H (what a test engineer has; gfst_ctrl_effect uses the model)
% inside BAND: em the worst of | |E_ii| - 1 | and |E_ij| (i ~= j), ep the worst
% |arg E_ii| in degrees.
  in = find (f >= band(1) & f <= band(2));
  nx = size (c.A, 1);
  em = 0;
  ep = 0;
  for j = in(:)'
    s = 2i * pi * f(j);
    E = H(:, :, j) * (c.C * ((s * eye (nx) - c.A) \ c.B) + c.D);
    d = diag (E);
    off = E - diag (d);
    em = max ([em; abs(abs (d) - 1); abs(off(:))]);
    ep = max ([ep; abs(angle (d)) * 180 / pi]);
  end
end
