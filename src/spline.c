/* Infinite-plate and beam splines (interpolation matrices for displacement and slope). */
#include "gfst/spline.h"
#include "spline_internal.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nonnull_internal.h"

static gfst_status check_points(int n, const double *x, const double *y, const char *arg, gfst_err *err)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(x[i]) || !isfinite(y[i]))
            return gfst_fail(err, GFST_ENONFINITE, arg, "%s has a NaN or Inf coordinate (point %d)", arg, i + 1);
    return GFST_OK;
}

static int duplicates(int n, const double *x, const double *y, double tol, int *a, int *b)
{
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++)
            if (hypot(x[i] - x[j], y[i] - y[j]) <= tol) {
                *a = i;
                *b = j;
                return 1;
            }
    return 0;
}

static double tps(double r2)
{
    return r2 > 0.0 ? r2 * log(r2) : 0.0;
}

/* Second moments of the points about (cx, cy), in units of sc. */
static void moments(const gfst_spline_frame *f, int ns, const double *xs, const double *ys,
                    double *sxx, double *syy, double *sxy)
{
    *sxx = *syy = *sxy = 0.0;
    for (int i = 0; i < ns; i++) {
        double u = (xs[i] - f->cx) / f->sc, v = (ys[i] - f->cy) / f->sc;
        *sxx += u * u;
        *syy += v * v;
        *sxy += u * v;
    }
}

void gfst_spline_frame_of(int kind, int ns, const double *xs, const double *ys, gfst_spline_frame *f)
{
    double mx = 0.0, my = 0.0, r = 0.0;
    for (int i = 0; i < ns; i++) {
        mx += xs[i];
        my += ys[i];
    }
    mx /= ns > 0 ? ns : 1;
    my /= ns > 0 ? ns : 1;
    for (int i = 0; i < ns; i++)
        r = fmax(r, hypot(xs[i] - mx, ys[i] - my));
    f->kind = kind == GFST_SPLINE_BEAM ? GFST_SPLINE_BEAM : GFST_SPLINE_IPS;
    f->npoly = f->kind == GFST_SPLINE_BEAM ? 2 : 3;
    f->cx = mx;
    f->cy = my;
    f->sc = r > 0.0 ? r : 1.0;
    f->tx = 1.0;
    f->ty = 0.0;
    if (f->kind == GFST_SPLINE_BEAM) {
        /* line direction: principal axis of the centred points */
        double sxx, syy, sxy;
        moments(f, ns, xs, ys, &sxx, &syy, &sxy);
        double th = 0.5 * atan2(2.0 * sxy, sxx - syy);
        f->tx = cos(th);
        f->ty = sin(th);
    }
}

gfst_status gfst_spline_points(int kind, int ns, const double *xs, const double *ys, const char *arg,
                               gfst_spline_frame *f, gfst_err *err)
{
    int beam = kind == GFST_SPLINE_BEAM, nmin = beam ? 2 : 3;
    if (ns < nmin)
        return gfst_fail(err, GFST_ESIZE, arg, "the %s spline needs at least %d structural points, got %d",
                         beam ? "beam" : "plate", nmin, ns);
    int rc = check_points(ns, xs, ys, arg, err);
    if (rc)
        return rc;
    gfst_spline_frame_of(kind, ns, xs, ys, f);
    int a, b;
    if (duplicates(ns, xs, ys, 1e-10 * f->sc, &a, &b))
        return gfst_fail(err, GFST_EARG, arg, "structural points %d and %d coincide", a + 1, b + 1);
    if (!beam) {
        /* collinear: the smallest singular value of the centred coordinates vanishes */
        double sxx, syy, sxy;
        moments(f, ns, xs, ys, &sxx, &syy, &sxy);
        double tr = sxx + syy, det = sxx * syy - sxy * sxy;
        double lmin = 0.5 * tr - sqrt(fmax(0.25 * tr * tr - det, 0.0));
        if (lmin <= 1e-10 * tr)
            return gfst_fail(err, GFST_EARG, arg,
                             "the structural points are collinear: the plate spline is undetermined "
                             "(use gfst_spline_beam)");
        return GFST_OK;
    }
    for (int i = 0; i < ns; i++) {
        double u = (xs[i] - f->cx) / f->sc, v = (ys[i] - f->cy) / f->sc, d = fabs(-f->ty * u + f->tx * v);
        if (d > 1e-8)
            return gfst_fail(err, GFST_EARG, arg,
                             "the structural points are not collinear (point %d is off the line "
                             "by %.3g): use gfst_spline_ips", i + 1, d * f->sc);
    }
    return GFST_OK;
}

