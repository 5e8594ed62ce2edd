function sp = gfst_loop_sscs (s, mode)
% sp = gfst_loop_sscs (s, mode): the shaker-structure parameters of the loop's plant, as
% gfst_sscs_mex ('ss', sp, Pm) takes them, from the SSCS S; for MODE 'ideal' the structure
% alone (no shaker dynamics, f_er = u_c).
  sp = struct ('Mq', s.Mq, 'Cq', s.Cq, 'Kq', s.Kq, 'Phi_e', s.Phi_e, 'm', s.m, 'c', s.c, ...
               'k', s.k, 'gain', s.gain, 'fa', s.fa);
  if strcmp (mode, 'ideal')
    z = zeros (1, numel (s.m));
    sp.m = z;  sp.c = z;  sp.k = z;  sp.fa = z;  sp.gain = ones (1, numel (s.m));
  end
end

%!test
%! s = struct ('Mq', 1, 'Cq', 0.1, 'Kq', 4, 'Phi_e', [1; 0.5], 'm', [0.2 0.3], 'c', [1 2], ...
%!             'k', [10 20], 'gain', [2 3], 'fa', [0.5 0.5]);
%! sp = gfst_loop_sscs (s, 'shakers');
%! assert ([sp.m sp.c sp.k sp.gain sp.fa], [0.2 0.3 1 2 10 20 2 3 0.5 0.5]);
%! sp = gfst_loop_sscs (s, 'ideal');
%! assert ([sp.m sp.c sp.k sp.gain sp.fa], [0 0 0 0 0 0 1 1 0 0]);
%! assert ([sp.Mq sp.Cq sp.Kq], [1 0.1 4]);
