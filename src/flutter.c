/* Flutter by the p-k method on tabulated aerodynamics and by eigenvalues of the
 * RFA aeroelastic state space (paper Eq. 32-33), with mode tracking over V. */
#include "gfst/flutter.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"
#include "gfst/rfa.h"
#include "bump_internal.h"
#include "nonnull_internal.h"

/* ---- not-a-knot cubic splines over k ---------------------------------------------- */

gfst_status gfst_flutter_check_kgrid(int nk, const double *k, gfst_err *err)
{
    GFST_NONNULL(err, k);
    for (int q = 0; q < nk; q++) {
        if (!isfinite(k[q]) || k[q] < 0.0)
            return gfst_fail(err, GFST_EARG, "k", "reduced frequencies must be finite and >= 0 "
                             "(k(%d) = %g)", q + 1, k[q]);
        if (q > 0 && !(k[q] > k[q - 1]))
            return gfst_fail(err, GFST_EARG, "k", "k must be strictly increasing (k(%d) <= k(%d))",
                             q + 1, q);
    }
    return GFST_OK;
}

void gfst_flutter_ktable_free(gfst_flutter_ktable *t)
{
    if (!t)
        return;
    free(t->k);
    free(t->y);
    free(t->m2);
    memset(t, 0, sizeof *t);
}

gfst_status gfst_flutter_ktable_init(gfst_flutter_ktable *t, int nel, int nk, const double *k,
                             const double complex *Q, gfst_err *err)
{
    GFST_NONNULL(err, t, Q);
    memset(t, 0, sizeof *t);
    if (nel < 1 || nk < 2)
        return gfst_fail(err, GFST_ESIZE, "k", "at least two reduced frequencies are needed");
    int rc = gfst_flutter_check_kgrid(nk, k, err);
    if (rc != GFST_OK)
        return rc;
    int ns = 2 * nel;
    t->k = malloc((size_t)nk * sizeof *t->k);
    t->y = malloc((size_t)ns * nk * sizeof *t->y);
    t->m2 = calloc((size_t)ns * nk, sizeof *t->m2);
    double *rhs = malloc((size_t)ns * nk * sizeof *rhs);
    double *ab = malloc((size_t)7 * nk * sizeof *ab);
    lapack_int *ipiv = malloc((size_t)nk * sizeof *ipiv);
    if (!t->k || !t->y || !t->m2 || !rhs || !ab || !ipiv) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for the k interpolation");
        goto done;
    }
    t->nel = nel;
    t->nk = nk;
    memcpy(t->k, k, (size_t)nk * sizeof *k);
    for (int q = 0; q < nk; q++)
        for (int e = 0; e < nel; e++) {
            double complex z = Q[e + (size_t)nel * q];
            if (!isfinite(creal(z)) || !isfinite(cimag(z))) {
                rc = gfst_fail(err, GFST_ENONFINITE, "Q", "Q has a NaN or Inf value");
                goto done;
            }
            t->y[e + (size_t)ns * q] = creal(z);
            t->y[nel + e + (size_t)ns * q] = cimag(z);
        }
    if (nk == 2)
        goto done;   /* linear: zero curvature */
    if (nk == 3) {   /* the parabola: constant curvature */
        for (int s = 0; s < ns; s++) {
            double d0 = (t->y[s + ns] - t->y[s]) / (k[1] - k[0]);
            double d1 = (t->y[s + 2 * ns] - t->y[s + ns]) / (k[2] - k[1]);
            double m = 2.0 * (d1 - d0) / (k[2] - k[0]);
            for (int q = 0; q < 3; q++)
                t->m2[s + (size_t)ns * q] = m;
        }
        goto done;
    }
    /* Second derivatives: interior continuity rows and not-a-knot end rows (a band of
     * two sub- and super-diagonals), solved by dgbsv for all series at once. */
    const int kl = 2, ku = 2, ldab = 2 * kl + ku + 1;
    memset(ab, 0, (size_t)ldab * nk * sizeof *ab);
#define AB(i, j) ab[(kl + ku + (i) - (j)) + (size_t)ldab * (j)]
    int n = nk;
    double h0 = k[1] - k[0], h1 = k[2] - k[1];
    AB(0, 0) = h1;
    AB(0, 1) = -(h0 + h1);
    AB(0, 2) = h0;
    for (int i = 1; i < n - 1; i++) {
        double hm = k[i] - k[i - 1], hp = k[i + 1] - k[i];
        AB(i, i - 1) = hm;
        AB(i, i) = 2.0 * (hm + hp);
        AB(i, i + 1) = hp;
    }
    double ha = k[n - 2] - k[n - 3], hb = k[n - 1] - k[n - 2];
    AB(n - 1, n - 3) = hb;
    AB(n - 1, n - 2) = -(ha + hb);
    AB(n - 1, n - 1) = ha;
#undef AB
    for (int s = 0; s < ns; s++) {
        rhs[0 + (size_t)nk * s] = 0.0;
        rhs[n - 1 + (size_t)nk * s] = 0.0;
        for (int i = 1; i < n - 1; i++) {
            double hm = k[i] - k[i - 1], hp = k[i + 1] - k[i];
            double dm = (t->y[s + (size_t)ns * i] - t->y[s + (size_t)ns * (i - 1)]) / hm;
            double dp = (t->y[s + (size_t)ns * (i + 1)] - t->y[s + (size_t)ns * i]) / hp;
            rhs[i + (size_t)nk * s] = 6.0 * (dp - dm);
        }
    }
    lapack_int info = LAPACKE_dgbsv(LAPACK_COL_MAJOR, n, kl, ku, ns, ab, ldab, ipiv, rhs, nk);
    if (info != 0) {
        rc = gfst_fail(err, GFST_ELAPACK, "k", "the spline system is singular (info %d)", (int)info);
        goto done;
    }
    for (int s = 0; s < ns; s++)
        for (int q = 0; q < nk; q++)
            t->m2[s + (size_t)ns * q] = rhs[q + (size_t)nk * s];
done:
    free(rhs);
    free(ab);
    free(ipiv);
    if (rc != GFST_OK)
        gfst_flutter_ktable_free(t);
    return rc;
}

/* The table interval [k[lo], k[lo+1]] holding x (the end ones beyond the table). */
static int ktable_interval(const gfst_flutter_ktable *t, double x)
{
    int lo = 0, hi = t->nk - 1;
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (t->k[mid] > x)
            hi = mid;
        else
            lo = mid;
    }
    return lo;
}

void gfst_flutter_ktable_eval(const gfst_flutter_ktable *t, double x, double *re, double *im)
{
    int ns = 2 * t->nel, lo = ktable_interval(t, x), hi = lo + 1;
    double h = t->k[hi] - t->k[lo], a = (t->k[hi] - x) / h, bb = (x - t->k[lo]) / h;
    double ca = (a * a * a - a) * h * h / 6.0, cb = (bb * bb * bb - bb) * h * h / 6.0;
    const double *ylo = t->y + (size_t)ns * lo, *yhi = t->y + (size_t)ns * hi;
    const double *mlo = t->m2 + (size_t)ns * lo, *mhi = t->m2 + (size_t)ns * hi;
    for (int e = 0; e < t->nel; e++) {
        re[e] = a * ylo[e] + bb * yhi[e] + ca * mlo[e] + cb * mhi[e];
        int f = t->nel + e;
        im[e] = a * ylo[f] + bb * yhi[f] + ca * mlo[f] + cb * mhi[f];
    }
}

void gfst_flutter_ktable_eval_d(const gfst_flutter_ktable *t, double x, double *re, double *im, double *dre, double *dim)
{
    int ns = 2 * t->nel, lo = ktable_interval(t, x), hi = lo + 1;
    double h = t->k[hi] - t->k[lo], a = (t->k[hi] - x) / h, bb = (x - t->k[lo]) / h;
    double ca = (a * a * a - a) * h * h / 6.0, cb = (bb * bb * bb - bb) * h * h / 6.0;
    /* d/dx of the same cubic: a' = -1/h, b' = 1/h */
    double da = -(3.0 * a * a - 1.0) * h / 6.0, db = (3.0 * bb * bb - 1.0) * h / 6.0;
    const double *ylo = t->y + (size_t)ns * lo, *yhi = t->y + (size_t)ns * hi;
    const double *mlo = t->m2 + (size_t)ns * lo, *mhi = t->m2 + (size_t)ns * hi;
    for (int e = 0; e < t->nel; e++) {
        int f = t->nel + e;
        re[e] = a * ylo[e] + bb * yhi[e] + ca * mlo[e] + cb * mhi[e];
        im[e] = a * ylo[f] + bb * yhi[f] + ca * mlo[f] + cb * mhi[f];
        dre[e] = (yhi[e] - ylo[e]) / h + da * mlo[e] + db * mhi[e];
        dim[e] = (yhi[f] - ylo[f]) / h + da * mlo[f] + db * mhi[f];
    }
}

