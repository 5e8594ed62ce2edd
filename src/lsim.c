/* Discrete-time simulation of ZOH / FOH discretised state spaces (see gfst/lsim.h). */
#include "gfst/lsim.h"

#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"
#include "nonnull_internal.h"

gfst_status gfst_lsim_discrete(int nx, int nu, int ny, const double *Ad, const double *B0, const double *B1,
                               const double *C, const double *D, int n, const double *u, const double *x0,
                               double *y, double *xend, gfst_err *err)
{
    if (nx < 0 || nu < 1 || ny < 1 || n < 0)
        return gfst_fail(err, GFST_ESIZE, "sys", "the system needs at least one input and output");
    if (!B0 || !C || !D || (nx > 0 && !Ad) || (n > 0 && (!u || !y)))
        return gfst_fail(err, GFST_EARG, "sys", "missing system matrices or signals");
    int rc;
    size_t nxx = (size_t)nx * nx;
    if ((rc = gfst_la_check_finite(nxx, Ad, "A", err)) ||
        (rc = gfst_la_check_finite((size_t)nx * nu, B0, "B", err)) ||
        (B1 && (rc = gfst_la_check_finite((size_t)nx * nu, B1, "B", err))) ||
        (rc = gfst_la_check_finite((size_t)ny * nx, C, "C", err)) ||
        (rc = gfst_la_check_finite((size_t)ny * nu, D, "D", err)) ||
        (rc = gfst_la_check_finite((size_t)n * nu, u, "u", err)))
        return rc;
    double *x = malloc((2 * (size_t)nx + 2 * (size_t)nu + (size_t)ny + 1) * sizeof *x);
    if (!x)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    double *xn = x + nx, *uk = xn + nx, *uk1 = uk + nu, *yk = uk1 + nu;
    if (x0)
        memcpy(x, x0, (size_t)nx * sizeof *x);
    else
        memset(x, 0, (size_t)nx * sizeof *x);
    for (int j = 0; j < nu && n > 0; j++)
        uk[j] = u[(size_t)n * j];
    for (int k = 0; k < n; k++) {
        int k1 = k + 1 < n ? k + 1 : k;
        for (int j = 0; j < nu; j++)
            uk1[j] = u[k1 + (size_t)n * j];
        /* y[k] = C x[k] + D u[k] */
        cblas_dgemv(CblasColMajor, CblasNoTrans, ny, nu, 1.0, D, ny, uk, 1, 0.0, yk, 1);
        if (nx > 0)
            cblas_dgemv(CblasColMajor, CblasNoTrans, ny, nx, 1.0, C, ny, x, 1, 1.0, yk, 1);
        for (int i = 0; i < ny; i++)
            y[k + (size_t)n * i] = yk[i];
        for (int i = 0; i < nx + ny; i++)
            if (!isfinite(i < nx ? x[i] : yk[i - nx])) {
                free(x);
                return gfst_fail(err, GFST_ENONFINITE, "sys", "%s %d became NaN or Inf at sample %d "
                                 "(the discretised system is unstable)", i < nx ? "state" : "output",
                                 i < nx ? i + 1 : i - nx + 1, k + 1);
            }
        if (nx > 0) {
            cblas_dgemv(CblasColMajor, CblasNoTrans, nx, nx, 1.0, Ad, nx, x, 1, 0.0, xn, 1);
            cblas_dgemv(CblasColMajor, CblasNoTrans, nx, nu, 1.0, B0, nx, uk, 1, 1.0, xn, 1);
            if (B1)
                cblas_dgemv(CblasColMajor, CblasNoTrans, nx, nu, 1.0, B1, nx, uk1, 1, 1.0, xn, 1);
            memcpy(x, xn, (size_t)nx * sizeof *x);
        }
        memcpy(uk, uk1, (size_t)nu * sizeof *uk);
    }
    if (xend)
        memcpy(xend, x, (size_t)nx * sizeof *x);
    free(x);
    return GFST_OK;
}

gfst_status gfst_lsim_zoh(int nx, int nu, const double *A, const double *B, double T, double *Ad, double *Bd,
                          gfst_err *err)
{
    GFST_NONNULL_IF(nx > 0, err, A, Ad);
    GFST_NONNULL_IF(nx > 0 && nu > 0, err, B, Bd);
    if (nx < 1 || nu < 0)
        return gfst_fail(err, GFST_ESIZE, "A", "A must be a non-empty square matrix and nu >= 0");
    if (!(T > 0.0) || !isfinite(T))
        return gfst_fail(err, GFST_EARG, "T", "the sample time must be positive and finite");
    int n = nx + nu;
    size_t nn = (size_t)n * n;
    double *M = calloc(2 * nn, sizeof *M), *E = M ? M + nn : NULL;
    if (!M)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the discretisation");
    for (int j = 0; j < nx; j++)
        for (int i = 0; i < nx; i++)
            M[i + (size_t)n * j] = A[i + (size_t)nx * j] * T;
    for (int j = 0; j < nu; j++)
        for (int i = 0; i < nx; i++)
            M[i + (size_t)n * (nx + j)] = B[i + (size_t)nx * j] * T;
    int rc = gfst_la_expm(n, M, E, err);
    if (rc == GFST_OK) {
        for (int j = 0; j < nx; j++)
            memcpy(Ad + (size_t)nx * j, E + (size_t)n * j, (size_t)nx * sizeof *Ad);
        for (int j = 0; j < nu; j++)
            memcpy(Bd + (size_t)nx * j, E + (size_t)n * (nx + j), (size_t)nx * sizeof *Bd);
    } else if (rc == GFST_ENONFINITE) {
        rc = gfst_fail(err, rc, "A", "A and B must be finite");
    }
    free(M);
    return rc;
}
