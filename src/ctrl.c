/* Force controllers (paper sections 4.3, 4.5): vector fitting of MIMO FRFs,
 * real state spaces of the fits, state-space inverses.  The relocation's QR route is
 * here; its normal-equation route in ctrl_fit_normal.c. */
#include "gfst/ctrl.h"

#include <cblas.h>
#include <lapacke.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

#include "blas_threads_internal.h"
#include "ctrl_internal.h"
#include "gfst/la.h"
#include "nonnull_internal.h"

/* GFST_CTRL_SIGMA_AUTO gives up the normal route after this many failures in a row */
#define VF_NORMAL_TRIES 2

/* starting poles -w/VF_START_Q +- i w (Gustavsen and Semlyen 1999: damping 1 %) */
#define VF_START_Q 100.0

/* gfst_ctrl_ss_inverse refuses a feedthrough D with a reciprocal condition below this */
#define SS_INVERSE_RCOND 1e-12

/* the per-entry QRs of r22_common: blocks of this many columns (measured fastest for
 * these narrow blocks, ahead of the recursive dgeqrt3) */
#define VF_QR_BLOCK 4

void gfst_ctrl_tf_opts_default(gfst_ctrl_tf_opts *o)
{
    if (!o)
        return;
    *o = (gfst_ctrl_tf_opts){.strict = 0, .stable = 1, .max_iter = 30, .tol = 1e-10,
                             .nthreads = 0, .sigma = GFST_CTRL_SIGMA_AUTO, .progress = NULL,
                             .progress_ctx = NULL};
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
        p[n++] = -w / VF_START_Q + I * w;
        p[n++] = -w / VF_START_Q - I * w;
    }
}

static gfst_status check_fit_args(int ny, int nu, int nf, const double *f_hz, const double complex *H,
                                  const double *W, int order, const gfst_ctrl_tf_opts *o,
                                  gfst_err *err)
{
    if (ny < 1 || nu < 1)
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
    size_t ne = (size_t)ny * nu * nf;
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
    if (o->sigma != GFST_CTRL_SIGMA_AUTO && o->sigma != GFST_CTRL_SIGMA_QR &&
        o->sigma != GFST_CTRL_SIGMA_NORMAL)
        return gfst_fail(err, GFST_EARG, "sigma", "sigma must be a GFST_CTRL_SIGMA_* value (it is %d)",
                         (int)o->sigma);
    if (f_hz[nf - 1] <= 0.0)
        return gfst_fail(err, GFST_EARG, "f", "f must hold a positive frequency");
    return GFST_OK;
}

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

/* Every array of the workspace, in one pass of the bump allocator (measure, then place):
 * the sizes come from w's counts, set by vf_open. */
static void vf_layout(vf_work *w, gfst_bump *b)
{
    size_t K = (size_t)w->K, N = (size_t)w->N, Ne = (size_t)w->Ne, N1 = N + 1, K2 = 2 * K,
           nc = (size_t)w->Nc, ncol = (size_t)w->ncol;
    size_t rows = Ne * N1 + 1, ncolM = ncol > nc + Ne ? ncol : nc + Ne;
    w->s = gfst_bump_take(b, K, sizeof *w->s);
    w->Phi = gfst_bump_take(b, K * N, sizeof *w->Phi);
    w->pnew = gfst_bump_take(b, N, sizeof *w->pnew);
    w->pbest = gfst_bump_take(b, N, sizeof *w->pbest);
    w->Hf = gfst_bump_take(b, Ne * K, sizeof *w->Hf);
    w->WH = gfst_bump_take(b, Ne * K, sizeof *w->WH);
    w->wk = gfst_bump_take(b, K, sizeof *w->wk);
    w->M = gfst_bump_take(b, K2 * ncolM, sizeof *w->M);
    w->Tq = gfst_bump_take(b, ncol * ncol, sizeof *w->Tq);
    w->AA = gfst_bump_take(b, rows * N1, sizeof *w->AA);
    w->AA0 = gfst_bump_take(b, rows * N1, sizeof *w->AA0);
    w->bb = gfst_bump_take(b, rows, sizeof *w->bb);
    w->scale = gfst_bump_take(b, N1 + ncolM, sizeof *w->scale);
    w->Z = gfst_bump_take(b, N * N, sizeof *w->Z);
    w->wr = gfst_bump_take(b, N, sizeof *w->wr);
    w->wi = gfst_bump_take(b, N, sizeof *w->wi);
    w->bvec = gfst_bump_take(b, N, sizeof *w->bvec);
    w->kind = gfst_bump_take(b, N, sizeof *w->kind);
    w->units = gfst_bump_take(b, N, sizeof *w->units);
    w->work = gfst_bump_take(b, (size_t)w->lwork, sizeof *w->work);
    w->ework = gfst_bump_take(b, (size_t)w->elwork, sizeof *w->ework);
    /* per-thread slices, each of whole cache lines (tws a multiple of 8 doubles) */
    w->tw = gfst_bump_take(b, (size_t)w->nth * w->tws, sizeof *w->tw);
    w->esse = gfst_bump_take(b, Ne, sizeof *w->esse);
    w->einfo = gfst_bump_take(b, Ne, sizeof *w->einfo);
    if (w->common) {
        /* r22_common's sigma columns and reflectors (also the normal route's scratch) */
        w->X = gfst_bump_take(b, K2 * Ne * N1, sizeof *w->X);
        w->V = gfst_bump_take(b, K2 * nc, sizeof *w->V);
        w->Tv = gfst_bump_take(b, nc * nc, sizeof *w->Tv);
    }
    if (w->normal > 0)
        gfst_ctrl_vf_normal_layout(w, b);
}

