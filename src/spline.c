/* Infinite-plate and beam splines (interpolation matrices for displacement and slope). */
#include "gfst/spline.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Centre and scale of a point set, for conditioning (both splines are invariant to it). */
static void frame(int n, const double *x, const double *y, double *cx, double *cy, double *sc)
{
    double mx = 0.0, my = 0.0;
    for (int i = 0; i < n; i++) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double r = 0.0;
    for (int i = 0; i < n; i++)
        r = fmax(r, hypot(x[i] - mx, y[i] - my));
    *cx = mx;
    *cy = my;
    *sc = r > 0.0 ? r : 1.0;
}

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

/* Solve the symmetric spline system C X = [0; I] (m = ns + npoly) and form G = B X for the
 * rows B of the aero points, given by the callback-free arrays Bz, Bx (na x m). */
static gfst_status solve_spline(int ns, int np, double *C, int na, const double *Bz, const double *Bx,
                                double *Gz, double *Gx, const char *arg, gfst_err *err)
{
    int m = ns + np;
    double *X = calloc((size_t)m * ns, sizeof *X);
    lapack_int *ipiv = malloc((size_t)m * sizeof *ipiv);
    if (!X || !ipiv) {
        free(X);
        free(ipiv);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    for (int j = 0; j < ns; j++)
        X[np + j + (size_t)m * j] = 1.0;
    double anorm = LAPACKE_dlange(LAPACK_COL_MAJOR, '1', m, m, C, m);
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, m, m, C, m, ipiv);
    double rcond = 0.0;
    if (info == 0)
        LAPACKE_dgecon(LAPACK_COL_MAJOR, '1', m, C, m, anorm, &rcond);
    int rc = GFST_OK;
    if (info != 0 || rcond < 1e-13) {
        rc = gfst_fail(err, GFST_ESINGULAR, arg,
                       "the spline system for %s is singular (rcond %.2g): the points do not "
                       "determine the interpolation", arg, rcond);
    } else {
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
    }
    free(X);
    free(ipiv);
    return rc;
}

static double tps(double r2)
{
    return r2 > 0.0 ? r2 * log(r2) : 0.0;
}

/* Checks shared by both splines: finite points, no coincident structural points; the
 * structural points' centre, scale and second moments in that centred, scaled frame. */
static gfst_status point_frame(int ns, const double *xs, const double *ys, int na, const double *xa,
                               const double *ya, double *cx, double *cy, double *sc, double *sxx,
                               double *syy, double *sxy, gfst_err *err)
{
    int rc;
    if ((rc = check_points(ns, xs, ys, "xy_struct", err)) || (rc = check_points(na, xa, ya, "xy_aero", err)))
        return rc;
    frame(ns, xs, ys, cx, cy, sc);
    int a, b;
    if (duplicates(ns, xs, ys, 1e-10 * *sc, &a, &b))
        return gfst_fail(err, GFST_EARG, "xy_struct", "structural points %d and %d coincide", a + 1, b + 1);
    *sxx = *syy = *sxy = 0.0;
    for (int i = 0; i < ns; i++) {
        double u = (xs[i] - *cx) / *sc, v = (ys[i] - *cy) / *sc;
        *sxx += u * u;
        *syy += v * v;
        *sxy += u * v;
    }
    return GFST_OK;
}

