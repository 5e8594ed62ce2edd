/* Welch cross-spectra by FFTW3 and the H1 / H2 FRF estimators (see gfst/frf.h). */
#include "gfst/frf.h"

#include <complex.h>
#include <fftw3.h>
#include <limits.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"

/* FFTW's threads API, weak: present only when the host process links libfftw3_threads
 * (Octave does, and sets 2 threads by default). */
#pragma weak fftw_planner_nthreads
#pragma weak fftw_plan_with_nthreads

static gfst_status check_opts(int n, const gfst_frf_welch_opts *o, gfst_err *err)
{
    if (!o)
        return gfst_fail(err, GFST_EARG, "opts", "options must be given");
    if (o->nfft < 2)
        return gfst_fail(err, GFST_EARG, "nfft", "nfft must be at least 2, got %d", o->nfft);
    if (o->noverlap < 0 || o->noverlap >= o->nfft)
        return gfst_fail(err, GFST_EARG, "overlap",
                         "the overlap must be between 0 and nfft - 1 samples, got %d", o->noverlap);
    if (o->window != GFST_FRF_WINDOW_HANN && o->window != GFST_FRF_WINDOW_RECT)
        return gfst_fail(err, GFST_EARG, "window", "unknown window code %d", o->window);
    if (n < o->nfft)
        return gfst_fail(err, GFST_ESIZE, "u",
                         "the records (%d samples) are shorter than one segment (%d)", n, o->nfft);
    return GFST_OK;
}

int gfst_frf_welch_nseg(int n, const gfst_frf_welch_opts *o)
{
    if (!o || o->nfft < 2 || o->noverlap < 0 || o->noverlap >= o->nfft || n < o->nfft)
        return 0;
    return 1 + (n - o->nfft) / (o->nfft - o->noverlap);
}

/* Welch accumulation.  The segments are transformed a batch at a time (a few MB of
 * spectra, so that they stay in cache), straight from the records when no window is
 * applied.  Each averaged quantity (the real and imaginary part of one cross-spectrum)
 * is a real array over the bins, accumulated over blocks of ACC_BLOCK bins with
 * contiguous, vectorisable loops. */
enum { ACC_BLOCK = 32, BATCH_BYTES = 4 << 20, FUSED_NU_MAX = 4 };

typedef struct welch_pair {
    int a, b;       /* channels (inputs first, then outputs): X_a conj(X_b) */
    int qre, qim;   /* quantities; qim < 0 on the diagonal (real) */
} welch_pair;

typedef struct welch_acc {
    int nu, ny, nch, nf, nfp, nfft, nseg;
    double wss, fs;
    int npair, nq;
    welch_pair *pair;
    int *uu, *yu, *yy;  /* quantity of (a, b): re at [2 (a + m b)], im at [2 (a + m b) + 1] */
    double *acc;        /* nq x nfp (nf padded to a multiple of ACC_BLOCK) */
} welch_acc;

/* Plans of one nfft-point transform, by the arrays' SIMD alignment (FFTW's new-array
 * execution needs the alignment the plan was made for). */
enum { PLAN_CACHE = 4 };
typedef struct plan_cache {
    int n;
    fftw_plan p[PLAN_CACHE];
    int ain[PLAN_CACHE], aout[PLAN_CACHE];
} plan_cache;

static void acc_free(welch_acc *w)
{
    free(w->pair), free(w->uu), free(w->acc);
    w->pair = NULL, w->uu = NULL, w->acc = NULL;
}

static void add_pair(welch_acc *w, int *map, int m, int a, int b, int ca, int cb)
{
    welch_pair *p = &w->pair[w->npair++];
    p->a = ca, p->b = cb;
    p->qre = map[2 * (a + m * b)] = w->nq++;
    p->qim = map[2 * (a + m * b) + 1] = (ca == cb) ? -1 : w->nq++;
}

