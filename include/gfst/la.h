/* Dense linear-algebra helpers over LAPACKE/CBLAS shared by the gfst modules.
 * All matrices are column-major (LAPACK's and Octave's order). */
#ifndef GFST_LA_H
#define GFST_LA_H

#include <stddef.h>

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* E = exp(A), A n x n: scaling and squaring with the degree-13 Pade approximant
 * (Higham, SIAM J. Matrix Anal. Appl. 26(4), 2005, Alg. 2.3).  A and E may not alias. */
gfst_status gfst_la_expm(int n, const double *A, double *E, gfst_err *err);

/* GFST_OK if all n values are finite, else GFST_ENONFINITE naming arg. */
gfst_status gfst_la_check_finite(size_t n, const double *x, const char *arg, gfst_err *err);

/* GFST_OK if the n x n matrix A is symmetric to a relative tolerance rtol
 * (|A_ij - A_ji| <= rtol * max|A|). */
gfst_status gfst_la_check_symmetric(int n, const double *A, double rtol, const char *arg, gfst_err *err);

/* Lowest nev eigenpairs of K x = w2 M x (M symmetric positive definite, K symmetric).
 * w2[nev] ascending; Phi (n x nev) mass-normalised (Phi' M Phi = I).
 * Neither K nor M is modified. */
gfst_status gfst_la_sym_eig_gen(int n, const double *K, const double *M, int nev,
                                double *w2, double *Phi, gfst_err *err);

/* Pole-residue form of a state space x' = A x + B u, y = C x + D u, from the
 * eigen-decomposition A = V diag(lambda) V^-1:
 *   H(s) = D + sum_k R_k / (s - lambda_k),  R_k = (C v_k)(w_k' B).
 * Evaluating at nf frequencies costs one (ny nu x nx) by (nx x nf) product. */
typedef struct gfst_la_pr {
    int nx, ny, nu;
    gfst_complex *lambda;   /* nx poles */
    gfst_complex *res;      /* (ny*nu) x nx residues, row i + ny*j of H */
    double *D;                /* ny x nu */
    double rcond;             /* reciprocal condition of the eigenvector matrix */
} gfst_la_pr;

/* Build the pole-residue form.  Fails with GFST_ESINGULAR when the eigenvector
 * matrix is too ill-conditioned (rcond below rcond_min) for a faithful result;
 * callers then fall back to gfst_la_ss_freqresp_direct. */
gfst_status gfst_la_pr_from_ss(int nx, int nu, int ny, const double *A, const double *B,
                               const double *C, const double *D, double rcond_min,
                               gfst_la_pr *pr, gfst_err *err);

/* H(:,:,j) = H(s_j), H is ny x nu x nf complex. */
gfst_status gfst_la_pr_eval(const gfst_la_pr *pr, int nf, const gfst_complex *s,
                            gfst_complex *H, gfst_err *err);

void gfst_la_pr_free(gfst_la_pr *pr);

/* H(s_j) by an LU solve of (s_j I - A) X = B per frequency: O(nx^3) each,
 * exact for any A (no eigen-decomposition). */
gfst_status gfst_la_ss_freqresp_direct(int nx, int nu, int ny, const double *A, const double *B,
                                       const double *C, const double *D, int nf,
                                       const gfst_complex *s, gfst_complex *H, gfst_err *err);

/* Frequency response with the fast pole-residue method where it is well
 * conditioned and the direct solve otherwise. */
gfst_status gfst_la_ss_freqresp(int nx, int nu, int ny, const double *A, const double *B,
                                const double *C, const double *D, int nf,
                                const gfst_complex *s, gfst_complex *H, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