/* Scaled frame coordinates: (u, v) for the plate spline, the line abscissa s for the beam. */
static void to_frame(const gfst_spline_frame *f, double x, double y, double *u, double *v)
{
    *u = (x - f->cx) / f->sc;
    *v = (y - f->cy) / f->sc;
}

void gfst_spline_system(const gfst_spline_frame *f, int ns, const double *xs, const double *ys,
                        double *C, int ldc)
{
    const int np = f->npoly, m = ns + np;
    for (int j = 0; j < m; j++)
        for (int i = 0; i < m; i++)
            C[i + (size_t)ldc * j] = 0.0;
    for (int j = 0; j < ns; j++) {
        double uj, vj;
        to_frame(f, xs[j], ys[j], &uj, &vj);
        double *cj = C + (size_t)ldc * (np + j);
        if (f->kind == GFST_SPLINE_BEAM) {
            double sj = f->tx * uj + f->ty * vj;
            cj[0] = C[np + j] = 1.0;
            cj[1] = C[(np + j) + (size_t)ldc] = sj;
            for (int i = 0; i < ns; i++) {
                double ui, vi;
                to_frame(f, xs[i], ys[i], &ui, &vi);
                double d = fabs(f->tx * ui + f->ty * vi - sj);
                cj[np + i] = d * d * d;
            }
        } else {
            cj[0] = C[np + j] = 1.0;
            cj[1] = C[(np + j) + (size_t)ldc] = uj;
            cj[2] = C[(np + j) + (size_t)ldc * 2] = vj;
            for (int i = 0; i < ns; i++) {
                double ui, vi;
                to_frame(f, xs[i], ys[i], &ui, &vi);
                double du = ui - uj, dv = vi - vj;
                cj[np + i] = tps(du * du + dv * dv);
            }
        }
    }
}

void gfst_spline_rows(const gfst_spline_frame *f, int ns, const double *xs, const double *ys,
                      int na, const double *xa, const double *ya, double *Bz, double *Bx, int ldb)
{
    const int np = f->npoly;
    const double sc = f->sc;
    for (int i = 0; i < na; i++) {
        double u, v;
        to_frame(f, xa[i], ya[i], &u, &v);
        if (f->kind == GFST_SPLINE_BEAM) {
            double s = f->tx * u + f->ty * v;
            Bz[i] = 1.0;
            Bz[i + (size_t)ldb] = s;
            if (Bx) {
                Bx[i] = 0.0;
                Bx[i + (size_t)ldb] = f->tx / sc;   /* ds/dx = tx / sc */
            }
            for (int j = 0; j < ns; j++) {
                double uj, vj;
                to_frame(f, xs[j], ys[j], &uj, &vj);
                double d = s - (f->tx * uj + f->ty * vj);
                Bz[i + (size_t)ldb * (np + j)] = fabs(d) * d * d;
                if (Bx)
                    Bx[i + (size_t)ldb * (np + j)] = 3.0 * fabs(d) * d * f->tx / sc;
            }
        } else {
            Bz[i] = 1.0;
            Bz[i + (size_t)ldb] = u;
            Bz[i + (size_t)ldb * 2] = v;
            if (Bx) {
                Bx[i] = 0.0;
                Bx[i + (size_t)ldb] = 1.0 / sc;
                Bx[i + (size_t)ldb * 2] = 0.0;
            }
            for (int j = 0; j < ns; j++) {
                double uj, vj;
                to_frame(f, xs[j], ys[j], &uj, &vj);
                double du = u - uj, dv = v - vj, r2 = du * du + dv * dv;
                Bz[i + (size_t)ldb * (np + j)] = tps(r2);
                /* d/dx (r^2 ln r^2) = 2 dx (ln r^2 + 1), dx in scaled units, d/dx = (1/sc) d/du */
                if (Bx)
                    Bx[i + (size_t)ldb * (np + j)] = r2 > 0.0 ? 2.0 * du * (log(r2) + 1.0) / sc : 0.0;
            }
        }
    }
}