gfst_status gfst_spline_ips(int ns, const double *xs, const double *ys, int na, const double *xa,
                            const double *ya, double *Gz, double *Gx, gfst_err *err)
{
    int rc;
    if (ns < 3)
        return gfst_fail(err, GFST_ESIZE, "xy_struct",
                         "the plate spline needs at least 3 structural points, got %d", ns);
    if (na < 0)
        return gfst_fail(err, GFST_ESIZE, "xy_aero", "bad number of aero points");
    double cx, cy, sc, sxx, syy, sxy;
    if ((rc = point_frame(ns, xs, ys, na, xa, ya, &cx, &cy, &sc, &sxx, &syy, &sxy, err)))
        return rc;
    /* collinear: the smallest singular value of the centred coordinates vanishes */
    double tr = sxx + syy, det = sxx * syy - sxy * sxy;
    double lmin = 0.5 * tr - sqrt(fmax(0.25 * tr * tr - det, 0.0));
    if (lmin <= 1e-10 * tr)
        return gfst_fail(err, GFST_EARG, "xy_struct",
                         "the structural points are collinear: the plate spline is undetermined "
                         "(use gfst_spline_beam)");
    const int np = 3, m = ns + np;
    double *C = calloc((size_t)m * m, sizeof *C);
    double *Bz = calloc((size_t)na * m + 1, sizeof *Bz);
    double *Bx = calloc((size_t)na * m + 1, sizeof *Bx);
    if (!C || !Bz || !Bx) {
        free(C);
        free(Bz);
        free(Bx);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    for (int j = 0; j < ns; j++) {
        double uj = (xs[j] - cx) / sc, vj = (ys[j] - cy) / sc;
        C[0 + (size_t)m * (np + j)] = C[(np + j) + 0] = 1.0;
        C[1 + (size_t)m * (np + j)] = C[(np + j) + (size_t)m * 1] = uj;
        C[2 + (size_t)m * (np + j)] = C[(np + j) + (size_t)m * 2] = vj;
        for (int i = 0; i < ns; i++) {
            double du = (xs[i] - cx) / sc - uj, dv = (ys[i] - cy) / sc - vj;
            C[(np + i) + (size_t)m * (np + j)] = tps(du * du + dv * dv);
        }
    }
    for (int i = 0; i < na; i++) {
        double u = (xa[i] - cx) / sc, v = (ya[i] - cy) / sc;
        Bz[i] = 1.0;
        Bz[i + (size_t)na] = u;
        Bz[i + (size_t)na * 2] = v;
        Bx[i + (size_t)na] = 1.0 / sc;
        for (int j = 0; j < ns; j++) {
            double du = u - (xs[j] - cx) / sc, dv = v - (ys[j] - cy) / sc, r2 = du * du + dv * dv;
            Bz[i + (size_t)na * (np + j)] = tps(r2);
            /* d/dx (r^2 ln r^2) = 2 dx (ln r^2 + 1), dx in scaled units, d/dx = (1/sc) d/du */
            Bx[i + (size_t)na * (np + j)] = r2 > 0.0 ? 2.0 * du * (log(r2) + 1.0) / sc : 0.0;
        }
    }
    rc = solve_spline(ns, np, C, na, Bz, Bx, Gz, Gx, "xy_struct", err);
    free(C);
    free(Bz);
    free(Bx);
    return rc;
}

gfst_status gfst_spline_beam(int ns, const double *xs, const double *ys, int na, const double *xa,
                             const double *ya, double *Gz, double *Gx, gfst_err *err)
{
    int rc;
    if (ns < 2)
        return gfst_fail(err, GFST_ESIZE, "xy_struct",
                         "the beam spline needs at least 2 structural points, got %d", ns);
    double cx, cy, sc, sxx, syy, sxy;
    if ((rc = point_frame(ns, xs, ys, na, xa, ya, &cx, &cy, &sc, &sxx, &syy, &sxy, err)))
        return rc;
    /* line direction: principal axis of the centred points */
    double th = 0.5 * atan2(2.0 * sxy, sxx - syy), tx = cos(th), ty = sin(th);
    for (int i = 0; i < ns; i++) {
        double u = (xs[i] - cx) / sc, v = (ys[i] - cy) / sc;
        if (fabs(-ty * u + tx * v) > 1e-8)
            return gfst_fail(err, GFST_EARG, "xy_struct",
                             "the structural points are not collinear (point %d is off the line "
                             "by %.3g): use gfst_spline_ips", i + 1, fabs(-ty * u + tx * v) * sc);
    }
    const int np = 2, m = ns + np;
    double *C = calloc((size_t)m * m, sizeof *C);
    double *Bz = calloc((size_t)na * m + 1, sizeof *Bz);
    double *Bx = calloc((size_t)na * m + 1, sizeof *Bx);
    if (!C || !Bz || !Bx) {
        free(C);
        free(Bz);
        free(Bx);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    for (int j = 0; j < ns; j++) {
        double sj = tx * (xs[j] - cx) / sc + ty * (ys[j] - cy) / sc;
        C[0 + (size_t)m * (np + j)] = C[(np + j) + 0] = 1.0;
        C[1 + (size_t)m * (np + j)] = C[(np + j) + (size_t)m * 1] = sj;
        for (int i = 0; i < ns; i++) {
            double si = tx * (xs[i] - cx) / sc + ty * (ys[i] - cy) / sc, d = fabs(si - sj);
            C[(np + i) + (size_t)m * (np + j)] = d * d * d;
        }
    }
    for (int i = 0; i < na; i++) {
        double s = tx * (xa[i] - cx) / sc + ty * (ya[i] - cy) / sc;
        Bz[i] = 1.0;
        Bz[i + (size_t)na] = s;
        Bx[i + (size_t)na] = tx / sc;   /* ds/dx = tx / sc */
        for (int j = 0; j < ns; j++) {
            double sj = tx * (xs[j] - cx) / sc + ty * (ys[j] - cy) / sc, d = s - sj;
            Bz[i + (size_t)na * (np + j)] = fabs(d) * d * d;
            Bx[i + (size_t)na * (np + j)] = 3.0 * fabs(d) * d * tx / sc;
        }
    }
    rc = solve_spline(ns, np, C, na, Bz, Bx, Gz, Gx, "xy_struct", err);
    free(C);
    free(Bz);
    free(Bx);
    return rc;
}
