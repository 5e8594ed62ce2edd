/* Force controllers, paper sections 4.3 and 4.5: rational fits of measured MIMO FRFs
 * by vector fitting, their real state spaces, and state-space inverses (the corrected
 * Eq. 34 decoupling controller u_c = G~^-1 f_e).  The model-based inverse of Eq. 25 is
 * gfst_sscs_inverse_state_space (sscs.h). */
#ifndef GFST_CTRL_H
#define GFST_CTRL_H


#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The route of the fit's relocation least squares (the relaxed sigma step). */
typedef enum gfst_ctrl_sigma_route {
    GFST_CTRL_SIGMA_AUTO = 0, /* the default: _NORMAL with weights common to all entries
                               * (W NULL or one weight per frequency), else _QR; after two
                               * failures of the normal route in a row, _QR for the rest */
    GFST_CTRL_SIGMA_QR = 1,   /* every step by the QRs of the entries' blocks (Deschrijver
                               * et al. 2008): the reference */
    GFST_CTRL_SIGMA_NORMAL = 2 /* the same least squares by normal equations formed in closed
                                * form (Cauchy sums) and refined to the QR route's solution
                                * (poles agree to ~1e-12; 2-10 x faster at 3 x 3 and 4 x 4,
                                * 100-500 frequencies, orders 2-10); a step where it fails
                                * is solved by the QRs.  Needs common weights (GFST_EARG) */
} gfst_ctrl_sigma_route;

/* Options of gfst_ctrl_tf_fit: fill with gfst_ctrl_tf_opts_default, then set fields. */
typedef struct gfst_ctrl_tf_opts {
    int strict;   /* 1: strictly proper, D = 0; 0: biproper, D fitted */
    int stable;   /* 1: reflect unstable poles into the left half plane every iteration */
    int max_iter; /* at most this many pole relocations (>= 0) */
    double tol;   /* converged when no pole moves by more than tol relative to its size */
    int nthreads; /* OpenMP threads for the per-entry QRs (the QR route, the normal
                   * route's fallback, per-entry weights); 0 (default): as many as the
                   * machine has (OpenMP's default).  The result does not depend on it
                   * (each entry gets the same calls).  Use 1 while another process keeps
                   * a core busy: libgomp's waiting threads spin, and each join then
                   * waits a time slice */
    gfst_ctrl_sigma_route sigma; /* GFST_CTRL_SIGMA_AUTO (default), _QR or _NORMAL */
    gfst_progress_fn progress;   /* NULL, or called after each relocation with
                                  * (progress_ctx, relocations done, max_iter) */
    void *progress_ctx;
} gfst_ctrl_tf_opts;

/* Defaults: biproper, stable, 30 iterations, tol 1e-10, all cores, GFST_CTRL_SIGMA_AUTO,
 * no progress. */
void gfst_ctrl_tf_opts_default(gfst_ctrl_tf_opts *o);

/* Fit statistics over the fitted samples (unweighted). */
typedef struct gfst_ctrl_tf_stats {
    double rms;     /* sqrt(sum |Hfit - H|^2 / sum |H|^2) over entries and samples */
    double max_err; /* max |Hfit - H| / max |H| */
    int iterations; /* pole relocations done */
    int converged;  /* 1 when the poles moved by less than tol in the last one */
    int normal_steps; /* relocations solved by the refined normal equations (the rest by
                       * the entries' QRs; see gfst_ctrl_sigma_route) */
} gfst_ctrl_tf_stats;

/* Common-pole rational fit of an FRF with nu inputs and ny outputs at nf frequencies
 * f_hz (>= 0, strictly increasing) by vector fitting with relaxation (Gustavsen and
 * Semlyen 1999, Gustavsen 2006) and the fast QR per entry (Deschrijver et al. 2008), or,
 * with weights common to the entries, the same relocation least squares by refined
 * normal equations (see gfst_ctrl_sigma_route):
 *     H(s) ~ D + sum_k R_k / (s - p_k),   s = 2 pi i f.
 * Storage (column-major): H is ny x nu x nf (H(i, j, k): output i over input j at f_hz[k]).
 * W (ny x nu x nf, positive) weights each sample's error, NULL for uniform.  poles0
 * (order) are the starting poles (conjugate pairs adjacent, positive imaginary part
 * first), NULL for pairs spread over the band.  The poles of the relocation with the
 * smallest weighted error are kept (an order too low for the data need not converge).
 * Outputs: poles (order, same pairing, by frequency), res (ny x nu x order), D (ny x nu,
 * zero when strict).  nf >= order + 1.  opts NULL: the defaults.
 * The entries' QRs run on opts->nthreads OpenMP threads.  With OpenBLAS, the call sets
 * OpenBLAS's own thread count to 1 and restores the caller's on return (a process-wide
 * setting: do not call BLAS from other threads meanwhile). */
gfst_status gfst_ctrl_tf_fit(int nu, int ny, int nf, const double *f_hz, const gfst_complex *H,
                             const double *W, int order, const gfst_complex *poles0,
                             const gfst_ctrl_tf_opts *opts, gfst_complex *poles,
                             gfst_complex *res, double *D, gfst_ctrl_tf_stats *stats,
                             gfst_err *err);

/* H(:,:,j) = D + sum_k res(:,:,k) / (2 pi i f_hz[j] - poles[k]); H is ny x nu x nf,
 * res ny x nu x order, D ny x nu. */
gfst_status gfst_ctrl_tf_eval(int nu, int ny, int order, const gfst_complex *poles,
                              const gfst_complex *res, const double *D, int nf,
                              const double *f_hz, gfst_complex *H, gfst_err *err);

/* Real state space of the pole-residue form, one block of the order poles per input
 * (nx = order * nu): a real pole is a 1 x 1 block, a pair sigma +- i omega the block
 * [sigma omega; -omega sigma] with B = [2; 0] and C = [Re R, Im R].
 * A nx x nx, B nx x nu, C ny x nx, Dm ny x nu (a copy of D; NULL: not wanted); res and
 * D as gfst_ctrl_tf_fit's.  Needs the pairing of gfst_ctrl_tf_fit. */
gfst_status gfst_ctrl_tf_ss(int nu, int ny, int order, const gfst_complex *poles,
                            const gfst_complex *res, const double *D, double *A, double *B,
                            double *C, double *Dm, gfst_err *err);

/* Inverse system of a square biproper state space (y = G u  ->  u = G^-1 y):
 * Ai = A - B D^-1 C, Bi = B D^-1, Ci = -D^-1 C, Di = D^-1 (nx states, n inputs and
 * outputs).  GFST_ESINGULAR when D is singular or too ill-conditioned (rcond < 1e-12). */
gfst_status gfst_ctrl_ss_inverse(int nx, int n, const double *A, const double *B,
                                 const double *C, const double *D, double *Ai, double *Bi,
                                 double *Ci, double *Di, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
