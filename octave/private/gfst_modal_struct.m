function mdl = gfst_modal_struct (freq_hz, omega, zeta, Phi, mq)
% The struct of gfst_modal and gfst_modal_from_modes; Mq, Cq, Kq (paper Eq. 6) from
% gfst_modal_matrices in C.  Arguments are validated by the callers.
  nm = numel (omega);
  mdl.freq_hz = freq_hz(:);
  mdl.omega = omega(:);
  mdl.zeta = zeta(:) .* ones (nm, 1);
  mdl.Phi = Phi;
  [mdl.Mq, mdl.Cq, mdl.Kq] = gfst_modal_mex ('matrices', omega(:), zeta(:), mq(:));
end