/* ---- shared pieces ---------------------------------------------------------------- */

/* Damping measure g = 2 Re(s) / |s| (flutter.h). */
double gfst_flutter_damping(double complex s)
{
    double a = cabs(s);
    return a > 0.0 ? 2.0 * creal(s) / a : 0.0;
}

typedef struct eigws {
    int N;
    double *A, *wr, *wi, *work;
    lapack_int lwork;
} eigws;

static int eigws_init(eigws *w, int N)
{
    memset(w, 0, sizeof *w);
    w->N = N;
    w->A = malloc((size_t)N * N * sizeof *w->A);
    w->wr = malloc((size_t)N * sizeof *w->wr);
    w->wi = malloc((size_t)N * sizeof *w->wi);
    if (!w->A || !w->wr || !w->wi)
        return GFST_ENOMEM;
    double q = 0.0;
    memset(w->A, 0, (size_t)N * N * sizeof *w->A);
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', N, w->A, N, w->wr, w->wi,
                                         NULL, 1, NULL, 1, &q, -1);
    w->lwork = info == 0 && q >= 1.0 ? (lapack_int)q : 4 * N;
    w->work = malloc((size_t)w->lwork * sizeof *w->work);
    return w->work ? GFST_OK : GFST_ENOMEM;
}

static void eigws_free(eigws *w)
{
    free(w->A);
    free(w->wr);
    free(w->wi);
    free(w->work);
}

/* Eigenvalues of w->A (destroyed). */
static int eigws_run(eigws *w)
{
    lapack_int info = LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', w->N, w->A, w->N, w->wr, w->wi,
                                         NULL, 1, NULL, 1, w->work, w->lwork);
    return info == 0 ? GFST_OK : GFST_ELAPACK;
}

/* Distances within this relative tolerance are a tie (e.g. a prediction on the axis
 * between the pair leaving a coalescence, s = +-sigma + i w). */
#define TIE_TOL 1e-9

/* Two roots within SAME_ROOT_TOL of a's size are one root (held by one mode only). */
#define SAME_ROOT_TOL 1e-7

static int same_root(double complex a, double complex b, double rel)
{
    return cabs(a - b) <= rel * fmax(cabs(a), 1e-300);
}

/* The one rule that settles two modes' claim on a root, in every assignment of roots to
 * modes here: the mode predicted nearer keeps it; distances equal within TIE_TOL are a
 * tie (exact arithmetic cannot decide them), won by the lower mode.  1 when mode a, at
 * distance da from the root, keeps it against mode b at db. */
static int roots_claim(double da, int a, double db, int b)
{
    if (fabs(da - db) <= TIE_TOL * fmax(da, db))
        return a < b;
    return da < db;
}

/* The eigenvalue with Im >= 0 nearest to s, of a tie the less stable (larger Re);
 * excluded[] marks taken ones (may be NULL). */
static int nearest_root(const eigws *w, double complex s, const int *excluded)
{
    int best = -1;
    double dbest = INFINITY;
    for (int i = 0; i < w->N; i++) {
        if (w->wi[i] < 0.0 || (excluded && excluded[i]))
            continue;
        double d = cabs(w->wr[i] + I * w->wi[i] - s);
        int tie = best >= 0 && fabs(d - dbest) <= TIE_TOL * fmax(d, dbest);
        if (tie ? w->wr[i] > w->wr[best] : d < dbest) {
            if (!tie || d < dbest)
                dbest = d;
            best = i;
        }
    }
    return best;
}

/* In-vacuo roots of M qdd + C qd + K q = 0 from MiK = M^-1 K, MiC = M^-1 C: the n
 * roots with Im > 0 in ascending frequency, completed by real roots nearest zero. */
static int vacuum_roots(int n, const double *MiK, const double *MiC, double complex *s0)
{
    eigws w;
    int N = 2 * n, rc = eigws_init(&w, N);
    int *used = calloc((size_t)N, sizeof *used);
    if (rc != GFST_OK || !used) {
        eigws_free(&w);
        free(used);
        return GFST_ENOMEM;
    }
    memset(w.A, 0, (size_t)N * N * sizeof *w.A);
    for (int i = 0; i < n; i++) {
        w.A[i + (size_t)N * (n + i)] = 1.0;
        for (int j = 0; j < n; j++) {
            w.A[n + i + (size_t)N * j] = -MiK[i + (size_t)n * j];
            w.A[n + i + (size_t)N * (n + j)] = -MiC[i + (size_t)n * j];
        }
    }
    rc = eigws_run(&w);
    /* Oscillatory: Im > 1e-6 of the largest |root|; below, a root is real (a rigid-body
     * double zero comes out of dgeev as two reals or a pair of Im ~ sqrt(eps) |A|^(1/2),
     * which must not decide the order of the modes). */
    double smax = 0.0;
    for (int i = 0; i < N && rc == GFST_OK; i++)
        smax = fmax(smax, hypot(w.wr[i], w.wi[i]));
    double wtol = 1e-6 * smax;
    for (int m = 0; m < n && rc == GFST_OK; m++) {
        int best = -1;
        for (int i = 0; i < N; i++) {   /* lowest positive frequency */
            if (used[i] || !(w.wi[i] > wtol))
                continue;
            if (best < 0 || w.wi[i] < w.wi[best])
                best = i;
        }
        if (best < 0)
            for (int i = 0; i < N; i++) {   /* real roots, nearest zero first */
                if (used[i] || fabs(w.wi[i]) > wtol)
                    continue;
                if (best < 0 || fabs(w.wr[i]) < fabs(w.wr[best]))
                    best = i;
            }
        if (best < 0) {
            rc = GFST_EUNSUP;
            break;
        }
        used[best] = 1;
        s0[m] = fabs(w.wi[best]) > wtol ? w.wr[best] + I * w.wi[best] : w.wr[best];
    }
    eigws_free(&w);
    free(used);
    return rc;
}

/* 1 when every entry of x (n values) is at most 1e100 in magnitude: the state matrices
 * built from M^-1 K etc. must leave dgeev's balancing room to square and sum them
 * (NaN there reaches LAPACK's XERBLA). */
static int within_scale(size_t n, const double *x)
{
    for (size_t i = 0; i < n; i++)
        if (!(fabs(x[i]) <= 1e100))
            return 0;
    return 1;
}

/* X = M^-1 B for nb columns (B n x nb), by LU; returns GFST_ESINGULAR if M is singular. */
static int solve_m(int n, const double *M, int nb, const double *B, double *X, double *lu, lapack_int *ipiv)
{
    memcpy(lu, M, (size_t)n * n * sizeof *lu);
    memcpy(X, B, (size_t)n * nb * sizeof *X);
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, lu, n, ipiv);
    if (info != 0)
        return GFST_ESINGULAR;
    info = LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n, nb, lu, n, ipiv, X, n);
    return info == 0 ? GFST_OK : GFST_ELAPACK;
}

/* Root of one mode at velocity V from a predicted root. */
typedef int (*solve_fn)(void *ctx, double V, double complex s_pred, double complex *s_out);

/* Neutral band of the damping g = 2 Re(s) / |s| (relative to |s|): an undamped root
 * (e.g. below a coalescence, where Re s = 0 in exact arithmetic) gives |g| of rounding
 * size, and its sign must not decide anything. */
#define FLUTTER_GTOL 1e-9

/* Lowest crossing of g out of the neutral band to g > FLUTTER_GTOL over the sweep, refined
 * by the Illinois method while g is outside the band, by bisection on g > FLUTTER_GTOL once
 * a point inside it is met (a neutral stretch below flutter). */
