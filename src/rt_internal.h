/* The sensors, estimators and delay compensation of the real-time step (rt_sensing.c),
 * the same system as octave/private/gfst_loop_sensing.m. */
#ifndef GFST_RT_INTERNAL_H
#define GFST_RT_INTERNAL_H

#include "gfst/rt.h"

/* A dense discrete state space, column-major: x' = A x + B u, y = C x + D u with n
 * states, m inputs, p outputs (one allocation; free with gfst_rt_ss_free). */
typedef struct gfst_rt_ss {
    int n, m, p;
    double *A, *B, *C, *D;
} gfst_rt_ss;

gfst_rt_ss *gfst_rt_ss_new(int n, int m, int p);
void gfst_rt_ss_free(gfst_rt_ss *s);

/* The sensing of nm measurement channels at T = 1/fs: inputs [z; zdot; zddot; w]
 * (4 nm, quantity-major; w = F u_c the feedthrough signals, used by compensated
 * acceleration sensors only), outputs the estimated and when compensated predicted
 * [z; zdot; zddot] (3 nm).  *tau receives the loop's own known delay (compute, hold,
 * transport, sensor low-pass).  *S is NULL when no sensing is needed (ideal sensors,
 * no low-pass, no compensation). */
gfst_status gfst_rt_sensing(int nm, double T, const gfst_rt_opts *o, gfst_rt_ss **S, double *tau, gfst_err *err);

#endif