/* Pairs: Guu lower triangle, Gyu, Gyy lower triangle (gyy_full) or diagonal. */
static int acc_layout(welch_acc *w, int gyy_full)
{
    const int nu = w->nu, ny = w->ny;
    int np = nu * (nu + 1) / 2 + ny * nu + (gyy_full ? ny * (ny + 1) / 2 : ny);
    w->pair = malloc((size_t)np * sizeof *w->pair);
    w->uu = malloc(2 * ((size_t)nu * nu + (size_t)ny * nu + (size_t)ny * ny) * sizeof *w->uu);
    if (!w->pair || !w->uu)
        return -1;
    w->yu = w->uu + 2 * (size_t)nu * nu;
    w->yy = w->yu + 2 * (size_t)ny * nu;
    for (size_t q = 0; q < 2 * ((size_t)nu * nu + (size_t)ny * nu + (size_t)ny * ny); q++)
        w->uu[q] = -1;
    w->npair = w->nq = 0;
    for (int b = 0; b < nu; b++)
        for (int a = b; a < nu; a++)
            add_pair(w, w->uu, nu, a, b, a, b);
    for (int b = 0; b < nu; b++)
        for (int a = 0; a < ny; a++)
            add_pair(w, w->yu, ny, a, b, nu + a, b);
    for (int b = 0; b < ny; b++)
        for (int a = b; a < (gyy_full ? ny : b + 1); a++)
            add_pair(w, w->yy, ny, a, b, nu + a, nu + b);
    /* every element is set by the first batch (acc_batch, first = 1) */
    w->acc = malloc((size_t)w->nq * w->nfp * sizeof *w->acc);
    return w->acc ? 0 : -1;
}

/* The plan of one transform from in to out, re-used for every segment and channel
 * whose arrays have the same alignment (usually one plan per call). */
static fftw_plan transform_plan(plan_cache *pc, int nfft, double *in, fftw_complex *out)
{
    int ain = fftw_alignment_of(in), aout = fftw_alignment_of((double *)out);
    for (int i = 0; i < pc->n; i++)
        if (pc->ain[i] == ain && pc->aout[i] == aout)
            return pc->p[i];
    int i = pc->n < PLAN_CACHE ? pc->n++ : PLAN_CACHE - 1;
    if (pc->p[i])
        fftw_destroy_plan(pc->p[i]);
    /* Single-threaded plans whatever the host set (the results then do not depend on it,
     * and on a shared machine the segments' transforms are too short to gain from two
     * threads); the host's setting is restored.  nthr > 1 means FFTW's threads are
     * initialised, so fftw_plan_with_nthreads does not reset FFTW. */
    int nthr = fftw_planner_nthreads && fftw_plan_with_nthreads ? fftw_planner_nthreads() : 1;
    if (nthr > 1)
        fftw_plan_with_nthreads(1);
    /* FFTW_ESTIMATE leaves the arrays untouched; out-of-place r2c preserves the input */
    pc->p[i] = fftw_plan_dft_r2c_1d(nfft, in, out, FFTW_ESTIMATE);
    if (nthr > 1)
        fftw_plan_with_nthreads(nthr);
    pc->ain[i] = ain, pc->aout[i] = aout;
    if (!pc->p[i])
        pc->n = i;
    return pc->p[i];
}


#define ACC_LANES 8
#define KERN_ATTR
#define KERN(name) name##_base
#include "frf_kernels.h"
#undef KERN_ATTR
#undef KERN
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__))
#define GFST_FRF_X86 1
#define KERN_ATTR __attribute__((target("avx2")))
#define KERN(name) name##_avx2
#include "frf_kernels.h"
#undef KERN_ATTR
#undef KERN
#define KERN_ATTR __attribute__((target("avx512f")))
#define KERN(name) name##_avx512
#include "frf_kernels.h"
#include "nonnull_internal.h"
#undef KERN_ATTR
#undef KERN
#endif

/* Instruction set of the kernels: 2 AVX-512, 1 AVX2, 0 baseline. */
static int kern_level(void)
{
#ifdef GFST_FRF_X86
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f"))
        return 2;
    if (__builtin_cpu_supports("avx2"))
        return 1;
#endif
    return 0;
}

static void acc_batch(welch_acc *w, const fftw_complex *X, int kb, double *restrict xs,
                      int first, int lev)
{
#ifdef GFST_FRF_X86
    if (lev == 2)
        acc_batch_avx512(w, X, kb, xs, first);
    else if (lev == 1)
        acc_batch_avx2(w, X, kb, xs, first);
    else
#endif
        acc_batch_base(w, X, kb, xs, first);
    (void)lev;
}

