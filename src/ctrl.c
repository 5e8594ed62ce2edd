/* Force controllers (paper sections 4.3, 4.5): vector fitting of MIMO FRFs,
 * real state spaces of the fits, state-space inverses. */
#include "gfst/ctrl.h"

#include <cblas.h>
#include <lapacke.h>
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "blas_threads_internal.h"
#include "gfst/la.h"
#include "nonnull_internal.h"

#define IDX(i, j, ld) ((size_t)(i) + (size_t)(ld) * (size_t)(j))

/* Below this |d~| the relaxed sigma is degenerate; re-solve with sigma(inf) = 1. */
#define VF_DTILDE_MIN 1e-8

/* sigma_gram refines its solution until the relative correction is below
 * VF_REFINE_TOL or stops shrinking; it accepts it when the last one is below
 * VF_REFINE_ACCEPT */
#define VF_REFINE_TOL 1e-10
#define VF_REFINE_ACCEPT 1e-10

/* cauchy_grams sums an entry directly where |p_b + conj p_a| is below this many
 * frequency steps (the closed form would lose more than ~1e-13) */
#define VF_CAUCHY_MIN 1e-2

/* residue_basis keeps CholeskyQR2 where its first pass leaves Q' Q within this of the
 * identity (columns' condition below ~1e7), else takes Householder */
#define VF_CHOLQR_DEV 1e-3

/* sigma_gram is given up after this many failures in a row */
#define VF_GRAM_TRIES 2

gfst_tf_opts gfst_tf_opts_default(void)
{
    gfst_tf_opts o = {.strict = 0, .stable = 1, .max_iter = 30, .tol = 1e-10, .nthreads = 1, .sigma_qr = 0};
    return o;
}

/* kind[n]: 0 a real pole, 1 the first (Im > 0) of a conjugate pair, 2 its conjugate. */
static gfst_status pole_kinds(int N, const double complex *p, int *kind, const char *arg, gfst_err *err)
{
    for (int n = 0; n < N; n++) {
        if (!isfinite(creal(p[n])) || !isfinite(cimag(p[n])))
            return gfst_fail(err, GFST_ENONFINITE, arg, "%s(%d) is not finite", arg, n + 1);
        if (cimag(p[n]) == 0.0) {
            kind[n] = 0;
        } else if (cimag(p[n]) > 0.0 && n + 1 < N && p[n + 1] == conj(p[n])) {
            kind[n] = 1;
            kind[n + 1] = 2;
            n++;
        } else {
            return gfst_fail(err, GFST_EARG, arg,
                             "%s(%d) must be real or followed by its conjugate (positive "
                             "imaginary part first)", arg, n + 1);
        }
    }
    return GFST_OK;
}

/* Real-coefficient basis of VF (Gustavsen and Semlyen 1999): 1/(s-a) for a real pole,
 * 1/(s-a) + 1/(s-a*) and i/(s-a) - i/(s-a*) for a pair.  Phi is K x N. */
static void vf_basis(int K, const double complex *s, int N, const double complex *p,
                     const int *kind, double complex *Phi)
{
    /* s = i om: 1/(s - p) = (-pr - i (om - pi)) / (pr^2 + (om - pi)^2), in real arithmetic
     * (vectorised) */
    for (int n = 0; n < N; n++) {
        if (kind[n] == 2)
            continue;
        double pr = creal(p[n]), pi = cimag(p[n]);
        double *f1 = (double *)(Phi + IDX(0, n, K));
        if (kind[n] == 0) {
#pragma omp simd
            for (int k = 0; k < K; k++) {
                double y = cimag(s[k]) - pi, d = pr * pr + y * y;
                f1[2 * k] = -pr / d;
                f1[2 * k + 1] = -y / d;
            }
        } else {
            double *f2 = (double *)(Phi + IDX(0, n + 1, K));
#pragma omp simd
            for (int k = 0; k < K; k++) {
                double y = cimag(s[k]) - pi, d = pr * pr + y * y;
                double z = cimag(s[k]) + pi, e = pr * pr + z * z;
                double ar = -pr / d, ai = -y / d, br = -pr / e, bi = -z / e;
                f1[2 * k] = ar + br; /* a + b */
                f1[2 * k + 1] = ai + bi;
                f2[2 * k] = bi - ai; /* i (a - b) */
                f2[2 * k + 1] = ar - br;
            }
        }
    }
}

/* Real block-diagonal pole matrix with the input vector of the basis:
 * [sigma omega; -omega sigma] and b = [2; 0] per pair, a and b = 1 per real pole. */
static void vf_pole_blocks(int N, const double complex *p, const int *kind, double *Ap, int lda,
                           double *b)
{
    for (int n = 0; n < N; n++) {
        if (kind[n] == 0) {
            Ap[IDX(n, n, lda)] = creal(p[n]);
            b[n] = 1.0;
        } else if (kind[n] == 1) {
            double sg = creal(p[n]), om = cimag(p[n]);
            Ap[IDX(n, n, lda)] = sg;
            Ap[IDX(n, n + 1, lda)] = om;
            Ap[IDX(n + 1, n, lda)] = -om;
            Ap[IDX(n + 1, n + 1, lda)] = sg;
            b[n] = 2.0;
            b[n + 1] = 0.0;
        }
    }
}

/* Eigenvalues of the real N x N matrix Z (overwritten) into p, pairs adjacent with the
 * positive imaginary part first (dgeev's order); work (lwork) sized by dgeev's query. */
static gfst_status real_eig(int N, double *Z, double *wr, double *wi, double complex *p,
                            double *work, lapack_int lwork, gfst_err *err)
{
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', N, Z, N, wr, wi, NULL, 1,
                                         NULL, 1, work, lwork);
    if (info != 0)
        return gfst_fail(err, GFST_ELAPACK, "H", "dgeev failed in the pole relocation (info %d)",
                         (int)info);
    for (int n = 0; n < N; n++)
        p[n] = wr[n] + I * wi[n];
    return GFST_OK;
}

typedef struct pole_unit {
    double complex p;
    int pair;
} pole_unit;

static int cmp_unit(const void *a, const void *b)
{
    const pole_unit *x = a, *y = b;
    double fx = fabs(cimag(x->p)), fy = fabs(cimag(y->p));
    if (fx != fy)
        return (fx > fy) - (fx < fy);
    return (creal(x->p) < creal(y->p)) - (creal(x->p) > creal(y->p));
}

/* Order poles by frequency |Im p| (real poles first, the slower decay first on ties). */
static void sort_poles(int N, double complex *p, const int *kind, pole_unit *u)
{
    int m = 0;
    for (int n = 0; n < N; n++)
        if (kind[n] != 2)
            u[m++] = (pole_unit){p[n], kind[n] == 1};
    qsort(u, (size_t)m, sizeof *u, cmp_unit);
    int n = 0;
    for (int i = 0; i < m; i++) {
        p[n++] = u[i].p;
        if (u[i].pair)
            p[n++] = conj(u[i].p);
    }
}

/* Largest relative move of a pole: max over new poles of the distance to the nearest old. */
static double pole_change(int N, const double complex *pn, const double complex *po)
{
    double worst = 0.0;
    for (int i = 0; i < N; i++) {
        double best = INFINITY;
        for (int j = 0; j < N; j++) {
            double d = cabs(pn[i] - po[j]) / fmax(cabs(po[j]), 1e-300);
            if (d < best)
                best = d;
        }
        if (best > worst)
            worst = best;
    }
    return worst;
}

/* Starting poles (Gustavsen and Semlyen 1999): pairs -w/100 +- i w with w evenly spread
 * over the band, and one real pole at minus the band's centre when N is odd. */
static void start_poles(int N, double wmin, double wmax, double complex *p)
{
    int np = N / 2, n = 0;
    if (N % 2)
        p[n++] = -0.5 * (wmin + wmax);
    for (int i = 0; i < np; i++) {
        double w = wmin + (wmax - wmin) * (i + 0.5) / np;
        p[n++] = -w / 100.0 + I * w;
        p[n++] = -w / 100.0 - I * w;
    }
}

static gfst_status check_fit_args(int no, int ni, int nf, const double *f_hz, const double complex *H,
                                  const double *W, int order, const gfst_tf_opts *o, gfst_err *err)
{
    if (no < 1 || ni < 1)
        return gfst_fail(err, GFST_ESIZE, "H", "H must have at least one output and one input");
    if (order < 1)
        return gfst_fail(err, GFST_EARG, "order", "order must be at least 1 (it is %d)", order);
    if (nf < order + 1)
        return gfst_fail(err, GFST_EARG, "order",
                         "order %d needs at least %d frequencies in the band (there are %d)",
                         order, order + 1, nf);
    if (!f_hz || !H)
        return gfst_fail(err, GFST_EARG, "f", "f and H are required");
    for (int k = 0; k < nf; k++) {
        if (!isfinite(f_hz[k]) || f_hz[k] < 0.0)
            return gfst_fail(err, GFST_EARG, "f", "f must be finite and non-negative (f(%d) = %g)",
                             k + 1, f_hz[k]);
        if (k > 0 && !(f_hz[k] > f_hz[k - 1]))
            return gfst_fail(err, GFST_EARG, "f", "f must be strictly increasing (at f(%d))", k + 1);
    }
    size_t ne = (size_t)no * ni * nf;
    for (size_t i = 0; i < ne; i++)
        if (!isfinite(creal(H[i])) || !isfinite(cimag(H[i])))
            return gfst_fail(err, GFST_ENONFINITE, "H", "H has a NaN or Inf value (element %zu)",
                             i + 1);
    if (W)
        for (size_t i = 0; i < ne; i++)
            if (!isfinite(W[i]) || !(W[i] > 0.0))
                return gfst_fail(err, GFST_EARG, "weights",
                                 "weights must be finite and positive (element %zu is %g)", i + 1,
                                 W[i]);
    if (!o || o->max_iter < 0 || !(o->tol >= 0.0))
        return gfst_fail(err, GFST_EARG, "iterations", "iterations must be >= 0 and tol >= 0");
    if (o->nthreads < 0)
        return gfst_fail(err, GFST_EARG, "nthreads", "nthreads must be >= 0 (0: the OpenMP default)");
    if (f_hz[nf - 1] <= 0.0)
        return gfst_fail(err, GFST_EARG, "f", "f must hold a positive frequency");
    return GFST_OK;
}

