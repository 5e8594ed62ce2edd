# C names whose prefix now matches their header (0.1.0); old names stay as deprecated
# macros in the headers.  Re-apply to code written against the old names:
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
s/\bgfst_tf_realise\b/gfst_block_tf_realise/g
s/\bgfst_lin_free\b/gfst_diagram_lin_free/g