gfst_status gfst_spline_lu(int m, double *C, lapack_int *ipiv, double *work, lapack_int *iwork,
                           const char *arg, gfst_err *err)
{
    /* the _work variants: no NaN scan and no allocation (the placement calls this often) */
    double anorm = LAPACKE_dlange_work(LAPACK_COL_MAJOR, '1', m, m, C, m, work);
    lapack_int info = LAPACKE_dgetrf_work(LAPACK_COL_MAJOR, m, m, C, m, ipiv);
    double rcond = 0.0;
    if (info == 0)
        LAPACKE_dgecon_work(LAPACK_COL_MAJOR, '1', m, C, m, anorm, &rcond, work, iwork);
    if (info != 0 || !(rcond >= 1e-13))
        return gfst_fail(err, GFST_ESINGULAR, arg,
                         "the spline system for %s is singular (rcond %.2g): the points do not "
                         "determine the interpolation", arg, rcond);
    return GFST_OK;
}

/* G = B X with C X = [0; I]: the whole spline of one kind from xs to xa. */
static gfst_status spline(int kind, int ns, const double *xs, const double *ys, int na, const double *xa,
                          const double *ya, double *Gz, double *Gx, gfst_err *err)
{
    const char *arg = "xy_struct";
    if (na < 0)
        return gfst_fail(err, GFST_ESIZE, "xy_aero", "bad number of aero points");
    gfst_spline_frame f;
    int rc = gfst_spline_points(kind, ns, xs, ys, arg, &f, err);
    if (rc || (rc = check_points(na, xa, ya, "xy_aero", err)))
        return rc;
    const int m = ns + f.npoly;
    double *C = malloc((size_t)m * m * sizeof *C);
    double *X = calloc((size_t)m * ns, sizeof *X);
    double *Bz = malloc(((size_t)na * m + 1) * sizeof *Bz);
    double *Bx = Gx ? malloc(((size_t)na * m + 1) * sizeof *Bx) : NULL;
    lapack_int *ipiv = malloc(2 * (size_t)m * sizeof *ipiv);
    double *work = malloc(4 * (size_t)m * sizeof *work);
    if (!C || !X || !Bz || (Gx && !Bx) || !ipiv || !work) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    gfst_spline_system(&f, ns, xs, ys, C, m);
    gfst_spline_rows(&f, ns, xs, ys, na, xa, ya, Bz, Bx, na);
    if ((rc = gfst_spline_lu(m, C, ipiv, work, ipiv + m, arg, err)))
        goto done;
    for (int j = 0; j < ns; j++)
        X[f.npoly + j + (size_t)m * j] = 1.0;
    LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'N', m, ns, C, m, ipiv, X, m);
    /* G = B X */
    for (int j = 0; j < ns; j++)
        for (int i = 0; i < na; i++) {
            double sz = 0.0, sx = 0.0;
            for (int q = 0; q < m; q++) {
                sz += Bz[i + (size_t)na * q] * X[q + (size_t)m * j];
                if (Gx)
                    sx += Bx[i + (size_t)na * q] * X[q + (size_t)m * j];
            }
            Gz[i + (size_t)na * j] = sz;
            if (Gx)
                Gx[i + (size_t)na * j] = sx;
        }
done:
    free(C);
    free(X);
    free(Bz);
    free(Bx);
    free(ipiv);
    free(work);
    return rc;
}

gfst_status gfst_spline_ips(int ns, const double *xs, const double *ys, int na, const double *xa,
                            const double *ya, double *Gz, double *Gx, gfst_err *err)
{
    GFST_NONNULL(err, xs, ys, xa, ya, Gz);
    return spline(GFST_SPLINE_IPS, ns, xs, ys, na, xa, ya, Gz, Gx, err);
}

gfst_status gfst_spline_beam(int ns, const double *xs, const double *ys, int na, const double *xa,
                             const double *ya, double *Gz, double *Gx, gfst_err *err)
{
    GFST_NONNULL(err, xs, ys, xa, ya, Gz);
    return spline(GFST_SPLINE_BEAM, ns, xs, ys, na, xa, ya, Gz, Gx, err);
}