static void find_flutter(void *ctx, solve_fn solve, int n, int nv, const double *V,
                         const double complex *s, gfst_flutter_res *res)
{
    const double gtol = FLUTTER_GTOL;
    res->Vf = NAN;
    res->ff = NAN;
    res->mode = 0;
    for (int m = 0; m < n; m++) {
        for (int iv = 1; iv < nv; iv++) {
            double complex sa = s[m + (size_t)n * (iv - 1)], sb = s[m + (size_t)n * iv];
            double ga = gfst_flutter_damping(sa), gb = gfst_flutter_damping(sb);
            if (!(ga <= gtol && gb > gtol && cimag(sb) > 1e-9 * cabs(sb)))
                continue;
            if (!isnan(res->Vf) && V[iv - 1] >= res->Vf)
                break;
            /* lo: g <= gtol, hi: g > gtol */
            double lo = V[iv - 1], hi = V[iv], flo = ga, fhi = gb;
            double complex slo = sa, shi = sb;
            int neutral = !(flo < -gtol), last = 0;   /* last: side replaced last, -1 lo, 1 hi */
            for (int it = 0; it < 60 && !neutral && hi - lo > 1e-13 * hi; it++) {
                double c = hi - fhi * (hi - lo) / (fhi - flo), fc;
                double complex sc, pred = slo + (c - lo) / (hi - lo) * (shi - slo);
                if (solve(ctx, c, pred, &sc) != GFST_OK)
                    break;
                fc = gfst_flutter_damping(sc);
                if (fabs(fc) <= gtol) {   /* in the band: bisect on [c, hi] */
                    lo = c; slo = sc;
                    neutral = 1;
                } else if (fc > gtol) {
                    hi = c; fhi = fc; shi = sc;
                    if (last == 1)
                        flo *= 0.5;   /* Illinois: lo kept twice */
                    last = 1;
                } else {
                    lo = c; flo = fc; slo = sc;
                    if (last == -1)
                        fhi *= 0.5;
                    last = -1;
                }
            }
            for (int it = 0; it < 60 && neutral && hi - lo > 1e-13 * hi; it++) {
                double cm = 0.5 * (lo + hi);
                double complex pred = slo + (cm - lo) / (hi - lo) * (shi - slo), sm;
                if (solve(ctx, cm, pred, &sm) != GFST_OK)
                    break;
                if (gfst_flutter_damping(sm) > gtol) {
                    hi = cm; shi = sm;
                } else {
                    lo = cm; slo = sm;
                }
            }
            if (isnan(res->Vf) || hi < res->Vf) {
                res->Vf = hi;
                res->ff = cimag(shi) / (2.0 * M_PI);
                res->mode = m + 1;
            }
            break;
        }
    }
}

/* Root of mode m at V[iv] predicted linearly from the grid (s: n x nv, s0: in vacuo). */
static double complex grid_predict(int n, int iv, const double *V, const double complex *s,
                                   const double complex *s0, int m)
{
    if (iv == 0)
        return s0[m];
    double complex s1 = s[m + (size_t)n * (iv - 1)];
    if (iv == 1)
        return s1;
    double complex s2 = s[m + (size_t)n * (iv - 2)];
    return s1 + (V[iv] - V[iv - 1]) / (V[iv - 1] - V[iv - 2]) * (s1 - s2);
}

static gfst_status check_common(int n, const double *M, const double *C, const double *K,
                                int nv, const double *V, double rho, double b, gfst_err *err)
{
    if (n < 1)
        return gfst_fail(err, GFST_ESIZE, "Mhh", "Mhh must not be empty");
    int rc;
    size_t nn = (size_t)n * n;
    if ((rc = gfst_la_check_finite(nn, M, "Mhh", err)) || (rc = gfst_la_check_finite(nn, C, "Chh", err)) ||
        (rc = gfst_la_check_finite(nn, K, "Khh", err)))
        return rc;
    if (nv < 1)
        return gfst_fail(err, GFST_ESIZE, "V", "V must not be empty");
    for (int i = 0; i < nv; i++) {
        if (!(V[i] > 0.0) || !isfinite(V[i]))
            return gfst_fail(err, GFST_EARG, "V", "velocities must be finite and positive");
        if (i > 0 && !(V[i] > V[i - 1]))
            return gfst_fail(err, GFST_EARG, "V", "V must be strictly increasing");
    }
    if (!(rho > 0.0) || !isfinite(rho))
        return gfst_fail(err, GFST_EARG, "rho", "the air density rho must be positive");
    if (!(b > 0.0) || !isfinite(b))
        return gfst_fail(err, GFST_EARG, "b", "the reference length b must be positive");
    /* Scale: the products formed below (rho V^2 / 2, V / b, the eigenproblem's squared
       norms) must not overflow, or NaN reaches LAPACK (dgebal's XERBLA). */
    const double big = 1e100;
    const char *nm[3] = {"Mhh", "Chh", "Khh"};
    const double *mat[3] = {M, C, K};
    for (int m = 0; m < 3; m++)
        for (size_t i = 0; i < nn; i++)
            if (fabs(mat[m][i]) > big)
                return gfst_fail(err, GFST_ENONFINITE, nm[m], "%s has an entry above 1e100 in magnitude "
                                 "(the eigenproblem would overflow): scale the units", nm[m]);
    /* a mass matrix that is not positive definite gives no physical roots (NaN damping) */
    double *S = malloc(nn * sizeof *S);
    if (!S)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            S[i + (size_t)j * n] = 0.5 * (M[i + (size_t)j * n] + M[j + (size_t)i * n]);
    lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'L', n, S, n);
    free(S);
    if (info != 0)
        return gfst_fail(err, GFST_ENOTPD, "Mhh", "Mhh must be positive definite");
    double vmax = V[nv - 1], vmin = V[0];
    if (!(0.5 * rho * vmax * vmax <= big))
        return gfst_fail(err, GFST_ENONFINITE, "rho", "the dynamic pressure rho V^2 / 2 = %g at V = %g "
                         "is above 1e100 (it would overflow): scale the units", 0.5 * rho * vmax * vmax, vmax);
    if (!(vmax / b <= big) || !(b / vmin <= big))
        return gfst_fail(err, GFST_ENONFINITE, "b", "V / b must lie between 1e-100 and 1e100 "
                         "(it would overflow): scale the units");
    return GFST_OK;
}

/* ---- p-k -------------------------------------------------------------------------- */

typedef struct pkctx {
    int n, nk, track;
    double rho, b, kfloor;
    double *MiK, *MiC;        /* M^-1 K, M^-1 C: the two halves of MiKC */
    gfst_flutter_ktable tab;  /* splines of M^-1 Q */
    double *qr, *qi, *qi2;    /* n x n values at k */
    eigws w;
    int *excl;                /* 2n flags for nearest_root */
    double complex *taken;    /* n roots held by other modes (pk_branch_root) */
    int maxit, nfail;
    /* tracking only: k derivatives, F, dF/ds, dF/dk (n x n), zgetri workspace */
    double *dqr, *dqi;
    double complex *F, *Fs, *Fk, *zwork;
    lapack_int *zpiv, lzwork;
    /* setup only: the LU of M, right-hand sides, M^-1 [K C], M^-1 Q at the nk k */
    double *lu, *rhs, *MiKC;
    lapack_int *ipiv;
    double complex *MiQ;
    gfst_bump mem;            /* the block all the arrays above are placed in */
} pkctx;

static void pk_layout(pkctx *c, gfst_bump *b)
{
    size_t n = (size_t)c->n, nn = n * n, nt = c->track ? nn : 0;
    c->qr = gfst_bump_take(b, nn, sizeof *c->qr);
    c->qi = gfst_bump_take(b, nn, sizeof *c->qi);
    c->qi2 = gfst_bump_take(b, nn, sizeof *c->qi2);
    c->excl = gfst_bump_take(b, 2 * n, sizeof *c->excl);
    c->taken = gfst_bump_take(b, n, sizeof *c->taken);
    c->dqr = gfst_bump_take(b, nt, sizeof *c->dqr);
    c->dqi = gfst_bump_take(b, nt, sizeof *c->dqi);
    c->F = gfst_bump_take(b, nt, sizeof *c->F);
    c->Fs = gfst_bump_take(b, nt, sizeof *c->Fs);
    c->Fk = gfst_bump_take(b, nt, sizeof *c->Fk);
    c->zwork = gfst_bump_take(b, c->track ? (size_t)c->lzwork : 0, sizeof *c->zwork);
    c->zpiv = gfst_bump_take(b, c->track ? n : 0, sizeof *c->zpiv);
    c->lu = gfst_bump_take(b, nn, sizeof *c->lu);
    c->rhs = gfst_bump_take(b, 2 * nn, sizeof *c->rhs);
    c->MiKC = gfst_bump_take(b, 2 * nn, sizeof *c->MiKC);
    c->ipiv = gfst_bump_take(b, n, sizeof *c->ipiv);
    c->MiQ = gfst_bump_take(b, nn * (size_t)c->nk, sizeof *c->MiQ);
}