/* Density scale of bin j: one-sided except at DC and Nyquist, averaged over segments. */
static double bin_scale(const welch_acc *w, int j)
{
    return (j == 0 || (w->nfft % 2 == 0 && j == w->nf - 1) ? 1.0 : 2.0) /
           (w->fs * w->wss * w->nseg);
}

/* Validate, transform and accumulate (the unscaled sums over the segments). */
static gfst_status welch_accumulate(int nu, int ny, int n, const double *u, const double *y, double fs,
                                    const gfst_frf_welch_opts *o, int gyy_full, welch_acc *w, gfst_err *err)
{
    memset(w, 0, sizeof *w);
    int rc = check_opts(n, o, err);
    if (rc)
        return rc;
    if (nu < 1 || ny < 1)
        return gfst_fail(err, GFST_ESIZE, "u", "at least one input and one output are needed");
    if (!(fs > 0.0) || !isfinite(fs))
        return gfst_fail(err, GFST_EARG, "fs", "fs must be positive and finite");

    if ((size_t)(nu + ny) * ((size_t)o->nfft / 2 + ACC_BLOCK) > INT_MAX)
        return gfst_fail(err, GFST_ESIZE, "nfft", "%d channels of %d-point spectra are too many",
                         nu + ny, o->nfft);
    const int nfft = o->nfft, nf = nfft / 2 + 1, nch = nu + ny;
    const int nseg = gfst_frf_welch_nseg(n, o), hop = nfft - o->noverlap;
    const int rect = o->window == GFST_FRF_WINDOW_RECT;
    w->nu = nu, w->ny = ny, w->nch = nch, w->nf = nf, w->nfft = nfft, w->nseg = nseg;
    w->nfp = (nf + ACC_BLOCK - 1) / ACC_BLOCK * ACC_BLOCK;
    w->fs = fs;
    size_t seg_bytes = (size_t)nch * nf * sizeof(fftw_complex);
    int kb = seg_bytes >= BATCH_BYTES ? 1 : (int)(BATCH_BYTES / seg_bytes);
    if (kb > nseg)
        kb = nseg;
    /* equal batches if a divisor of nseg is near (one plan size instead of two) */
    for (int d = kb + kb / 4; d >= (kb + 1) / 2; d--)
        if (d <= nseg && nseg % d == 0) {
            kb = d;
            break;
        }
    double *win = rect ? NULL : malloc((size_t)nfft * sizeof *win);
    double *xs = malloc((size_t)2 * kb * nch * ACC_BLOCK * sizeof *xs);
    double *in = rect ? NULL : fftw_malloc((size_t)kb * nch * nfft * sizeof *in);
    fftw_complex *X = fftw_malloc((size_t)kb * nch * nf * sizeof *X);
    plan_cache pc = {0};
    if ((!rect && (!win || !in)) || !xs || !X || acc_layout(w, gyy_full)) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for %d-point spectra of %d channels",
                       nfft, nch);
        goto done;
    }
    double wss = rect ? nfft : 0.0;
    for (int i = 0; i < nfft && !rect; i++) {
        /* periodic Hann, the DFT-even window used for Welch averaging */
        win[i] = 0.5 - 0.5 * cos(2.0 * M_PI * i / nfft);
        wss += win[i] * win[i];
    }
    w->wss = wss;
    const int lev = kern_level();

    for (int s0 = 0; s0 < nseg; s0 += kb) {
        const int k = nseg - s0 < kb ? nseg - s0 : kb;
        const size_t i0 = (size_t)s0 * hop;
        if (!rect)
            for (int s = 0; s < k; s++)
                for (int c = 0; c < nch; c++) {
                    const double *src = (c < nu ? u + (size_t)c * n : y + (size_t)(c - nu) * n) +
                                        i0 + (size_t)s * hop;
                    double *dst = in + ((size_t)s * nch + c) * nfft;
                    for (int i = 0; i < nfft; i++)
                        dst[i] = win[i] * src[i];
                }
        for (int s = 0; s < k; s++)
            for (int c = 0; c < nch; c++) {
                /* the records are read in place without a window */
                double *src = rect ? (double *)((c < nu ? u + (size_t)c * n : y + (size_t)(c - nu) * n) +
                                                i0 + (size_t)s * hop)
                                   : in + ((size_t)s * nch + c) * nfft;
                fftw_complex *dst = X + ((size_t)s * nch + c) * nf;
                fftw_plan p = transform_plan(&pc, nfft, src, dst);
                if (!p)
                    goto noplan;
                fftw_execute_dft_r2c(p, src, dst);
            }
        acc_batch(w, X, k, xs, s0 == 0, lev);
    }

    /* A NaN or Inf sample makes its segment's spectrum non-finite, so the power sums show
     * it; only then (and for samples past the last segment) are the records scanned. */
    double tot = 0.0;
    for (int p = 0; p < w->npair; p++)
        if (w->pair[p].qim < 0)
            for (int j = 0; j < nf; j++)
                tot += w->acc[(size_t)w->pair[p].qre * w->nfp + j];
    size_t used = (size_t)(nseg - 1) * hop + nfft, tail = (size_t)n - used;
    int bad = !isfinite(tot);
    for (int c = 0; c < nch && !bad; c++)
        bad = gfst_la_check_finite(tail, (c < nu ? u + (size_t)c * n : y + (size_t)(c - nu) * n) + used,
                                "", NULL) != GFST_OK;
    if (bad && ((rc = gfst_la_check_finite((size_t)n * nu, u, "u", err)) ||
                (rc = gfst_la_check_finite((size_t)n * ny, y, "y", err))))
        goto done;
    goto done;
