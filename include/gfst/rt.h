/* Real-time step of the GFST force path (paper section 4.5): the condensed aerodynamic
 * force of a rational approximation at speed V (Eq. 33) in series with a force
 * controller (f_e -> u_c), discretised once at the sample rate by the matrix exponential
 * with a zero-order hold on the measured inputs u = [z_m; zdot_m; zddot_m]:
 *   x[k+1] = Ad x[k] + Bd u[k],   u_c[k] = Cd x[k] + Dd u[k].
 * With a one-sample compute delay (as on a rig, where u_c computed from the samples at k
 * is applied at k+1) the output is held one sample: u_c[k] = Cd x[k-1] + Dd u[k-1],
 * u_c[0] = 0, realised by ne more states.  In front of it, when asked (gfst_rt_opts), the
 * sensors' estimators and the delay compensation, designed here as gfst_loop designs
 * them.  gfst_rt_step allocates nothing, takes no lock and prints nothing. */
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

/* The sensors in front of the force path (gfst_loop's 'sensors'). */
typedef enum gfst_rt_sensors {
    GFST_RT_SENSORS_IDEAL = 0,     /* z, zdot, zddot measured */
    GFST_RT_SENSORS_DISPLACEMENT,  /* z measured; zdot, zddot by centred differences */
    GFST_RT_SENSORS_ACCELERATION   /* zddot measured; z, zdot by drift-free integration */
} gfst_rt_sensors;

/* Options of gfst_rt_create; gfst_rt_opts_default sets the defaults in [].  The
 * estimators are those of gfst_loop (octave/gfst_loop.m documents them and their
 * errors in the flutter band; octave/private/gfst_loop_sensing.m is the same design):
 * the same options give the same system to rounding. */
typedef struct gfst_rt_opts {
    int compute_delay;          /* 1 [1]: u_c[k] from the samples at k - 1 (the held output);
                                   0: none (then sensing, low-pass and compensation are refused) */
    gfst_rt_sensors sensors;    /* [GFST_RT_SENSORS_IDEAL] */
    double sensor_bandwidth;    /* the sensors' Butterworth low-pass corner, Hz [INFINITY: none],
                                   below fs/2, by the bilinear transform */
    int sensor_order;           /* its order, 1..8 [2] */
    double sensor_highpass;     /* the corner of the integration of accelerations, Hz [0.1] */
    int compensate;             /* 1: predict the measured signals by the delay tau [0]; valid
                                   while the structure's highest mode is below fs/10 (beyond,
                                   the prediction can destabilise that mode: gfst_loop warns) */
    double tau;                 /* the delay compensated, s [NAN: the loop's own known delay,
                                   1/fs + 1/(2 fs) + transport_delay + the low-pass's group delay] */
    double transport_delay;     /* a transport delay in the force path, s, part of the known
                                   delay (the step does not add it) [0] */
    const double *feedthrough;  /* F, nm x ne column-major: the step of zddot at the sensors per
                                   unit step of u_c, subtracted by compensated acceleration
                                   sensors [NULL: none] */
    int measured_inputs;        /* 1: the object's inputs are the measured signals only (z, zdot,
                                   zddot for ideal sensors, z for displacement, zddot for
                                   acceleration, nm each); 0: [z; zdot; zddot] (3 nm) [0] */
} gfst_rt_opts;

void gfst_rt_opts_default(gfst_rt_opts *o);

/* Discretise at fs samples per second with the options o (NULL: the defaults).  *rt
 * receives the new object (free with gfst_rt_free); all states start at zero. */
gfst_status gfst_rt_create(const gfst_rt_aero *aero, const gfst_rt_ctrl *ctrl, double fs, const gfst_rt_opts *o,
                           gfst_rt **rt, gfst_err *err);

/* The loop's own known delay for these options (s): 1/fs + 1/(2 fs) + o->transport_delay +
 * the group delay at 0 Hz of the sensor low-pass. */
double gfst_rt_known_delay(double fs, const gfst_rt_opts *o);

/* One sample: z, zdot, zddot (nm each) in, u_c (ne) out (an object of measured_inputs 0).
 * No allocation. */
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