static void pk_free(pkctx *c)
{
    eigws_free(&c->w);
    gfst_flutter_ktable_free(&c->tab);
    gfst_bump_close(&c->mem);
}

/* Input checks of the p-k methods. */
static gfst_status pk_check(int n, const double *M, const double *C, const double *K, int nk, const double *k,
                            const double complex *Q, int nv, const double *V, double rho, double b, gfst_err *err)
{
    int rc = check_common(n, M, C, K, nv, V, rho, b, err);
    if (rc != GFST_OK)
        return rc;
    if (nk < 2)
        return gfst_fail(err, GFST_ESIZE, "k", "at least two reduced frequencies are needed");
    if ((rc = gfst_flutter_check_kgrid(nk, k, err)) != GFST_OK)
        return rc;
    if (!(k[nk - 1] <= 1e100))
        return gfst_fail(err, GFST_ENONFINITE, "k", "k must not exceed 1e100 (the spline would overflow)");
    size_t nn = (size_t)n * n;
    for (size_t i = 0; i < nn * nk; i++)
        if (!isfinite(creal(Q[i])) || !isfinite(cimag(Q[i])))
            return gfst_fail(err, GFST_ENONFINITE, "Qhh", "Qhh has a NaN or Inf value");
        else if (!(cabs(Q[i]) <= 1e100))
            return gfst_fail(err, GFST_ENONFINITE, "Qhh", "Qhh has an entry above 1e100 in magnitude "
                             "(it would overflow): scale the units");
    return GFST_OK;
}

/* Checks, M^-1 K, M^-1 C, the splines of M^-1 Q(k) and the in-vacuo roots s0 (n). */
static gfst_status pk_setup(pkctx *c, int n, const double *M, const double *C, const double *K,
                            int nk, const double *k, const double complex *Q, int nv, const double *V,
                            double rho, double b, int track, double complex *s0, gfst_err *err)
{
    memset(c, 0, sizeof *c);
    int rc = pk_check(n, M, C, K, nk, k, Q, nv, V, rho, b, err);
    if (rc != GFST_OK)
        return rc;
    size_t nn = (size_t)n * n;
    c->n = n;
    c->nk = nk;
    c->track = track;
    c->rho = rho;
    c->b = b;
    c->kfloor = 1e-4 * k[nk - 1];
    c->maxit = 100;
    if (track) {
        double complex wq = 0.0;
        lapack_int info = LAPACKE_zgetri_work(LAPACK_COL_MAJOR, n, NULL, n, NULL, &wq, -1);
        c->lzwork = info == 0 && creal(wq) >= n ? (lapack_int)creal(wq) : 64 * (lapack_int)n;
    }
    pk_layout(c, &c->mem);
    if (gfst_bump_open(&c->mem) != 0 || eigws_init(&c->w, 2 * n) != GFST_OK)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the p-k solution");
    pk_layout(c, &c->mem);
    memcpy(c->rhs, K, nn * sizeof *c->rhs);
    memcpy(c->rhs + nn, C, nn * sizeof *c->rhs);
    if (solve_m(n, M, 2 * n, c->rhs, c->MiKC, c->lu, c->ipiv) != GFST_OK)
        return gfst_fail(err, GFST_ESINGULAR, "Mhh", "Mhh must be non-singular");
    if (!within_scale(2 * nn, c->MiKC))
        return gfst_fail(err, GFST_ENONFINITE, "Mhh", "Mhh^-1 Khh or Mhh^-1 Chh has an entry above 1e100 "
                         "(Mhh is tiny against Khh, Chh): scale the units");
    c->MiK = c->MiKC;
    c->MiC = c->MiKC + nn;
    /* M^-1 Q(k_j): real and imaginary parts as 2n right-hand sides (LU reused). */
    for (int q = 0; q < nk; q++) {
        for (size_t i = 0; i < nn; i++) {
            c->rhs[i] = creal(Q[i + nn * q]);
            c->rhs[nn + i] = cimag(Q[i + nn * q]);
        }
        LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', n, 2 * n, c->lu, n, c->ipiv, c->rhs, n);
        if (!within_scale(2 * nn, c->rhs))
            return gfst_fail(err, GFST_ENONFINITE, "Qhh", "Mhh^-1 Qhh has an entry above 1e100 (Mhh is tiny "
                             "against Qhh): scale the units");
        for (size_t i = 0; i < nn; i++)
            c->MiQ[i + nn * q] = c->rhs[i] + I * c->rhs[nn + i];
    }
    if ((rc = gfst_flutter_ktable_init(&c->tab, (int)nn, nk, k, c->MiQ, err)) != GFST_OK)
        return rc;
    if (vacuum_roots(n, c->MiK, c->MiC, s0) != GFST_OK)
        return gfst_fail(err, GFST_ELAPACK, "Khh", "the in-vacuo eigenvalue problem failed");
    return GFST_OK;
}

static void pk_matrix(pkctx *c, double V, double k)
{
    int n = c->n, N = 2 * n;
    double qinf = 0.5 * c->rho * V * V, keff = fmax(k, c->kfloor);
    gfst_flutter_ktable_eval(&c->tab, k, c->qr, c->qi);
    if (keff != k)
        gfst_flutter_ktable_eval(&c->tab, keff, c->qi2, c->qi);
    double fd = qinf * c->b / (V * keff);
    double *A = c->w.A;
    memset(A, 0, (size_t)N * N * sizeof *A);
    for (int i = 0; i < n; i++)
        A[i + (size_t)N * (n + i)] = 1.0;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            size_t e = i + (size_t)n * j;
            A[n + i + (size_t)N * j] = -c->MiK[e] + qinf * c->qr[e];
            A[n + i + (size_t)N * (n + j)] = -c->MiC[e] + fd * c->qi[e];
        }
}

/* A root is real when |Im s| <= PK_REAL_TOL |s|: Newton converges to 1e-11 |s|, and dgeev
 * may return a nearly double real root as a pair with Im of rounding size; such a root is
 * put on the axis, so that its sign or exact zero decides nothing. */
#define PK_REAL_TOL 1e-9

static int pk_is_real(double complex s)
{
    return fabs(cimag(s)) <= PK_REAL_TOL * cabs(s);
}

static double complex pk_real_snap(double complex s)
{
    return pk_is_real(s) ? creal(s) : s;
}

/* k iteration of one mode from a predicted root; with avoid, the first pick skips the
 * eigenvalue nearest to *avoid (a root already taken by another mode). */
static int pk_iterate(pkctx *c, double V, double complex s_pred, const double complex *avoid,
                      double complex *s_out)
{
    double complex s = s_pred;
    int converged = 0;
    for (int it = 0; it < c->maxit; it++) {
        double k = fabs(cimag(s)) * c->b / V;
        pk_matrix(c, V, k);
        if (eigws_run(&c->w) != GFST_OK)
            return GFST_ELAPACK;
        int i;
        if (avoid && it == 0) {
            memset(c->excl, 0, (size_t)c->w.N * sizeof *c->excl);
            int t = nearest_root(&c->w, *avoid, NULL);
            if (t >= 0)
                c->excl[t] = 1;
            i = nearest_root(&c->w, s, c->excl);
        } else {
            i = nearest_root(&c->w, s, NULL);
        }
        if (i < 0)
            return GFST_ENOCONV;
        s = c->w.wr[i] + I * c->w.wi[i];
        double knew = c->w.wi[i] * c->b / V;
        if (fabs(knew - k) <= 1e-12 + 1e-10 * k) {
            converged = 1;
            break;
        }
    }
    if (!converged)
        c->nfail++;
    *s_out = pk_real_snap(s);
    return GFST_OK;
}

/* The branch rule, where a mode meets a branch point (a double root: a complex pair
 * meeting on the real axis, or two roots coalescing) and which root it continues on is a
 * choice, not continuity: of the roots (Im s >= 0) of c->w, the matrix of the k iteration
 * that gave sr, about as near the last root cur as sr (within twice its distance) and not
 * held by another mode (taken, nt values), the least stable (largest Re s); past a pair
 * meeting on the real axis that is the real root that shows divergence.  A complex pick
 * is refined by the k iteration (its k differs from that of c->w). */