noplan:
    rc = gfst_fail(err, GFST_ENOMEM, "", "no FFTW plan for %d-point transforms", nfft);
done:
    for (int i = 0; i < pc.n; i++)
        fftw_destroy_plan(pc.p[i]);
    fftw_free(in);
    fftw_free(X);
    free(win), free(xs);
    if (rc)
        acc_free(w);
    return rc;
}

/* Scaled full spectral matrices (upper triangles from the lower). */
static void welch_store(const welch_acc *w, double complex *Guu, double complex *Gyu,
                        double complex *Gyy)
{
    const int nu = w->nu, ny = w->ny;
    const double *A = w->acc;
    const size_t P = w->nfp;
    for (int j = 0; j < w->nf; j++) {
        const double sc = bin_scale(w, j);
        if (Guu) {
            double complex *g = Guu + (size_t)nu * nu * j;
            for (int b = 0; b < nu; b++)
                for (int a = b; a < nu; a++) {
                    int qr = w->uu[2 * (a + nu * b)], qi = w->uu[2 * (a + nu * b) + 1];
                    double re = A[qr * P + j] * sc, im = qi < 0 ? 0.0 : A[qi * P + j] * sc;
                    g[a + nu * b] = CMPLX(re, im);
                    g[b + nu * a] = CMPLX(re, -im);
                }
        }
        if (Gyu) {
            double complex *g = Gyu + (size_t)ny * nu * j;
            for (int q = 0; q < ny * nu; q++)
                g[q] = CMPLX(A[w->yu[2 * q] * P + j] * sc, A[w->yu[2 * q + 1] * P + j] * sc);
        }
        if (Gyy) {
            double complex *g = Gyy + (size_t)ny * ny * j;
            for (int b = 0; b < ny; b++)
                for (int a = b; a < ny; a++) {
                    int qr = w->yy[2 * (a + ny * b)], qi = w->yy[2 * (a + ny * b) + 1];
                    double re = A[qr * P + j] * sc, im = qi < 0 ? 0.0 : A[qi * P + j] * sc;
                    g[a + ny * b] = CMPLX(re, im);
                    g[b + ny * a] = CMPLX(re, -im);
                }
        }
    }
}

gfst_status gfst_frf_welch_spectra(int nu, int ny, int n, const double *u, const double *y, double fs,
                                   const gfst_frf_welch_opts *o, double complex *Guu, double complex *Gyu,
                                   double complex *Gyy, gfst_err *err)
{
    GFST_NONNULL(err, u, y, o, Guu, Gyu);
    welch_acc w;
    int rc = welch_accumulate(nu, ny, n, u, y, fs, o, Gyy != NULL, &w, err);
    if (rc)
        return rc;
    welch_store(&w, Guu, Gyu, Gyy);
    acc_free(&w);
    return GFST_OK;
}

