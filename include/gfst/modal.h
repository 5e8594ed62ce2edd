/* Modal models of a structure (paper Eq. 4-6). */
#ifndef GFST_MODAL_H
#define GFST_MODAL_H

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Lowest nmodes undamped modes of the FE model M qdd + K q = 0.
 * M (n x n) symmetric positive definite, K (n x n) symmetric positive semi-definite.
 * Outputs: omega[nmodes] rad/s ascending, Phi (n x nmodes) mass-normalised. */
gfst_status gfst_modal_fe(int n, const double *M, const double *K, int nmodes,
                          double *omega, double *Phi, gfst_err *err);

/* Diagonal modal matrices (Eq. 6, modal damping): Mq = diag(mq), Kq = diag(mq w^2),
 * Cq = diag(2 zeta mq w).  zeta has nzeta = 1 or nmodes entries; mq may be NULL (unit).
 * Mq, Cq, Kq are nmodes x nmodes, full storage. */
gfst_status gfst_modal_matrices(int nmodes, const double *omega, int nzeta, const double *zeta,
                                const double *mq, double *Mq, double *Cq, double *Kq, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