static int pk_branch_root(pkctx *c, double V, double complex cur, double complex sr,
                          const double complex *taken, int nt, double complex *out)
{
    double d = 2.0 * cabs(sr - cur);
    double complex best = sr;
    int found = 0;
    for (int i = 0; i < c->w.N; i++) {
        double complex z = pk_real_snap(c->w.wr[i] + I * c->w.wi[i]);
        if (cimag(z) < 0.0 || cabs(z - cur) > d)
            continue;
        int held = 0;
        for (int j = 0; j < nt && !held; j++)
            held = same_root(z, taken[j], SAME_ROOT_TOL);
        if (!held && (!found || creal(z) > creal(best))) {
            best = z;
            found = 1;
        }
    }
    if (!found || cabs(best - sr) <= 1e-12 * fmax(cabs(sr), 1e-300)) {
        *out = sr;
        return GFST_OK;
    }
    if (cimag(best) == 0.0) {   /* a real eigenvalue of the k = 0 matrix is a p-k root */
        *out = best;
        return GFST_OK;
    }
    return pk_iterate(c, V, best, NULL, out);
}

static int pk_solve(void *vctx, double V, double complex s_pred, double complex *s_out)
{
    return pk_iterate(vctx, V, s_pred, NULL, s_out);
}

/* All modes at V[iv] by the k iteration from predicted roots (pred: n scratch). */
static gfst_status pk_eig_step(pkctx *c, int iv, const double *V, double complex *s, double complex *pred,
                               const double complex *s0, gfst_err *err)
{
    int n = c->n;
    double complex *sv = s + (size_t)n * iv;
    for (int m = 0; m < n; m++) {
        pred[m] = grid_predict(n, iv, V, s, s0, m);
        if (pk_iterate(c, V[iv], pred[m], NULL, &sv[m]) != GFST_OK)
            return gfst_fail(err, GFST_ELAPACK, "Qhh", "dgeev failed at V = %g", V[iv]);
    }
    /* A root that reached the real axis since the last grid speed takes the branch rule
     * (pk_branch_root), as in tracking. */
    for (int m = 0; m < n && iv > 0; m++) {
        double complex last = s[m + (size_t)n * (iv - 1)], sr;
        if (pk_is_real(last) || !pk_is_real(sv[m]))
            continue;
        if (pk_iterate(c, V[iv], pred[m], NULL, &sr) != GFST_OK)
            return gfst_fail(err, GFST_ELAPACK, "Qhh", "dgeev failed at V = %g", V[iv]);
        int nt = 0;
        for (int j = 0; j < n; j++)
            if (j != m)
                c->taken[nt++] = sv[j];
        if (pk_branch_root(c, V[iv], last, sr, c->taken, nt, &sv[m]) != GFST_OK)
            return gfst_fail(err, GFST_ELAPACK, "Qhh", "dgeev failed at V = %g", V[iv]);
    }
    /* Two modes on one root: the one predicted farther from it looks again. */
    for (int m = 1; m < n; m++)
        for (int j = 0; j < m; j++) {
            if (!same_root(sv[m], sv[j], SAME_ROOT_TOL))
                continue;
            double dm = cabs(pred[m] - sv[m]), dj = cabs(pred[j] - sv[j]);
            int redo = roots_claim(dj, j, dm, m) ? m : j;
            double complex taken = sv[redo == m ? j : m];
            if (pk_iterate(c, V[iv], pred[redo], &taken, &sv[redo]) != GFST_OK)
                return gfst_fail(err, GFST_ELAPACK, "Qhh", "dgeev failed at V = %g", V[iv]);
        }
    return GFST_OK;
}

gfst_status gfst_flutter_pk(int n, const double *M, const double *C, const double *K,
                            int nk, const double *k, const double complex *Q,
                            int nv, const double *V, double rho, double b,
                            double complex *s, gfst_flutter_res *res, gfst_err *err)
{
    GFST_NONNULL(err, M, C, K, k, Q, V, s, res);
    pkctx c;
    double complex *s0 = n > 0 ? malloc((size_t)n * sizeof *s0) : NULL;
    double complex *pred = n > 0 ? malloc((size_t)n * sizeof *pred) : NULL;
    int rc = pk_setup(&c, n, M, C, K, nk, k, Q, nv, V, rho, b, 0, s0, err);
    if (rc == GFST_OK && (!s0 || !pred))
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for the p-k solution");
    for (int iv = 0; iv < nv && rc == GFST_OK; iv++)
        rc = pk_eig_step(&c, iv, V, s, pred, s0, err);
    if (rc == GFST_OK) {
        find_flutter(&c, pk_solve, n, nv, V, s, res);
        res->nfail = c.nfail;
        res->nsteps = nv;
    }
    free(s0);
    free(pred);
    pk_free(&c);
    return rc;
}

/* ---- p-k by root tracking --------------------------------------------------------- */

#define PK_NEWTON_MAXIT 12

/* Newton iteration on det F(s) = 0 from s0, with (M^-1 times) the p-k flutter matrix
 *   F(s) = s^2 I + s (M^-1 C - qinf (b/V) QI(k) / k) + M^-1 K - qinf QR(k),  k = Im(s) b / V,
 * whose roots are the fixed points of pk_iterate (QR + i QI = M^-1 Q; on the axis F is
 * the flutter matrix with Q(k)).  F is not analytic in s (k = Im s b / V), so the step
 * solves the real 2 x 2 system in (Re s, Im s) of  1 + tr(F^-1 dF/dx) dx + tr(F^-1 dF/dy) dy = 0
 * (d log det F = tr(F^-1 dF), one LU).  Returns 1 when converged, 0 otherwise. */
static int pk_newton(pkctx *c, double V, double complex s0, double complex *s_out)
{
    int n = c->n;
    size_t nn = (size_t)n * n;
    double qinf = 0.5 * c->rho * V * V, bv = c->b / V;
    double complex s = s0;
    int snapped = 0;
    for (int it = 0; it < PK_NEWTON_MAXIT; it++) {
        if (cimag(s) < 0.0)
            s = conj(s);   /* F(conj s) = conj F(s): follow the root with Im s >= 0 */
        double k = cimag(s) * bv;
        int low = k < c->kfloor;
        gfst_flutter_ktable_eval_d(&c->tab, k, c->qr, c->qi, c->dqr, c->dqi);
        if (low)   /* QI/k frozen at the floor, as in pk_matrix */
            gfst_flutter_ktable_eval(&c->tab, c->kfloor, c->qi2, c->qi);
        double beta = qinf * bv / (low ? c->kfloor : k);
        for (size_t e = 0; e < nn; e++) {
            double d = c->MiC[e] - beta * c->qi[e];
            double dbq = low ? 0.0 : beta * (c->dqi[e] - c->qi[e] / k);   /* d(beta QI)/dk */
            c->F[e] = s * d + c->MiK[e] - qinf * c->qr[e];
            c->Fs[e] = d;
            c->Fk[e] = -(s * dbq + qinf * c->dqr[e]);
        }
        for (int i = 0; i < n; i++) {
            c->F[i + (size_t)n * i] += s * s;
            c->Fs[i + (size_t)n * i] += 2.0 * s;
        }
        lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, c->F, n, c->zpiv);
        if (info > 0) {   /* exactly singular: s is a root */
            *s_out = s;
            return 1;
        }
        if (info < 0 || LAPACKE_zgetri_work(LAPACK_COL_MAJOR, n, c->F, n, c->zpiv, c->zwork, c->lzwork))
            return 0;
        double complex a = 0.0, ck = 0.0;   /* tr(F^-1 Fs), tr(F^-1 Fk) */
        for (int j = 0; j < n; j++)
            for (int i = 0; i < n; i++) {
                a += c->F[i + (size_t)n * j] * c->Fs[j + (size_t)n * i];
                ck += c->F[i + (size_t)n * j] * c->Fk[j + (size_t)n * i];
            }
        double complex cy = I * a + bv * ck;   /* d/dy = i d/ds + (b/V) d/dk */
        double det = creal(a) * cimag(cy) - creal(cy) * cimag(a);
        if (!(fabs(det) > 0.0) || !isfinite(det))
            return 0;
        double complex ds = -cimag(cy) / det + I * (cimag(a) / det);
        s += ds;
        if (!isfinite(creal(s)) || !isfinite(cimag(s)))
            return 0;
        if (cabs(ds) <= 1e-11 * cabs(s)) {
            if (cimag(s) != 0.0 && pk_is_real(s) && !snapped) {
                s = creal(s);   /* Newton from a real s stays real: converge on the axis */
                snapped = 1;
                continue;
            }
            *s_out = cimag(s) < 0.0 ? conj(s) : s;
            return 1;
        }
    }
    return 0;
}