/* H1 and the coherences from the accumulators (nu <= FUSED_NU_MAX), a block of bins
 * at a time (frf_kernels.h). */
static void frf_fused(const welch_acc *w, double complex *H1, double *coh_ord, double *coh_mult,
                      int lev)
{
    /* bins whose input power is at round-off level of the strongest bin count as unexcited */
    double trmax = 0.0;
    for (int j = 0; j < w->nf; j++) {
        double tr = 0.0, sc = bin_scale(w, j);
        for (int a = 0; a < w->nu; a++)
            tr += w->acc[w->uu[2 * (a + w->nu * a)] * (size_t)w->nfp + j] * sc;
        trmax = fmax(trmax, tr);
    }
    for (int j0 = 0; j0 < w->nf; j0 += ACC_BLOCK) {
#ifdef GFST_FRF_X86
        if (lev == 2)
            frf_block_avx512(w, j0, trmax, H1, coh_ord, coh_mult);
        else if (lev == 1)
            frf_block_avx2(w, j0, trmax, H1, coh_ord, coh_mult);
        else
#endif
            frf_block_base(w, j0, trmax, H1, coh_ord, coh_mult);
    }
    (void)lev;
}

gfst_status gfst_frf_welch(int nu, int ny, int n, const double *u, const double *y, double fs,
                           const gfst_frf_welch_opts *o, const gfst_frf_out *out, gfst_err *err)
{
    GFST_NONNULL(err, u, y, o);
    if (!out)
        return gfst_fail(err, GFST_EARG, "out", "the outputs must be given");
    if (out->H2 && nu != ny)
        return gfst_fail(err, GFST_EUNSUP, "estimator",
                         "H2 needs as many outputs as inputs (%d outputs, %d inputs)", ny, nu);
    const int general = out->H2 || nu > FUSED_NU_MAX;
    welch_acc w;
    int rc = welch_accumulate(nu, ny, n, u, y, fs, o, general || out->Gyy, &w, err);
    if (rc)
        return rc;
    if (!general) {
        welch_store(&w, out->Guu, out->Gyu, out->Gyy);
        frf_fused(&w, out->H1, out->coh_ord, out->coh_mult, kern_level());
        acc_free(&w);
        return GFST_OK;
    }
    /* H2 or many inputs: full spectra and the per-bin LAPACK path */
    const size_t nf = (size_t)w.nf;
    double complex *Guu = out->Guu, *Gyu = out->Gyu, *Gyy = out->Gyy;
    double complex *own = NULL, *H1 = out->H1;
    size_t need = (Guu ? 0 : (size_t)nu * nu) + (Gyu ? 0 : (size_t)ny * nu) +
                  (Gyy ? 0 : (size_t)ny * ny) + (H1 ? 0 : (size_t)ny * nu);
    if (need && !(own = malloc(need * nf * sizeof *own))) {
        acc_free(&w);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the spectra");
    }
    double complex *next = own;
    if (!Guu)
        Guu = next, next += (size_t)nu * nu * nf;
    if (!Gyu)
        Gyu = next, next += (size_t)ny * nu * nf;
    if (!Gyy)
        Gyy = next, next += (size_t)ny * ny * nf;
    if (!H1)
        H1 = next;
    welch_store(&w, Guu, Gyu, Gyy);
    acc_free(&w);
    rc = gfst_frf_from_spectra(nu, ny, (int)nf, Guu, Gyu, Gyy, H1, out->H2, out->coh_ord,
                               out->coh_mult, err);
    free(own);
    return rc;
}