/* Workspace of one fit, sized once. */
typedef struct vf_work {
    int K, N, Ne, Nc, ncol, nth;
    int gram; /* > 0: try sigma_gram first (the failures in a row it may still have) */
    int nnormal; /* relocations solved by sigma_gram */
    double complex *s, *Phi, *pnew, *pbest, *Hf, *WH;
    double *M, *X, *Tq, *work, *AA, *AA0, *bb, *scale, *Z, *wr, *wi, *bvec, *wk;
    double *V, *Tv;    /* the reflectors of [Phi_w, 1_w] as full matrices: 2K x Nc, Nc x Nc */
    double *tw, *esse; /* per-thread scratch slices (tws doubles each), per-entry sse */
    size_t tws;
    int *einfo;
    double hn2; /* sum |W H|^2 */
    /* the normal-equation route of the sigma step (common weights; see sigma_gram) */
    double *Phis, *whs;     /* [Phi, 1] and w h, real rows then imaginary: 2K x (N+1), 2K x Ne */
    double *Q1, *Ri, *R2;   /* Q1 R1 = A1 (2K x Nc), Ri = R1^-1, R2 scratch (Nc x Nc) */
    double *GA, *Tall, *Nm; /* A1' A1; T_e = Q1' X_e (Nc x Ne (N+1)); the normal matrix */
    double *Ns, *gs, *rr, *gv, *yv, *dy; /* its scaled Cholesky factor, scaling, relaxation
                                          * row, solution and refinement vectors */
    double *Zr, *Zt, *ua;   /* residuals (2K x Ne), Q1' residuals (Nc x Ne), 2 x 2K scratch */
    double *somega, *om;    /* sqrt(sum_e |w h_e|^2) and 2 pi f (K) */
    double complex *Hv, *c0, *c12, *Gam, *invd; /* cauchy_grams': its weights (K x Ne+2),
                                                 * their sums, c values, Gamma, 1/(p + p~) */
    double *Ps, *Hs, *Mc;   /* psi (K x 2N: real, imaginary), the weights split, the sums */
    double dsmax;           /* the largest step of s (rad/s) */
    int unitw;              /* all weights 1 */
    void *gblock; /* the one allocation behind them */
    int *kind;
    lapack_int lwork, elwork;
    double *ework; /* dgeev's */
    pole_unit *units;
} vf_work;

/* Least squares min ||A x - B|| (m x n, m >= n, nrhs columns) by a recursive QR
 * (dgeqrt3, BLAS 3) and Q' B with its compact WY form: x in the first n rows of B.
 * A is overwritten; T (n x n) and work (n x nrhs) are scratch. */
static int ls_qr(int m, int n, int nrhs, double *A, int lda, double *B, int ldb, double *T,
                 double *work)
{
    lapack_int info = LAPACKE_dgeqrt3_work(LAPACK_COL_MAJOR, m, n, A, lda, T, n);
    if (info == 0)
        info = LAPACKE_dgemqrt_work(LAPACK_COL_MAJOR, 'L', 'T', m, nrhs, n, n, A, lda, T, n, B,
                                    ldb, work);
    if (info == 0)
        info = LAPACKE_dtrtrs_work(LAPACK_COL_MAJOR, 'U', 'N', 'N', n, nrhs, A, lda, B, ldb);
    return (int)info;
}

static void vf_free(vf_work *w)
{
    free(w->s);
    free(w->Phi);
    free(w->pnew);
    free(w->pbest);
    free(w->Hf);
    free(w->WH);
    free(w->wk);
    free(w->M);
    free(w->X);
    free(w->V);
    free(w->Tv);
    free(w->Tq);
    free(w->work);
    free(w->AA);
    free(w->AA0);
    free(w->bb);
    free(w->scale);
    free(w->Z);
    free(w->wr);
    free(w->wi);
    free(w->bvec);
    free(w->kind);
    free(w->units);
    free(w->ework);
    free(w->tw);
    free(w->esse);
    free(w->einfo);
    free(w->gblock);
}