/* Newton from the prediction, the k iteration if Newton fails (flutter refinement). */
static int pk_track_solve(void *vctx, double V, double complex s_pred, double complex *s_out)
{
    if (pk_newton(vctx, V, s_pred, s_out))
        return GFST_OK;
    return pk_iterate(vctx, V, s_pred, NULL, s_out);
}

/* Root of mode m at V extrapolated through the nh stored speeds (Lagrange, nh <= 3). */
static double complex pk_extrapolate(int n, int nh, const double *Vh, const double complex *Sh, int m, double V)
{
    double complex p = 0.0;
    for (int i = 0; i < nh; i++) {
        double l = 1.0;
        for (int j = 0; j < nh; j++)
            if (j != i)
                l *= (V - Vh[j]) / (Vh[i] - Vh[j]);
        p += l * Sh[m + (size_t)n * i];
    }
    return p;
}

/* Distance of each root cur[m] (at V) to its nearest neighbour among all roots: the other
 * modes' roots, every root's conjugate (its own too: a pair that may meet on the real
 * axis) and the real roots, untracked ones included (the eigenvalues of the k = 0 matrix
 * within 1e-6 of the axis; the one that is cur[m] itself excluded). */
static int pk_neighbour_dist(pkctx *c, double V, const double complex *cur, double *dist)
{
    int n = c->n, N = c->w.N;
    pk_matrix(c, V, 0.0);
    if (eigws_run(&c->w) != GFST_OK)
        return GFST_ELAPACK;
    for (int m = 0; m < n; m++) {
        double dm = INFINITY;
        for (int j = 0; j < n; j++) {
            if (j != m)
                dm = fmin(dm, cabs(cur[j] - cur[m]));
            if (j != m || !pk_is_real(cur[m]))
                dm = fmin(dm, cabs(conj(cur[j]) - cur[m]));
        }
        int self = -1;   /* the real eigenvalue nearest a real cur[m] is cur[m] */
        if (pk_is_real(cur[m])) {
            double ds = INFINITY;
            for (int i = 0; i < N; i++) {
                double complex z = c->w.wr[i] + I * c->w.wi[i];
                if (fabs(c->w.wi[i]) <= 1e-6 * cabs(z) && cabs(z - cur[m]) < ds) {
                    ds = cabs(z - cur[m]);
                    self = i;
                }
            }
        }
        for (int i = 0; i < N; i++) {
            double complex z = c->w.wr[i] + I * c->w.wi[i];
            if (i != self && fabs(c->w.wi[i]) <= 1e-6 * cabs(z))
                dm = fmin(dm, cabs(z - cur[m]));
        }
        dist[m] = dm;
    }
    return GFST_OK;
}

void gfst_flutter_pk_track_opts_default(gfst_flutter_pk_track_opts *o)
{
    if (o)
        memset(o, 0, sizeof *o);
}

/* State of the tracking over the speeds (one gfst_bump block). */
typedef struct pktrack {
    int n;
    double complex *s0;      /* n in-vacuo roots */
    double complex *pred;    /* n predicted roots */
    double complex *snew;    /* n roots at the speed tried */
    double complex *Sh;      /* n x 3: the roots at the last nh speeds taken, Vh */
    double *dist;            /* n: each root's distance to its nearest neighbour */
    int *okm;                /* n: the root of mode m is accepted */
    int *passive;            /* n: on the k iteration since a branch point */
    double Vh[3];
    int nh;
} pktrack;

static void pktrack_layout(pktrack *t, gfst_bump *b)
{
    size_t n = (size_t)t->n;
    t->s0 = gfst_bump_take(b, n, sizeof *t->s0);
    t->pred = gfst_bump_take(b, n, sizeof *t->pred);
    t->snew = gfst_bump_take(b, n, sizeof *t->snew);
    t->Sh = gfst_bump_take(b, 3 * n, sizeof *t->Sh);
    t->dist = gfst_bump_take(b, n, sizeof *t->dist);
    t->okm = gfst_bump_take(b, n, sizeof *t->okm);
    t->passive = gfst_bump_take(b, n, sizeof *t->passive);
}

/* Roots of every mode at Vn from the last ones (cur, at Vc): okm[m] when the root lies
 * nearer its prediction than a quarter, and nearer its last value than half, of its
 * distance to the nearest other root (pk_neighbour_dist), so that roots cannot pass each
 * other, nor reach the real axis, within a step.  The tracked modes first; the passive
 * ones (k iteration, up to maxit eigenproblems each) only for a step the tracked ones
 * accept (a step longer than hmin that fails is halved anyway). */
static int pk_track_try(pkctx *c, pktrack *t, double Vc, double Vn, double hmin, const double complex *cur,
                        int *all_ok)
{
    int n = c->n, rc = GFST_OK, ok = 1;
    for (int pass = 0; pass < 2 && rc == GFST_OK; pass++)
        for (int m = 0; m < n && rc == GFST_OK; m++) {
            if (t->passive[m] != pass || (!ok && Vn - Vc > hmin))
                continue;
            t->pred[m] = pk_extrapolate(n, t->nh, t->Vh, t->Sh, m, Vn);
            if (t->passive[m]) {   /* k iteration from the last root, checked the same way */
                int nf = c->nfail;
                rc = pk_iterate(c, Vn, cur[m], NULL, &t->snew[m]);
                /* a k iteration that does not converge says nothing of the step */
                t->okm[m] = c->nfail > nf || cabs(t->snew[m] - cur[m]) < 0.5 * t->dist[m];
            } else {
                t->okm[m] = pk_newton(c, Vn, t->pred[m], &t->snew[m]) &&
                            cabs(t->snew[m] - t->pred[m]) < 0.25 * t->dist[m] &&
                            cabs(t->snew[m] - cur[m]) < 0.5 * t->dist[m];
            }
            ok = ok && t->okm[m];
        }
    for (int m = 1; m < n && ok; m++)   /* two modes on one root */
        for (int j = 0; j < m; j++)
            if (cabs(t->snew[m] - t->snew[j]) <= 1e-8 * cabs(t->snew[m]))
                ok = t->okm[m] = 0;
    *all_ok = ok;
    return rc;
}

/* At the smallest step the modes that still fail (at a branch point: a pair meeting on the
 * real axis, or two roots coalescing) take the k iteration from their last root cur[m]
 * (extrapolation is poor there) and the branch rule, and continue by the k iteration to
 * the last speed.  A root is held by the modes before m and the accepted ones. */
static int pk_track_branch(pkctx *c, pktrack *t, double Vn, const double complex *cur, int *followed)
{
    int n = c->n, rc = GFST_OK;
    for (int m = 0; m < n && rc == GFST_OK; m++) {
        if (t->okm[m])
            continue;
        t->passive[m] = 1;
        followed[m] = 0;
        rc = pk_iterate(c, Vn, cur[m], NULL, &t->snew[m]);
        int nt = 0;
        for (int j = 0; j < n; j++)
            if (j != m && (j < m || t->okm[j]))
                c->taken[nt++] = t->snew[j];
        if (rc == GFST_OK)
            rc = pk_branch_root(c, Vn, cur[m], t->snew[m], c->taken, nt, &t->snew[m]);
        for (int j = 0; j < n && rc == GFST_OK; j++)   /* not on a root another mode holds */
            if (j != m && (j < m || t->okm[j]) && same_root(t->snew[m], t->snew[j], SAME_ROOT_TOL))
                rc = pk_iterate(c, Vn, cur[m], &t->snew[j], &t->snew[m]);
        for (int i = 0; i < t->nh; i++)   /* a fresh history: the predictor starts over */
            t->Sh[m + (size_t)n * i] = t->snew[m];
    }
    return rc;
}

/* Append the roots snew at Vn to the history (the last three speeds). */
static void pk_track_push(pktrack *t, double Vn)
{
    int n = t->n;
    if (t->nh == 3) {
        t->Vh[0] = t->Vh[1];
        t->Vh[1] = t->Vh[2];
        memmove(t->Sh, t->Sh + n, (size_t)2 * n * sizeof *t->Sh);
        t->nh = 2;
    }
    t->Vh[t->nh] = Vn;
    memcpy(t->Sh + (size_t)n * t->nh, t->snew, (size_t)n * sizeof *t->Sh);
    t->nh++;
}

