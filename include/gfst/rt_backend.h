/* The plant side of a real-time GFST run (gfst-rt-run): a backend of two callbacks.  At
 * every sample hit t_k the runner
 *   1. calls write_shakers with the voltages u_c[k] (computed at the previous hit: the
 *      one-sample compute delay), which the backend holds until the next write;
 *   2. calls read_sensors for the measured signals y[k] at t_k (with u_c[k] applied);
 *   3. computes u_c[k+1] from y[k] (gfst_rt_step_measured).
 * A data-acquisition backend fills the struct with its own callbacks and context (a
 * DAC write and an ADC read); the runner needs nothing else.  Callbacks return 0 on
 * success; a non-zero return stops the run.  They must not block beyond the sample time.
 *
 * The backend in the box simulates the SSCS and structure in the same process as a
 * discrete system over one sample with the voltages held (zero-order hold, exact for
 * the linear plant):  x[k+1] = A x[k] + B u_c[k],  y[k] = C x[k] + D u_c[k]. */
#ifndef GFST_RT_BACKEND_H
#define GFST_RT_BACKEND_H

#include <stdint.h>

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gfst_rt_backend {
    void *ctx;   /* the backend's own state */
    int ny;      /* measured signals */
    int nu;      /* shaker voltages */
    int (*write_shakers)(void *ctx, const double *u_c);
    int (*read_sensors)(void *ctx, double *y);
    void (*close)(void *ctx);   /* frees ctx; may be NULL */
} gfst_rt_backend;

/* The simulated plant (A nx x nx, B nx x nu, C ny x nx, D ny x nu, x0 nx; copied; x0 may
 * be NULL for rest).  The first write holds u_c[0] from t_0; each later write first
 * advances the state over the sample with the voltages held since the last one. */
gfst_status gfst_rt_backend_sim(int nx, int nu, int ny, const double *A, const double *B, const double *C,
                                const double *D, const double *x0, gfst_rt_backend *be, gfst_err *err);

/* Sensor noise on the simulated plant: each read adds white Gaussian noise of standard
 * deviation sigma[i] (ny, >= 0) to y[i], from the library's stream seeded by seed
 * (xoshiro256**, the same sequence for the same seed). */
gfst_status gfst_rt_backend_sim_noise(gfst_rt_backend *be, const double *sigma, uint64_t seed, gfst_err *err);

/* The simulated plant's state now (nx). */
void gfst_rt_backend_sim_state(const gfst_rt_backend *be, double *x);

#ifdef __cplusplus
}
#endif
#endif
