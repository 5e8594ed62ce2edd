/* Free-decay fits and shaker parameters (paper section 3.1.2, Eq. 26-28). */
#include "gfst/ident.h"

#include <complex.h>
#include <fftw3.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"
#include "nonnull_internal.h"

enum { NPAR = 5, PENCIL_MAX = 600, MIN_SAMPLES = 16, LM_MAXIT = 200, GUARD_MAX = 32 };

/* p = [A, B, sigma, wd, offset]: y = exp(-sigma tau) (A cos wd tau + B sin wd tau) + offset.
 * J (may be NULL) receives the derivatives with respect to p. */
static double decay_model(const double p[NPAR], double tau, double *J)
{
    double e = exp(-p[2] * tau), c = cos(p[3] * tau), s = sin(p[3] * tau);
    double osc = e * (p[0] * c + p[1] * s);
    if (J) {
        J[0] = e * c;
        J[1] = e * s;
        J[2] = -tau * osc;
        J[3] = tau * e * (p[1] * c - p[0] * s);
        J[4] = 1.0;
    }
    return osc + p[4];
}

static double sum_sq_resid(int n0, int n, const double *t, const double *y, const double p[NPAR])
{
    double s = 0.0;
    for (int i = n0; i < n; i++) {
        double r = y[i] - decay_model(p, t[i] - t[0], NULL);
        s += r * r;
    }
    return s;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Frequency [Hz] of the largest spectral peak of x (m samples, step dt), above one
 * cycle per record, from a 4x zero-padded FFT. */
static gfst_status peak_frequency(int m, const double *x, double dt, double *f, gfst_err *err)
{
    int nfft = 4 * m, nf = nfft / 2 + 1;
    double *in = fftw_malloc((size_t)nfft * sizeof *in);
    fftw_complex *X = fftw_malloc((size_t)nf * sizeof *X);
    fftw_plan plan = (in && X) ? fftw_plan_dft_r2c_1d(nfft, in, X, FFTW_ESTIMATE) : NULL;
    if (!plan) {
        fftw_free(in), fftw_free(X);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    double mean = 0.0;
    for (int i = 0; i < m; i++)
        mean += x[i] / m;
    for (int i = 0; i < nfft; i++)
        in[i] = i < m ? x[i] - mean : 0.0;
    fftw_execute(plan);
    int jbest = -1;
    double best = -1.0;
    for (int j = 4; j < nf; j++) {
        double a = creal(X[j] * conj(X[j]));
        if (a > best)
            best = a, jbest = j;
    }
    *f = jbest > 0 ? jbest / (nfft * dt) : 0.0;
    fftw_destroy_plan(plan);
    fftw_free(in), fftw_free(X);
    return GFST_OK;
}

/* Matrix pencil on nd samples x[k] (spacing h): the damped pole exp((-sigma + i wd) h). */
static gfst_status matrix_pencil(int nd, const double *x, double h, double *sigma, double *wd,
                                 gfst_err *err)
{
    const int L = nd / 3, rows = nd - L, cols = L + 1, order = 3;
    double *Hk = malloc((size_t)rows * cols * sizeof *Hk);
    double *S = malloc((size_t)cols * sizeof *S);
    double *U = malloc((size_t)rows * cols * sizeof *U);
    double *VT = malloc((size_t)cols * cols * sizeof *VT);
    double *V1 = malloc((size_t)L * order * sizeof *V1);
    double *V2 = malloc((size_t)L * order * sizeof *V2);
    int rc = GFST_OK;
    if (!Hk || !S || !U || !VT || !V1 || !V2) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for the matrix pencil");
        goto done;
    }
    for (int c = 0; c < cols; c++)
        for (int r = 0; r < rows; r++)
            Hk[r + (size_t)rows * c] = x[r + c];
    lapack_int info = LAPACKE_dgesdd(LAPACK_COL_MAJOR, 'S', rows, cols, Hk, rows, S, U, rows,
                                     VT, cols);
    if (info != 0) {
        rc = gfst_fail(err, GFST_ELAPACK, "y", "the SVD of the Hankel matrix failed (info %d)",
                       (int)info);
        goto done;
    }
    /* Signal subspace: the first three right singular vectors, V1 without its last row and
     * V2 without its first; the poles are the eigenvalues of pinv(V1) V2. */
    for (int q = 0; q < order; q++)
        for (int r = 0; r < L; r++) {
            V1[r + (size_t)L * q] = VT[q + (size_t)cols * r];
            V2[r + (size_t)L * q] = VT[q + (size_t)cols * (r + 1)];
        }
    info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', L, order, order, V1, L, V2, L);
    if (info != 0) {
        rc = gfst_fail(err, GFST_ENOCONV, "y", "y holds no damped oscillation (rank-deficient pencil)");
        goto done;
    }
    double Z[9], wr[3], wi[3], vdum[1];
    for (int q = 0; q < order; q++)
        for (int r = 0; r < order; r++)
            Z[r + 3 * q] = V2[r + (size_t)L * q];
    info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', order, Z, order, wr, wi, vdum, 1, vdum, 1);
    int best = -1;
    for (int q = 0; q < order && info == 0; q++)
        if (wi[q] > 0.0 && (best < 0 || wi[q] > wi[best]))
            best = q;
    if (best < 0) {
        rc = gfst_fail(err, GFST_EARG, "y", "y holds no damped oscillation (the fitted poles are real)");
        goto done;
    }
    double complex z = wr[best] + I * wi[best];
    *sigma = -log(cabs(z)) / h;
    *wd = carg(z) / h;
done:
    free(Hk), free(S), free(U), free(VT), free(V1), free(V2);
    return rc;
}

/* Amplitudes and offset by linear least squares for fixed sigma, wd. */
static gfst_status linear_amplitudes(int n0, int n, const double *t, const double *y, double p[NPAR],
                                     gfst_err *err)
{
    int m = n - n0;
    double *A = malloc((size_t)m * 3 * sizeof *A), *b = malloc((size_t)m * sizeof *b);
    if (!A || !b) {
        free(A), free(b);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    for (int i = 0; i < m; i++) {
        double tau = t[n0 + i] - t[0], e = exp(-p[2] * tau);
        A[i] = e * cos(p[3] * tau);
        A[i + m] = e * sin(p[3] * tau);
        A[i + 2 * m] = 1.0;
        b[i] = y[n0 + i];
    }
    lapack_int info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', m, 3, 1, A, m, b, m);
    if (info == 0)
        p[0] = b[0], p[1] = b[1], p[4] = b[2];
    free(A), free(b);
    return info == 0 ? GFST_OK
                     : gfst_fail(err, GFST_ESINGULAR, "y", "the amplitude fit is singular");
}

/* Levenberg-Marquardt (Marquardt's diagonal scaling) on samples n0..n-1. */
static int levenberg_marquardt(int n0, int n, const double *t, const double *y, double p[NPAR],
                               int *iterations)
{
    double cost = sum_sq_resid(n0, n, t, y, p), lambda = 1e-3;
    double scale = fmax(fabs(p[3]), 1e-300), amp = fmax(hypot(p[0], p[1]), 1e-300);
    int it;
    for (it = 0; it < LM_MAXIT; it++) {
        double JTJ[NPAR * NPAR] = {0}, JTr[NPAR] = {0}, J[NPAR];
        for (int i = n0; i < n; i++) {
            double r = y[i] - decay_model(p, t[i] - t[0], J);
            for (int a = 0; a < NPAR; a++) {
                JTr[a] += J[a] * r;
                for (int b = 0; b <= a; b++)
                    JTJ[a + NPAR * b] += J[a] * J[b];
            }
        }
        int accepted = 0, converged = 0;
        while (!accepted && lambda < 1e12) {
            double Aa[NPAR * NPAR], d[NPAR];
            memcpy(Aa, JTJ, sizeof Aa);
            memcpy(d, JTr, sizeof d);
            for (int a = 0; a < NPAR; a++)
                Aa[a + NPAR * a] *= 1.0 + lambda;
            if (LAPACKE_dposv(LAPACK_COL_MAJOR, 'L', NPAR, 1, Aa, NPAR, d, NPAR) != 0) {
                lambda *= 10.0;
                continue;
            }
            double q[NPAR];
            for (int a = 0; a < NPAR; a++)
                q[a] = p[a] + d[a];
            double c2 = sum_sq_resid(n0, n, t, y, q);
            if (c2 <= cost) {
                converged = cost - c2 <= 1e-15 * cost;
                for (int a = 0; a < NPAR; a++) {
                    double s = (a == 2 || a == 3) ? scale : amp;
                    if (fabs(d[a]) > 1e-10 * s)
                        break;
                    if (a == NPAR - 1)
                        converged = 1;
                }
                memcpy(p, q, sizeof q);
                cost = c2;
                lambda = fmax(lambda / 3.0, 1e-12);
                accepted = 1;
            } else {
                lambda *= 4.0;
            }
        }
        if (!accepted || converged)
            break;
    }
    *iterations = it + 1;
    return GFST_OK;
}

/* Start values of sigma, wd (p[2], p[3]) by the matrix pencil on a window of the record:
 * the part holding 95 % of the oscillation's energy, doubled, past the guard band of a
 * possible release transient (skip < 0) or the skip samples given; decimated to about 8
 * samples per period or more. */
static gfst_status pencil_start(int n, const double *ys, int skip, double dt, double p[NPAR], gfst_err *err)
{
    int p0 = skip < 0 ? (n / 20 < GUARD_MAX ? n / 20 : GUARD_MAX) : skip;
    int m = n - p0, rc;
    double mean = 0.0, tot = 0.0, cum = 0.0;
    for (int i = p0; i < n; i++)
        mean += ys[i] / m;
    for (int i = p0; i < n; i++)
        tot += (ys[i] - mean) * (ys[i] - mean);
    int i95 = m;
    for (int i = p0; i < n; i++) {
        cum += (ys[i] - mean) * (ys[i] - mean);
        if (cum >= 0.95 * tot) {
            i95 = i - p0 + 1;
            break;
        }
    }
    int nw = 2 * i95 < 64 ? 64 : 2 * i95;
    if (nw > m)
        nw = m;
    double fpk = 0.0;
    if ((rc = peak_frequency(nw, ys + p0, dt, &fpk, err)))
        return rc;
    double per = fpk > 0.0 ? 1.0 / (8.0 * fpk * dt) : nw;
    int dec = nw / 300, dmax = per < nw ? (int)per : nw;
    if (dec > dmax)
        dec = dmax;
    if (dec < 1)
        dec = 1;
    int nd = nw / dec;
    if (nd > PENCIL_MAX)
        nd = PENCIL_MAX;
    double *xd = malloc((size_t)nd * sizeof *xd);
    if (!xd)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    for (int k = 0; k < nd; k++)
        xd[k] = ys[p0 + (size_t)k * dec] - mean;
    rc = matrix_pencil(nd, xd, dec * dt, &p[2], &p[3], err);
    free(xd);
    return rc;
}

/* Release transient: fit without a guard band of leading samples, extrapolate back over
 * it and drop up to the last sample beyond 6 robust standard deviations; if that lies past
 * the guard band, move the band on and repeat.  *n0: the first sample kept; r: n scratch. */
static gfst_status drop_transient(int n, const double *t, const double *ys, double p[NPAR], double *r, int *n0,
                                  int *iterations, gfst_err *err)
{
    int base = *n0, guard = (n - *n0) / 20 < GUARD_MAX ? (n - *n0) / 20 : GUARD_MAX, rc, iters = 0;
    for (int pass = 0; pass < 8; pass++) {
        int nfit = base + guard;
        if (n - nfit < MIN_SAMPLES)
            break;
        if ((rc = linear_amplitudes(nfit, n, t, ys, p, err)))
            return rc;
        levenberg_marquardt(nfit, n, t, ys, p, &iters);
        *iterations += iters;
        int m = n - nfit;
        for (int i = nfit; i < n; i++)
            r[i - nfit] = fabs(ys[i] - decay_model(p, t[i] - t[0], NULL));
        qsort(r, (size_t)m, sizeof *r, cmp_double);
        double sd = 1.4826 * r[m / 2];
        int last = -1, iend = base + 2 * guard < n ? base + 2 * guard : n;
        for (int i = base; i < iend; i++)
            if (fabs(ys[i] - decay_model(p, t[i] - t[0], NULL)) > 6.0 * sd)
                last = i;
        if (last < 0)
            break;
        *n0 = last + 1;
        if (last < base + guard)
            break;
        base = *n0;
    }
    return GFST_OK;
}

/* The fitted decay p on samples n0..n-1 as a gfst_ident_decay_fit, after the checks that it
 * is one: an oscillation above the noise, 3 periods or more, sampled finely enough, decaying
 * below half its amplitude.  resid (may be NULL): ys - fit at every sample. */
static gfst_status decay_result(int n, const double *t, const double *ys, int n0, double dt, const double p[NPAR],
                                int iterations, gfst_ident_decay_fit *fit, double *resid, gfst_err *err)
{
    double ss_fit = 0.0, ss_res = 0.0;
    for (int i = 0; i < n; i++) {
        double mdl = decay_model(p, t[i] - t[0], NULL);
        if (resid)
            resid[i] = ys[i] - mdl;
        if (i >= n0) {
            ss_res += (ys[i] - mdl) * (ys[i] - mdl);
            ss_fit += (mdl - p[4]) * (mdl - p[4]);
        }
    }
    if (!(ss_fit > 4.0 * ss_res))
        return gfst_fail(err, GFST_EARG, "y",
                         "y holds no damped oscillation above the noise (the fit explains %.2g of "
                         "the power left in the residual; at least 4 is needed)",
                         ss_res > 0.0 ? ss_fit / ss_res : 0.0);
    const double T = t[n - 1] - t[n0], sigma = p[2], wd = fabs(p[3]);
    const double wn = hypot(sigma, wd);
    if (wd * T / (2.0 * M_PI) < 3.0)
        return gfst_fail(err, GFST_EARG, "y",
                         "the record is too short: it spans %.2g periods of the %.4g Hz oscillation; "
                         "a free-decay fit needs at least 3", wd * T / (2.0 * M_PI), wd / (2.0 * M_PI));
    if (2.0 * wd * dt > M_PI / 2.0)
        return gfst_fail(err, GFST_EARG, "t",
                         "the record is sampled too coarsely: the %.4g Hz oscillation needs a "
                         "sample rate above %.4g Hz", wd / (2.0 * M_PI), 4.0 * wd / (2.0 * M_PI));
    if (!(sigma > 0.0) || exp(-sigma * T) > 0.5)
        return gfst_fail(err, GFST_EARG, "y",
                         "the record does not decay: its amplitude falls only to %.0f %% over %.3g s; "
                         "a free-decay record must fall below half its initial amplitude",
                         100.0 * exp(-sigma * T), T);
    fit->sigma = sigma;
    fit->f_hz = wn / (2.0 * M_PI);
    fit->fd_hz = wd / (2.0 * M_PI);
    fit->zeta = sigma / wn;
    fit->amp = hypot(p[0], p[1]);
    fit->phase = atan2(-p[1] * (p[3] < 0 ? -1.0 : 1.0), p[0]);
    fit->offset = p[4];
    fit->rms_resid = sqrt(ss_res / (n - n0));
    fit->snr_db = ss_res > 0.0 ? 10.0 * log10(ss_fit / ss_res) : INFINITY;
    fit->skip = n0;
    fit->iterations = iterations;
    return GFST_OK;
}

/* The fit of a centred record scaled to unit peak (see gfst_ident_free_decay). */
static gfst_status fit_scaled(int n, const double *t, const double *ys, int skip, double dt,
                              gfst_ident_decay_fit *fit, double *resid, gfst_err *err)
{
    int n0 = skip > 0 ? skip : 0, iters = 0, total_iters = 0;
    double p[NPAR] = {0};
    int rc = pencil_start(n, ys, skip, dt, p, err);
    if (rc)
        return rc;
    double *r = malloc((size_t)n * sizeof *r);
    if (!r)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    if (skip < 0 && (rc = drop_transient(n, t, ys, p, r, &n0, &total_iters, err)))
        goto done;
    if (n - n0 < MIN_SAMPLES) {
        rc = gfst_fail(err, GFST_EARG, "y", "the record is too short: fewer than %d samples "
                       "remain after the release transient", MIN_SAMPLES);
        goto done;
    }
    if ((rc = linear_amplitudes(n0, n, t, ys, p, err)))
        goto done;
    levenberg_marquardt(n0, n, t, ys, p, &iters);
    total_iters += iters;
    rc = decay_result(n, t, ys, n0, dt, p, total_iters, fit, resid, err);
done:
    free(r);
    return rc;
}

gfst_status gfst_ident_free_decay(int n, const double *t, const double *y, int skip,
                                  gfst_ident_decay_fit *fit, double *resid, gfst_err *err)
{
    if (!t || !y || !fit)
        return gfst_fail(err, GFST_EARG, "y", "t, y and fit must be given");
    if (n < MIN_SAMPLES || (skip > 0 && n - skip < MIN_SAMPLES))
        return gfst_fail(err, GFST_EARG, "y",
                         "the record is too short: a free-decay fit needs at least %d samples "
                         "after the skipped ones, got %d", MIN_SAMPLES, skip > 0 ? n - skip : n);
    int rc;
    if ((rc = gfst_la_check_finite((size_t)n, t, "t", err)) ||
        (rc = gfst_la_check_finite((size_t)n, y, "y", err)))
        return rc;
    const double dt = (t[n - 1] - t[0]) / (n - 1);
    if (!(dt > 0.0))
        return gfst_fail(err, GFST_EARG, "t", "t must be increasing");
    for (int i = 1; i < n; i++)
        if (fabs(t[i] - t[i - 1] - dt) > 1e-6 * dt)
            return gfst_fail(err, GFST_EARG, "t",
                             "t must be uniformly sampled (step %d is %.6g s, the mean %.6g s)",
                             i, t[i] - t[i - 1], dt);

    /* Work on y centred and scaled to unit peak: any physical unit or size of record. */
    double ymean = 0.0, yscale = 0.0;
    for (int i = 0; i < n; i++)
        ymean += y[i] / n;
    for (int i = 0; i < n; i++)
        yscale = fmax(yscale, fabs(y[i] - ymean));
    if (!(yscale > 0.0) || !isfinite(yscale))
        return gfst_fail(err, GFST_EARG, "y", "y holds no damped oscillation (it is constant)");
    double *ys = malloc((size_t)n * sizeof *ys);
    if (!ys)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    for (int i = 0; i < n; i++)
        ys[i] = (y[i] - ymean) / yscale;
    rc = fit_scaled(n, t, ys, skip, dt, fit, resid, err);
    if (rc == GFST_OK) {
        fit->amp *= yscale;
        fit->offset = fit->offset * yscale + ymean;
        fit->rms_resid *= yscale;
        if (resid)
            for (int i = 0; i < n; i++)
                resid[i] *= yscale;
    }
    free(ys);
    return rc;
}

gfst_status gfst_ident_shaker_from_decay(double f1, double f2, double zeta1, double dm, double *m,
                                         double *k, double *c, gfst_err *err)
{
    GFST_NONNULL(err, m, k, c);
    if (!(f1 > 0.0) || !isfinite(f1))
        return gfst_fail(err, GFST_EARG, "f1", "f1 must be positive and finite");
    if (!(f2 > 0.0) || !(f2 < f1))
        return gfst_fail(err, GFST_EARG, "f2",
                         "f2 (%.6g Hz) must be positive and below f1 (%.6g Hz): the added "
                         "mass must lower the natural frequency", f2, f1);
    if (!(dm > 0.0) || !isfinite(dm))
        return gfst_fail(err, GFST_EARG, "dm", "dm must be positive and finite");
    if (!(zeta1 >= 0.0) || !isfinite(zeta1))
        return gfst_fail(err, GFST_EARG, "zeta", "the damping ratio must be finite and >= 0");
    double r = f1 / f2;
    *m = dm / (r * r - 1.0);                     /* Eq. 28 */
    *k = *m * (2.0 * M_PI * f1) * (2.0 * M_PI * f1); /* Eq. 26 */
    *c = 2.0 * zeta1 * sqrt(*k * *m);
    return GFST_OK;
}