/* Track from V[iv - 1] to V[iv] by steps h (halved while a step fails, doubled after one
 * that passes); *fresh: the last roots changed, their neighbour distances are due.  The
 * speeds taken are counted in *ns and recorded in o->steps. */
static gfst_status pk_track_interval(pkctx *c, pktrack *t, const double *V, int iv, double *h, int *fresh,
                                     const gfst_flutter_pk_track_opts *o, int *ns, int *followed, gfst_err *err)
{
    int n = c->n, rc = GFST_OK;
    double hgrid = V[iv] - V[iv - 1], hmin = 1e-6 * hgrid, Vc = V[iv - 1];
    *h = fmin(*h, hgrid);
    while (Vc < V[iv]) {
        double Vn = Vc + *h > V[iv] - 1e-9 * hgrid ? V[iv] : Vc + *h;
        const double complex *cur = t->Sh + (size_t)n * (t->nh - 1);
        int nfail0 = c->nfail;   /* nfail counts grid speeds only */
        if (*fresh && pk_neighbour_dist(c, Vc, cur, t->dist) != GFST_OK)
            return gfst_fail(err, GFST_ELAPACK, "Qhh", "dgeev failed at V = %g", Vc);
        *fresh = 0;
        int all_ok;
        rc = pk_track_try(c, t, Vc, Vn, hmin, cur, &all_ok);
        if (rc == GFST_OK && !all_ok && Vn - Vc > hmin) {
            c->nfail = nfail0;
            *h = 0.5 * (Vn - Vc);
            continue;
        }
        if (rc == GFST_OK)
            rc = pk_track_branch(c, t, Vn, cur, followed);
        if (rc != GFST_OK)
            return gfst_fail(err, GFST_ELAPACK, "Qhh", "dgeev failed at V = %g", Vn);
        if (Vn < V[iv])
            c->nfail = nfail0;
        if (all_ok && Vn - Vc >= 0.5 * *h)   /* (Vc + h) - Vc may round below h */
            *h *= 2.0;
        pk_track_push(t, Vn);
        if (*ns < o->maxsteps)
            o->steps[*ns] = Vn;
        (*ns)++;
        Vc = Vn;
        *fresh = 1;
    }
    return GFST_OK;
}

gfst_status gfst_flutter_pk_track(int n, const double *M, const double *C, const double *K,
                                  int nk, const double *k, const double complex *Q,
                                  int nv, const double *V, double rho, double b,
                                  const gfst_flutter_pk_track_opts *o, double complex *s, int *followed,
                                  gfst_flutter_res *res, gfst_err *err)
{
    GFST_NONNULL(err, M, C, K, k, Q, V, s, followed, res);
    gfst_flutter_pk_track_opts dflt;
    gfst_flutter_pk_track_opts_default(&dflt);
    if (!o)
        o = &dflt;
    if (o->maxsteps < 0 || (o->maxsteps > 0 && !o->steps))
        return gfst_fail(err, GFST_EARG, "steps", "steps must hold maxsteps >= 0 values");
    pkctx c;
    memset(&c, 0, sizeof c);
    pktrack t = {.n = n > 0 ? n : 0};
    gfst_bump bump = {0};
    pktrack_layout(&t, &bump);
    int rc = gfst_bump_open(&bump) == 0 ? GFST_OK
                                        : gfst_fail(err, GFST_ENOMEM, "", "out of memory for the p-k solution");
    pktrack_layout(&t, &bump);
    if (rc != GFST_OK || (rc = pk_setup(&c, n, M, C, K, nk, k, Q, nv, V, rho, b, 1, t.s0, err)) != GFST_OK)
        goto done;
    memset(t.passive, 0, (size_t)n * sizeof *t.passive);
    /* the lowest speed from the eigenproblem, as the 'eig' method */
    if ((rc = pk_eig_step(&c, 0, V, s, t.pred, t.s0, err)) != GFST_OK)
        goto done;
    t.Vh[0] = V[0];
    t.nh = 1;
    memcpy(t.Sh, s, (size_t)n * sizeof *t.Sh);
    for (int m = 0; m < n; m++)
        followed[m] = 1;
    int ns = 0;
    if (o->maxsteps > 0)
        o->steps[0] = V[0];
    ns = 1;
    if (o->progress)
        o->progress(o->progress_ctx, 1, nv);
    double h = nv > 1 ? V[1] - V[0] : 0.0;
    int fresh = 1;
    for (int iv = 1; iv < nv; iv++) {
        if ((rc = pk_track_interval(&c, &t, V, iv, &h, &fresh, o, &ns, followed, err)) != GFST_OK)
            goto done;
        memcpy(s + (size_t)n * iv, t.Sh + (size_t)n * (t.nh - 1), (size_t)n * sizeof *s);
        if (o->progress)
            o->progress(o->progress_ctx, iv + 1, nv);
    }
    find_flutter(&c, pk_track_solve, n, nv, V, s, res);
    res->nfail = c.nfail;
    res->nsteps = ns;
done:
    gfst_bump_close(&bump);
    pk_free(&c);
    return rc;
}

/* ---- state space ------------------------------------------------------------------ */

typedef struct ssctx {
    int n, ns;
    double rho, b;
    const double *M, *C, *K, *A0, *A1, *A2, *D, *E, *Rd;
    double *Mb, *B, *X, *lu;
    double *Aa, *Ba, *Ca, *Da;   /* aerodynamic state space of gfst_rfa_ss at V */
    lapack_int *ipiv;
    eigws w;
    double complex *s0, *pred;   /* n in-vacuo roots, n predicted roots */
    double *MiKC;                /* [M^-1 K, M^-1 C] */
    int *taken, *done_m;         /* 2n + ns roots, n modes assigned */
} ssctx;

/* M qdd + C qd + K q = f,  f = Ca xa + Da [q; qd; qdd],  xa' = Aa xa + Ba [q; qd; qdd]
 * (Eq. 33): qdd = Mb^-1 (-(K - Da1) q - (C - Da2) qd + Ca xa) with Mb = M - Da3, and the
 * lag rows [Ba1 Ba2 Aa] + Ba3 [qdd row]. */
static int ss_matrix(ssctx *c, double V)
{
    int n = c->n, ns = c->ns, N = 2 * n + ns;
    size_t nn = (size_t)n * n;
    double qinf = 0.5 * c->rho * V * V;
    if (gfst_rfa_ss(n, n, ns, c->A0, c->A1, c->A2, c->D, c->E, c->Rd, V, c->b, qinf, c->Aa, c->Ba, c->Ca,
                    c->Da, NULL) != GFST_OK)
        return GFST_EARG;
    for (size_t i = 0; i < nn; i++) {
        c->Mb[i] = c->M[i] - c->Da[2 * nn + i];
        c->B[i] = c->K[i] - c->Da[i];
        c->B[nn + i] = c->C[i] - c->Da[nn + i];
    }
    for (size_t i = 0; i < (size_t)n * ns; i++)
        c->B[2 * nn + i] = -c->Ca[i];
    if (solve_m(n, c->Mb, 2 * n + ns, c->B, c->X, c->lu, c->ipiv) != GFST_OK)
        return GFST_ESINGULAR;
    if (!within_scale((size_t)n * (2 * n + ns), c->X))
        return GFST_ENONFINITE;
    double *A = c->w.A;
    memset(A, 0, (size_t)N * N * sizeof *A);
    for (int i = 0; i < n; i++)
        A[i + (size_t)N * (n + i)] = 1.0;
    for (int j = 0; j < N; j++)
        for (int i = 0; i < n; i++)
            A[n + i + (size_t)N * j] = -c->X[i + (size_t)n * j];
    if (ns == 0)
        return eigws_run(&c->w);
    for (int j = 0; j < 2 * n; j++)
        for (int i = 0; i < ns; i++)
            A[2 * n + i + (size_t)N * j] = c->Ba[i + (size_t)ns * j];
    for (int j = 0; j < ns; j++)
        for (int i = 0; i < ns; i++)
            A[2 * n + i + (size_t)N * (2 * n + j)] = c->Aa[i + (size_t)ns * j];
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ns, N, n, 1.0, c->Ba + (size_t)ns * 2 * n, ns,
                A + n, N, 1.0, A + 2 * n, N);
    return eigws_run(&c->w);
}

static int ss_solve(void *vctx, double V, double complex s_pred, double complex *s_out)
{
    ssctx *c = vctx;
    int rc = ss_matrix(c, V);
    if (rc != GFST_OK)
        return rc;
    int i = nearest_root(&c->w, s_pred, NULL);
    if (i < 0)
        return GFST_ENOCONV;
    *s_out = c->w.wr[i] + I * c->w.wi[i];
    return GFST_OK;
}

