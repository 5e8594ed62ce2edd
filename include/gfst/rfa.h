/* Rational function approximation of aerodynamic matrices tabulated over reduced
 * frequency k (paper Eq. 32):
 *   Q(p) = A0 + A1 p + A2 p^2 + D (I p - R)^-1 E p,   p = s b / V (p = i k on the axis).
 * Roger's form is the special case D = [I I ... I], R = blkdiag(r_l I), E = [A_3; A_4; ...].
 * Q may be rectangular (nr x nc): modal (square) or condensed (excitation x measurement). */
#ifndef GFST_RFA_H
#define GFST_RFA_H


#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { GFST_RFA_ROGER = 0, GFST_RFA_MS = 1 };

typedef struct gfst_rfa_opts {
    int method;                /* GFST_RFA_ROGER or GFST_RFA_MS */
    const double *Q0;          /* nr x nc: fit exact at k = 0 (A0 = Q0) when not NULL */
    double kc;                 /* > 0: fit exact at k = kc ... */
    const gfst_complex *Qc;  /* ... to this nr x nc value (used when not NULL) */
    const double *W;           /* nr x nc x nk weights >= 0, or NULL for all ones */
    int maxiter;               /* minimum-state iterations (<= 0: 200) */
    double tol;                /* relative change of the weighted error to stop (<= 0: 1e-10) */
} gfst_rfa_opts;

/* Fill o with the defaults: Roger's form, no constraints, unit weights, 200 iterations,
 * tol 1e-10 (then set fields). */
void gfst_rfa_opts_default(gfst_rfa_opts *o);

/* The k grid is checked by gfst_flutter_check_kgrid (gfst/flutter.h). */

/* Number of lag states of the fitted form: nlag (MS) or nr*nlag (Roger). */
int gfst_rfa_nstates(int method, int nr, int nlag);

/* Fit Q (nr x nc x nk complex, column-major) at the nk reduced frequencies k (>= 0,
 * strictly increasing) with nlag distinct lag roots r (< 0, units of p).
 * Outputs (caller-allocated): A0, A1, A2 nr x nc; D nr x ns; E ns x nc; Rd ns (diagonal
 * of R), with ns = gfst_rfa_nstates(method, nr, nlag).
 * rcond: smallest reciprocal condition number (columns equilibrated) of the linear
 * least-squares problems solved (0 if one was rank-deficient: the lag set is ill-chosen).
 * iters: minimum-state iterations done (0 for Roger).  Either may be NULL. */
gfst_status gfst_rfa_fit(int nr, int nc, int nk, const double *k, const gfst_complex *Q,
                         int nlag, const double *r, const gfst_rfa_opts *opts,
                         double *A0, double *A1, double *A2, double *D, double *E, double *Rd,
                         double *rcond, int *iters, gfst_err *err);

/* Qfit(:,:,j) = Q(i k_j) of a fitted form (ns lag states, R diagonal Rd). */
gfst_status gfst_rfa_eval(int nr, int nc, int ns, const double *A0, const double *A1,
                          const double *A2, const double *D, const double *E, const double *Rd,
                          int nk, const double *k, gfst_complex *Qfit, gfst_err *err);

/* State space of the fitted form at velocity V (paper Eq. 33), force f = qinf Q(s b/V) z:
 *   x' = A x + B u,  f = C x + Dm u,  u = [z; z'; z''] (3 nc inputs), ns lag states,
 *   A = (V/b) diag(Rd), B = [0 E 0], C = qinf D, Dm = qinf [A0, (b/V) A1, (b/V)^2 A2].
 * Requires V > 0, b > 0, qinf >= 0 and Rd < 0.  Outputs caller-allocated (column-major):
 * A ns x ns, B ns x 3nc, C nr x ns, Dm nr x 3nc.  No allocation. */
gfst_status gfst_rfa_ss(int nr, int nc, int ns, const double *A0, const double *A1, const double *A2,
                        const double *D, const double *E, const double *Rd, double V, double b, double qinf,
                        double *A, double *B, double *C, double *Dm, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
