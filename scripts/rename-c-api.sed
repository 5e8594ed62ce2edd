# C names whose prefix now matches their header (0.1.0; the deprecated macros are gone).
# Re-apply to code written against the old names (argument orders that changed are listed
# in NEWS and must be edited by hand):
#   sed -i -E -f scripts/rename-c-api.sed FILES
s/\bgfst_fit_free_decay\b/gfst_ident_free_decay/g
s/\bgfst_shaker_from_decay\b/gfst_ident_shaker_from_decay/g
s/\bgfst_dlsim\b/gfst_lsim_discrete/g
s/\bgfst_check_finite\b/gfst_la_check_finite/g
s/\bgfst_check_symmetric\b/gfst_la_check_symmetric/g
s/\bgfst_sym_eig_gen\b/gfst_la_sym_eig_gen/g
s/\bgfst_pr_from_ss\b/gfst_la_pr_from_ss/g
s/\bgfst_pr_eval\b/gfst_la_pr_eval/g
s/\bgfst_pr_free\b/gfst_la_pr_free/g
s/\bgfst_ss_freqresp_direct\b/gfst_la_ss_freqresp_direct/g
s/\bgfst_ss_freqresp\b/gfst_la_ss_freqresp/g
s/\bgfst_aero_mesh_build\b/gfst_dlm_mesh_build/g
s/\bgfst_aero_mesh_free\b/gfst_dlm_mesh_free/g
s/\bgfst_dlm_default_opts\b/gfst_dlm_opts_default/g
s/\bgfst_welch_nseg\b/gfst_frf_welch_nseg/g
s/\bgfst_welch_spectra\b/gfst_frf_welch_spectra/g
# issue 22 (ctrl.h): the fit's counts also changed order, (no, ni, ...) -> (nu, ny, ...):
# swap the first two arguments of gfst_ctrl_tf_fit, _tf_eval and _tf_ss by hand
s/\bgfst_tf_fit\b/gfst_ctrl_tf_fit/g
s/\bgfst_tf_eval\b/gfst_ctrl_tf_eval/g
s/\bgfst_tf_ss\b/gfst_ctrl_tf_ss/g
s/\bgfst_tf_opts_default\b/gfst_ctrl_tf_opts_default/g
s/\bgfst_tf_opts\b/gfst_ctrl_tf_opts/g
s/\bgfst_tf_stats\b/gfst_ctrl_tf_stats/g
s/\bgfst_ss_inverse\b/gfst_ctrl_ss_inverse/g
s/\bgfst_ktable_/gfst_flutter_ktable_/g
s/\bgfst_ktable\b/gfst_flutter_ktable/g
s/\bgfst_check_kgrid\b/gfst_flutter_check_kgrid/g
s/\bgfst_welch_opts\b/gfst_frf_welch_opts/g
s/\bgfst_window\b/gfst_frf_window/g
s/\bGFST_WINDOW_/GFST_FRF_WINDOW_/g
s/\bgfst_decay_fit\b/gfst_ident_decay_fit/g
s/\bgfst_pr\b/gfst_la_pr/g
s/\bgfst_tf_realise\b/gfst_block_tf_realise/g
s/\bgfst_lin_free\b/gfst_diagram_lin_free/g
s/\bgfst_diagram_linearize\b/gfst_diagram_linearise/g