static gfst_status vf_alloc(vf_work *w, int K, int N, int Ne, int strict, int common, int nth,
                            const double *f_hz, const double complex *H, const double *W,
                            gfst_err *err)
{
    memset(w, 0, sizeof *w);
    w->nth = nth;
    w->K = K;
    w->N = N;
    w->Ne = Ne;
    w->Nc = N + !strict;
    w->ncol = w->Nc + N + 1;
    size_t rows = (size_t)Ne * (N + 1) + 1, ncolM = (size_t)(w->ncol > w->Nc + Ne ? w->ncol : w->Nc + Ne);
    w->s = malloc((size_t)K * sizeof *w->s);
    w->Phi = malloc((size_t)K * N * sizeof *w->Phi);
    w->pnew = malloc((size_t)N * sizeof *w->pnew);
    w->pbest = malloc((size_t)N * sizeof *w->pbest);
    w->Hf = malloc((size_t)Ne * K * sizeof *w->Hf);
    w->WH = malloc((size_t)Ne * K * sizeof *w->WH);
    w->wk = malloc((size_t)K * sizeof *w->wk);
    w->M = malloc((size_t)2 * K * ncolM * sizeof *w->M);
    w->Tq = malloc((size_t)w->ncol * w->ncol * sizeof *w->Tq);
    w->AA = malloc(rows * (N + 1) * sizeof *w->AA);
    w->AA0 = malloc(rows * (N + 1) * sizeof *w->AA0);
    w->bb = malloc(rows * sizeof *w->bb);
    w->scale = malloc(((size_t)N + 1 + ncolM) * sizeof *w->scale);
    w->Z = malloc((size_t)N * N * sizeof *w->Z);
    w->wr = malloc((size_t)N * sizeof *w->wr);
    w->wi = malloc((size_t)N * sizeof *w->wi);
    w->bvec = malloc((size_t)N * sizeof *w->bvec);
    w->kind = malloc((size_t)N * sizeof *w->kind);
    w->units = malloc((size_t)N * sizeof *w->units);
    if (!w->s || !w->Phi || !w->pnew || !w->pbest || !w->Hf || !w->WH || !w->wk || !w->M || !w->Tq || !w->AA || !w->AA0 || !w->bb ||
        !w->scale || !w->Z || !w->wr || !w->wi || !w->bvec || !w->kind || !w->units) {
        vf_free(w);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for a fit of order %d", N);
    }
    for (int k = 0; k < K; k++)
        w->s[k] = I * 2.0 * M_PI * f_hz[k];
    /* The weighted data, fixed over the iterations: WH(:, e) = W h_e, entry by entry. */
    w->hn2 = 0.0;
    for (int e = 0; e < Ne; e++)
        for (int k = 0; k < K; k++) {
            double complex wh = (W ? W[e + (size_t)Ne * k] : 1.0) * H[e + (size_t)Ne * k];
            w->WH[k + (size_t)K * e] = wh;
            w->hn2 += creal(wh * conj(wh));
        }
    w->unitw = 1;
    for (int k = 0; k < K; k++) {
        w->wk[k] = W ? W[(size_t)Ne * k] : 1.0;
        w->unitw = w->unitw && w->wk[k] == 1.0;
    }
    /* scratch of ls_qr's dgemqrt: (columns of Q) x (right-hand sides, at most Ne) */
    w->lwork = (lapack_int)w->ncol * Ne;
    if (common) {
        /* the QR route's sigma columns, or sigma_gram's slices of blocks */
        w->X = malloc((size_t)2 * K * Ne * (N + 1) * sizeof *w->X);
        w->V = malloc((size_t)2 * K * w->Nc * sizeof *w->V);
        w->Tv = malloc((size_t)w->Nc * w->Nc * sizeof *w->Tv);
        /* one block for the normal-equation route's arrays */
        size_t N1 = (size_t)N + 1, K2 = 2 * (size_t)K, nc = (size_t)w->Nc;
        size_t nd = K2 * nc + nc * Ne * N1 + 2 * N1 * N1 + K2 * Ne + nc * Ne +
                    5 * N1 + K + K2 * N1 + K2 * Ne + 2 * K2 + K + (size_t)K * 2 * N +
                    (size_t)K * 2 * (Ne + 2) + (size_t)2 * (Ne + 2) * 2 * N + 3 * nc * nc;
        size_t nzc = (size_t)K * (Ne + 2) + (Ne + 2) + 2 * (size_t)N + N1 * N1 + (size_t)N * N;
        w->gblock = malloc(nzc * sizeof(double complex) + nd * sizeof(double));
        if (!w->X || !w->V || !w->Tv || !w->gblock) {
            vf_free(w);
            return gfst_fail(err, GFST_ENOMEM, "", "out of memory for a fit of order %d", N);
        }
        w->Hv = w->gblock; /* the complex arrays first: alignment */
        w->c0 = w->Hv + (size_t)K * (Ne + 2);
        w->c12 = w->c0 + (Ne + 2);
        w->Gam = w->c12 + 2 * (size_t)N;
        w->invd = w->Gam + N1 * N1;
        w->Q1 = (double *)(w->invd + (size_t)N * N);
        w->Tall = w->Q1 + K2 * nc;
        w->Nm = w->Tall + nc * Ne * N1;
        w->Ns = w->Nm + N1 * N1;
        w->Zr = w->Ns + N1 * N1;
        w->Zt = w->Zr + K2 * Ne;
        w->gs = w->Zt + nc * Ne;
        w->rr = w->gs + N1;
        w->gv = w->rr + N1;
        w->yv = w->gv + N1;
        w->dy = w->yv + N1;
        w->somega = w->dy + N1;
        w->Phis = w->somega + K;
        w->whs = w->Phis + K2 * N1;
        w->ua = w->whs + K2 * Ne;
        w->om = w->ua + 2 * K2;
        w->Ps = w->om + K;
        w->Hs = w->Ps + (size_t)K * 2 * N;
        w->Mc = w->Hs + (size_t)K * 2 * (Ne + 2);
        w->GA = w->Mc + (size_t)2 * (Ne + 2) * 2 * N;
        w->Ri = w->GA + nc * nc;
        w->R2 = w->Ri + nc * nc;
        for (int k = 0; k < K; k++)
            w->om[k] = 2.0 * M_PI * f_hz[k];
        for (int e = 0; e < Ne; e++)
            for (int k = 0; k < K; k++) {
                w->whs[IDX(k, e, K2)] = creal(w->WH[k + (size_t)K * e]);
                w->whs[IDX(K + k, e, K2)] = cimag(w->WH[k + (size_t)K * e]);
            }
        for (int k = 0; k < K; k++) {
            double a = 0.0;
            for (int e = 0; e < Ne; e++)
                a += creal(w->WH[k + (size_t)K * e] * conj(w->WH[k + (size_t)K * e]));
            w->somega[k] = sqrt(a);
        }
        /* the weights of sigma_gram's Cauchy sums: w w h_e (A1' X_e), sum_e |w h_e|^2
         * (sum_e X_e' X_e) and w^2 (A1' A1), and their plain sums */
        for (int e = 0; e < Ne + 2; e++) {
            double complex acc = 0.0;
            for (int k = 0; k < K; k++) {
                double complex v = e < Ne    ? w->wk[k] * w->WH[k + (size_t)K * e]
                                   : e == Ne ? w->somega[k] * w->somega[k]
                                             : w->wk[k] * w->wk[k];
                w->Hv[k + (size_t)K * e] = v;
                w->Hs[k + (size_t)K * e] = creal(v);
                w->Hs[k + (size_t)K * (Ne + 2 + e)] = cimag(v);
                acc += v;
            }
            w->c0[e] = acc;
        }
        w->dsmax = 0.0;
        for (int k = 1; k < K; k++)
            w->dsmax = fmax(w->dsmax, 2.0 * M_PI * (f_hz[k] - f_hz[k - 1]));
    }
    /* per thread: with common weights two Nc x (N + 1) products and dgeqrt's T and work,
     * 4 x (N + 1) each; else an entry's 2K x ncol matrix and its T.  Slices of whole
     * cache lines, so every thread's scratch is aligned alike. */
    w->tws = common ? (size_t)(N + 1) * (2 * w->Nc + 8)
                    : (size_t)w->ncol * (2 * (size_t)K + w->ncol);
    w->tws = (w->tws + 7) & ~(size_t)7;
    w->tw = aligned_alloc(64, (size_t)nth * w->tws * sizeof *w->tw);
    w->esse = malloc((size_t)Ne * sizeof *w->esse);
    w->einfo = malloc((size_t)Ne * sizeof *w->einfo);
    w->work = malloc((size_t)w->lwork * sizeof *w->work);
    double q = 0.0;
    if (LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', N, w->Z, N, w->wr, w->wi, NULL, 1, NULL, 1,
                           &q, -1) == 0 && q >= 1.0)
        w->elwork = (lapack_int)q;
    else
        w->elwork = 4 * (lapack_int)N; /* dgeev's documented minimum without vectors: 3N */
    w->ework = malloc((size_t)w->elwork * sizeof *w->ework);
    if (!w->work || !w->ework || !w->tw || !w->esse || !w->einfo) {
        vf_free(w);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for a fit of order %d", N);
    }
    return GFST_OK;
}

/* -a b into (re, im), by the textbook product: the operands are finite, so C's
 * Inf/NaN recovery of complex multiplication (Annex G) is not needed here. */
static inline void neg_cmul(double complex a, double complex b, double *re, double *im)
{
    double ar = creal(a), ai = cimag(a), br = creal(b), bi = cimag(b);
    *re = ai * bi - ar * br;
    *im = -(ar * bi + ai * br);
}

/* After the entries' QRs: the first failure, or *sse = the sum of the entries' errors
 * (in entry order, whatever thread computed each). */
static gfst_status r22_sum(const vf_work *w, double *sse, gfst_err *err)
{
    double acc = 0.0;
    for (int e = 0; e < w->Ne; e++) {
        if (w->einfo[e] != 0)
            return gfst_fail(err, GFST_ELAPACK, "H", "the QR of entry %d failed (info %d)", e + 1,
                             w->einfo[e]);
        acc += w->esse[e];
    }
    *sse = acc;
    return GFST_OK;
}

/* The per-entry QR of Deschrijver et al. (2008): for each entry e, QR of
 * [Phi_w, 1_w, -diag(w h_e) [Phi, 1]] (real and imaginary rows) keeps only the block
 * R22 of the sigma unknowns, stacked into w->AA.  The last column of R22_e holds the
 * part of w h_e outside the residue columns, so *sse = sum_e |R22_e(:, end)|^2 is the
 * weighted squared error of the residue fit with the same poles. */
static gfst_status r22_per_entry(vf_work *w, const double *W, double *sse, gfst_err *err)
{
    const int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, ncol = w->ncol, N1 = N + 1, K2 = 2 * K;
    const int rows = Ne * N1 + 1;
#pragma omp parallel for num_threads(w->nth) if (w->nth > 1) schedule(dynamic, 1)
    for (int e = 0; e < Ne; e++) {
#ifdef _OPENMP
        double *M = w->tw + w->tws * (size_t)omp_get_thread_num();
#else
        double *M = w->tw;
#endif
        double *Tq = M + (size_t)K2 * ncol;
        const double complex *wh = w->WH + (size_t)K * e;
        for (int n = 0; n < N; n++) {
            const double complex *ph = w->Phi + (size_t)K * n;
            double *vr = M + IDX(0, n, K2), *ur = M + IDX(0, Nc + n, K2);
            for (int k = 0; k < K; k++) {
                double wk = W[e + (size_t)Ne * k];
                vr[k] = wk * creal(ph[k]);
                vr[K + k] = wk * cimag(ph[k]);
                neg_cmul(wh[k], ph[k], ur + k, ur + K + k);
            }
        }
        double *one = M + IDX(0, N, K2), *hr = M + IDX(0, Nc + N, K2);
        for (int k = 0; k < K; k++) {
            if (Nc > N) {
                one[k] = W[e + (size_t)Ne * k];
                one[K + k] = 0.0;
            }
            hr[k] = -creal(wh[k]);
            hr[K + k] = -cimag(wh[k]);
        }
        lapack_int info = LAPACKE_dgeqrt3_work(LAPACK_COL_MAJOR, K2, ncol, M, K2, Tq, ncol);
        w->einfo[e] = (int)info;
        double acc = 0.0;
        if (info == 0) {
            for (int c = 0; c < N1; c++)
                for (int r = 0; r <= c; r++)
                    w->AA[IDX(e * N1 + r, c, rows)] = M[IDX(Nc + r, Nc + c, K2)];
            for (int r = 0; r <= N; r++)
                acc += M[IDX(Nc + r, Nc + N, K2)] * M[IDX(Nc + r, Nc + N, K2)];
        }
        w->esse[e] = acc;
    }
    return r22_sum(w, sse, err);
}

/* With common weights: the QR (dgeqrt3) of the residue columns A1 = [Phi_w, 1_w] (real
 * and imaginary rows) into w->M (R1 above the diagonal, the reflectors below), T (Nc x Nc,
 * upper triangular) in w->Tv, and with full_v the reflectors written out in full,
 * Q = I - V T V' with V (2K x Nc) unit lower trapezoidal in w->V,
 * so that products with Q are plain dgemm (no OpenBLAS buffer, whose lock threads would
 * contend for in dgemqrt's dtrmm).  Returns LAPACK's info. */
