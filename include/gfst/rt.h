/* Real-time step of the GFST force path (paper section 4.5): the condensed aerodynamic
 * force of a rational approximation at speed V (Eq. 33) in series with a force
 * controller (f_e -> u_c), discretised once at the sample rate by the matrix exponential
 * with a zero-order hold on the measured inputs u = [z_m; zdot_m; zddot_m]:
 *   x[k+1] = Ad x[k] + Bd u[k],   u_c[k] = Cd x[k] + Dd u[k].
 * With a one-sample compute delay (as on a rig, where u_c computed from the samples at k
 * is applied at k+1) the output is held one sample: u_c[k] = Cd x[k-1] + Dd u[k-1],
 * u_c[0] = 0, realised by ne more states.  gfst_rt_step allocates nothing, takes no lock
 * and prints nothing. */
#ifndef GFST_RT_H
#define GFST_RT_H

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct gfst_rt gfst_rt;

/* The condensed-force RFA, ne x nm (excitation x measurement), in the form of
 * gfst_rfa_fit (ns lag states, R = diag(Rd)); force f_e = qinf Q(s b/V) z_m, qinf = rho V^2/2. */
typedef struct gfst_rt_aero {
    int ne, nm, ns;
    const double *A0, *A1, *A2;   /* ne x nm */
    const double *D;              /* ne x ns */
    const double *E;              /* ns x nm */
    const double *Rd;             /* ns lag roots < 0 */
    double V, b, rho;             /* speed, reference semi-chord, air density */
} gfst_rt_aero;

/* Force controller x' = Ac x + Bc f_e, u_c = Cc x + Dc f_e with nc >= 0 states:
 * Ac nc x nc, Bc nc x ne, Cc ne x nc, Dc ne x ne (Ac, Bc, Cc may be NULL when nc = 0). */
typedef struct gfst_rt_ctrl {
    int nc;
    const double *Ac, *Bc, *Cc, *Dc;
} gfst_rt_ctrl;

/* Discretise at fs samples per second; delay = 1 for the one-sample compute delay, else 0.
 * *rt receives the new object (free with gfst_rt_free); all states start at zero. */
gfst_status gfst_rt_create(const gfst_rt_aero *aero, const gfst_rt_ctrl *ctrl, double fs, int delay,
                           gfst_rt **rt, gfst_err *err);

/* One sample: z, zdot, zddot (nm each) in, u_c (ne) out.  No allocation. */
void gfst_rt_step(gfst_rt *rt, const double *z, const double *zdot, const double *zddot, double *u_c);

/* All states back to zero. */
void gfst_rt_reset(gfst_rt *rt);

/* Sizes of the discrete system: states, inputs (3 nm), outputs (ne). */
void gfst_rt_dims(const gfst_rt *rt, int *nx, int *nu, int *ny);

/* Copies of Ad (nx x nx), Bd (nx x nu), Cd (ny x nx), Dd (ny x nu); any may be NULL. */
void gfst_rt_matrices(const gfst_rt *rt, double *Ad, double *Bd, double *Cd, double *Dd);

void gfst_rt_free(gfst_rt *rt);

/* The real-time step of a given discrete system, from the measured signals y alone:
 *   x[k+1] = A x[k] + B y[k],   u_c[k] = C x[k] + D y[k],
 * A nx x nx, B nx x nu, C ny x nx, D ny x nu (column-major, copied; nx may be 0).  It is
 * the form of the sampled force path with its sensors, estimators and delay compensation
 * that gfst_loop builds (octave/private/gfst_loop_sensed.m; gfst_rt_run writes it for the
 * runner gfst-rt-run).  Step it with gfst_rt_step_measured; gfst_rt_dims and
 * gfst_rt_matrices apply. */
gfst_status gfst_rt_create_ss(int nx, int nu, int ny, const double *A, const double *B, const double *C,
                              const double *D, gfst_rt **rt, gfst_err *err);

/* One sample: the measured signals y (nu) in, u_c (ny) out.  No allocation.  For an
 * object of gfst_rt_create the inputs are [z_m; zdot_m; zddot_m]. */
void gfst_rt_step_measured(gfst_rt *rt, const double *y, double *u_c);

#ifdef __cplusplus
}
#endif
#endif
