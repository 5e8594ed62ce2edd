/* Every public entry point of include/gfst/ headers that returns a gfst_status, called with
 * each of its pointer arguments NULL in turn (the others pointing at zeroed memory, sizes
 * 1): it must return, not crash.  Expectation per row: 'n' GFST_EARG naming exactly that
 * argument; 'e' GFST_EARG (an earlier check names the struct or array it belongs to);
 * 'a' any failure status (a size check comes first).  Pointers documented as optional
 * (may be NULL) are not listed.  Table made by calling every pointer argument NULL. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "gfst/gfst.h"

static double dummy[1 << 16];   /* zeroed stand-in for every other pointer argument */
static gfst_err e;

struct null_case {
    const char *fn, *arg;
    char expect;
    gfst_status (*call)(void);
};

static gfst_status case_0(void)
{
    gfst_err_clear(&e);
    return gfst_block_param_num(NULL, (const char *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_1(void)
{
    gfst_err_clear(&e);
    return gfst_block_param_num((const gfst_block *)(void *)dummy, NULL, (int *)(void *)dummy, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_2(void)
{
    gfst_err_clear(&e);
    return gfst_block_param_num((const gfst_block *)(void *)dummy, (const char *)(void *)dummy, NULL, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_3(void)
{
    gfst_err_clear(&e);
    return gfst_block_param_num((const gfst_block *)(void *)dummy, (const char *)(void *)dummy, (int *)(void *)dummy, NULL, (const double **)(void *)dummy, &e);
}

static gfst_status case_4(void)
{
    gfst_err_clear(&e);
    return gfst_block_param_num((const gfst_block *)(void *)dummy, (const char *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, NULL, &e);
}

static gfst_status case_5(void)
{
    gfst_err_clear(&e);
    return gfst_block_param_scalar(NULL, (const char *)(void *)dummy, 1, (double *)(void *)dummy, &e);
}

static gfst_status case_6(void)
{
    gfst_err_clear(&e);
    return gfst_block_param_scalar((const gfst_block *)(void *)dummy, NULL, 1, (double *)(void *)dummy, &e);
}

static gfst_status case_7(void)
{
    gfst_err_clear(&e);
    return gfst_block_param_scalar((const gfst_block *)(void *)dummy, (const char *)(void *)dummy, 1, NULL, &e);
}

static gfst_status case_8(void)
{
    gfst_err_clear(&e);
    return gfst_block_ports(NULL, 1, 1, &e);
}

static gfst_status case_9(void)
{
    gfst_err_clear(&e);
    return gfst_block_ss_set(NULL, 1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, &e);
}

static gfst_status case_10(void)
{
    gfst_err_clear(&e);
    return gfst_block_ss_init(NULL, &e);
}

static gfst_status case_11(void)
{
    gfst_err_clear(&e);
    return gfst_block_ss_jacobian(NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_12(void)
{
    gfst_err_clear(&e);
    return gfst_block_tf_realise(1, NULL, 1, (const double *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_13(void)
{
    gfst_err_clear(&e);
    return gfst_block_tf_realise(1, (const double *)(void *)dummy, 1, NULL, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_14(void)
{
    gfst_err_clear(&e);
    return gfst_block_tf_realise(1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_15(void)
{
    gfst_err_clear(&e);
    return gfst_block_tf_realise(1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_16(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_add_type(NULL, (const gfst_block_type *)(void *)dummy, &e);
}

static gfst_status case_17(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_add_type((gfst_diagram *)(void *)dummy, NULL, &e);
}

static gfst_status case_18(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_add_block(NULL, (const char *)(void *)dummy, (const char *)(void *)dummy, &e);
}

static gfst_status case_19(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_add_block((gfst_diagram *)(void *)dummy, NULL, (const char *)(void *)dummy, &e);
}

static gfst_status case_20(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_add_block((gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, NULL, &e);
}

static gfst_status case_21(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_param(NULL, (const char *)(void *)dummy, (const char *)(void *)dummy, 1, 1, (const double *)(void *)dummy, &e);
}

static gfst_status case_22(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_param((gfst_diagram *)(void *)dummy, NULL, (const char *)(void *)dummy, 1, 1, (const double *)(void *)dummy, &e);
}

static gfst_status case_23(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_param((gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, NULL, 1, 1, (const double *)(void *)dummy, &e);
}

static gfst_status case_24(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_param((gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, (const char *)(void *)dummy, 1, 1, NULL, &e);
}

static gfst_status case_25(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_param_str(NULL, (const char *)(void *)dummy, (const char *)(void *)dummy, (const char *)(void *)dummy, &e);
}

static gfst_status case_26(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_param_str((gfst_diagram *)(void *)dummy, NULL, (const char *)(void *)dummy, (const char *)(void *)dummy, &e);
}

static gfst_status case_27(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_param_str((gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, NULL, (const char *)(void *)dummy, &e);
}

static gfst_status case_28(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_param_str((gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, (const char *)(void *)dummy, NULL, &e);
}

static gfst_status case_29(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_check_block(NULL, (const char *)(void *)dummy, &e);
}

static gfst_status case_30(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_check_block((gfst_diagram *)(void *)dummy, NULL, &e);
}

static gfst_status case_31(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_connect(NULL, (const char *)(void *)dummy, (const char *)(void *)dummy, &e);
}

static gfst_status case_32(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_connect((gfst_diagram *)(void *)dummy, NULL, (const char *)(void *)dummy, &e);
}

static gfst_status case_33(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_connect((gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, NULL, &e);
}

static gfst_status case_34(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_set_algebraic(NULL, 1, &e);
}

static gfst_status case_35(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_start(NULL, 1, 1, (const gfst_sim_opts *)(void *)dummy, &e);
}

static gfst_status case_36(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_step(NULL, &e);
}

static gfst_status case_37(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_simulate(NULL, 1, 1, (const gfst_sim_opts *)(void *)dummy, &e);
}

static gfst_status case_38(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_log(NULL, (const char *)(void *)dummy, (long *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_39(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_log((const gfst_diagram *)(void *)dummy, NULL, (long *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_40(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_log((const gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, NULL, (int *)(void *)dummy, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_41(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_log((const gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, (long *)(void *)dummy, NULL, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_42(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_log((const gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, (long *)(void *)dummy, (int *)(void *)dummy, NULL, (const double **)(void *)dummy, &e);
}

static gfst_status case_43(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_log((const gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, (long *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, NULL, &e);
}

static gfst_status case_44(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_signal(NULL, (const char *)(void *)dummy, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_45(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_signal((const gfst_diagram *)(void *)dummy, NULL, (int *)(void *)dummy, (const double **)(void *)dummy, &e);
}

static gfst_status case_46(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_signal((const gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, NULL, (const double **)(void *)dummy, &e);
}

static gfst_status case_47(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_signal((const gfst_diagram *)(void *)dummy, (const char *)(void *)dummy, (int *)(void *)dummy, NULL, &e);
}

static gfst_status case_48(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_linearise(NULL, 1, (const char *const *)(void *)dummy, 1, (const char *const *)(void *)dummy, (gfst_lin *)(void *)dummy, &e);
}

static gfst_status case_49(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_linearise((gfst_diagram *)(void *)dummy, 1, NULL, 1, (const char *const *)(void *)dummy, (gfst_lin *)(void *)dummy, &e);
}

static gfst_status case_50(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_linearise((gfst_diagram *)(void *)dummy, 1, (const char *const *)(void *)dummy, 1, NULL, (gfst_lin *)(void *)dummy, &e);
}

static gfst_status case_51(void)
{
    gfst_err_clear(&e);
    return gfst_diagram_linearise((gfst_diagram *)(void *)dummy, 1, (const char *const *)(void *)dummy, 1, (const char *const *)(void *)dummy, NULL, &e);
}

static gfst_status case_52(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, NULL, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (const gfst_ctrl_tf_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, (gfst_ctrl_tf_stats *)(void *)dummy, &e);
}

static gfst_status case_53(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (const gfst_ctrl_tf_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, (gfst_ctrl_tf_stats *)(void *)dummy, &e);
}

static gfst_status case_54(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, NULL, 1, (const double complex *)(void *)dummy, (const gfst_ctrl_tf_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, (gfst_ctrl_tf_stats *)(void *)dummy, &e);
}

static gfst_status case_55(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (const gfst_ctrl_tf_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, (gfst_ctrl_tf_stats *)(void *)dummy, &e);
}

static gfst_status case_56(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, NULL, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, (gfst_ctrl_tf_stats *)(void *)dummy, &e);
}

static gfst_status case_57(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (const gfst_ctrl_tf_opts *)(void *)dummy, NULL, (double complex *)(void *)dummy, (double *)(void *)dummy, (gfst_ctrl_tf_stats *)(void *)dummy, &e);
}

static gfst_status case_58(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (const gfst_ctrl_tf_opts *)(void *)dummy, (double complex *)(void *)dummy, NULL, (double *)(void *)dummy, (gfst_ctrl_tf_stats *)(void *)dummy, &e);
}

static gfst_status case_59(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (const gfst_ctrl_tf_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, NULL, (gfst_ctrl_tf_stats *)(void *)dummy, &e);
}

static gfst_status case_60(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (const gfst_ctrl_tf_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_61(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_eval(1, 1, 1, NULL, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_62(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_eval(1, 1, 1, (const double complex *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_63(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_eval(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_64(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_eval(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_65(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_eval(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_66(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_ss(1, 1, 1, NULL, (const double complex *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_67(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_ss(1, 1, 1, (const double complex *)(void *)dummy, NULL, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_68(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_ss(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_69(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_ss(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_70(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_ss(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_71(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_tf_ss(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_72(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_ss_inverse(1, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_73(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_ss_inverse(1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_74(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_ss_inverse(1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_75(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_ss_inverse(1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_76(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_ss_inverse(1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_77(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_ss_inverse(1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_78(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_ss_inverse(1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_79(void)
{
    gfst_err_clear(&e);
    return gfst_ctrl_ss_inverse(1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_80(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_mesh_build(1, NULL, (gfst_aero_mesh *)(void *)dummy, &e);
}

static gfst_status case_81(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_mesh_build(1, (const gfst_caero *)(void *)dummy, NULL, &e);
}

static gfst_status case_82(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_aic(NULL, 1, 1, (const double *)(void *)dummy, 1, (const gfst_dlm_opts *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_83(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_aic((const gfst_aero_mesh *)(void *)dummy, 1, 1, NULL, 1, (const gfst_dlm_opts *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_84(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_aic((const gfst_aero_mesh *)(void *)dummy, 1, 1, (const double *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_85(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_aic((const gfst_aero_mesh *)(void *)dummy, 1, 1, (const double *)(void *)dummy, 1, (const gfst_dlm_opts *)(void *)dummy, NULL, &e);
}

static gfst_status case_86(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_invert(1, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_87(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_invert(1, 1, (double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_88(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_factor(1, 1, NULL, (int *)(void *)dummy, &e);
}

static gfst_status case_89(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_factor(1, 1, (double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_90(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_forces(NULL, 1, 1, (const double *)(void *)dummy, 1, (const gfst_dlm_opts *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_91(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_forces((const gfst_aero_mesh *)(void *)dummy, 1, 1, NULL, 1, (const gfst_dlm_opts *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_92(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_forces((const gfst_aero_mesh *)(void *)dummy, 1, 1, (const double *)(void *)dummy, 1, NULL, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_93(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_forces((const gfst_aero_mesh *)(void *)dummy, 1, 1, (const double *)(void *)dummy, 1, (const gfst_dlm_opts *)(void *)dummy, 1, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_94(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_forces((const gfst_aero_mesh *)(void *)dummy, 1, 1, (const double *)(void *)dummy, 1, (const gfst_dlm_opts *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_95(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_forces((const gfst_aero_mesh *)(void *)dummy, 1, 1, (const double *)(void *)dummy, 1, (const gfst_dlm_opts *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_96(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_forces((const gfst_aero_mesh *)(void *)dummy, 1, 1, (const double *)(void *)dummy, 1, (const gfst_dlm_opts *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_97(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_kernel(1, 1, 1, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_98(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_kernel(1, 1, 1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_99(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_kernel(1, 1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, 1, (double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_100(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_kernel(1, 1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_101(void)
{
    gfst_err_clear(&e);
    return gfst_dlm_kernel(1, 1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_102(void)
{
    gfst_err_clear(&e);
    return gfst_fe_plate_prop_check(NULL, &e);
}

static gfst_status case_103(void)
{
    gfst_err_clear(&e);
    return gfst_fe_beam_prop_check(NULL, 1, &e);
}

static gfst_status case_104(void)
{
    gfst_err_clear(&e);
    return gfst_fe_mitc4(NULL, (const gfst_fe_plate_prop *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_105(void)
{
    gfst_err_clear(&e);
    return gfst_fe_mitc4((const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_106(void)
{
    gfst_err_clear(&e);
    return gfst_fe_mitc4((const double *)(void *)dummy, (const gfst_fe_plate_prop *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_107(void)
{
    gfst_err_clear(&e);
    return gfst_fe_mitc4((const double *)(void *)dummy, (const gfst_fe_plate_prop *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_108(void)
{
    gfst_err_clear(&e);
    return gfst_fe_frame(NULL, (const double *)(void *)dummy, (const gfst_fe_beam_prop *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_109(void)
{
    gfst_err_clear(&e);
    return gfst_fe_frame((const double *)(void *)dummy, NULL, (const gfst_fe_beam_prop *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_110(void)
{
    gfst_err_clear(&e);
    return gfst_fe_frame((const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_111(void)
{
    gfst_err_clear(&e);
    return gfst_fe_frame((const double *)(void *)dummy, (const double *)(void *)dummy, (const gfst_fe_beam_prop *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_112(void)
{
    gfst_err_clear(&e);
    return gfst_fe_frame((const double *)(void *)dummy, (const double *)(void *)dummy, (const gfst_fe_beam_prop *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_113(void)
{
    gfst_err_clear(&e);
    return gfst_fe_frame_axes(NULL, (const double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_114(void)
{
    gfst_err_clear(&e);
    return gfst_fe_frame_axes((const double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_115(void)
{
    gfst_err_clear(&e);
    return gfst_fe_frame_axes((const double *)(void *)dummy, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_116(void)
{
    gfst_err_clear(&e);
    return gfst_fe_check_quad(NULL, (const char *)(void *)dummy, &e);
}

static gfst_status case_117(void)
{
    gfst_err_clear(&e);
    return gfst_fe_check_quad((const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_118(void)
{
    gfst_err_clear(&e);
    return gfst_fe_mesh_quad(NULL, 1, 1, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_119(void)
{
    gfst_err_clear(&e);
    return gfst_fe_mesh_quad((const double *)(void *)dummy, 1, 1, NULL, (int *)(void *)dummy, &e);
}

static gfst_status case_120(void)
{
    gfst_err_clear(&e);
    return gfst_fe_mesh_quad((const double *)(void *)dummy, 1, 1, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_121(void)
{
    gfst_err_clear(&e);
    return gfst_fe_assemble(1, 1, NULL, 1, (const int *)(void *)dummy, (const void *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_122(void)
{
    gfst_err_clear(&e);
    return gfst_fe_assemble(1, 1, (const double *)(void *)dummy, 1, NULL, (const void *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_123(void)
{
    gfst_err_clear(&e);
    return gfst_fe_assemble(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, NULL, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_124(void)
{
    gfst_err_clear(&e);
    return gfst_fe_assemble(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, (const void *)(void *)dummy, NULL, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_125(void)
{
    gfst_err_clear(&e);
    return gfst_fe_assemble(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, (const void *)(void *)dummy, (int *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_126(void)
{
    gfst_err_clear(&e);
    return gfst_fe_assemble(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, (const void *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_127(void)
{
    gfst_err_clear(&e);
    return gfst_fe_assemble(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, (const void *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_128(void)
{
    gfst_err_clear(&e);
    return gfst_fe_interp_matrix(1, 1, NULL, 1, (const int *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const char *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_129(void)
{
    gfst_err_clear(&e);
    return gfst_fe_interp_matrix(1, 1, (const double *)(void *)dummy, 1, NULL, 1, (const double *)(void *)dummy, 1, (const char *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_130(void)
{
    gfst_err_clear(&e);
    return gfst_fe_interp_matrix(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, 1, NULL, 1, (const char *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_131(void)
{
    gfst_err_clear(&e);
    return gfst_fe_interp_matrix(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, 1, (const double *)(void *)dummy, 1, NULL, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_132(void)
{
    gfst_err_clear(&e);
    return gfst_fe_interp_matrix(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const char *)(void *)dummy, NULL, (int *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_133(void)
{
    gfst_err_clear(&e);
    return gfst_fe_interp_matrix(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const char *)(void *)dummy, (int *)(void *)dummy, NULL, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_134(void)
{
    gfst_err_clear(&e);
    return gfst_fe_interp_matrix(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const char *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, NULL, (int *)(void *)dummy, &e);
}

static gfst_status case_135(void)
{
    gfst_err_clear(&e);
    return gfst_fe_interp_matrix(1, 1, (const double *)(void *)dummy, 1, (const int *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const char *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_136(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ktable_init(NULL, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, &e);
}

static gfst_status case_137(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ktable_init((gfst_flutter_ktable *)(void *)dummy, 1, 1, NULL, (const double complex *)(void *)dummy, &e);
}

static gfst_status case_138(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ktable_init((gfst_flutter_ktable *)(void *)dummy, 1, 1, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_139(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk(1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_140(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk(1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_141(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk(1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_142(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_143(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_144(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, NULL, 1, 1, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_145(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_146(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, (double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_147(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (int *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_148(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (int *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_149(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (int *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_150(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (int *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_151(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (int *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_152(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, NULL, 1, 1, NULL, (double complex *)(void *)dummy, (int *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_153(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, NULL, (int *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_154(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, NULL, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_158(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_pk_track(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (int *)(void *)dummy, NULL, &e);
}

static gfst_status case_159(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_160(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_161(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_162(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_163(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_164(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_165(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_166(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_167(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_168(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, 1, 1, NULL, (double complex *)(void *)dummy, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_169(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, NULL, (gfst_flutter_res *)(void *)dummy, &e);
}

static gfst_status case_170(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_ss(1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, 1, NULL, (double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_171(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch_spectra(1, 1, 1, NULL, (const double *)(void *)dummy, 1, (const gfst_frf_welch_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_172(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch_spectra(1, 1, 1, (const double *)(void *)dummy, NULL, 1, (const gfst_frf_welch_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_173(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch_spectra(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_174(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch_spectra(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const gfst_frf_welch_opts *)(void *)dummy, NULL, (double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_175(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch_spectra(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const gfst_frf_welch_opts *)(void *)dummy, (double complex *)(void *)dummy, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_176(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch_spectra(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const gfst_frf_welch_opts *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_177(void)
{
    gfst_err_clear(&e);
    return gfst_frf_from_spectra(1, 1, 1, NULL, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_178(void)
{
    gfst_err_clear(&e);
    return gfst_frf_from_spectra(1, 1, 1, (const double complex *)(void *)dummy, NULL, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_179(void)
{
    gfst_err_clear(&e);
    return gfst_frf_from_spectra(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, NULL, (double complex *)(void *)dummy, (double complex *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_180(void)
{
    gfst_err_clear(&e);
    return gfst_frf_from_spectra(1, 1, 1, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, (const double complex *)(void *)dummy, NULL, (double complex *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_181(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch(1, 1, 1, NULL, (const double *)(void *)dummy, 1, (const gfst_frf_welch_opts *)(void *)dummy, (const gfst_frf_out *)(void *)dummy, &e);
}

static gfst_status case_182(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch(1, 1, 1, (const double *)(void *)dummy, NULL, 1, (const gfst_frf_welch_opts *)(void *)dummy, (const gfst_frf_out *)(void *)dummy, &e);
}

static gfst_status case_183(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (const gfst_frf_out *)(void *)dummy, &e);
}

static gfst_status case_184(void)
{
    gfst_err_clear(&e);
    return gfst_frf_welch(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const gfst_frf_welch_opts *)(void *)dummy, NULL, &e);
}

static gfst_status case_185(void)
{
    gfst_err_clear(&e);
    return gfst_ident_free_decay(1, NULL, (const double *)(void *)dummy, 1, (gfst_ident_decay_fit *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_186(void)
{
    gfst_err_clear(&e);
    return gfst_ident_free_decay(1, (const double *)(void *)dummy, NULL, 1, (gfst_ident_decay_fit *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_187(void)
{
    gfst_err_clear(&e);
    return gfst_ident_free_decay(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_188(void)
{
    gfst_err_clear(&e);
    return gfst_ident_free_decay(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (gfst_ident_decay_fit *)(void *)dummy, NULL, &e);
}

static gfst_status case_189(void)
{
    gfst_err_clear(&e);
    return gfst_ident_shaker_from_decay(1, 1, 1, 1, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_190(void)
{
    gfst_err_clear(&e);
    return gfst_ident_shaker_from_decay(1, 1, 1, 1, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_191(void)
{
    gfst_err_clear(&e);
    return gfst_ident_shaker_from_decay(1, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_192(void)
{
    gfst_err_clear(&e);
    return gfst_la_expm(1, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_193(void)
{
    gfst_err_clear(&e);
    return gfst_la_expm(1, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_194(void)
{
    gfst_err_clear(&e);
    return gfst_la_check_finite(1, NULL, (const char *)(void *)dummy, &e);
}

static gfst_status case_195(void)
{
    gfst_err_clear(&e);
    return gfst_la_check_symmetric(1, NULL, 1, (const char *)(void *)dummy, &e);
}

static gfst_status case_196(void)
{
    gfst_err_clear(&e);
    return gfst_la_sym_eig_gen(1, NULL, (const double *)(void *)dummy, 1, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_197(void)
{
    gfst_err_clear(&e);
    return gfst_la_sym_eig_gen(1, (const double *)(void *)dummy, NULL, 1, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_198(void)
{
    gfst_err_clear(&e);
    return gfst_la_sym_eig_gen(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_199(void)
{
    gfst_err_clear(&e);
    return gfst_la_sym_eig_gen(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_200(void)
{
    gfst_err_clear(&e);
    return gfst_la_pr_from_ss(1, 1, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (gfst_la_pr *)(void *)dummy, &e);
}

static gfst_status case_201(void)
{
    gfst_err_clear(&e);
    return gfst_la_pr_from_ss(1, 1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (gfst_la_pr *)(void *)dummy, &e);
}

static gfst_status case_202(void)
{
    gfst_err_clear(&e);
    return gfst_la_pr_from_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (gfst_la_pr *)(void *)dummy, &e);
}

static gfst_status case_203(void)
{
    gfst_err_clear(&e);
    return gfst_la_pr_from_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (gfst_la_pr *)(void *)dummy, &e);
}

static gfst_status case_204(void)
{
    gfst_err_clear(&e);
    return gfst_la_pr_from_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, &e);
}

static gfst_status case_205(void)
{
    gfst_err_clear(&e);
    return gfst_la_pr_eval(NULL, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_206(void)
{
    gfst_err_clear(&e);
    return gfst_la_pr_eval((const gfst_la_pr *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_207(void)
{
    gfst_err_clear(&e);
    return gfst_la_pr_eval((const gfst_la_pr *)(void *)dummy, 1, (const double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_208(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp_direct(1, 1, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_209(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp_direct(1, 1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_210(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp_direct(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_211(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp_direct(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_212(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp_direct(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_213(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp_direct(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_214(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp(1, 1, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_215(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp(1, 1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_216(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_217(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (const double complex *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_218(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_219(void)
{
    gfst_err_clear(&e);
    return gfst_la_ss_freqresp(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double complex *)(void *)dummy, NULL, &e);
}

static gfst_status case_220(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_zoh(1, 1, NULL, (const double *)(void *)dummy, 1, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_221(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_zoh(1, 1, (const double *)(void *)dummy, NULL, 1, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_222(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_zoh(1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_223(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_zoh(1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_224(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_discrete(1, 1, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_225(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_discrete(1, 1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_226(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_discrete(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_227(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_discrete(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_228(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_discrete(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_229(void)
{
    gfst_err_clear(&e);
    return gfst_lsim_discrete(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_230(void)
{
    gfst_err_clear(&e);
    return gfst_modal_fe(1, NULL, (const double *)(void *)dummy, 1, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_231(void)
{
    gfst_err_clear(&e);
    return gfst_modal_fe(1, (const double *)(void *)dummy, NULL, 1, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_232(void)
{
    gfst_err_clear(&e);
    return gfst_modal_fe(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_233(void)
{
    gfst_err_clear(&e);
    return gfst_modal_fe(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_234(void)
{
    gfst_err_clear(&e);
    return gfst_modal_matrices(1, NULL, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_235(void)
{
    gfst_err_clear(&e);
    return gfst_modal_matrices(1, (const double *)(void *)dummy, 1, NULL, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_236(void)
{
    gfst_err_clear(&e);
    return gfst_modal_matrices(1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_237(void)
{
    gfst_err_clear(&e);
    return gfst_modal_matrices(1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_238(void)
{
    gfst_err_clear(&e);
    return gfst_modal_matrices(1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_239(void)
{
    gfst_err_clear(&e);
    return gfst_place_basis(1, 1, NULL, 1, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_240(void)
{
    gfst_err_clear(&e);
    return gfst_place_basis(1, 1, (const double *)(void *)dummy, 1, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_241(void)
{
    gfst_err_clear(&e);
    return gfst_place_basis(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_242(void)
{
    gfst_err_clear(&e);
    return gfst_place_basis(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_243(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, NULL, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_244(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, NULL, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_245(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, NULL, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_246(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_247(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_248(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_249(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_250(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_251(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_252(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_253(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_254(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_255(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_256(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_257(void)
{
    gfst_err_clear(&e);
    return gfst_place_factor(1, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_258(void)
{
    gfst_err_clear(&e);
    return gfst_place_objective(NULL, 1, 1, (const int *)(void *)dummy, 1, (const int *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_259(void)
{
    gfst_err_clear(&e);
    return gfst_place_objective((const gfst_place_data *)(void *)dummy, 1, 1, NULL, 1, (const int *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_260(void)
{
    gfst_err_clear(&e);
    return gfst_place_objective((const gfst_place_data *)(void *)dummy, 1, 1, (const int *)(void *)dummy, 1, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_261(void)
{
    gfst_err_clear(&e);
    return gfst_place_objective((const gfst_place_data *)(void *)dummy, 1, 1, (const int *)(void *)dummy, 1, (const int *)(void *)dummy, NULL, &e);
}

static gfst_status case_262(void)
{
    gfst_err_clear(&e);
    return gfst_place_condensed(NULL, 1, (const int *)(void *)dummy, 1, (const int *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_263(void)
{
    gfst_err_clear(&e);
    return gfst_place_condensed((const gfst_place_data *)(void *)dummy, 1, NULL, 1, (const int *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_264(void)
{
    gfst_err_clear(&e);
    return gfst_place_condensed((const gfst_place_data *)(void *)dummy, 1, (const int *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_265(void)
{
    gfst_err_clear(&e);
    return gfst_place_condensed((const gfst_place_data *)(void *)dummy, 1, (const int *)(void *)dummy, 1, (const int *)(void *)dummy, NULL, &e);
}

static gfst_status case_266(void)
{
    gfst_err_clear(&e);
    return gfst_place_ga(NULL, 1, 1, (const gfst_place_ga_opts *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, (long *)(void *)dummy, &e);
}

static gfst_status case_267(void)
{
    gfst_err_clear(&e);
    return gfst_place_ga((const gfst_place_data *)(void *)dummy, 1, 1, NULL, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, (long *)(void *)dummy, &e);
}

static gfst_status case_268(void)
{
    gfst_err_clear(&e);
    return gfst_place_ga((const gfst_place_data *)(void *)dummy, 1, 1, (const gfst_place_ga_opts *)(void *)dummy, NULL, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, (long *)(void *)dummy, &e);
}

static gfst_status case_269(void)
{
    gfst_err_clear(&e);
    return gfst_place_ga((const gfst_place_data *)(void *)dummy, 1, 1, (const gfst_place_ga_opts *)(void *)dummy, (int *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, (long *)(void *)dummy, &e);
}

static gfst_status case_270(void)
{
    gfst_err_clear(&e);
    return gfst_place_ga((const gfst_place_data *)(void *)dummy, 1, 1, (const gfst_place_ga_opts *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, NULL, (double *)(void *)dummy, (int *)(void *)dummy, (long *)(void *)dummy, &e);
}

static gfst_status case_271(void)
{
    gfst_err_clear(&e);
    return gfst_place_ga((const gfst_place_data *)(void *)dummy, 1, 1, (const gfst_place_ga_opts *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, NULL, (int *)(void *)dummy, (long *)(void *)dummy, &e);
}

static gfst_status case_272(void)
{
    gfst_err_clear(&e);
    return gfst_place_ga((const gfst_place_data *)(void *)dummy, 1, 1, (const gfst_place_ga_opts *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (long *)(void *)dummy, &e);
}

static gfst_status case_273(void)
{
    gfst_err_clear(&e);
    return gfst_place_ga((const gfst_place_data *)(void *)dummy, 1, 1, (const gfst_place_ga_opts *)(void *)dummy, (int *)(void *)dummy, (int *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, NULL, &e);
}

static gfst_status case_274(void)
{
    gfst_err_clear(&e);
    return gfst_flutter_check_kgrid(1, NULL, &e);
}

static gfst_status case_275(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, NULL, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_276(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_277(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, NULL, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_278(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_279(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_280(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_281(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_282(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_283(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_284(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (int *)(void *)dummy, &e);
}

static gfst_status case_285(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (int *)(void *)dummy, &e);
}

static gfst_status case_286(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_fit(1, 1, 1, (const double *)(void *)dummy, (const double complex *)(void *)dummy, 1, (const double *)(void *)dummy, (const gfst_rfa_opts *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_287(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_eval(1, 1, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_288(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_eval(1, 1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_289(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_eval(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_290(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_eval(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_291(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_eval(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_292(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_eval(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_293(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_eval(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_294(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_eval(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_295(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_296(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_297(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_298(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_299(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (const double *)(void *)dummy, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_300(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_301(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, 1, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_302(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, 1, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_303(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_304(void)
{
    gfst_err_clear(&e);
    return gfst_rfa_ss(1, 1, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, 1, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_305(void)
{
    gfst_err_clear(&e);
    return gfst_rt_create(NULL, (const gfst_rt_ctrl *)(void *)dummy, 1, NULL, (gfst_rt **)(void *)dummy, &e);
}

static gfst_status case_306(void)
{
    gfst_err_clear(&e);
    return gfst_rt_create((const gfst_rt_aero *)(void *)dummy, NULL, 1, NULL, (gfst_rt **)(void *)dummy, &e);
}

static gfst_status case_307(void)
{
    gfst_err_clear(&e);
    return gfst_rt_create((const gfst_rt_aero *)(void *)dummy, (const gfst_rt_ctrl *)(void *)dummy, 1, NULL, NULL, &e);
}

static gfst_status case_rt_noise_be(void)
{
    gfst_err_clear(&e);
    return gfst_rt_backend_sim_noise(NULL, (const double *)(void *)dummy, 1, &e);
}

static gfst_status case_rt_noise_sigma(void)
{
    gfst_err_clear(&e);
    return gfst_rt_backend_sim_noise((gfst_rt_backend *)(void *)dummy, NULL, 1, &e);
}

static gfst_status case_308(void)
{
    gfst_err_clear(&e);
    return gfst_spline_ips(1, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_309(void)
{
    gfst_err_clear(&e);
    return gfst_spline_ips(1, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_310(void)
{
    gfst_err_clear(&e);
    return gfst_spline_ips(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_311(void)
{
    gfst_err_clear(&e);
    return gfst_spline_ips(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_312(void)
{
    gfst_err_clear(&e);
    return gfst_spline_ips(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_313(void)
{
    gfst_err_clear(&e);
    return gfst_spline_ips(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_314(void)
{
    gfst_err_clear(&e);
    return gfst_spline_beam(1, NULL, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_315(void)
{
    gfst_err_clear(&e);
    return gfst_spline_beam(1, (const double *)(void *)dummy, NULL, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_316(void)
{
    gfst_err_clear(&e);
    return gfst_spline_beam(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, NULL, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_317(void)
{
    gfst_err_clear(&e);
    return gfst_spline_beam(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_318(void)
{
    gfst_err_clear(&e);
    return gfst_spline_beam(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_319(void)
{
    gfst_err_clear(&e);
    return gfst_spline_beam(1, (const double *)(void *)dummy, (const double *)(void *)dummy, 1, (const double *)(void *)dummy, (const double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_320(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_check(NULL, &e);
}

static gfst_status case_321(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_coupled_matrices(NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_322(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_coupled_matrices((const gfst_sscs *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_323(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_coupled_matrices((const gfst_sscs *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_324(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_coupled_matrices((const gfst_sscs *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_325(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_coupled_modes(NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_326(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_coupled_modes((const gfst_sscs *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_327(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_coupled_modes((const gfst_sscs *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_328(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_coupled_modes((const gfst_sscs *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_329(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_state_space(NULL, 1, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_330(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_state_space((const gfst_sscs *)(void *)dummy, 1, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_331(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_state_space((const gfst_sscs *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_332(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_state_space((const gfst_sscs *)(void *)dummy, 1, (const double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_333(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_state_space((const gfst_sscs *)(void *)dummy, 1, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_334(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_state_space((const gfst_sscs *)(void *)dummy, 1, (const double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_335(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_force_frf(NULL, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_336(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_force_frf((const gfst_sscs *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_337(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_force_frf((const gfst_sscs *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_338(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_force_frf_direct(NULL, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_339(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_force_frf_direct((const gfst_sscs *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_340(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_force_frf_direct((const gfst_sscs *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_341(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_inverse_frf(NULL, 1, (const double *)(void *)dummy, (double complex *)(void *)dummy, &e);
}

static gfst_status case_342(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_inverse_frf((const gfst_sscs *)(void *)dummy, 1, NULL, (double complex *)(void *)dummy, &e);
}

static gfst_status case_343(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_inverse_frf((const gfst_sscs *)(void *)dummy, 1, (const double *)(void *)dummy, NULL, &e);
}

static gfst_status case_344(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_inverse_state_space(NULL, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_345(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_inverse_state_space((const gfst_sscs *)(void *)dummy, 1, NULL, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_346(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_inverse_state_space((const gfst_sscs *)(void *)dummy, 1, (double *)(void *)dummy, NULL, (double *)(void *)dummy, (double *)(void *)dummy, &e);
}

static gfst_status case_347(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_inverse_state_space((const gfst_sscs *)(void *)dummy, 1, (double *)(void *)dummy, (double *)(void *)dummy, NULL, (double *)(void *)dummy, &e);
}

static gfst_status case_348(void)
{
    gfst_err_clear(&e);
    return gfst_sscs_inverse_state_space((const gfst_sscs *)(void *)dummy, 1, (double *)(void *)dummy, (double *)(void *)dummy, (double *)(void *)dummy, NULL, &e);
}

static gfst_status case_349(void)
{
    gfst_err_clear(&e);
    return gfst_uff_parse(NULL, 1, (const char *)(void *)dummy, 1, (gfst_uff_file *)(void *)dummy, &e);
}

static gfst_status case_350(void)
{
    gfst_err_clear(&e);
    return gfst_uff_parse((const char *)(void *)dummy, 1, (const char *)(void *)dummy, 1, NULL, &e);
}

static gfst_status case_351(void)
{
    gfst_err_clear(&e);
    return gfst_uff_read(NULL, 1, (gfst_uff_file *)(void *)dummy, &e);
}

static gfst_status case_352(void)
{
    gfst_err_clear(&e);
    return gfst_uff_read((const char *)(void *)dummy, 1, NULL, &e);
}

static gfst_status case_353(void)
{
    gfst_err_clear(&e);
    return gfst_uff_format(NULL, 1, (char **)(void *)dummy, (size_t *)(void *)dummy, &e);
}

static gfst_status case_354(void)
{
    gfst_err_clear(&e);
    return gfst_uff_format((const gfst_uff_file *)(void *)dummy, 1, NULL, (size_t *)(void *)dummy, &e);
}

static gfst_status case_355(void)
{
    gfst_err_clear(&e);
    return gfst_uff_format((const gfst_uff_file *)(void *)dummy, 1, (char **)(void *)dummy, NULL, &e);
}

static gfst_status case_356(void)
{
    gfst_err_clear(&e);
    return gfst_uff_write(NULL, (const gfst_uff_file *)(void *)dummy, 1, &e);
}

static gfst_status case_357(void)
{
    gfst_err_clear(&e);
    return gfst_uff_write((const char *)(void *)dummy, NULL, 1, &e);
}

static const struct null_case cases[] = {
    {"gfst_block_param_num", "b", 'n', case_0},
    {"gfst_block_param_num", "name", 'n', case_1},
    {"gfst_block_param_num", "rows", 'n', case_2},
    {"gfst_block_param_num", "cols", 'n', case_3},
    {"gfst_block_param_num", "val", 'n', case_4},
    {"gfst_block_param_scalar", "b", 'n', case_5},
    {"gfst_block_param_scalar", "name", 'n', case_6},
    {"gfst_block_param_scalar", "v", 'n', case_7},
    {"gfst_block_ports", "b", 'n', case_8},
    {"gfst_block_ss_set", "b", 'n', case_9},
    {"gfst_block_ss_init", "b", 'n', case_10},
    {"gfst_block_ss_jacobian", "b", 'n', case_11},
    {"gfst_block_tf_realise", "num", 'n', case_12},
    {"gfst_block_tf_realise", "den", 'n', case_13},
    {"gfst_block_tf_realise", "order", 'n', case_14},
    {"gfst_block_tf_realise", "D", 'n', case_15},
    {"gfst_diagram_add_type", "d", 'e', case_16},
    {"gfst_diagram_add_type", "type", 'n', case_17},
    {"gfst_diagram_add_block", "d", 'n', case_18},
    {"gfst_diagram_add_block", "name", 'n', case_19},
    {"gfst_diagram_add_block", "type", 'e', case_20},
    {"gfst_diagram_set_param", "d", 'n', case_21},
    {"gfst_diagram_set_param", "block", 'n', case_22},
    {"gfst_diagram_set_param", "param", 'a', case_23},
    {"gfst_diagram_set_param", "val", 'e', case_24},
    {"gfst_diagram_set_param_str", "d", 'n', case_25},
    {"gfst_diagram_set_param_str", "block", 'n', case_26},
    {"gfst_diagram_set_param_str", "param", 'n', case_27},
    {"gfst_diagram_set_param_str", "str", 'a', case_28},
    {"gfst_diagram_check_block", "d", 'a', case_29},
    {"gfst_diagram_check_block", "block", 'a', case_30},
    {"gfst_diagram_connect", "d", 'e', case_31},
    {"gfst_diagram_connect", "from", 'n', case_32},
    {"gfst_diagram_connect", "to", 'e', case_33},
    {"gfst_diagram_set_algebraic", "d", 'n', case_34},
    {"gfst_diagram_start", "d", 'n', case_35},
    {"gfst_diagram_step", "d", 'a', case_36},
    {"gfst_diagram_simulate", "d", 'n', case_37},
    {"gfst_diagram_log", "d", 'a', case_38},
    {"gfst_diagram_log", "logger", 'a', case_39},
    {"gfst_diagram_log", "n", 'n', case_40},
    {"gfst_diagram_log", "w", 'n', case_41},
    {"gfst_diagram_log", "decimation", 'n', case_42},
    {"gfst_diagram_log", "data", 'n', case_43},
    {"gfst_diagram_signal", "d", 'a', case_44},
    {"gfst_diagram_signal", "port", 'n', case_45},
    {"gfst_diagram_signal", "w", 'n', case_46},
    {"gfst_diagram_signal", "val", 'n', case_47},
    {"gfst_diagram_linearise", "d", 'n', case_48},
    {"gfst_diagram_linearise", "inputs", 'n', case_49},
    {"gfst_diagram_linearise", "outputs", 'a', case_50},
    {"gfst_diagram_linearise", "lin", 'e', case_51},
    {"gfst_ctrl_tf_fit", "f_hz", 'n', case_52},
    {"gfst_ctrl_tf_fit", "H", 'n', case_53},
    {"gfst_ctrl_tf_fit", "W", 'e', case_54},
    {"gfst_ctrl_tf_fit", "poles0", 'e', case_55},
    {"gfst_ctrl_tf_fit", "opts", 'e', case_56},
    {"gfst_ctrl_tf_fit", "poles", 'n', case_57},
    {"gfst_ctrl_tf_fit", "res", 'n', case_58},
    {"gfst_ctrl_tf_fit", "D", 'n', case_59},
    {"gfst_ctrl_tf_fit", "stats", 'e', case_60},
    {"gfst_ctrl_tf_eval", "poles", 'n', case_61},
    {"gfst_ctrl_tf_eval", "res", 'n', case_62},
    {"gfst_ctrl_tf_eval", "D", 'n', case_63},
    {"gfst_ctrl_tf_eval", "f_hz", 'n', case_64},
    {"gfst_ctrl_tf_eval", "H", 'n', case_65},
    {"gfst_ctrl_tf_ss", "poles", 'n', case_66},
    {"gfst_ctrl_tf_ss", "res", 'n', case_67},
    {"gfst_ctrl_tf_ss", "D", 'n', case_68},
    {"gfst_ctrl_tf_ss", "A", 'n', case_69},
    {"gfst_ctrl_tf_ss", "B", 'n', case_70},
    {"gfst_ctrl_tf_ss", "C", 'n', case_71},
    {"gfst_ctrl_ss_inverse", "A", 'n', case_72},
    {"gfst_ctrl_ss_inverse", "B", 'n', case_73},
    {"gfst_ctrl_ss_inverse", "C", 'n', case_74},
    {"gfst_ctrl_ss_inverse", "D", 'n', case_75},
    {"gfst_ctrl_ss_inverse", "Ai", 'n', case_76},
    {"gfst_ctrl_ss_inverse", "Bi", 'n', case_77},
    {"gfst_ctrl_ss_inverse", "Ci", 'n', case_78},
    {"gfst_ctrl_ss_inverse", "Di", 'n', case_79},
    {"gfst_dlm_mesh_build", "pan", 'a', case_80},
    {"gfst_dlm_mesh_build", "m", 'n', case_81},
    {"gfst_dlm_aic", "m", 'a', case_82},
    {"gfst_dlm_aic", "k", 'n', case_83},
    {"gfst_dlm_aic", "opts", 'a', case_84},
    {"gfst_dlm_aic", "D", 'n', case_85},
    {"gfst_dlm_invert", "D", 'n', case_86},
    {"gfst_dlm_invert", "A", 'n', case_87},
    {"gfst_dlm_factor", "D", 'n', case_88},
    {"gfst_dlm_factor", "ipiv", 'n', case_89},
    {"gfst_dlm_forces", "m", 'a', case_90},
    {"gfst_dlm_forces", "k", 'n', case_91},
    {"gfst_dlm_forces", "opts", 'a', case_92},
    {"gfst_dlm_forces", "Gz", 'n', case_93},
    {"gfst_dlm_forces", "Gx", 'n', case_94},
    {"gfst_dlm_forces", "H", 'n', case_95},
    {"gfst_dlm_forces", "Q", 'n', case_96},
    {"gfst_dlm_kernel", "x0", 'n', case_97},
    {"gfst_dlm_kernel", "y0", 'n', case_98},
    {"gfst_dlm_kernel", "z0", 'n', case_99},
    {"gfst_dlm_kernel", "P1", 'n', case_100},
    {"gfst_dlm_kernel", "P2", 'n', case_101},
    {"gfst_fe_plate_prop_check", "p", 'e', case_102},
    {"gfst_fe_beam_prop_check", "p", 'e', case_103},
    {"gfst_fe_mitc4", "xy", 'n', case_104},
    {"gfst_fe_mitc4", "p", 'n', case_105},
    {"gfst_fe_mitc4", "ke", 'e', case_106},
    {"gfst_fe_mitc4", "me", 'e', case_107},
    {"gfst_fe_frame", "p0", 'n', case_108},
    {"gfst_fe_frame", "p1", 'n', case_109},
    {"gfst_fe_frame", "p", 'n', case_110},
    {"gfst_fe_frame", "ke", 'e', case_111},
    {"gfst_fe_frame", "me", 'e', case_112},
    {"gfst_fe_frame_axes", "p0", 'n', case_113},
    {"gfst_fe_frame_axes", "p1", 'n', case_114},
    {"gfst_fe_frame_axes", "T", 'e', case_115},
    {"gfst_fe_check_quad", "corners", 'n', case_116},
    {"gfst_fe_check_quad", "arg", 'e', case_117},
    {"gfst_fe_mesh_quad", "corners", 'n', case_118},
    {"gfst_fe_mesh_quad", "nodes", 'n', case_119},
    {"gfst_fe_mesh_quad", "elems", 'n', case_120},
    {"gfst_fe_assemble", "nodes", 'n', case_121},
    {"gfst_fe_assemble", "elems", 'n', case_122},
    {"gfst_fe_assemble", "prop", 'n', case_123},
    {"gfst_fe_assemble", "ri", 'n', case_124},
    {"gfst_fe_assemble", "ci", 'n', case_125},
    {"gfst_fe_assemble", "Kv", 'n', case_126},
    {"gfst_fe_assemble", "Mv", 'a', case_127},
    {"gfst_fe_interp_matrix", "nodes", 'n', case_128},
    {"gfst_fe_interp_matrix", "elems", 'n', case_129},
    {"gfst_fe_interp_matrix", "pts", 'n', case_130},
    {"gfst_fe_interp_matrix", "arg", 'a', case_131},
    {"gfst_fe_interp_matrix", "ri", 'n', case_132},
    {"gfst_fe_interp_matrix", "ci", 'n', case_133},
    {"gfst_fe_interp_matrix", "V", 'n', case_134},
    {"gfst_fe_interp_matrix", "elem_of", 'a', case_135},
    {"gfst_flutter_ktable_init", "t", 'n', case_136},
    {"gfst_flutter_ktable_init", "k", 'a', case_137},
    {"gfst_flutter_ktable_init", "Q", 'n', case_138},
    {"gfst_flutter_pk", "M", 'n', case_139},
    {"gfst_flutter_pk", "C", 'n', case_140},
    {"gfst_flutter_pk", "K", 'n', case_141},
    {"gfst_flutter_pk", "k", 'n', case_142},
    {"gfst_flutter_pk", "Q", 'n', case_143},
    {"gfst_flutter_pk", "V", 'n', case_144},
    {"gfst_flutter_pk", "s", 'n', case_145},
    {"gfst_flutter_pk", "res", 'n', case_146},
    {"gfst_flutter_pk_track", "M", 'n', case_147},
    {"gfst_flutter_pk_track", "C", 'n', case_148},
    {"gfst_flutter_pk_track", "K", 'n', case_149},
    {"gfst_flutter_pk_track", "k", 'n', case_150},
    {"gfst_flutter_pk_track", "Q", 'n', case_151},
    {"gfst_flutter_pk_track", "V", 'n', case_152},
    {"gfst_flutter_pk_track", "s", 'n', case_153},
    {"gfst_flutter_pk_track", "followed", 'n', case_154},
    {"gfst_flutter_pk_track", "res", 'n', case_158},
    {"gfst_flutter_ss", "M", 'n', case_159},
    {"gfst_flutter_ss", "C", 'n', case_160},
    {"gfst_flutter_ss", "K", 'n', case_161},
    {"gfst_flutter_ss", "A0", 'n', case_162},
    {"gfst_flutter_ss", "A1", 'n', case_163},
    {"gfst_flutter_ss", "A2", 'n', case_164},
    {"gfst_flutter_ss", "D", 'n', case_165},
    {"gfst_flutter_ss", "E", 'n', case_166},
    {"gfst_flutter_ss", "Rd", 'n', case_167},
    {"gfst_flutter_ss", "V", 'n', case_168},
    {"gfst_flutter_ss", "s", 'n', case_169},
    {"gfst_flutter_ss", "res", 'n', case_170},
    {"gfst_frf_welch_spectra", "u", 'n', case_171},
    {"gfst_frf_welch_spectra", "y", 'n', case_172},
    {"gfst_frf_welch_spectra", "o", 'n', case_173},
    {"gfst_frf_welch_spectra", "Guu", 'n', case_174},
    {"gfst_frf_welch_spectra", "Gyu", 'n', case_175},
    {"gfst_frf_welch_spectra", "Gyy", 'e', case_176},
    {"gfst_frf_from_spectra", "Guu", 'n', case_177},
    {"gfst_frf_from_spectra", "Gyu", 'n', case_178},
    {"gfst_frf_from_spectra", "Gyy", 'n', case_179},
    {"gfst_frf_from_spectra", "H1", 'n', case_180},
    {"gfst_frf_welch", "u", 'n', case_181},
    {"gfst_frf_welch", "y", 'n', case_182},
    {"gfst_frf_welch", "o", 'n', case_183},
    {"gfst_frf_welch", "out", 'n', case_184},
    {"gfst_ident_free_decay", "t", 'e', case_185},
    {"gfst_ident_free_decay", "y", 'n', case_186},
    {"gfst_ident_free_decay", "fit", 'e', case_187},
    {"gfst_ident_free_decay", "resid", 'e', case_188},
    {"gfst_ident_shaker_from_decay", "m", 'n', case_189},
    {"gfst_ident_shaker_from_decay", "k", 'n', case_190},
    {"gfst_ident_shaker_from_decay", "c", 'n', case_191},
    {"gfst_la_expm", "A", 'n', case_192},
    {"gfst_la_expm", "E", 'e', case_193},
    {"gfst_la_check_finite", "x", 'n', case_194},
    {"gfst_la_check_symmetric", "A", 'n', case_195},
    {"gfst_la_sym_eig_gen", "K", 'n', case_196},
    {"gfst_la_sym_eig_gen", "M", 'n', case_197},
    {"gfst_la_sym_eig_gen", "w2", 'n', case_198},
    {"gfst_la_sym_eig_gen", "Phi", 'n', case_199},
    {"gfst_la_pr_from_ss", "A", 'n', case_200},
    {"gfst_la_pr_from_ss", "B", 'n', case_201},
    {"gfst_la_pr_from_ss", "C", 'n', case_202},
    {"gfst_la_pr_from_ss", "D", 'n', case_203},
    {"gfst_la_pr_from_ss", "pr", 'n', case_204},
    {"gfst_la_pr_eval", "pr", 'n', case_205},
    {"gfst_la_pr_eval", "s", 'n', case_206},
    {"gfst_la_pr_eval", "H", 'n', case_207},
    {"gfst_la_ss_freqresp_direct", "A", 'n', case_208},
    {"gfst_la_ss_freqresp_direct", "B", 'n', case_209},
    {"gfst_la_ss_freqresp_direct", "C", 'n', case_210},
    {"gfst_la_ss_freqresp_direct", "D", 'n', case_211},
    {"gfst_la_ss_freqresp_direct", "s", 'n', case_212},
    {"gfst_la_ss_freqresp_direct", "H", 'n', case_213},
    {"gfst_la_ss_freqresp", "A", 'n', case_214},
    {"gfst_la_ss_freqresp", "B", 'n', case_215},
    {"gfst_la_ss_freqresp", "C", 'n', case_216},
    {"gfst_la_ss_freqresp", "D", 'n', case_217},
    {"gfst_la_ss_freqresp", "s", 'n', case_218},
    {"gfst_la_ss_freqresp", "H", 'n', case_219},
    {"gfst_lsim_zoh", "A", 'n', case_220},
    {"gfst_lsim_zoh", "B", 'n', case_221},
    {"gfst_lsim_zoh", "Ad", 'n', case_222},
    {"gfst_lsim_zoh", "Bd", 'n', case_223},
    {"gfst_lsim_discrete", "Ad", 'e', case_224},
    {"gfst_lsim_discrete", "B0", 'e', case_225},
    {"gfst_lsim_discrete", "C", 'e', case_226},
    {"gfst_lsim_discrete", "D", 'e', case_227},
    {"gfst_lsim_discrete", "u", 'e', case_228},
    {"gfst_lsim_discrete", "y", 'e', case_229},
    {"gfst_modal_fe", "M", 'n', case_230},
    {"gfst_modal_fe", "K", 'n', case_231},
    {"gfst_modal_fe", "omega", 'n', case_232},
    {"gfst_modal_fe", "Phi", 'n', case_233},
    {"gfst_modal_matrices", "omega", 'n', case_234},
    {"gfst_modal_matrices", "zeta", 'n', case_235},
    {"gfst_modal_matrices", "Mq", 'n', case_236},
    {"gfst_modal_matrices", "Cq", 'n', case_237},
    {"gfst_modal_matrices", "Kq", 'n', case_238},
    {"gfst_place_basis", "xy", 'n', case_239},
    {"gfst_place_basis", "xy_aero", 'a', case_240},
    {"gfst_place_basis", "Bz", 'n', case_241},
    {"gfst_place_basis", "Bx", 'a', case_242},
    {"gfst_place_factor", "xy", 'n', case_243},
    {"gfst_place_factor", "xy_cp", 'a', case_244},
    {"gfst_place_factor", "xy_lp", 'a', case_245},
    {"gfst_place_factor", "phi_cp", 'a', case_246},
    {"gfst_place_factor", "phi_cpx", 'a', case_247},
    {"gfst_place_factor", "phi_lp", 'a', case_248},
    {"gfst_place_factor", "Gz", 'n', case_249},
    {"gfst_place_factor", "Gx", 'n', case_250},
    {"gfst_place_factor", "Ge", 'n', case_251},
    {"gfst_place_factor", "Rz", 'n', case_252},
    {"gfst_place_factor", "Rx", 'n', case_253},
    {"gfst_place_factor", "Re", 'n', case_254},
    {"gfst_place_factor", "nz", 'n', case_255},
    {"gfst_place_factor", "nx", 'n', case_256},
    {"gfst_place_factor", "ne", 'n', case_257},
    {"gfst_place_objective", "d", 'n', case_258},
    {"gfst_place_objective", "imeas", 'a', case_259},
    {"gfst_place_objective", "iexc", 'a', case_260},
    {"gfst_place_objective", "J", 'a', case_261},
    {"gfst_place_condensed", "d", 'n', case_262},
    {"gfst_place_condensed", "imeas", 'n', case_263},
    {"gfst_place_condensed", "iexc", 'n', case_264},
    {"gfst_place_condensed", "Q", 'n', case_265},
    {"gfst_place_ga", "d", 'n', case_266},
    {"gfst_place_ga", "o", 'n', case_267},
    {"gfst_place_ga", "meas", 'n', case_268},
    {"gfst_place_ga", "exc", 'n', case_269},
    {"gfst_place_ga", "J", 'n', case_270},
    {"gfst_place_ga", "history", 'a', case_271},
    {"gfst_place_ga", "ngen", 'a', case_272},
    {"gfst_place_ga", "nevals", 'a', case_273},
    {"gfst_flutter_check_kgrid", "k", 'n', case_274},
    {"gfst_rfa_fit", "k", 'n', case_275},
    {"gfst_rfa_fit", "Q", 'n', case_276},
    {"gfst_rfa_fit", "r", 'n', case_277},
    {"gfst_rfa_fit", "opts", 'a', case_278},
    {"gfst_rfa_fit", "A0", 'n', case_279},
    {"gfst_rfa_fit", "A1", 'n', case_280},
    {"gfst_rfa_fit", "A2", 'n', case_281},
    {"gfst_rfa_fit", "D", 'n', case_282},
    {"gfst_rfa_fit", "E", 'n', case_283},
    {"gfst_rfa_fit", "Rd", 'n', case_284},
    {"gfst_rfa_fit", "rcond_out", 'a', case_285},
    {"gfst_rfa_fit", "iters_out", 'a', case_286},
    {"gfst_rfa_eval", "A0", 'n', case_287},
    {"gfst_rfa_eval", "A1", 'n', case_288},
    {"gfst_rfa_eval", "A2", 'n', case_289},
    {"gfst_rfa_eval", "D", 'n', case_290},
    {"gfst_rfa_eval", "E", 'n', case_291},
    {"gfst_rfa_eval", "Rd", 'n', case_292},
    {"gfst_rfa_eval", "k", 'n', case_293},
    {"gfst_rfa_eval", "Qfit", 'n', case_294},
    {"gfst_rfa_ss", "A0", 'e', case_295},
    {"gfst_rfa_ss", "A1", 'e', case_296},
    {"gfst_rfa_ss", "A2", 'e', case_297},
    {"gfst_rfa_ss", "D", 'e', case_298},
    {"gfst_rfa_ss", "E", 'e', case_299},
    {"gfst_rfa_ss", "Rd", 'e', case_300},
    {"gfst_rfa_ss", "A", 'e', case_301},
    {"gfst_rfa_ss", "B", 'e', case_302},
    {"gfst_rfa_ss", "C", 'e', case_303},
    {"gfst_rfa_ss", "Dm", 'e', case_304},
    {"gfst_rt_create", "aero", 'e', case_305},
    {"gfst_rt_create", "ctrl", 'n', case_306},
    {"gfst_rt_create", "out", 'e', case_307},
    {"gfst_rt_backend_sim_noise", "be", 'n', case_rt_noise_be},
    {"gfst_rt_backend_sim_noise", "sigma", 'e', case_rt_noise_sigma},
    {"gfst_spline_ips", "xs", 'n', case_308},
    {"gfst_spline_ips", "ys", 'n', case_309},
    {"gfst_spline_ips", "xa", 'n', case_310},
    {"gfst_spline_ips", "ya", 'n', case_311},
    {"gfst_spline_ips", "Gz", 'n', case_312},
    {"gfst_spline_ips", "Gx", 'a', case_313},
    {"gfst_spline_beam", "xs", 'n', case_314},
    {"gfst_spline_beam", "ys", 'n', case_315},
    {"gfst_spline_beam", "xa", 'n', case_316},
    {"gfst_spline_beam", "ya", 'n', case_317},
    {"gfst_spline_beam", "Gz", 'n', case_318},
    {"gfst_spline_beam", "Gx", 'a', case_319},
    {"gfst_sscs_check", "sys", 'n', case_320},
    {"gfst_sscs_coupled_matrices", "sys", 'n', case_321},
    {"gfst_sscs_coupled_matrices", "Mc", 'n', case_322},
    {"gfst_sscs_coupled_matrices", "Cc", 'n', case_323},
    {"gfst_sscs_coupled_matrices", "Kc", 'n', case_324},
    {"gfst_sscs_coupled_modes", "sys", 'n', case_325},
    {"gfst_sscs_coupled_modes", "f_hz", 'n', case_326},
    {"gfst_sscs_coupled_modes", "zeta", 'n', case_327},
    {"gfst_sscs_coupled_modes", "Phi_g", 'n', case_328},
    {"gfst_sscs_state_space", "sys", 'n', case_329},
    {"gfst_sscs_state_space", "Phi_rows", 'a', case_330},
    {"gfst_sscs_state_space", "A", 'n', case_331},
    {"gfst_sscs_state_space", "B", 'n', case_332},
    {"gfst_sscs_state_space", "C", 'n', case_333},
    {"gfst_sscs_state_space", "D", 'n', case_334},
    {"gfst_sscs_force_frf", "sys", 'n', case_335},
    {"gfst_sscs_force_frf", "f_hz", 'n', case_336},
    {"gfst_sscs_force_frf", "G", 'n', case_337},
    {"gfst_sscs_force_frf_direct", "sys", 'n', case_338},
    {"gfst_sscs_force_frf_direct", "f_hz", 'n', case_339},
    {"gfst_sscs_force_frf_direct", "G", 'n', case_340},
    {"gfst_sscs_inverse_frf", "sys", 'n', case_341},
    {"gfst_sscs_inverse_frf", "f_hz", 'n', case_342},
    {"gfst_sscs_inverse_frf", "Gi", 'n', case_343},
    {"gfst_sscs_inverse_state_space", "sys", 'n', case_344},
    {"gfst_sscs_inverse_state_space", "A", 'n', case_345},
    {"gfst_sscs_inverse_state_space", "B", 'n', case_346},
    {"gfst_sscs_inverse_state_space", "C", 'n', case_347},
    {"gfst_sscs_inverse_state_space", "D", 'n', case_348},
    {"gfst_uff_parse", "buf", 'n', case_349},
    {"gfst_uff_parse", "out", 'n', case_350},
    {"gfst_uff_read", "path", 'n', case_351},
    {"gfst_uff_read", "out", 'n', case_352},
    {"gfst_uff_format", "f", 'e', case_353},
    {"gfst_uff_format", "buf", 'n', case_354},
    {"gfst_uff_format", "len", 'e', case_355},
    {"gfst_uff_write", "path", 'n', case_356},
    {"gfst_uff_write", "f", 'n', case_357}
};


static void test_null_arguments(void **state)
{
    (void)state;
    int bad = 0, n = (int)(sizeof cases / sizeof cases[0]);
    for (int i = 0; i < n; i++) {
        gfst_status rc = cases[i].call();
        int ok = cases[i].expect == 'n'   ? rc == GFST_EARG && strcmp(e.arg, cases[i].arg) == 0
                 : cases[i].expect == 'e' ? rc == GFST_EARG
                                          : rc != GFST_OK;
        if (!ok) {
            printf("# %s with %s = NULL: status %d, arg '%s': %s\n", cases[i].fn, cases[i].arg, rc, e.arg, e.msg);
            bad++;
        }
    }
    assert_true(n > 250);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_null_arguments),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