static int residue_reflectors(vf_work *w, int full_v)
{
    const int K = w->K, N = w->N, Nc = w->Nc, K2 = 2 * K;
    double *A1 = w->M;
    for (int n = 0; n < N; n++) {
        const double complex *ph = w->Phi + (size_t)K * n;
        double *vr = A1 + IDX(0, n, K2);
        for (int k = 0; k < K; k++) {
            vr[k] = w->wk[k] * creal(ph[k]);
            vr[K + k] = w->wk[k] * cimag(ph[k]);
        }
    }
    if (Nc > N)
        for (int k = 0; k < K; k++) {
            A1[IDX(k, N, K2)] = w->wk[k];
            A1[IDX(K + k, N, K2)] = 0.0;
        }
    lapack_int info = LAPACKE_dgeqrt3_work(LAPACK_COL_MAJOR, K2, Nc, A1, K2, w->Tv, Nc);
    for (int j = 0; j < Nc; j++)
        for (int i = j + 1; i < Nc; i++)
            w->Tv[IDX(i, j, Nc)] = 0.0;
    for (int j = 0; j < Nc && full_v; j++) {
        double *v = w->V + IDX(0, j, K2);
        for (int i = 0; i < j; i++)
            v[i] = 0.0;
        v[j] = 1.0;
        memcpy(v + j + 1, A1 + IDX(j + 1, j, K2), (size_t)(K2 - j - 1) * sizeof *v);
    }
    return (int)info;
}

/* Entry e's sigma columns X_e = -diag(w h_e) [Phi, 1] (real and imaginary rows) into
 * columns e (N + 1) .. of w->X. */
static void sigma_columns(vf_work *w, int e)
{
    const int K = w->K, N = w->N, N1 = N + 1, K2 = 2 * K;
    const double complex *wh = w->WH + (size_t)K * e;
    for (int n = 0; n < N; n++) {
        const double complex *ph = w->Phi + (size_t)K * n;
        double *ur = w->X + IDX(0, e * N1 + n, K2);
        for (int k = 0; k < K; k++)
            neg_cmul(wh[k], ph[k], ur + k, ur + K + k);
    }
    double *hr = w->X + IDX(0, e * N1 + N, K2);
    for (int k = 0; k < K; k++) {
        hr[k] = -creal(wh[k]);
        hr[K + k] = -cimag(wh[k]);
    }
}

/* The same R22 blocks when the weights are common to all entries: the residue columns
 * [Phi_w, 1_w] are then the same for every entry, so their Householder reflectors are
 * computed once (dgeqrt3) and applied to each entry's sigma columns (dgemqrt); each entry
 * then needs only the QR of its trailing (2K - Nc) x (N + 1) block.  Mathematically the
 * per-entry QR above, at a fraction of the work.  The entries are shared out over the
 * OpenMP threads, each entry by the same calls on the same data whatever thread runs it,
 * so the result does not depend on the thread count. */
static gfst_status r22_common(vf_work *w, double *sse, gfst_err *err)
{
    const int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, N1 = N + 1, K2 = 2 * K;
    const int rows = Ne * N1 + 1;
    double *X = w->X;
    lapack_int info1 = 0;
#pragma omp parallel num_threads(w->nth) if (w->nth > 1)
    {
#pragma omp single nowait
        info1 = residue_reflectors(w, 1);
#pragma omp for schedule(dynamic, 1) nowait
        for (int e = 0; e < Ne; e++)
            sigma_columns(w, e);
#pragma omp barrier
#ifdef _OPENMP
        double *tw = w->tw + w->tws * (size_t)omp_get_thread_num();
#else
        double *tw = w->tw;
#endif
        double *w1 = tw, *w2 = w1 + (size_t)Nc * N1, *tt = w2 + (size_t)Nc * N1,
               *wt = tt + (size_t)4 * N1;
#pragma omp for schedule(dynamic, 1)
        for (int e = 0; e < Ne; e++) {
            double *Xe = X + IDX(0, e * N1, K2), *T = Xe + Nc;
            lapack_int info = info1;
            if (info == 0) {
                /* X_e <- Q' X_e = X_e - V (T' (V' X_e)) */
                cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, Nc, N1, K2, 1.0, w->V, K2,
                            Xe, K2, 0.0, w1, Nc);
                cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, Nc, N1, Nc, 1.0, w->Tv, Nc,
                            w1, Nc, 0.0, w2, Nc);
                cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2, N1, Nc, -1.0, w->V,
                            K2, w2, Nc, 1.0, Xe, K2);
            }
            /* blocked QR, R only (blocks of 4 columns measured fastest for these narrow
             * blocks, ahead of the recursive dgeqrt3) */
            int bs = N1 < 4 ? N1 : 4;
            if (info == 0)
                info = LAPACKE_dgeqrt_work(LAPACK_COL_MAJOR, K2 - Nc, N1, bs, T, K2, tt, bs, wt);
            w->einfo[e] = (int)info;
            double acc = 0.0;
            if (info == 0) {
                for (int c = 0; c < N1; c++)
                    for (int r = 0; r <= c; r++)
                        w->AA[IDX(e * N1 + r, c, rows)] = T[IDX(r, c, K2)];
                for (int r = 0; r <= N; r++)
                    acc += T[IDX(r, N, K2)] * T[IDX(r, N, K2)];
            }
            w->esse[e] = acc;
        }
    }
    return r22_sum(w, sse, err);
}

/* The (N + 1) x (N + 1) products Gamma = [Phi, 1]^H diag(v) [Phi, 1] for the Ne + 2
 * weight vectors v of w->Hv, in closed form from Cauchy sums instead of K-term sums
 * for each of the (N + 1)^2 entries.  With psi_n = 1/(s - p_n) and s = i omega,
 * conj(psi_a) psi_b = (psi_b - 1/(s + conj p_a)) / -(p_b + conj p_a), so
 *     Gamma_psi(a, b) = (c(-conj p_a) - c(p_b)) / (p_b + conj p_a),
 *     Gamma_psi(a, N) = -c(-conj p_a),  Gamma_psi(N, b) = c(p_b),  Gamma_psi(N, N) = c0
 * with c(z) = sum_k v_k / (s_k - z): one complex product (Ne + 2) x K x 2N.  The
 * difference loses about eps ln(band / sigma) dw / sigma for a pole at sigma from the
 * axis (dw the frequency step): where |p_b + conj p_a| < VF_CAUCHY_MIN dw the entry is
 * summed directly.  The real
 * basis is Phi = Psi B (B: 1 for a real pole, [1 i; 1 -i] for a pair).  Out: w->Tall
 * (Nc x Ne (N + 1)) = A1' X_e = -Re(B^H Gamma_psi(v_e) B) (rows of the residue
 * columns), the upper triangle of w->Nm = sum_e X_e' X_e = Re(B^H Gamma_psi(v_Ne) B)
 * and that of w->GA = A1' A1 (v = w^2, the residue columns). */