void gfst_flutter_ss_opts_default(gfst_flutter_ss_opts *o)
{
    if (o)
        memset(o, 0, sizeof *o);
}

/* Sizes and scales of the RFA terms (the rest is checked by gfst_rfa_ss). */
static gfst_status ss_check(int n, int ns, const double *A0, const double *A1, const double *A2, const double *D,
                            const double *E, const double *Rd, gfst_err *err)
{
    if (ns < 0)
        return gfst_fail(err, GFST_ESIZE, "rfa", "the number of lag states must be >= 0");
    size_t nn = (size_t)n * n;
    const char *nm[6] = {"rfa.A0", "rfa.A1", "rfa.A2", "rfa.D", "rfa.E", "rfa.R"};
    const double *mat[6] = {A0, A1, A2, D, E, Rd};
    size_t len[6] = {nn, nn, nn, (size_t)n * ns, (size_t)n * ns, (size_t)ns};
    for (int m = 0; m < 6; m++)
        for (size_t i = 0; i < len[m]; i++)
            if (fabs(mat[m][i]) > 1e100)
                return gfst_fail(err, GFST_ENONFINITE, nm[m], "%s has an entry above 1e100 in magnitude "
                                 "(it would overflow): scale the units", nm[m]);
    return GFST_OK;
}

/* The arrays of ssctx and of the sweep (one gfst_bump block). */
static void ss_layout(ssctx *c, gfst_bump *b)
{
    size_t n = (size_t)c->n, ns1 = c->ns > 0 ? (size_t)c->ns : 1, N = 2 * n + (size_t)c->ns;
    size_t nn = n * n, nb = n * N;
    c->Mb = gfst_bump_take(b, nn, sizeof *c->Mb);
    c->lu = gfst_bump_take(b, nn, sizeof *c->lu);
    c->B = gfst_bump_take(b, nb, sizeof *c->B);
    c->X = gfst_bump_take(b, nb, sizeof *c->X);
    c->ipiv = gfst_bump_take(b, n, sizeof *c->ipiv);
    c->Aa = gfst_bump_take(b, ns1 * ns1, sizeof *c->Aa);
    c->Ba = gfst_bump_take(b, ns1 * 3 * n, sizeof *c->Ba);
    c->Ca = gfst_bump_take(b, n * ns1, sizeof *c->Ca);
    c->Da = gfst_bump_take(b, 3 * nn, sizeof *c->Da);
    c->s0 = gfst_bump_take(b, n, sizeof *c->s0);
    c->pred = gfst_bump_take(b, n, sizeof *c->pred);
    c->MiKC = gfst_bump_take(b, 2 * nn, sizeof *c->MiKC);
    c->taken = gfst_bump_take(b, N, sizeof *c->taken);
    c->done_m = gfst_bump_take(b, n, sizeof *c->done_m);
}

/* The RFA's own checks (finite, lag roots < 0) and the in-vacuo roots c->s0. */
static gfst_status ss_setup(ssctx *c, const double *V, gfst_err *err)
{
    int n = c->n;
    size_t nn = (size_t)n * n;
    gfst_status rc = gfst_rfa_ss(n, n, c->ns, c->A0, c->A1, c->A2, c->D, c->E, c->Rd, V[0], c->b,
                                 0.5 * c->rho * V[0] * V[0], c->Aa, c->Ba, c->Ca, c->Da, err);
    if (rc != GFST_OK)
        return rc;
    memcpy(c->B, c->K, nn * sizeof *c->B);
    memcpy(c->B + nn, c->C, nn * sizeof *c->B);
    if (solve_m(n, c->M, 2 * n, c->B, c->MiKC, c->lu, c->ipiv) != GFST_OK)
        return gfst_fail(err, GFST_ESINGULAR, "Mhh", "Mhh must be non-singular");
    if (!within_scale(2 * nn, c->MiKC))
        return gfst_fail(err, GFST_ENONFINITE, "Mhh", "Mhh^-1 Khh or Mhh^-1 Chh has an entry above 1e100 "
                         "(Mhh is tiny against Khh, Chh): scale the units");
    if (vacuum_roots(n, c->MiKC, c->MiKC + nn, c->s0) != GFST_OK)
        return gfst_fail(err, GFST_ELAPACK, "Khh", "the in-vacuo eigenvalue problem failed");
    return GFST_OK;
}

/* Greedy assignment of the eigenvalues of c->w to the modes' predictions c->pred: the
 * closest (mode, root) pair first, each root used once (the rule of roots_claim). */
static void ss_assign(ssctx *c, double complex *sv)
{
    int n = c->n;
    memset(c->taken, 0, (size_t)c->w.N * sizeof *c->taken);
    memset(c->done_m, 0, (size_t)n * sizeof *c->done_m);
    for (int a = 0; a < n; a++) {
        int bm = -1, br = -1;
        double bd = INFINITY;
        for (int m = 0; m < n; m++) {
            if (c->done_m[m])
                continue;
            int r = nearest_root(&c->w, c->pred[m], c->taken);
            if (r < 0)
                continue;
            double d = cabs(c->w.wr[r] + I * c->w.wi[r] - c->pred[m]);
            if (bm < 0 || !roots_claim(bd, bm, d, m)) {
                bd = d; bm = m; br = r;
            }
        }
        if (bm < 0) {   /* fewer roots than modes (cannot happen with Im >= 0 halves) */
            for (int m = 0; m < n; m++)
                if (!c->done_m[m])
                    sv[m] = c->pred[m];
            return;
        }
        c->taken[br] = 1;
        c->done_m[bm] = 1;
        sv[bm] = c->w.wr[br] + I * c->w.wi[br];
    }
}

gfst_status gfst_flutter_ss(int n, const double *M, const double *C, const double *K,
                            int ns, const double *A0, const double *A1, const double *A2,
                            const double *D, const double *E, const double *Rd,
                            int nv, const double *V, double rho, double b,
                            const gfst_flutter_ss_opts *o, double complex *s, gfst_flutter_res *res,
                            gfst_err *err)
{
    GFST_NONNULL(err, M, C, K, A0, A1, A2, V, s, res);
    GFST_NONNULL_IF(ns > 0, err, D, E, Rd);
    gfst_flutter_ss_opts dflt;
    gfst_flutter_ss_opts_default(&dflt);
    if (!o)
        o = &dflt;
    int rc = check_common(n, M, C, K, nv, V, rho, b, err);
    if (rc != GFST_OK || (rc = ss_check(n, ns, A0, A1, A2, D, E, Rd, err)) != GFST_OK)
        return rc;
    ssctx c = {.n = n, .ns = ns, .rho = rho, .b = b, .M = M, .C = C, .K = K,
               .A0 = A0, .A1 = A1, .A2 = A2, .D = D, .E = E, .Rd = Rd};
    gfst_bump bump = {0};
    ss_layout(&c, &bump);
    if (gfst_bump_open(&bump) != 0 || eigws_init(&c.w, 2 * n + ns) != GFST_OK) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for the state-space flutter solution");
        goto done;
    }
    ss_layout(&c, &bump);
    if ((rc = ss_setup(&c, V, err)) != GFST_OK)
        goto done;
    for (int iv = 0; iv < nv; iv++) {
        for (int m = 0; m < n; m++)
            c.pred[m] = grid_predict(n, iv, V, s, c.s0, m);
        rc = ss_matrix(&c, V[iv]);
        if (rc != GFST_OK) {
            rc = rc == GFST_ESINGULAR
                     ? gfst_fail(err, rc, "rfa.A2", "M - qinf (b/V)^2 A2 is singular at V = %g", V[iv])
                 : rc == GFST_ENONFINITE
                     ? gfst_fail(err, rc, "rfa", "the aeroelastic state matrix at V = %g has an entry above "
                                 "1e100 (M - qinf (b/V)^2 A2 is nearly singular, or the scales are extreme)", V[iv])
                     : gfst_fail(err, rc, "rfa", "dgeev failed at V = %g", V[iv]);
            goto done;
        }
        ss_assign(&c, s + (size_t)n * iv);
        if (o->progress)
            o->progress(o->progress_ctx, iv + 1, nv);
    }
    find_flutter(&c, ss_solve, n, nv, V, s, res);
    res->nfail = 0;
    res->nsteps = nv;
done:
    gfst_bump_close(&bump);
    eigws_free(&c.w);
    return rc;
}