gfst_status gfst_frf_from_spectra(int nu, int ny, int nf, const double complex *Guu,
                                  const double complex *Gyu, const double complex *Gyy,
                                  double complex *H1, double complex *H2, double *coh_ord,
                                  double *coh_mult, gfst_err *err)
{
    GFST_NONNULL(err, Guu, Gyu, H1);
    if (nf < 1 || nu < 1 || ny < 1)
        return gfst_fail(err, GFST_ESIZE, "H", "empty spectra");
    if (H2 && nu != ny)
        return gfst_fail(err, GFST_EUNSUP, "estimator",
                         "H2 needs as many outputs as inputs (%d outputs, %d inputs)", ny, nu);
    if ((H2 || coh_ord || coh_mult) && !Gyy)
        return gfst_fail(err, GFST_EARG, "Gyy", "Gyy is needed for H2 and the coherences");
    const int m = nu > ny ? nu : ny;
    double complex *L = malloc((size_t)m * m * sizeof *L);
    double complex *X = malloc((size_t)m * m * sizeof *X);
    lapack_int *ipiv = malloc((size_t)m * sizeof *ipiv);
    if (!L || !X || !ipiv) {
        free(L), free(X), free(ipiv);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    const double nan = NAN;
    /* bins whose input power is at round-off level of the strongest bin count as unexcited */
    double trmax = 0.0;
    for (int j = 0; j < nf; j++) {
        double tr = 0.0;
        for (int a = 0; a < nu; a++)
            tr += creal(Guu[(size_t)nu * nu * j + a + nu * a]);
        trmax = fmax(trmax, tr);
    }
    for (int j = 0; j < nf; j++) {
        const double complex *guu = Guu + (size_t)nu * nu * j, *gyu = Gyu + (size_t)ny * nu * j;
        const double complex *gyy = Gyy ? Gyy + (size_t)ny * ny * j : NULL;
        double complex *h1 = H1 + (size_t)ny * nu * j;
        /* H1^H = Guu^-1 Gyu^H (Guu Hermitian): Cholesky of Guu. */
        memcpy(L, guu, (size_t)nu * nu * sizeof *L);
        for (int a = 0; a < nu; a++)
            for (int b = 0; b < ny; b++)
                X[a + nu * b] = conj(gyu[b + ny * a]);
        int ok = LAPACKE_zpotrf_work(LAPACK_COL_MAJOR, 'L', nu, L, nu) == 0;
        if (ok) {
            /* reject a numerically singular Guu (e.g. a bin without excitation) */
            double dmin = INFINITY, dmax = 0.0;
            for (int a = 0; a < nu; a++) {
                double d = creal(L[a + nu * a]);
                dmin = fmin(dmin, d), dmax = fmax(dmax, d);
            }
            ok = dmax > 0.0 && dmin > 1e-7 * dmax && dmax * dmax > 1e-24 * trmax;
        }
        if (ok)
            ok = LAPACKE_zpotrs_work(LAPACK_COL_MAJOR, 'L', nu, ny, L, nu, X, nu) == 0;
        for (int a = 0; a < ny; a++)
            for (int b = 0; b < nu; b++)
                h1[a + ny * b] = ok ? conj(X[b + nu * a]) : CMPLX(nan, nan);
        if (H2) {
            /* H2^H = Gyu^-1 Gyy (Gyy Hermitian). */
            double complex *h2 = H2 + (size_t)ny * nu * j;
            memcpy(L, gyu, (size_t)nu * nu * sizeof *L);
            memcpy(X, gyy, (size_t)nu * nu * sizeof *X);
            int ok2 = LAPACKE_zgesv_work(LAPACK_COL_MAJOR, nu, nu, L, nu, ipiv, X, nu) == 0;
            for (int a = 0; a < nu && ok2; a++)
                ok2 = isfinite(creal(X[a])) && isfinite(cimag(X[a]));
            for (int a = 0; a < ny; a++)
                for (int b = 0; b < nu; b++)
                    h2[a + ny * b] = ok2 ? conj(X[b + nu * a]) : CMPLX(nan, nan);
        }
        if (coh_ord)
            for (int a = 0; a < ny; a++)
                for (int b = 0; b < nu; b++) {
                    double den = creal(gyy[a + ny * a]) * creal(guu[b + nu * b]);
                    double g = gyu[a + ny * b] * conj(gyu[a + ny * b]);
                    coh_ord[(size_t)ny * nu * j + a + ny * b] = den > 0.0 ? g / den : nan;
                }
        if (coh_mult)
            for (int a = 0; a < ny; a++) {
                double complex s = 0.0;
                for (int b = 0; b < nu; b++)
                    s += h1[a + ny * b] * conj(gyu[a + ny * b]);
                double den = creal(gyy[a + ny * a]);
                coh_mult[(size_t)ny * j + a] = (ok && den > 0.0) ? creal(s) / den : nan;
            }
    }
    free(L), free(X), free(ipiv);
    return GFST_OK;
}