static void cauchy_grams(vf_work *w, const double complex *p)
{
    const int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, N1 = N + 1, N2 = 2 * N, E1 = Ne + 2,
              E2 = 2 * E1;
    /* psi_n = 1/(i om - p_n) = (-pr - i (om - pi)) / (pr^2 + (om - pi)^2): real parts in
     * columns 0..N-1 of Ps, imaginary parts in N..2N-1 */
    double *Ps = w->Ps;
    for (int n = 0; n < N; n++) {
        double *cr = Ps + IDX(0, n, K), *ci = Ps + IDX(0, N + n, K);
        const double *om = w->om;
        double pr = creal(p[n]), pi = cimag(p[n]);
#pragma omp simd
        for (int k = 0; k < K; k++) {
            double y = om[k] - pi, d = pr * pr + y * y;
            cr[k] = -pr / d;
            ci[k] = -y / d;
        }
    }
    /* 1 / (p_b + conj p_a), or 0 where the closed form would cancel (summed directly) */
    double complex *inv = w->invd;
    for (int b = 0; b < N; b++)
        for (int a = 0; a < N; a++) {
            double complex d = p[b] + conj(p[a]);
            double dr = creal(d), di = cimag(d), m2 = dr * dr + di * di;
            inv[IDX(a, b, N)] = m2 > VF_CAUCHY_MIN * VF_CAUCHY_MIN * w->dsmax * w->dsmax
                                    ? (dr - I * di) / m2 : 0.0;
        }
    /* c(p_n) = sum v psi_n and c(-conj p_n) = -sum v conj(psi_n) (1/(s + conj p) =
     * -conj(psi) on the axis) from the four real sums of [vr vi]' [psr psi]: one real
     * product of half the work of the complex one */
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, E2, N2, K, 1.0, w->Hs, K, Ps, K, 0.0,
                w->Mc, E2);
    /* the assembly in real arithmetic (split parts: no complex-multiply NaN branches) */
    double *Gr = (double *)w->Gam, *Gi = Gr + (size_t)N1 * N1;
    double *c1r = (double *)w->c12, *c1i = c1r + N, *c2r = c1i + N, *c2i = c2r + N;
    const double *ir = (const double *)inv; /* interleaved: ir[2 m], ir[2 m + 1] */
    for (int e = 0; e < E1; e++) {
        /* c1 = c(p_n), c2 = c(-conj p_n) */
        for (int n = 0; n < N; n++) {
            double A = w->Mc[IDX(e, n, E2)], B = w->Mc[IDX(E1 + e, N + n, E2)],
                   C = w->Mc[IDX(e, N + n, E2)], D = w->Mc[IDX(E1 + e, n, E2)];
            c1r[n] = A - B;
            c1i[n] = C + D;
            c2r[n] = -(A + B);
            c2i[n] = C - D;
        }
        for (int b = 0; b < N; b++) {
            for (int a = 0; a < N; a++) {
                size_t m = IDX(a, b, N);
                double yr = ir[2 * m], yi = ir[2 * m + 1];
                if (yr != 0.0 || yi != 0.0) {
                    double xr = c2r[a] - c1r[b], xi = c2i[a] - c1i[b];
                    Gr[IDX(a, b, N1)] = xr * yr - xi * yi;
                    Gi[IDX(a, b, N1)] = xr * yi + xi * yr;
                } else {
                    const double *ar = Ps + IDX(0, a, K), *ai = Ps + IDX(0, N + a, K),
                                 *br = Ps + IDX(0, b, K), *bi = Ps + IDX(0, N + b, K);
                    const double complex *v = w->Hv + (size_t)K * e;
                    double complex acc = 0.0;
                    for (int k = 0; k < K; k++)
                        acc += (ar[k] - I * ai[k]) * v[k] * (br[k] + I * bi[k]);
                    Gr[IDX(a, b, N1)] = creal(acc);
                    Gi[IDX(a, b, N1)] = cimag(acc);
                }
            }
            Gr[IDX(N, b, N1)] = c1r[b];
            Gi[IDX(N, b, N1)] = c1i[b];
        }
        for (int a = 0; a < N; a++) {
            Gr[IDX(a, N, N1)] = -c2r[a];
            Gi[IDX(a, N, N1)] = -c2i[a];
        }
        Gr[IDX(N, N, N1)] = creal(w->c0[e]);
        Gi[IDX(N, N, N1)] = cimag(w->c0[e]);
        /* G B (columns: g1 + g2, i (g1 - g2)), then B^H G (rows: g1 + g2, -i (g1 - g2)) */
        for (int n = 0; n < N; n++)
            if (w->kind[n] == 1)
                for (int r = 0; r < N1; r++) {
                    size_t i1 = IDX(r, n, N1), i2 = IDX(r, n + 1, N1);
                    double ar = Gr[i1], ai = Gi[i1], br = Gr[i2], bi = Gi[i2];
                    Gr[i1] = ar + br;
                    Gi[i1] = ai + bi;
                    Gr[i2] = bi - ai;
                    Gi[i2] = ar - br;
                }
        for (int n = 0; n < N; n++)
            if (w->kind[n] == 1)
                for (int c = 0; c < N1; c++) {
                    size_t i1 = IDX(n, c, N1), i2 = IDX(n + 1, c, N1);
                    double ar = Gr[i1], ai = Gi[i1], br = Gr[i2], bi = Gi[i2];
                    Gr[i1] = ar + br;
                    Gi[i1] = ai + bi;
                    Gr[i2] = ai - bi;
                    Gi[i2] = br - ar;
                }
        if (e < Ne) {
            for (int c = 0; c < N1; c++)
                for (int r = 0; r < Nc; r++)
                    w->Tall[IDX(r, e * N1 + c, Nc)] = -Gr[IDX(r, c, N1)];
        } else if (e == Ne) {
            for (int c = 0; c < N1; c++)
                for (int r = 0; r <= c; r++)
                    w->Nm[IDX(r, c, N1)] = Gr[IDX(r, c, N1)];
        } else {
            for (int c = 0; c < Nc; c++)
                for (int r = 0; r < Nc; r++)
                    w->GA[IDX(r, c, Nc)] = r <= c ? Gr[IDX(r, c, N1)] : 0.0;
        }
    }
}

/* S x for the normal-equation route: w->Zr(:, e) = P X_e x (P = I - Q1 Q1', the
 * projection off the residue columns), with X_e x = -w h_e u, u = [Phi, 1] x. */
static void sigma_apply(vf_work *w, const double *x)
{
    const int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, K2 = 2 * K;
    const double *ur = w->ua, *ui = w->ua + K;
    cblas_dgemv(CblasColMajor, CblasNoTrans, K2, N + 1, 1.0, w->Phis, K2, x, 1, 0.0, w->ua, 1);
    for (int e = 0; e < Ne; e++) {
        const double *hr = w->whs + IDX(0, e, K2), *hi = hr + K;
        double *zr = w->Zr + IDX(0, e, K2), *zi = zr + K;
        #pragma omp simd
        for (int k = 0; k < K; k++) {
            zr[k] = hi[k] * ui[k] - hr[k] * ur[k];
            zi[k] = -(hr[k] * ui[k] + hi[k] * ur[k]);
        }
    }
    /* Q1' (X_e x) itself, not T_e x: the residual must not inherit T's rounding */
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, Nc, Ne, K2, 1.0, w->Q1, K2, w->Zr, K2,
                0.0, w->Zt, Nc);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2, Ne, Nc, -1.0, w->Q1, K2, w->Zt,
                Nc, 1.0, w->Zr, K2);
}

/* g = sum_e X_e' z_e for z_e = w->Zr(:, e): -[Phi, 1]' (sum_e conj(w h_e) z_e) in real
 * and imaginary rows. */
static void sigma_adjoint(vf_work *w, double *g)
{
    const int K = w->K, N = w->N, Ne = w->Ne, K2 = 2 * K;
    double *ar = w->ua + K2, *ai = ar + K;
    memset(ar, 0, (size_t)K2 * sizeof *ar);
    for (int e = 0; e < Ne; e++) {
        const double *hr = w->whs + IDX(0, e, K2), *hi = hr + K;
        const double *zr = w->Zr + IDX(0, e, K2), *zi = zr + K;
        #pragma omp simd
        for (int k = 0; k < K; k++) {
            ar[k] += hr[k] * zr[k] + hi[k] * zi[k];
            ai[k] += hr[k] * zi[k] - hi[k] * zr[k];
        }
    }
    cblas_dgemv(CblasColMajor, CblasTrans, K2, N + 1, -1.0, w->Phis, K2, ar, 1, 0.0, g, 1);
}

/* Q1 R1 = A1, A1 = [Phi_w, 1_w] the residue columns (2K x Nc), for sigma_gram: Q1 into
 * w->Q1, R1^-1 into w->Ri.  By CholeskyQR2 (Yamamoto et al. 2015) from the Gram A1' A1
 * of cauchy_grams: R from its Cholesky factor, Q = A1 R^-1, repeated once on Q, which
 * makes Q1 orthonormal to rounding while A1 is far from rank deficient (the first Q
 * orthonormal within VF_CHOLQR_DEV; columns of partial fractions have condition
 * numbers in the tens to thousands).  Otherwise, or if a Cholesky fails, by Householder
 * (residue_reflectors).  Returns nonzero only if both fail. */
static int residue_basis(vf_work *w)
{
    const int K = w->K, Nc = w->Nc, K2 = 2 * K;
    double *Q = w->Q1, *Ri = w->Ri, *R2 = w->R2;
    memcpy(Ri, w->GA, (size_t)Nc * Nc * sizeof *Ri);
    int ok = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', Nc, Ri, Nc) == 0 &&
             LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', Nc, Ri, Nc) == 0;
    if (ok) {
        /* Q = A1 R^-1 (A1 = [Phi, 1] itself with uniform weights) */
        if (w->unitw) {
            for (int j = 0; j < Nc; j++)
                for (int i = j + 1; i < Nc; i++)
                    Ri[IDX(i, j, Nc)] = 0.0;
            cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2, Nc, Nc, 1.0, w->Phis, K2, Ri,
                        Nc, 0.0, Q, K2);
        } else {
            for (int n = 0; n < Nc; n++) {
                const double *b = w->Phis + IDX(0, n, K2);
                double *q = Q + IDX(0, n, K2);
                for (int k = 0; k < K; k++) {
                    q[k] = w->wk[k] * b[k];
                    q[K + k] = w->wk[k] * b[K + k];
                }
            }
            cblas_dtrmm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, K2, Nc,
                        1.0, Ri, Nc, Q, K2);
        }
        /* once more on Q: R2 = chol(Q' Q), Q1 = Q R2^-1, R1^-1 = R^-1 R2^-1 */
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, Nc, Nc, K2, 1.0, Q, K2, Q, K2, 0.0, R2,
                    Nc);
        /* the first pass must have left Q near orthonormal (the Gram's conditioning) */
        double dev = 0.0;
        for (int j = 0; j < Nc; j++)
            for (int i = 0; i < Nc; i++) {
                dev = fmax(dev, fabs(R2[IDX(i, j, Nc)] - (i == j)));
                if (i > j)
                    R2[IDX(i, j, Nc)] = 0.0;
            }
        ok = dev < VF_CHOLQR_DEV && LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', Nc, R2, Nc) == 0 &&
             LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', Nc, R2, Nc) == 0;
        if (ok) {
            cblas_dtrmm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, K2, Nc,
                        1.0, R2, Nc, Q, K2);
            cblas_dtrmm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, Nc, Nc,
                        1.0, R2, Nc, Ri, Nc);
            return 0;
        }
    }
    /* Householder: Q1 = the first Nc columns of I - V T V' = E - V (T V1'), V = [V1; V2]
     * the reflectors below the diagonal of w->M (V1 unit lower triangular) */
    if (residue_reflectors(w, 0) != 0)
        return 1;
    const double *A1 = w->M;
    double *TV = R2; /* Nc x Nc scratch */
    for (int j = 0; j < Nc; j++)
        memcpy(TV + IDX(0, j, Nc), w->Tv + IDX(0, j, Nc), (size_t)Nc * sizeof *TV);
    cblas_dtrmm(CblasColMajor, CblasRight, CblasLower, CblasTrans, CblasUnit, Nc, Nc, 1.0, A1, K2,
                TV, Nc);
    for (int j = 0; j < Nc; j++)
        memcpy(Q + IDX(0, j, K2), TV + IDX(0, j, Nc), (size_t)Nc * sizeof *TV);
    cblas_dtrmm(CblasColMajor, CblasLeft, CblasLower, CblasNoTrans, CblasUnit, Nc, Nc, -1.0, A1, K2,
                Q, K2);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2 - Nc, Nc, Nc, -1.0, A1 + Nc, K2, TV,
                Nc, 0.0, Q + Nc, K2);
    for (int j = 0; j < Nc; j++)
        Q[IDX(j, j, K2)] += 1.0;
    for (int j = 0; j < Nc; j++)
        for (int i = 0; i < Nc; i++)
            Ri[IDX(i, j, Nc)] = i <= j ? A1[IDX(i, j, K2)] : 0.0;
    return LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', Nc, Ri, Nc) != 0;
}

