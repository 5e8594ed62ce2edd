/* Time-domain simulation of a sampled linear system (virtual tests, paper section 3). */
#ifndef GFST_LSIM_H
#define GFST_LSIM_H

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Zero-order-hold discretisation of x' = A x + B u at sample time T > 0:
 *   Ad = exp(A T),  Bd = int_0^T exp(A t) dt B,  from exp([A B; 0 0] T) = [Ad Bd; 0 I].
 * A nx x nx, B nx x nu (nu >= 0); Ad, Bd caller-allocated. */
gfst_status gfst_lsim_zoh(int nx, int nu, const double *A, const double *B, double T, double *Ad, double *Bd,
                          gfst_err *err);

/* Discrete recursion of an exactly discretised continuous system:
 *   x[k+1] = Ad x[k] + B0 u[k] + B1 u[k+1],   y[k] = C x[k] + D u[k],   k = 0 .. n-1.
 * Zero-order hold: B1 = NULL; first-order (triangle) hold: B1 != NULL, and u[n] is taken
 * equal to u[n-1].  u is n x nu and y is n x ny (one column per channel); x0 (nx, NULL = 0)
 * is the initial state and xend (nx, may be NULL) receives x[n].  The loop allocates
 * nothing (its workspace is taken once, before the first step). */
gfst_status gfst_lsim_discrete(int nx, int nu, int ny, const double *Ad, const double *B0, const double *B1,
                               const double *C, const double *D, int n, const double *u, const double *x0,
                               double *y, double *xend, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
