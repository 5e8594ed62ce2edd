function F = gfst_loop_feedthrough (loop)
% F = gfst_loop_feedthrough (loop): the step of the sampled zddot at the sensors per unit
% step of the held voltages u_c (nm x ne): the direct term of the plant's accelerance,
% Pm Mq^-1 Phi_e' for the ideal loop (f_er = u_c), the SSCS's own (Eq. 16-18) with
% shakers.  With a model-error plant (loop.design) it is the design's, as a test would
% know it.  Compensated acceleration sensors subtract F u_c before integrating
% (gfst_loop_sensing).
  s = loop.sys;
  Pm = loop.Phi_m;
  if isfield (loop, 'design') && ~isempty (loop.design)
    s = loop.design.sys;
    Pm = full (s.Phi(loop.design.meas, :));
  end
  nq = size (s.Mq, 1);
  sp = gfst_loop_sscs (s, loop.mode);
  [~, Bp] = gfst_sscs_mex ('ss', sp, Pm);
  F = Pm * Bp(nq + 1:2 * nq, :);
end