/* The relaxed sigma step by the normal equations of the stacked blocks, for common
 * weights: sum_e R22_e' R22_e = sum_e X_e' P X_e = G - sum_e T_e' T_e with
 * G = sum_e X_e' X_e = Re([Phi, 1]^H diag(sum_e |w h_e|^2) [Phi, 1]) and
 * T_e = Q1' X_e = R1^-T A1' X_e, the Gram-type products G and A1' X_e in closed form
 * from Cauchy sums (cauchy_grams: O(K N Ne) work instead of O(K N^2 Ne)) and Q1 R1 = A1
 * by residue_basis.  The normal equations lose accuracy (they square the condition
 * number, and G - T'T cancels), so the solution is refined with residuals computed
 * through P = I - Q1 Q1' itself (corrected semi-normal equations, Bjorck 1996, section
 * 6.6.5) until the correction is below VF_REFINE_TOL: the least-squares solution of the
 * QR route to its accuracy.  Returns 0 with ct (N) and *dt, or 1 when this route does
 * not apply (a Cholesky fails, the refinement stalls above VF_REFINE_ACCEPT, or d~ is
 * degenerate): the caller then takes the QR route.  *sse as r22_common's, from
 * explicit residuals. */
static int sigma_gram(vf_work *w, const double complex *p, double *sse, double *ct, double *dt)
{
    const int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, N1 = N + 1, K2 = 2 * K;
    const int NN = Ne * N1;
    for (int n = 0; n <= N; n++) {
        const double complex *ph = w->Phi + (size_t)K * n;
        double *b = w->Phis + IDX(0, n, K2);
        for (int k = 0; k < K; k++) {
            b[k] = n < N ? creal(ph[k]) : 1.0;
            b[K + k] = n < N ? cimag(ph[k]) : 0.0;
        }
    }
    /* A1' X_e (in Tall), sum_e X_e' X_e (in Nm) and A1' A1 (in GA) from Cauchy sums */
    cauchy_grams(w, p);
    /* Q1 R1 = A1, and R1^-1 in w->Ri */
    if (residue_basis(w) != 0)
        return 1;
    /* T_e = Q1' X_e = R1^-T A1' X_e (R1^-1 written out: a product beats a triangular
     * solve for this small triangle) */
    memcpy(w->X, w->Tall, (size_t)Nc * NN * sizeof *w->X);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, Nc, NN, Nc, 1.0, w->Ri, Nc, w->X, Nc, 0.0,
                w->Tall, Nc);
    /* residue-fit errors P w h_e, explicitly (no cancellation) */
    for (int e = 0; e < Ne; e++) {
        for (int k = 0; k < K2; k++)
            w->Zr[IDX(k, e, K2)] = -w->whs[IDX(k, e, K2)];
        memcpy(w->Zt + IDX(0, e, Nc), w->Tall + IDX(0, e * N1 + N, Nc), (size_t)Nc * sizeof *w->Zt);
    }
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2, Ne, Nc, -1.0, w->Q1, K2, w->Zt, Nc,
                1.0, w->Zr, K2);
    *sse = cblas_ddot(K2 * Ne, w->Zr, 1, w->Zr, 1);
    /* G (from cauchy_grams, in Nm), minus T_e' T_e */
    for (int e = 0; e < Ne; e++)
        cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, N1, Nc, -1.0, w->Tall + IDX(0, e * N1, Nc),
                    Nc, 1.0, w->Nm, N1);
    /* the relaxation row, as in vf_relocate's QR route */
    double scl = sqrt(w->hn2) / K, bK = scl * K;
    for (int n = 0; n < N; n++) {
        double sum = 0.0;
        for (int k = 0; k < K; k++)
            sum += creal(w->Phi[IDX(k, n, K)]);
        w->rr[n] = scl * sum;
    }
    w->rr[N] = bK;
    cblas_dsyr(CblasColMajor, CblasUpper, N1, 1.0, w->rr, 1, w->Nm, N1);
    /* column scaling (the QR route's), Cholesky of the scaled matrix */
    for (int c = 0; c < N1; c++) {
        if (!(w->Nm[IDX(c, c, N1)] > 0.0))
            return 1;
        w->gs[c] = 1.0 / sqrt(w->Nm[IDX(c, c, N1)]);
    }
    for (int j = 0; j < N1; j++)
        for (int i = 0; i <= j; i++)
            w->Ns[IDX(i, j, N1)] = w->gs[i] * w->Nm[IDX(i, j, N1)] * w->gs[j];
    if (LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', N1, w->Ns, N1) != 0)
        return 1;
    for (int c = 0; c < N1; c++)
        w->yv[c] = w->gs[c] * w->rr[c] * bK;
    if (LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', N1, 1, w->Ns, N1, w->yv, N1) != 0)
        return 1;
    /* refinement: y += Ns^-1 D S~' (b - S~ D y), S~ = [S; relaxation row] */
    double step = INFINITY;
    for (int it = 0; it < 6; it++) {
        double prev = step;
        for (int c = 0; c < N1; c++)
            w->gv[c] = w->gs[c] * w->yv[c];
        double rho_r = bK - cblas_ddot(N1, w->rr, 1, w->gv, 1);
        sigma_apply(w, w->gv);
        sigma_adjoint(w, w->dy);
        for (int c = 0; c < N1; c++)
            w->dy[c] = w->gs[c] * (rho_r * w->rr[c] - w->dy[c]);
        if (LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', N1, 1, w->Ns, N1, w->dy, N1) != 0)
            return 1;
        double dmax = 0.0, ymax = 0.0;
        for (int c = 0; c < N1; c++) {
            w->yv[c] += w->dy[c];
            dmax = fmax(dmax, fabs(w->dy[c]));
            ymax = fmax(ymax, fabs(w->yv[c]));
        }
        step = ymax > 0.0 ? dmax / ymax : INFINITY;
        /* done once the correction is below VF_REFINE_TOL, or where the corrections
         * stop shrinking (the least squares' own sensitivity to rounding) */
        if (step <= VF_REFINE_TOL || step > 0.25 * prev)
            break;
    }
    if (!(step <= VF_REFINE_ACCEPT))
        return 1;
    for (int c = 0; c < N1; c++)
        w->gv[c] = w->gs[c] * w->yv[c];
    if (fabs(w->gv[N]) < VF_DTILDE_MIN)
        return 1;
    memcpy(ct, w->gv, (size_t)N * sizeof *ct);
    *dt = w->gv[N];
    return 0;
}

/* One pole relocation (relaxed VF, Gustavsen 2006): the stacked R22 of the entries plus
 * the relaxation row Re sum_k sigma(s_k) = K give sigma = d~ + sum c~ phi, whose zeros
 * are the new poles.  *sse: the weighted squared error of the residue fit with p. */
static gfst_status vf_relocate(vf_work *w, const double *W, double complex *p, double *sse,
                               gfst_err *err)
{
    int K = w->K, N = w->N, Ne = w->Ne, N1 = N + 1;
    int rows = Ne * N1 + 1, rc;
    vf_basis(K, w->s, N, p, w->kind, w->Phi);
    double dt, *ct = w->bb;
    if (w->X && w->gram > 0) {
        if (sigma_gram(w, p, sse, ct, &dt) == 0) {
            w->gram = VF_GRAM_TRIES;
            w->nnormal++;
            goto zeros;
        }
        w->gram--; /* rank deficiency tends to persist: after VF_GRAM_TRIES failures in a
                    * row the QR route only */
    }
    memset(w->AA, 0, (size_t)rows * N1 * sizeof *w->AA);
    if ((rc = w->X ? r22_common(w, sse, err) : r22_per_entry(w, W, sse, err)))
        return rc;
    /* Relaxation row, scaled like the data (Gustavsen 2006). */
    double scl = sqrt(w->hn2) / K;
    for (int n = 0; n < N; n++) {
        double sum = 0.0;
        for (int k = 0; k < K; k++)
            sum += creal(w->Phi[IDX(k, n, K)]);
        w->AA[IDX(rows - 1, n, rows)] = scl * sum;
    }
    w->AA[IDX(rows - 1, N, rows)] = scl * K;
    /* Column scaling for the conditioning of the least squares. */
    for (int c = 0; c < N1; c++) {
        double nrm = sqrt(cblas_ddot(rows, w->AA + IDX(0, c, rows), 1, w->AA + IDX(0, c, rows), 1));
        w->scale[c] = nrm > 0.0 ? 1.0 / nrm : 1.0;
        cblas_dscal(rows, w->scale[c], w->AA + IDX(0, c, rows), 1);
    }
    memcpy(w->AA0, w->AA, (size_t)rows * N1 * sizeof *w->AA);
    memset(w->bb, 0, (size_t)rows * sizeof *w->bb);
    w->bb[rows - 1] = scl * K;
    int info = ls_qr(rows, N1, 1, w->AA, rows, w->bb, rows, w->Tq, w->work);
    if (info != 0)
        return gfst_fail(err, GFST_ESINGULAR, "H", "the sigma least squares is rank deficient");
    dt = w->bb[N] * w->scale[N];
    if (fabs(dt) < VF_DTILDE_MIN) {
        /* Non-relaxed VF (1999): sigma(inf) = d~ = 1, without the relaxation row. */
        int r0 = rows - 1;
        for (int i = 0; i < r0; i++)
            w->bb[i] = -w->AA0[IDX(i, N, rows)] / w->scale[N];
        info = ls_qr(r0, N, 1, w->AA0, rows, w->bb, rows, w->Tq, w->work);
        if (info != 0)
            return gfst_fail(err, GFST_ESINGULAR, "H", "the sigma least squares is rank deficient");
        dt = 1.0;
    }
    for (int n = 0; n < N; n++)
        ct[n] *= w->scale[n];
zeros:
    /* Zeros of sigma: eig(Ap - b c~' / d~). */
    memset(w->Z, 0, (size_t)N * N * sizeof *w->Z);
    vf_pole_blocks(N, p, w->kind, w->Z, N, w->bvec);
    for (int j = 0; j < N; j++)
        for (int i = 0; i < N; i++)
            w->Z[IDX(i, j, N)] -= w->bvec[i] * ct[j] / dt;
    rc = real_eig(N, w->Z, w->wr, w->wi, w->pnew, w->ework, w->elwork, err);
    if (rc)
        return rc;
    for (int n = 0; n < N; n++)
        if (!isfinite(creal(w->pnew[n])) || !isfinite(cimag(w->pnew[n])))
            return gfst_fail(err, GFST_ENOCONV, "H", "the pole relocation gave non-finite poles");
    return GFST_OK;
}

/* Residues and D for fixed poles: weighted linear least squares per entry (one solve with
 * every entry as a right-hand side when the weights are common).  *sse: the weighted
 * squared error sum |W (Hfit - H)|^2, the least-squares residual (rows Nc.. of Q' w h). */
static gfst_status vf_residues(vf_work *w, const double *W, int common, const double complex *p,
                               double complex *res, double *D, double *sse, gfst_err *err)
{
    int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, K2 = 2 * K;
    int nrhs = common ? Ne : 1;
    double *M = w->M, *X = w->M + (size_t)K2 * Nc, acc = 0.0;
    vf_basis(K, w->s, N, p, w->kind, w->Phi);
    for (int e0 = 0; e0 < Ne; e0 += nrhs) {
        for (int n = 0; n < N; n++) {
            const double complex *ph = w->Phi + (size_t)K * n;
            double *vr = M + IDX(0, n, K2);
            for (int k = 0; k < K; k++) {
                double wk = W ? W[e0 + (size_t)Ne * k] : 1.0;
                vr[k] = wk * creal(ph[k]);
                vr[K + k] = wk * cimag(ph[k]);
            }
        }
        if (Nc > N)
            for (int k = 0; k < K; k++) {
                M[IDX(k, N, K2)] = W ? W[e0 + (size_t)Ne * k] : 1.0;
                M[IDX(K + k, N, K2)] = 0.0;
            }
        for (int r = 0; r < nrhs; r++) {
            const double complex *wh = w->WH + (size_t)K * (e0 + r);
            double *xr = X + IDX(0, r, K2);
            for (int k = 0; k < K; k++) {
                xr[k] = creal(wh[k]);
                xr[K + k] = cimag(wh[k]);
            }
        }
        for (int c = 0; c < Nc; c++) {
            double nrm = sqrt(cblas_ddot(K2, M + IDX(0, c, K2), 1, M + IDX(0, c, K2), 1));
            w->scale[c] = nrm > 0.0 ? 1.0 / nrm : 1.0;
            cblas_dscal(K2, w->scale[c], M + IDX(0, c, K2), 1);
        }
        int info = ls_qr(K2, Nc, nrhs, M, K2, X, K2, w->Tq, w->work);
        if (info != 0)
            return gfst_fail(err, GFST_ESINGULAR, "H",
                             "the residue least squares is rank deficient (poles too close?)");
        for (int r = 0; r < nrhs; r++) {
            int e = e0 + r;
            const double *x = X + IDX(0, r, K2);
            for (int n = 0; n < N; n++) {
                double c1 = x[n] * w->scale[n];
                if (w->kind[n] == 0) {
                    res[e + (size_t)Ne * n] = c1;
                } else if (w->kind[n] == 1) {
                    double c2 = x[n + 1] * w->scale[n + 1];
                    res[e + (size_t)Ne * n] = c1 + I * c2;
                    res[e + (size_t)Ne * (n + 1)] = c1 - I * c2;
                }
            }
            D[e] = Nc > N ? x[N] * w->scale[N] : 0.0;
            acc += cblas_ddot(K2 - Nc, x + Nc, 1, x + Nc, 1);
        }
    }
    *sse = acc;
    return GFST_OK;
}

/* Sorts the poles p, finds their residues and D (kept when fresh says res and D already
 * hold those of p and sorting leaves p as it is) and the fitted response in w->Hf. */
static gfst_status vf_final(vf_work *w, int no, int ni, const double *W, int common, int fresh,
                            double complex *p, double complex *res, double *D, const double *f_hz,
                            gfst_err *err)
{
    int N = w->N, rc;
    double sse;
    if ((rc = pole_kinds(N, p, w->kind, "poles", err)))
        return rc;
    memcpy(w->pnew, p, (size_t)N * sizeof *p);
    sort_poles(N, p, w->kind, w->units);
    fresh = fresh && memcmp(w->pnew, p, (size_t)N * sizeof *p) == 0;
    if ((rc = pole_kinds(N, p, w->kind, "poles", err)) ||
        (!fresh && (rc = vf_residues(w, W, common, p, res, D, &sse, err))) ||
        (rc = gfst_tf_eval(no, ni, N, p, res, D, w->K, f_hz, w->Hf, err)))
        return rc;
    return GFST_OK;
}

/* sum |Hf - H|^2, sum |H|^2, max |Hf - H|, max |H|: squared moduli without hypot where
 * nothing overflows or underflows (the usual case), else cabs. */
static void fit_errors(size_t n, const double complex *Hf, const double complex *H, double *se,
                       double *sh, double *emax, double *hmax)
{
    double a = 0.0, b = 0.0, ea = 0.0, hb = 0.0;
    for (size_t i = 0; i < n; i++) {
        double complex d = Hf[i] - H[i];
        double e = creal(d) * creal(d) + cimag(d) * cimag(d),
               h = creal(H[i]) * creal(H[i]) + cimag(H[i]) * cimag(H[i]);
        a += e;
        b += h;
        ea = fmax(ea, e);
        hb = fmax(hb, h);
    }
    if (isfinite(a) && isfinite(b) && hb > 1e-290) {
        *se = a;
        *sh = b;
        *emax = sqrt(ea);
        *hmax = sqrt(hb);
        return;
    }
    a = b = ea = hb = 0.0;
    for (size_t i = 0; i < n; i++) {
        double e = cabs(Hf[i] - H[i]), h = cabs(H[i]);
        a += e * e;
        b += h * h;
        ea = fmax(ea, e);
        hb = fmax(hb, h);
    }
    *se = a;
    *sh = b;
    *emax = ea;
    *hmax = hb;
}

gfst_status gfst_tf_fit(int no, int ni, int nf, const double *f_hz, const double complex *H,
                        const double *W, int order, const double complex *poles0,
                        const gfst_tf_opts *opts, double complex *poles, double complex *res,
                        double *D, gfst_tf_stats *stats, gfst_err *err)
{
    GFST_NONNULL(err, f_hz, H, poles, res, D);
    gfst_tf_opts o = opts ? *opts : gfst_tf_opts_default();
    int rc = check_fit_args(no, ni, nf, f_hz, H, W, order, &o, err);
    if (rc)
        return rc;
    int N = order, Ne = no * ni, K = nf;
    vf_work w;
    int common = 1;
    if (W)
        for (int k = 0; k < K && common; k++)
            for (int e = 1; e < Ne; e++)
                if (W[e + (size_t)Ne * k] != W[(size_t)Ne * k]) {
                    common = 0;
                    break;
                }
    int nth = o.nthreads > 0 ? o.nthreads : 1;
#ifdef _OPENMP
    if (o.nthreads <= 0)
        nth = omp_get_max_threads();
#else
    nth = 1;
#endif
    if (nth > Ne)
        nth = Ne;
    if ((rc = vf_alloc(&w, K, N, Ne, o.strict, common, nth, f_hz, H, W, err)))
        return rc;
    /* The matrices here are too small for OpenBLAS's threads to pay (on a loaded machine
     * they double the CPU time): one thread during the fit, the caller's count restored. */
    w.gram = o.sigma_qr ? 0 : VF_GRAM_TRIES;
    int nblas = gfst_blas_threads_one();
    if (poles0)
        memcpy(poles, poles0, (size_t)N * sizeof *poles);
    else
        start_poles(N, 2.0 * M_PI * f_hz[0], 2.0 * M_PI * f_hz[K - 1], poles);
    if ((rc = pole_kinds(N, poles, w.kind, "poles", err)))
        goto done;
    /* VF need not converge when the order is too low for the data (the poles wander):
     * the poles of the relocation with the smallest weighted error are kept.  The error
     * of a relocation's poles comes with the next relocation (its residue columns are
     * those of the residue fit), the last one's from its residue fit. */
    double best = INFINITY, sse;
    int it = 0, converged = 0;
    for (it = 0; it < o.max_iter && !converged;) {
        if ((rc = vf_relocate(&w, W, poles, &sse, err)))
            goto done;
        if (it > 0 && sse < best) {
            best = sse;
            memcpy(w.pbest, poles, (size_t)N * sizeof *poles);
        }
        it++;
        for (int n = 0; n < N; n++)
            if (o.stable && creal(w.pnew[n]) > 0.0)
                w.pnew[n] = -creal(w.pnew[n]) + I * cimag(w.pnew[n]);
        converged = pole_change(N, w.pnew, poles) <= o.tol;
        memcpy(poles, w.pnew, (size_t)N * sizeof *poles);
        if ((rc = pole_kinds(N, poles, w.kind, "poles", err)))
            goto done;
        sort_poles(N, poles, w.kind, w.units);
        if ((rc = pole_kinds(N, poles, w.kind, "poles", err)))
            goto done;
    }
    int fresh = 0; /* res and D are those of poles */
    if (it > 0) {
        if ((rc = vf_residues(&w, W, common, poles, res, D, &sse, err)))
            goto done;
        if (sse < best) {
            memcpy(w.pbest, poles, (size_t)N * sizeof *poles);
            fresh = 1;
        }
        memcpy(poles, w.pbest, (size_t)N * sizeof *poles);
    }
    if ((rc = vf_final(&w, no, ni, W, common, fresh, poles, res, D, f_hz, err)))
        goto done;
    if (stats) {
        double se = 0.0, sh = 0.0, emax = 0.0, hmax = 0.0;
        fit_errors((size_t)Ne * K, w.Hf, H, &se, &sh, &emax, &hmax);
        stats->rms = sh > 0.0 ? sqrt(se / sh) : sqrt(se);
        stats->max_err = hmax > 0.0 ? emax / hmax : emax;
        stats->iterations = it;
        stats->converged = converged;
        stats->normal_steps = w.nnormal;
    }
done:
    gfst_blas_threads_restore(nblas);
    vf_free(&w);
    return rc;
}

gfst_status gfst_tf_eval(int no, int ni, int order, const double complex *poles,
                         const double complex *res, const double *D, int nf, const double *f_hz,
                         double complex *H, gfst_err *err)
{
    GFST_NONNULL_IF(order > 0, err, poles, res);
    GFST_NONNULL_IF(no > 0 && ni > 0, err, D);
    GFST_NONNULL_IF(nf > 0, err, f_hz);
    GFST_NONNULL_IF(nf > 0 && no > 0 && ni > 0, err, H);
    if (no < 1 || ni < 1 || order < 0 || nf < 0)
        return gfst_fail(err, GFST_ESIZE, "fit", "the fit must have outputs, inputs and order >= 0");
    double complex *s = malloc(((size_t)nf + 1) * sizeof *s);
    if (!s)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    for (int k = 0; k < nf; k++)
        s[k] = I * 2.0 * M_PI * f_hz[k];
    /* A borrowed pole-residue view (la.h): same layout, (no*ni) x order residues. */
    gfst_la_pr pr = {.nx = order, .ny = no, .nu = ni, .lambda = (double complex *)poles,
                  .res = (double complex *)res, .D = (double *)D, .rcond = 1.0};
    int rc = gfst_la_pr_eval(&pr, nf, s, H, err);
    free(s);
    return rc;
}

gfst_status gfst_tf_ss(int no, int ni, int order, const double complex *poles,
                       const double complex *res, const double *D, double *A, double *B, double *C,
                       double *Dm, gfst_err *err)
{
    GFST_NONNULL_IF(order > 0, err, poles, res, A, B, C);
    GFST_NONNULL_IF(no > 0 && ni > 0, err, D);
    if (no < 1 || ni < 1 || order < 0)
        return gfst_fail(err, GFST_ESIZE, "fit", "the fit must have outputs, inputs and order >= 0");
    int N = order, nx = N * ni, Ne = no * ni, rc;
    int *kind = malloc(((size_t)N + 1) * sizeof *kind);
    double *b = malloc(((size_t)N + 1) * sizeof *b);
    if (!kind || !b) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    if ((rc = pole_kinds(N, poles, kind, "fit.poles", err)))
        goto done;
    memset(A, 0, (size_t)nx * nx * sizeof *A);
    memset(B, 0, (size_t)nx * ni * sizeof *B);
    memset(C, 0, (size_t)no * nx * sizeof *C);
    for (int j = 0; j < ni; j++) {
        int o = j * N;
        vf_pole_blocks(N, poles, kind, A + IDX(o, o, nx), nx, b);
        for (int n = 0; n < N; n++) {
            B[IDX(o + n, j, nx)] = b[n];
            for (int i = 0; i < no; i++) {
                double complex r = res[i + (size_t)no * j + (size_t)Ne * n];
                if (kind[n] == 0) {
                    C[IDX(i, o + n, no)] = creal(r);
                } else if (kind[n] == 1) {
                    C[IDX(i, o + n, no)] = creal(r);
                    C[IDX(i, o + n + 1, no)] = cimag(r);
                }
            }
        }
    }
    if (Dm)
        memcpy(Dm, D, (size_t)Ne * sizeof *Dm);
done:
    free(kind);
    free(b);
    return rc;
}

gfst_status gfst_ss_inverse(int nx, int n, const double *A, const double *B, const double *C,
                            const double *D, double *Ai, double *Bi, double *Ci, double *Di,
                            gfst_err *err)
{
    GFST_NONNULL_IF(nx > 0, err, A, B, C, Ai, Bi, Ci);
    GFST_NONNULL_IF(n > 0, err, D, Di);
    if (nx < 0 || n < 1)
        return gfst_fail(err, GFST_ESIZE, "D", "the state space must have a square D");
    int rc;
    size_t nxs = (size_t)nx;
    if ((rc = gfst_la_check_finite(nxs * nx, A, "A", err)) ||
        (rc = gfst_la_check_finite(nxs * n, B, "B", err)) ||
        (rc = gfst_la_check_finite(nxs * n, C, "C", err)) ||
        (rc = gfst_la_check_finite((size_t)n * n, D, "D", err)))
        return rc;
    lapack_int *ipiv = malloc((size_t)n * sizeof *ipiv);
    if (!ipiv)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    memcpy(Di, D, (size_t)n * n * sizeof *Di);
    double anorm = LAPACKE_dlange(LAPACK_COL_MAJOR, '1', n, n, Di, n), rcond = 0.0;
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, Di, n, ipiv);
    if (info == 0 && anorm > 0.0)
        LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', n, Di, n, anorm, &rcond);
    if (info != 0 || !(rcond >= 1e-12)) {
        free(ipiv);
        return gfst_fail(err, GFST_ESINGULAR, "D",
                         "the feedthrough D is singular (rcond %.3g): the system has no proper "
                         "inverse (fit it 'biproper')", rcond);
    }
    info = LAPACKE_dgetri(LAPACK_COL_MAJOR, n, Di, n, ipiv);
    free(ipiv);
    if (info != 0)
        return gfst_fail(err, GFST_ESINGULAR, "D", "the feedthrough D is singular");
    if (nx == 0)
        return GFST_OK;
    /* Ci = -D^-1 C, Bi = B D^-1, Ai = A + B Ci. */
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, nx, n, -1.0, Di, n, C, n, 0.0, Ci, n);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nx, n, n, 1.0, B, nx, Di, n, 0.0, Bi, nx);
    memcpy(Ai, A, nxs * nx * sizeof *Ai);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nx, nx, n, 1.0, B, nx, Ci, n, 1.0, Ai, nx);
    return GFST_OK;
}
