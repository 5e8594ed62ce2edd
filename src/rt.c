/* Real-time step of the condensed aerodynamic force and the force controller (rt.h). */
#include "gfst/rt.h"

#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"
#include "gfst/lsim.h"
#include "gfst/rfa.h"
#include "nonnull_internal.h"

struct gfst_rt {
    int nx, nu, ny, nm;
    double *M;   /* (ny + nx) x (nx + nu): [Cd Dd; Ad Bd], one product per step */
    double *w;   /* nx + nu: [x[k]; u[k]] */
    double *r;   /* ny + nx: [u_c[k]; x[k+1]] */
};

void gfst_rt_free(gfst_rt *rt)
{
    if (!rt)
        return;
    free(rt->M);
    free(rt->w);
    free(rt->r);
    free(rt);
}

static gfst_status check_ctrl(const gfst_rt_ctrl *c, int ne, gfst_err *err)
{
    if (!c)
        return gfst_fail(err, GFST_EARG, "ctrl", "ctrl is NULL");
    if (c->nc < 0)
        return gfst_fail(err, GFST_ESIZE, "ctrl", "the controller's number of states must be >= 0");
    if (!c->Dc || (c->nc > 0 && (!c->Ac || !c->Bc || !c->Cc)))
        return gfst_fail(err, GFST_EARG, "ctrl", "a controller matrix is NULL");
    size_t nc = (size_t)c->nc;
    int rc;
    if ((rc = gfst_la_check_finite(nc * nc, c->Ac, "ctrl.A", err)) ||
        (rc = gfst_la_check_finite(nc * ne, c->Bc, "ctrl.B", err)) ||
        (rc = gfst_la_check_finite((size_t)ne * nc, c->Cc, "ctrl.C", err)) ||
        (rc = gfst_la_check_finite((size_t)ne * ne, c->Dc, "ctrl.D", err)))
        return rc;
    return GFST_OK;
}

/* Series connection, x = [xa; xc]:  A = [Aa 0; Bc Ca Ac],  B = [Ba; Bc Da],
 * C = [Dc Ca  Cc],  D = Dc Da;  then ZOH of (A, B) at T. */
static gfst_status build(gfst_rt *rt, const gfst_rt_aero *a, const gfst_rt_ctrl *c, double T, int delay,
                         double *w, gfst_err *err)
{
    int ns = a->ns, nc = c->nc, ne = a->ne, nu = 3 * a->nm, n0 = ns + nc, nx = rt->nx, ld = rt->ny + nx;
    double qinf = 0.5 * a->rho * a->V * a->V;
    double *Aa = w, *Ba = Aa + (size_t)ns * ns, *Ca = Ba + (size_t)ns * nu, *Da = Ca + (size_t)ne * ns;
    double *A = Da + (size_t)ne * nu, *B = A + (size_t)n0 * n0, *C = B + (size_t)n0 * nu,
           *D = C + (size_t)ne * n0, *Ad = D + (size_t)ne * nu, *Bd = Ad + (size_t)n0 * n0;
    int rc = gfst_rfa_ss(ne, a->nm, ns, a->A0, a->A1, a->A2, a->D, a->E, a->Rd, a->V, a->b, qinf, Aa, Ba, Ca,
                         Da, err);
    if (rc)
        return rc;
    memset(A, 0, (size_t)n0 * n0 * sizeof *A);
    for (int j = 0; j < ns; j++)
        memcpy(A + (size_t)n0 * j, Aa + (size_t)ns * j, (size_t)ns * sizeof *A);
    for (int j = 0; j < nc; j++)
        memcpy(A + ns + (size_t)n0 * (ns + j), c->Ac + (size_t)nc * j, (size_t)nc * sizeof *A);
    for (int j = 0; j < nu; j++)
        memcpy(B + (size_t)n0 * j, Ba + (size_t)ns * j, (size_t)ns * sizeof *B);
    for (int j = 0; j < nc; j++)
        memcpy(C + (size_t)ne * (ns + j), c->Cc + (size_t)ne * j, (size_t)ne * sizeof *C);
    if (nc > 0) {
        if (ns > 0)
            cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nc, ns, ne, 1.0, c->Bc, nc, Ca, ne, 0.0,
                        A + ns, n0);
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nc, nu, ne, 1.0, c->Bc, nc, Da, ne, 0.0, B + ns,
                    n0);
    }
    if (ns > 0)
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ne, ns, ne, 1.0, c->Dc, ne, Ca, ne, 0.0, C, ne);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, ne, nu, ne, 1.0, c->Dc, ne, Da, ne, 0.0, D, ne);
    if (n0 > 0 && (rc = gfst_lsim_zoh(n0, nu, A, B, T, Ad, Bd, err)))
        return rc;
    /* M = [Cd Dd; Ad Bd]; with the delay the held output y = C x + D u is state n0.. */
    double *M = rt->M;
    memset(M, 0, (size_t)ld * (nx + nu) * sizeof *M);
    int yr = delay ? ne + n0 : 0;   /* row of the first new held output */
    for (int j = 0; j < n0; j++) {
        for (int i = 0; i < ne; i++)
            M[yr + i + (size_t)ld * j] = C[i + (size_t)ne * j];
        for (int i = 0; i < n0; i++)
            M[ne + i + (size_t)ld * j] = Ad[i + (size_t)n0 * j];
    }
    for (int j = 0; j < nu; j++) {
        for (int i = 0; i < ne; i++)
            M[yr + i + (size_t)ld * (nx + j)] = D[i + (size_t)ne * j];
        for (int i = 0; i < n0; i++)
            M[ne + i + (size_t)ld * (nx + j)] = Bd[i + (size_t)n0 * j];
    }
    if (delay)   /* u_c[k] = the held output, state n0 + i */
        for (int i = 0; i < ne; i++)
            M[i + (size_t)ld * (n0 + i)] = 1.0;
    return GFST_OK;
}