/* Sizes the workspace of a fit, allocates it (one block) and fills the data that stay
 * fixed over the iterations.  normal: the failures in a row the normal route may have
 * (0: QR route only). */
static gfst_status vf_open(vf_work *w, int K, int N, int Ne, int strict, int common, int normal,
                           int nth, const double *f_hz, const double complex *H, const double *W,
                           gfst_err *err)
{
    memset(w, 0, sizeof *w);
    w->nth = nth;
    w->K = K;
    w->N = N;
    w->Ne = Ne;
    w->Nc = N + !strict;
    w->ncol = w->Nc + N + 1;
    w->common = common;
    w->normal = w->normal_max = common ? normal : 0;
    /* scratch of ls_qr's dgemqrt: (columns of Q) x (right-hand sides, at most Ne) */
    w->lwork = (lapack_int)w->ncol * Ne;
    double q = 0.0, dum[1] = {0.0};
    if (LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', N, dum, N, dum, dum, NULL, 1, NULL, 1,
                           &q, -1) == 0 && q >= 1.0)
        w->elwork = (lapack_int)q;
    else
        w->elwork = 4 * (lapack_int)N; /* dgeev's documented minimum without vectors: 3N */
    /* per thread: with common weights two Nc x (N + 1) products and dgeqrt's T and work,
     * 4 x (N + 1) each; else an entry's 2K x ncol matrix and its T */
    w->tws = common ? (size_t)(N + 1) * (2 * w->Nc + 2 * VF_QR_BLOCK)
                    : (size_t)w->ncol * (2 * (size_t)K + w->ncol);
    w->tws = (w->tws + 7) & ~(size_t)7;
    vf_layout(w, &w->mem);
    if (gfst_bump_open(&w->mem) != 0)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for a fit of order %d", N);
    vf_layout(w, &w->mem);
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
    if (w->normal > 0)
        gfst_ctrl_vf_normal_init(w, f_hz);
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
int gfst_ctrl_vf_residue_reflectors(vf_work *w, int full_v)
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
        info1 = gfst_ctrl_vf_residue_reflectors(w, 1);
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
               *wt = tt + (size_t)VF_QR_BLOCK * N1;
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
            /* blocked QR, R only */
            int bs = N1 < VF_QR_BLOCK ? N1 : VF_QR_BLOCK;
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
    if (w->normal > 0) {
        if (gfst_ctrl_vf_sigma_normal(w, p, sse, ct, &dt) == 0) {
            w->normal = w->normal_max;
            w->nnormal++;
            goto zeros;
        }
        w->normal--; /* rank deficiency tends to persist: after normal_max failures in a
                      * row the QR route only */
    }
    memset(w->AA, 0, (size_t)rows * N1 * sizeof *w->AA);
    if ((rc = w->common ? r22_common(w, sse, err) : r22_per_entry(w, W, sse, err)))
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
static gfst_status vf_final(vf_work *w, int nu, int ny, const double *W, int common, int fresh,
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
        (rc = gfst_ctrl_tf_eval(nu, ny, N, p, res, D, w->K, f_hz, w->Hf, err)))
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

/* The weights are common to all entries: W NULL, or W(:, :, k) one value per k. */
static int weights_common(int Ne, int K, const double *W)
{
    if (W)
        for (int k = 0; k < K; k++)
            for (int e = 1; e < Ne; e++)
                if (W[e + (size_t)Ne * k] != W[(size_t)Ne * k])
                    return 0;
    return 1;
}

