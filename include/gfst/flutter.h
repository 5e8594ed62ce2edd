/* Flutter solutions of  M qdd + C qd + K q = qinf Q(k) q,  qinf = rho V^2 / 2,  k = w b / V:
 * the p-k method on a tabulated Q(k) and the eigenvalues of the aeroelastic state space
 * built on a rational approximation (paper Eq. 32-33).
 * Roots s (rad/s) are returned per mode and velocity; damping g = 2 Re(s) / |s|
 * (= -2 zeta, positive when unstable); frequency Im(s) / (2 pi). */
#ifndef GFST_FLUTTER_H
#define GFST_FLUTTER_H


#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Not-a-knot cubic splines (one per real and imaginary part of each of nel elements)
 * of a complex matrix tabulated at nk strictly increasing k; beyond the table the end
 * cubics are extended.  nk = 2: linear, nk = 3: the parabola. */
typedef struct gfst_flutter_ktable {
    int nel, nk;
    double *k;     /* nk */
    double *y;     /* 2 nel x nk: real parts, then imaginary parts, per k */
    double *m2;    /* second derivatives, same layout */
} gfst_flutter_ktable;

gfst_status gfst_flutter_ktable_init(gfst_flutter_ktable *t, int nel, int nk, const double *k,
                             const gfst_complex *Q, gfst_err *err);
/* re, im: nel values at k (no allocation). */
void gfst_flutter_ktable_eval(const gfst_flutter_ktable *t, double k, double *re, double *im);
/* The same and the derivatives d/dk (dre, dim: nel values each). */
void gfst_flutter_ktable_eval_d(const gfst_flutter_ktable *t, double k, double *re, double *im, double *dre, double *dim);
void gfst_flutter_ktable_free(gfst_flutter_ktable *t);

/* GFST_OK if the nk reduced frequencies are finite, >= 0 and strictly increasing. */
gfst_status gfst_flutter_check_kgrid(int nk, const double *k, gfst_err *err);

/* Damping measure of a root s (rad/s): g = 2 Re(s) / |s| (= -2 zeta; positive when
 * unstable), 0 at s = 0.  The one definition, used by every flutter result. */
double gfst_flutter_damping(gfst_complex s);

/* Results of a flutter sweep. */
typedef struct gfst_flutter_res {
    double Vf, ff;  /* lowest velocity where a mode's damping g leaves the neutral band
                       |g| <= 1e-9 to g > 0 with a non-zero frequency, refined between the
                       grid points (bisection on g > 1e-9 where g is neutral below, e.g.
                       undamped before a coalescence); NaN if none */
    int mode;       /* its mode index (1-based), 0 if none */
    int nfail;      /* p-k points whose k iteration did not converge */
    int nsteps;     /* gfst_flutter_pk_track: speeds taken (the grid plus halvings); others nv */
} gfst_flutter_res;

/* p-k method (k-dependent aerodynamic stiffness and damping, Q = QR + i QI):
 *   s x = [0 I; -M^-1 (K - qinf QR(k)), -M^-1 (C - qinf (b/V) QI(k) / k)] x,  k = Im(s) b / V,
 * iterated per mode to convergence of k (QI/k is taken at k >= 1e-4 max(k table) near k = 0).
 * M, C, K: n x n; Q: n x n x nk at the tabulated k; V: nv positive increasing.
 * s: n x nv roots (caller-allocated), modes tracked from the in-vacuo roots by a linear
 * predictor in V and the nearest root. */
gfst_status gfst_flutter_pk(int n, const double *M, const double *C, const double *K,
                            int nk, const double *k, const gfst_complex *Q,
                            int nv, const double *V, double rho, double b,
                            gfst_complex *s, gfst_flutter_res *res, gfst_err *err);

/* p-k method by root tracking: the same roots as gfst_flutter_pk (the fixed points of its
 * k iteration), started at V[0] by it, then followed over V by a predictor (quadratic
 * extrapolation of the last speeds taken) and Newton iteration on the determinant of
 *   F(s) = s^2 M + s (C - qinf (b/V) QI(k) / k) + K - qinf QR(k),  k = Im(s) b / V
 * (= s^2 M + s C + K - qinf Q(k) on the axis), its derivative tr(F^-1 dF) from one LU per
 * iteration and Q, dQ/dk from the splines.  The speed step is halved while a Newton
 * iteration fails or a root comes nearer to another than a quarter (from its prediction)
 * or half (from its last value) of their distance; the others are the other modes'
 * roots, every root's conjugate (its own too) and all real roots (the eigenvalues of the
 * k = 0 matrix), so roots neither swap nor reach the real axis within a step.  At 1e-6 of
 * the grid step the modes that still fail are at a branch point (a double root: a complex
 * pair meeting on the real axis, or two roots coalescing; rarely Newton failing there):
 * they take the k iteration from then on (to the last speed), and one rule picks the root they
 * continue on: of the roots about as near the last root, the least stable (largest
 * Re s), so past a pair meeting on the real axis the mode follows the real root that
 * shows divergence.  followed[] (n values): 1 = the mode never crossed a branch point.
 * A root with |Im s| <= 1e-9 |s| is taken as real (put on the axis).
 * o may be NULL (the defaults).  res->nsteps: the number of speeds taken (it may exceed
 * o->maxsteps; the record holds the first ones). */
typedef struct gfst_flutter_pk_track_opts {
    int maxsteps;               /* speeds to record in steps (0: none) */
    double *steps;              /* maxsteps values (caller-allocated): the first speeds taken */
    gfst_progress_fn progress;  /* called after each grid speed, done = 1..nv of total = nv, */
    void *progress_ctx;         /* or NULL */
} gfst_flutter_pk_track_opts;

/* Defaults: no step record, no progress callback. */
void gfst_flutter_pk_track_opts_default(gfst_flutter_pk_track_opts *o);

gfst_status gfst_flutter_pk_track(int n, const double *M, const double *C, const double *K,
                                  int nk, const double *k, const gfst_complex *Q,
                                  int nv, const double *V, double rho, double b,
                                  const gfst_flutter_pk_track_opts *o, gfst_complex *s, int *followed,
                                  gfst_flutter_res *res, gfst_err *err);

/* Eigenvalues of the aeroelastic state space over V, x = [q; qd; lag states]:
 *   (M - qinf (b/V)^2 A2) qdd + (C - qinf (b/V) A1) qd + (K - qinf A0) q = qinf D xa,
 *   xa' = (V/b) R xa + E qd,   R = diag(Rd)  (ns lag states, A0..A2 n x n, D n x ns, E ns x n).
 * s: n x nv structural roots, tracked by a greedy nearest assignment to predicted roots.
 * o may be NULL (the defaults). */
typedef struct gfst_flutter_ss_opts {
    gfst_progress_fn progress;  /* called after each speed, done = 1..nv of total = nv, */
    void *progress_ctx;         /* or NULL */
} gfst_flutter_ss_opts;

/* Defaults: no progress callback. */
void gfst_flutter_ss_opts_default(gfst_flutter_ss_opts *o);

gfst_status gfst_flutter_ss(int n, const double *M, const double *C, const double *K,
                            int ns, const double *A0, const double *A1, const double *A2,
                            const double *D, const double *E, const double *Rd,
                            int nv, const double *V, double rho, double b,
                            const gfst_flutter_ss_opts *o, gfst_complex *s, gfst_flutter_res *res,
                            gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
