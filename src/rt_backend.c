/* The simulated plant backend of the real-time runner (rt_backend.h). */
#include "gfst/rt_backend.h"

#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"
#include "rng_internal.h"

typedef struct sim {
    int nx, nu, ny, started;
    double *A, *B, *C, *D, *x, *xn, *u;
    double *sigma;   /* sensor noise standard deviations (ny), NULL: none */
    uint64_t rng[4];
} sim;

static void sim_close(void *ctx)
{
    sim *s = ctx;
    if (!s)
        return;
    free(s->A);
    free(s->B);
    free(s->C);
    free(s->D);
    free(s->x);
    free(s->xn);
    free(s->u);
    free(s->sigma);
    free(s);
}

/* a uniform in (0, 1) */
static double uniform(uint64_t r[4])
{
    return ((double)(gfst_rng_next(r) >> 11) + 0.5) * 0x1.0p-53;
}

static int sim_write(void *ctx, const double *u_c)
{
    sim *s = ctx;
    if (s->started && s->nx > 0) {   /* x[k] = A x[k-1] + B u_c[k-1] */
        cblas_dgemv(CblasColMajor, CblasNoTrans, s->nx, s->nx, 1.0, s->A, s->nx, s->x, 1, 0.0, s->xn, 1);
        cblas_dgemv(CblasColMajor, CblasNoTrans, s->nx, s->nu, 1.0, s->B, s->nx, s->u, 1, 1.0, s->xn, 1);
        memcpy(s->x, s->xn, (size_t)s->nx * sizeof *s->x);
    }
    s->started = 1;
    memcpy(s->u, u_c, (size_t)s->nu * sizeof *s->u);
    return 0;
}

static int sim_read(void *ctx, double *y)
{
    sim *s = ctx;   /* y[k] = C x[k] + D u_c[k] */
    cblas_dgemv(CblasColMajor, CblasNoTrans, s->ny, s->nu, 1.0, s->D, s->ny, s->u, 1, 0.0, y, 1);
    if (s->nx > 0)
        cblas_dgemv(CblasColMajor, CblasNoTrans, s->ny, s->nx, 1.0, s->C, s->ny, s->x, 1, 1.0, y, 1);
    if (s->sigma)   /* Box-Muller: one normal per signal */
        for (int i = 0; i < s->ny; i++)
            y[i] += s->sigma[i] * sqrt(-2.0 * log(uniform(s->rng))) * cos(2.0 * M_PI * uniform(s->rng));
    return 0;
}

static double *dup(const double *a, size_t n)
{
    double *b = malloc((n > 0 ? n : 1) * sizeof *b);
    if (b && a)
        memcpy(b, a, n * sizeof *b);
    else if (b)
        memset(b, 0, (n > 0 ? n : 1) * sizeof *b);
    return b;
}

gfst_status gfst_rt_backend_sim(int nx, int nu, int ny, const double *A, const double *B, const double *C,
                                const double *D, const double *x0, gfst_rt_backend *be, gfst_err *err)
{
    if (!be)
        return gfst_fail(err, GFST_EARG, "be", "the backend pointer is NULL");
    memset(be, 0, sizeof *be);
    if (nx < 0 || nu < 1 || ny < 1)
        return gfst_fail(err, GFST_ESIZE, "A", "the plant must have nx >= 0 states, nu >= 1 inputs and ny >= 1 outputs");
    if (!D || (nx > 0 && (!A || !B || !C)))
        return gfst_fail(err, GFST_EARG, "A", "a plant matrix is NULL");
    size_t n = (size_t)nx;
    int rc;
    if ((rc = gfst_la_check_finite(n * n, A, "A", err)) || (rc = gfst_la_check_finite(n * nu, B, "B", err)) ||
        (rc = gfst_la_check_finite((size_t)ny * n, C, "C", err)) ||
        (rc = gfst_la_check_finite((size_t)ny * nu, D, "D", err)) ||
        (x0 && (rc = gfst_la_check_finite(n, x0, "x0", err))))
        return rc;
    sim *s = calloc(1, sizeof *s);
    if (!s)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the simulated plant");
    s->nx = nx;
    s->nu = nu;
    s->ny = ny;
    s->A = dup(A, n * n);
    s->B = dup(B, n * nu);
    s->C = dup(C, (size_t)ny * n);
    s->D = dup(D, (size_t)ny * nu);
    s->x = dup(x0, n);
    s->xn = dup(NULL, n);
    s->u = dup(NULL, (size_t)nu);
    if (!s->A || !s->B || !s->C || !s->D || !s->x || !s->xn || !s->u) {
        sim_close(s);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the simulated plant");
    }
    be->ctx = s;
    be->ny = ny;
    be->nu = nu;
    be->write_shakers = sim_write;
    be->read_sensors = sim_read;
    be->close = sim_close;
    return GFST_OK;
}

void gfst_rt_backend_sim_state(const gfst_rt_backend *be, double *x)
{
    const sim *s = be->ctx;
    memcpy(x, s->x, (size_t)s->nx * sizeof *x);
}

gfst_status gfst_rt_backend_sim_noise(gfst_rt_backend *be, const double *sigma, uint64_t seed, gfst_err *err)
{
    if (!be || !be->ctx || be->read_sensors != sim_read)
        return gfst_fail(err, GFST_EARG, "be", "be must be a simulated backend of gfst_rt_backend_sim");
    if (!sigma)
        return gfst_fail(err, GFST_EARG, "sigma", "sigma is NULL");
    sim *s = be->ctx;
    for (int i = 0; i < s->ny; i++)
        if (!(sigma[i] >= 0.0) || !isfinite(sigma[i]))
            return gfst_fail(err, GFST_EARG, "sigma", "sigma must be >= 0 and finite");
    if (!s->sigma && !(s->sigma = malloc((size_t)s->ny * sizeof *s->sigma)))
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the sensor noise");
    memcpy(s->sigma, sigma, (size_t)s->ny * sizeof *sigma);
    gfst_rng_seed(s->rng, seed);
    return GFST_OK;
}