gfst_status gfst_ctrl_tf_fit(int nu, int ny, int nf, const double *f_hz, const double complex *H,
                             const double *W, int order, const double complex *poles0,
                             const gfst_ctrl_tf_opts *opts, double complex *poles,
                             double complex *res, double *D, gfst_ctrl_tf_stats *stats,
                             gfst_err *err)
{
    GFST_NONNULL(err, f_hz, H, poles, res, D);
    gfst_ctrl_tf_opts o;
    if (opts)
        o = *opts;
    else
        gfst_ctrl_tf_opts_default(&o);
    int rc = check_fit_args(ny, nu, nf, f_hz, H, W, order, &o, err);
    if (rc)
        return rc;
    int N = order, Ne = ny * nu, K = nf;
    int common = weights_common(Ne, K, W);
    if (o.sigma == GFST_CTRL_SIGMA_NORMAL && !common)
        return gfst_fail(err, GFST_EARG, "sigma",
                         "sigma 'normal' needs weights common to all entries of H (one weight "
                         "per frequency): use 'auto' or 'qr'");
    int normal = o.sigma == GFST_CTRL_SIGMA_QR ? 0
                 : o.sigma == GFST_CTRL_SIGMA_NORMAL ? INT_MAX : VF_NORMAL_TRIES;
    int nth = o.nthreads > 0 ? o.nthreads : 1;
#ifdef _OPENMP
    if (o.nthreads <= 0)
        nth = omp_get_max_threads();
#else
    nth = 1;
#endif
    if (nth > Ne)
        nth = Ne;
    vf_work w;
    if ((rc = vf_open(&w, K, N, Ne, o.strict, common, normal, nth, f_hz, H, W, err)))
        return rc;
    /* The matrices here are too small for OpenBLAS's threads to pay (on a loaded machine
     * they double the CPU time): one thread during the fit, the caller's count restored. */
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
        if (o.progress)
            o.progress(o.progress_ctx, it, o.max_iter);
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
    if ((rc = vf_final(&w, nu, ny, W, common, fresh, poles, res, D, f_hz, err)))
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
    gfst_bump_close(&w.mem);
    return rc;
}

gfst_status gfst_ctrl_tf_eval(int nu, int ny, int order, const double complex *poles,
                              const double complex *res, const double *D, int nf,
                              const double *f_hz, double complex *H, gfst_err *err)
{
    GFST_NONNULL_IF(order > 0, err, poles, res);
    GFST_NONNULL_IF(ny > 0 && nu > 0, err, D);
    GFST_NONNULL_IF(nf > 0, err, f_hz);
    GFST_NONNULL_IF(nf > 0 && ny > 0 && nu > 0, err, H);
    if (ny < 1 || nu < 1 || order < 0 || nf < 0)
        return gfst_fail(err, GFST_ESIZE, "fit", "the fit must have outputs, inputs and order >= 0");
    double complex *s = malloc(((size_t)nf + 1) * sizeof *s);
    if (!s)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    for (int k = 0; k < nf; k++)
        s[k] = I * 2.0 * M_PI * f_hz[k];
    /* A borrowed pole-residue view (la.h): same layout, (ny*nu) x order residues. */
    gfst_la_pr pr = {.nx = order, .ny = ny, .nu = nu, .lambda = (double complex *)poles,
                  .res = (double complex *)res, .D = (double *)D, .rcond = 1.0};
    int rc = gfst_la_pr_eval(&pr, nf, s, H, err);
    free(s);
    return rc;
}

gfst_status gfst_ctrl_tf_ss(int nu, int ny, int order, const double complex *poles,
                            const double complex *res, const double *D, double *A, double *B,
                            double *C, double *Dm, gfst_err *err)
{
    GFST_NONNULL_IF(order > 0, err, poles, res, A, B, C);
    GFST_NONNULL_IF(ny > 0 && nu > 0, err, D);
    if (ny < 1 || nu < 1 || order < 0)
        return gfst_fail(err, GFST_ESIZE, "fit", "the fit must have outputs, inputs and order >= 0");
    int N = order, nx = N * nu, Ne = ny * nu, rc;
    int *kind = malloc(((size_t)N + 1) * sizeof *kind);
    double *b = malloc(((size_t)N + 1) * sizeof *b);
    if (!kind || !b) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    if ((rc = pole_kinds(N, poles, kind, "fit.poles", err)))
        goto done;
    memset(A, 0, (size_t)nx * nx * sizeof *A);
    memset(B, 0, (size_t)nx * nu * sizeof *B);
    memset(C, 0, (size_t)ny * nx * sizeof *C);
    for (int j = 0; j < nu; j++) {
        int o = j * N;
        vf_pole_blocks(N, poles, kind, A + IDX(o, o, nx), nx, b);
        for (int n = 0; n < N; n++) {
            B[IDX(o + n, j, nx)] = b[n];
            for (int i = 0; i < ny; i++) {
                double complex r = res[i + (size_t)ny * j + (size_t)Ne * n];
                if (kind[n] == 0) {
                    C[IDX(i, o + n, ny)] = creal(r);
                } else if (kind[n] == 1) {
                    C[IDX(i, o + n, ny)] = creal(r);
                    C[IDX(i, o + n + 1, ny)] = cimag(r);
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

gfst_status gfst_ctrl_ss_inverse(int nx, int n, const double *A, const double *B,
                                 const double *C, const double *D, double *Ai, double *Bi,
                                 double *Ci, double *Di, gfst_err *err)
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
    if (info != 0 || !(rcond >= SS_INVERSE_RCOND)) {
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