gfst_status gfst_rt_create(const gfst_rt_aero *aero, const gfst_rt_ctrl *ctrl, double fs, int delay,
                           gfst_rt **out, gfst_err *err)
{
    GFST_NONNULL(err, ctrl);
    if (!out)
        return gfst_fail(err, GFST_EARG, "rt", "the output pointer is NULL");
    *out = NULL;
    if (!aero)
        return gfst_fail(err, GFST_EARG, "rfa", "aero is NULL");
    if (aero->ne < 1 || aero->nm < 1 || aero->ns < 0)
        return gfst_fail(err, GFST_ESIZE, "rfa", "the RFA must be ne x nm with ne, nm >= 1 and ns >= 0 lag states");
    if (!(aero->rho >= 0.0) || !isfinite(aero->rho))
        return gfst_fail(err, GFST_EARG, "rho", "rho must be non-negative and finite");
    if (!(aero->V > 0.0) || !isfinite(aero->V))
        return gfst_fail(err, GFST_EARG, "V", "V must be positive and finite");
    int rc = check_ctrl(ctrl, aero->ne, err);
    if (rc)
        return rc;
    if (!(fs > 0.0) || !isfinite(fs))
        return gfst_fail(err, GFST_EARG, "fs", "the sample rate must be positive and finite");
    if (delay != 0 && delay != 1)
        return gfst_fail(err, GFST_EARG, "delay", "delay must be 0 or 1 (samples)");
    gfst_rt *rt = calloc(1, sizeof *rt);
    if (!rt)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    int ne = aero->ne, ns = aero->ns, nc = ctrl->nc, nu = 3 * aero->nm, n0 = ns + nc;
    rt->ny = ne;
    rt->nu = nu;
    rt->nm = aero->nm;
    rt->nx = n0 + (delay ? ne : 0);
    size_t ld = (size_t)rt->ny + rt->nx;
    rt->M = malloc(ld * ((size_t)rt->nx + nu) * sizeof *rt->M);
    rt->w = calloc((size_t)rt->nx + nu, sizeof *rt->w);
    rt->r = calloc(ld, sizeof *rt->r);
    size_t nw = (size_t)ns * ns + (size_t)ns * nu + (size_t)ne * ns + (size_t)ne * nu + 2 * (size_t)n0 * n0 +
                (size_t)n0 * nu + (size_t)ne * n0 + (size_t)ne * nu + (size_t)n0 * nu;
    double *w = malloc((nw > 0 ? nw : 1) * sizeof *w);
    if (!rt->M || !rt->w || !rt->r || !w)
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    else
        rc = build(rt, aero, ctrl, 1.0 / fs, delay, w, err);
    free(w);
    if (rc) {
        gfst_rt_free(rt);
        return rc;
    }
    *out = rt;
    return GFST_OK;
}

