/* The vector fit's workspace (src/ctrl.c), shared with its normal-equation route
 * (src/ctrl_fit_normal.c).  Every array is laid out once, by vf_layout in ctrl.c (and
 * gfst_ctrl_vf_normal_layout for the normal route's), measured and then placed with the
 * bump allocator of bump_internal.h. */
#ifndef GFST_CTRL_INTERNAL_H
#define GFST_CTRL_INTERNAL_H

#include <complex.h>
#include <lapacke.h>
#include <stddef.h>

#include "bump_internal.h"
#include "gfst/ctrl.h"

#define IDX(i, j, ld) ((size_t)(i) + (size_t)(ld) * (size_t)(j))

/* Below this |d~| the relaxed sigma is degenerate; re-solve with sigma(inf) = 1. */
#define VF_DTILDE_MIN 1e-8

typedef struct pole_unit {
    double complex p;
    int pair;
} pole_unit;

/* Workspace of one fit. */
typedef struct vf_work {
    int K, N, Ne, Nc, ncol, nth;
    int common;  /* the weights are common to all entries (r22_common, the normal route) */
    int normal;  /* > 0: try the normal route first (the failures in a row it may still
                  * have, reset to normal_max by a success) */
    int normal_max; /* VF_NORMAL_TRIES (GFST_CTRL_SIGMA_AUTO), INT_MAX (_NORMAL), 0 (_QR) */
    int nnormal; /* relocations solved by the normal route */
    double complex *s, *Phi, *pnew, *pbest, *Hf, *WH;
    double *M, *X, *Tq, *work, *AA, *AA0, *bb, *scale, *Z, *wr, *wi, *bvec, *wk;
    double *V, *Tv;    /* the reflectors of [Phi_w, 1_w] as full matrices: 2K x Nc, Nc x Nc */
    double *tw, *esse; /* per-thread scratch slices (tws doubles each), per-entry sse */
    size_t tws;
    int *einfo;
    double hn2; /* sum |W H|^2 */
    int *kind;
    lapack_int lwork, elwork;
    double *ework; /* dgeev's */
    pole_unit *units;
    /* the normal-equation route of the sigma step (common weights; ctrl_fit_normal.c) */
    double *Phis, *whs;     /* [Phi, 1] and w h, real rows then imaginary: 2K x (N+1), 2K x Ne */
    double *Q1, *Ri, *R2;   /* Q1 R1 = A1 (2K x Nc), Ri = R1^-1, R2 scratch (Nc x Nc) */
    double *GA, *Tall, *Nm; /* A1' A1; T_e = Q1' X_e (Nc x Ne (N+1)); the normal matrix */
    double *Ns, *gs, *rr, *gv, *yv, *dy; /* its scaled Cholesky factor, scaling, relaxation
                                          * row, solution and refinement vectors */
    double *Zr, *Zt, *ua;   /* residuals (2K x Ne), Q1' residuals (Nc x Ne), 2 x 2K scratch */
    double *somega, *om;    /* sqrt(sum_e |w h_e|^2) and 2 pi f (K) */
    double complex *Hv, *c0, *c12, *Gam, *invd; /* cauchy_grams': its weights (K x Ne+2),
                                                 * their sums, c values, Gamma, 1/(p + p~) */
    double *Ps, *Hs, *Mc;   /* psi (K x 2N: real, imaginary), the weights split, the sums */
    double dsmax;           /* the largest step of s (rad/s) */
    int unitw;              /* all weights 1 */
    gfst_bump mem;          /* the one allocation behind every array */
} vf_work;

/* ctrl.c: the QR of the residue columns [Phi_w, 1_w] into w->M and w->Tv (with full_v
 * the reflectors in full into w->V).  Returns LAPACK's info. */
int gfst_ctrl_vf_residue_reflectors(vf_work *w, int full_v);

/* ctrl_fit_normal.c: the normal route's arrays (a layout pass of the bump allocator). */
void gfst_ctrl_vf_normal_layout(vf_work *w, gfst_bump *b);

/* ctrl_fit_normal.c: its data fixed over the iterations (after w->WH, w->wk are set). */
void gfst_ctrl_vf_normal_init(vf_work *w, const double *f_hz);

/* ctrl_fit_normal.c: the relaxed sigma step by refined normal equations.  Returns 0 with
 * ct (N), *dt and *sse, or 1 when the route does not apply (the QR route then does). */
int gfst_ctrl_vf_sigma_normal(vf_work *w, const double complex *p, double *sse, double *ct,
                              double *dt);

#endif