void gfst_rt_step(gfst_rt *rt, const double *z, const double *zdot, const double *zddot, double *u_c)
{
    int nx = rt->nx, nm = rt->nm, ny = rt->ny;
    double *u = rt->w + nx;
    memcpy(u, z, (size_t)nm * sizeof *u);
    memcpy(u + nm, zdot, (size_t)nm * sizeof *u);
    memcpy(u + 2 * nm, zddot, (size_t)nm * sizeof *u);
    /* [u_c[k]; x[k+1]] = [Cd Dd; Ad Bd] [x[k]; u[k]] */
    cblas_dgemv(CblasColMajor, CblasNoTrans, ny + nx, nx + rt->nu, 1.0, rt->M, ny + nx, rt->w, 1, 0.0, rt->r, 1);
    memcpy(u_c, rt->r, (size_t)ny * sizeof *u_c);
    memcpy(rt->w, rt->r + ny, (size_t)nx * sizeof *rt->w);
}

gfst_status gfst_rt_create_ss(int nx, int nu, int ny, const double *A, const double *B, const double *C,
                              const double *D, gfst_rt **out, gfst_err *err)
{
    if (!out)
        return gfst_fail(err, GFST_EARG, "rt", "the output pointer is NULL");
    *out = NULL;
    if (nx < 0 || nu < 1 || ny < 1)
        return gfst_fail(err, GFST_ESIZE, "A", "the system must have nx >= 0 states, nu >= 1 inputs and ny >= 1 outputs");
    if (!C || !D || !B || (nx > 0 && !A))
        return gfst_fail(err, GFST_EARG, "A", "a system matrix is NULL");
    int rc;
    size_t n = (size_t)nx;
    if ((rc = gfst_la_check_finite(n * n, A, "A", err)) || (rc = gfst_la_check_finite(n * nu, B, "B", err)) ||
        (rc = gfst_la_check_finite((size_t)ny * n, C, "C", err)) ||
        (rc = gfst_la_check_finite((size_t)ny * nu, D, "D", err)))
        return rc;
    gfst_rt *rt = calloc(1, sizeof *rt);
    if (!rt)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    rt->nx = nx;
    rt->nu = nu;
    rt->ny = ny;
    rt->nm = 0;
    size_t ld = (size_t)ny + nx;
    rt->M = malloc(ld * (n + nu) * sizeof *rt->M);
    rt->w = calloc(n + nu, sizeof *rt->w);
    rt->r = calloc(ld, sizeof *rt->r);
    if (!rt->M || !rt->w || !rt->r) {
        gfst_rt_free(rt);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    }
    /* M = [C D; A B] */
    for (size_t j = 0; j < n + nu; j++)
        for (size_t i = 0; i < ld; i++) {
            double v;
            if (i < (size_t)ny)
                v = j < n ? C[i + ny * j] : D[i + ny * (j - n)];
            else
                v = j < n ? A[(i - ny) + n * j] : B[(i - ny) + n * (j - n)];
            rt->M[i + ld * j] = v;
        }
    *out = rt;
    return GFST_OK;
}

void gfst_rt_step_measured(gfst_rt *rt, const double *y, double *u_c)
{
    int nx = rt->nx, ny = rt->ny;
    memcpy(rt->w + nx, y, (size_t)rt->nu * sizeof *y);
    cblas_dgemv(CblasColMajor, CblasNoTrans, ny + nx, nx + rt->nu, 1.0, rt->M, ny + nx, rt->w, 1, 0.0, rt->r, 1);
    memcpy(u_c, rt->r, (size_t)ny * sizeof *u_c);
    memcpy(rt->w, rt->r + ny, (size_t)nx * sizeof *rt->w);
}

void gfst_rt_reset(gfst_rt *rt)
{
    memset(rt->w, 0, (size_t)rt->nx * sizeof *rt->w);
}

void gfst_rt_dims(const gfst_rt *rt, int *nx, int *nu, int *ny)
{
    if (nx)
        *nx = rt->nx;
    if (nu)
        *nu = rt->nu;
    if (ny)
        *ny = rt->ny;
}

void gfst_rt_matrices(const gfst_rt *rt, double *Ad, double *Bd, double *Cd, double *Dd)
{
    int nx = rt->nx, nu = rt->nu, ny = rt->ny, ld = ny + nx;
    for (int j = 0; j < nx + nu; j++)
        for (int i = 0; i < ld; i++) {
            double v = rt->M[i + (size_t)ld * j];
            if (i < ny && j < nx && Cd)
                Cd[i + (size_t)ny * j] = v;
            else if (i < ny && j >= nx && Dd)
                Dd[i + (size_t)ny * (j - nx)] = v;
            else if (i >= ny && j < nx && Ad)
                Ad[(i - ny) + (size_t)nx * j] = v;
            else if (i >= ny && j >= nx && Bd)
                Bd[(i - ny) + (size_t)nx * (j - nx)] = v;
        }
}
