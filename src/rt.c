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
#include "rt_internal.h"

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

void gfst_rt_opts_default(gfst_rt_opts *o)
{
    if (!o)
        return;
    memset(o, 0, sizeof *o);
    o->compute_delay = 1;
    o->sensors = GFST_RT_SENSORS_IDEAL;
    o->sensor_bandwidth = INFINITY;
    o->sensor_order = 2;
    o->sensor_highpass = 0.1;
    o->compensate = 0;
    o->tau = NAN;
    o->transport_delay = 0.0;
    o->feedthrough = NULL;
    o->measured_inputs = 0;
}

/* M = [C D; A B] of the system (A nx x nx, B nx x nu, C ny x nx, D ny x nu) */
static void place(gfst_rt *rt, const double *A, const double *B, const double *C, const double *D)
{
    size_t n = (size_t)rt->nx, nu = (size_t)rt->nu, ny = (size_t)rt->ny, ld = ny + n;
    for (size_t j = 0; j < n + nu; j++)
        for (size_t i = 0; i < ld; i++) {
            double v;
            if (i < ny)
                v = j < n ? C[i + ny * j] : D[i + ny * (j - n)];
            else
                v = j < n ? A[(i - ny) + n * j] : B[(i - ny) + n * (j - n)];
            rt->M[i + ld * j] = v;
        }
}

/* C (m x n, ldc) = alpha A (m x k, lda) B (k x n, ldb) + beta C, for any size >= 0 */
static void mm(int m, int n, int k, double alpha, const double *A, int lda, const double *B, int ldb, double beta,
               double *C, int ldc)
{
    if (m > 0 && n > 0 && k > 0)
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, m, n, k, alpha, A, lda > 0 ? lda : 1, B,
                    ldb > 0 ? ldb : 1, beta, C, ldc > 0 ? ldc : 1);
    else if (m > 0 && n > 0 && beta == 0.0)
        for (int j = 0; j < n; j++)
            memset(C + (size_t)ldc * j, 0, (size_t)m * sizeof *C);
}

/* The continuous force path, the condensed RFA and the controller in series,
 * x = [xa; xc]:  A = [Aa 0; Bc Ca Ac],  B = [Ba; Bc Da],  C = [Dc Ca  Cc],  D = Dc Da. */
static gfst_status series_ct(const gfst_rt_aero *a, const gfst_rt_ctrl *c, double *A, double *B, double *C,
                             double *D, double *w, gfst_err *err)
{
    int ns = a->ns, nc = c->nc, ne = a->ne, nu = 3 * a->nm, n0 = ns + nc;
    double qinf = 0.5 * a->rho * a->V * a->V;
    double *Aa = w, *Ba = Aa + (size_t)ns * ns, *Ca = Ba + (size_t)ns * nu, *Da = Ca + (size_t)ne * ns;
    int rc = gfst_rfa_ss(ne, a->nm, ns, a->A0, a->A1, a->A2, a->D, a->E, a->Rd, a->V, a->b, qinf, Aa, Ba, Ca,
                         Da, err);
    if (rc)
        return rc;
    memset(A, 0, (size_t)n0 * n0 * sizeof *A);
    memset(B, 0, (size_t)n0 * nu * sizeof *B);
    memset(C, 0, (size_t)ne * n0 * sizeof *C);
    for (int j = 0; j < ns; j++)
        memcpy(A + (size_t)n0 * j, Aa + (size_t)ns * j, (size_t)ns * sizeof *A);
    for (int j = 0; j < nc; j++)
        memcpy(A + ns + (size_t)n0 * (ns + j), c->Ac + (size_t)nc * j, (size_t)nc * sizeof *A);
    for (int j = 0; j < nu; j++)
        memcpy(B + (size_t)n0 * j, Ba + (size_t)ns * j, (size_t)ns * sizeof *B);
    for (int j = 0; j < nc; j++)
        memcpy(C + (size_t)ne * (ns + j), c->Cc + (size_t)ne * j, (size_t)ne * sizeof *C);
    if (nc > 0) {
        mm(nc, ns, ne, 1.0, c->Bc, nc, Ca, ne, 0.0, A + ns, n0);
        mm(nc, nu, ne, 1.0, c->Bc, nc, Da, ne, 0.0, B + ns, n0);
    }
    mm(ne, ns, ne, 1.0, c->Dc, ne, Ca, ne, 0.0, C, ne);
    mm(ne, nu, ne, 1.0, c->Dc, ne, Da, ne, 0.0, D, ne);
    return GFST_OK;
}

/* The discrete path: ZOH of the series at T; with the compute delay the output held,
 * states [x; y]: Ad = [Phi 0; C 0], Bd = [Gam; D], Cd = [0 I], Dd = 0.  With comp the
 * path's own states also take the first-order hold of their predicted input
 * (gfst_loop_sensed): Gam += G1 [u -> udot = (zdot, zddot, 0)],
 * G1 = int_0^T e^(A (T - s)) B s ds. */
static gfst_status discrete_path(int n0, int ne, int nm, const double *A, const double *B, const double *C,
                                 const double *D, double T, int delay, int comp, double *Ad, double *Bd,
                                 double *Cd, double *Dd, gfst_err *err)
{
    int nu = 3 * nm, nf = n0 + (delay ? ne : 0);
    size_t na = (size_t)n0 + 2 * nu;
    double *Phi = malloc(((size_t)n0 * n0 + (size_t)n0 * nu + 2 * na * na + 1) * sizeof *Phi);
    if (!Phi)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    double *Gam = Phi + (size_t)n0 * n0, *X = Gam + (size_t)n0 * nu, *E = X + na * na;
    int rc = GFST_OK;
    if (n0 > 0 && (rc = gfst_lsim_zoh(n0, nu, A, B, T, Phi, Gam, err))) {
        free(Phi);
        return rc;
    }
    if (comp && n0 > 0) {
        memset(X, 0, na * na * sizeof *X);
        for (int j = 0; j < n0; j++)
            for (int i = 0; i < n0; i++)
                X[i + na * j] = A[i + (size_t)n0 * j] * T;
        for (int j = 0; j < nu; j++) {
            for (int i = 0; i < n0; i++)
                X[i + na * (n0 + j)] = B[i + (size_t)n0 * j] * T;
            X[(n0 + j) + na * (n0 + nu + j)] = T;
        }
        if ((rc = gfst_la_expm((int)na, X, E, err))) {
            free(Phi);
            return rc;
        }
        for (int j = nm; j < nu; j++)   /* column j: G1 column j - nm */
            for (int i = 0; i < n0; i++)
                Gam[i + (size_t)n0 * j] += E[i + na * (n0 + nu + j - nm)];
    }
    memset(Ad, 0, (size_t)nf * nf * sizeof *Ad);
    memset(Bd, 0, (size_t)nf * nu * sizeof *Bd);
    int ny = ne;
    memset(Cd, 0, (size_t)ny * nf * sizeof *Cd);
    memset(Dd, 0, (size_t)ny * nu * sizeof *Dd);
    for (int j = 0; j < n0; j++) {
        for (int i = 0; i < n0; i++)
            Ad[i + (size_t)nf * j] = Phi[i + (size_t)n0 * j];
        for (int i = 0; i < ne; i++) {
            if (delay)
                Ad[n0 + i + (size_t)nf * j] = C[i + (size_t)ne * j];
            else
                Cd[i + (size_t)ny * j] = C[i + (size_t)ne * j];
        }
    }
    for (int j = 0; j < nu; j++) {
        for (int i = 0; i < n0; i++)
            Bd[i + (size_t)nf * j] = Gam[i + (size_t)n0 * j];
        for (int i = 0; i < ne; i++) {
            if (delay)
                Bd[n0 + i + (size_t)nf * j] = D[i + (size_t)ne * j];
            else
                Dd[i + (size_t)ny * j] = D[i + (size_t)ne * j];
        }
    }
    if (delay)
        for (int i = 0; i < ne; i++)
            Cd[i + (size_t)ny * (n0 + i)] = 1.0;
    free(Phi);
    return GFST_OK;
}

static gfst_status check_opts(const gfst_rt_opts *o, double fs, int nm, int ne, gfst_err *err)
{
    if (o->compute_delay != 0 && o->compute_delay != 1)
        return gfst_fail(err, GFST_EARG, "compute_delay", "compute_delay must be 0 or 1");
    if (o->sensors != GFST_RT_SENSORS_IDEAL && o->sensors != GFST_RT_SENSORS_DISPLACEMENT &&
        o->sensors != GFST_RT_SENSORS_ACCELERATION)
        return gfst_fail(err, GFST_EARG, "sensors", "sensors must be ideal, displacement or acceleration");
    if (!(o->sensor_bandwidth > 0.0) || (isfinite(o->sensor_bandwidth) && o->sensor_bandwidth >= fs / 2.0))
        return gfst_fail(err, GFST_EARG, "sensor_bandwidth",
                         "sensor_bandwidth must be positive and below fs/2 (INFINITY: no low-pass)");
    if (o->sensor_order < 1 || o->sensor_order > 8)
        return gfst_fail(err, GFST_EARG, "sensor_order", "sensor_order must lie in 1..8");
    if (!(o->sensor_highpass > 0.0) || !isfinite(o->sensor_highpass))
        return gfst_fail(err, GFST_EARG, "sensor_highpass", "sensor_highpass must be positive and finite");
    if (o->compensate != 0 && o->compensate != 1)
        return gfst_fail(err, GFST_EARG, "compensate", "compensate must be 0 or 1");
    if (!isnan(o->tau) && !(o->tau >= 0.0 && isfinite(o->tau)))
        return gfst_fail(err, GFST_EARG, "tau", "tau must be >= 0 and finite (NAN: the known delay)");
    if (!(o->transport_delay >= 0.0) || !isfinite(o->transport_delay))
        return gfst_fail(err, GFST_EARG, "transport_delay", "transport_delay must be >= 0 and finite");
    if (o->measured_inputs != 0 && o->measured_inputs != 1)
        return gfst_fail(err, GFST_EARG, "measured_inputs", "measured_inputs must be 0 or 1");
    int sensing = o->sensors != GFST_RT_SENSORS_IDEAL || isfinite(o->sensor_bandwidth) || o->compensate;
    if (sensing && !o->compute_delay)
        return gfst_fail(err, GFST_EARG, "compute_delay",
                         "sensors, a sensor low-pass and compensation need the one-sample compute delay");
    if (o->feedthrough)
        return gfst_la_check_finite((size_t)nm * ne, o->feedthrough, "feedthrough", err);
    return GFST_OK;
}

/* The path with its sensing in front (gfst_loop_sensed): S (4 nm inputs [Z; w], 3 nm
 * outputs), w = F u_c = F Cd x:  A = [S.A, S.Bw F Cd; Bd S.C, Ad + Bd S.Dw F Cd],
 * B = [S.Bz; Bd S.Dz], C = [0, Cd], D = 0 (Dd = 0 with the compute delay). */
static gfst_status with_sensing(gfst_rt *rt, const gfst_rt_ss *S, const double *F, int nf, int ne, int nm,
                                const double *Ad, const double *Bd, const double *Cd, int *cols, gfst_err *err)
{
    int ns = S->n, nz = 3 * nm, nx = ns + nf, nu = rt->nu;
    size_t k = (size_t)nx * nx + (size_t)nx * nz + (size_t)ne * nx + (size_t)ne * nz + (size_t)nm * nf +
               (size_t)ns * nf + (size_t)nz * nf;
    double *A = calloc(k, sizeof *A);
    if (!A)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    double *B = A + (size_t)nx * nx, *C = B + (size_t)nx * nz, *D = C + (size_t)ne * nx, *FC = D + (size_t)ne * nz,
           *Bw = FC + (size_t)nm * nf, *Dw = Bw + (size_t)ns * nf;
    if (F)
        mm(nm, nf, ne, 1.0, F, nm, Cd, ne, 0.0, FC, nm);
    mm(ns, nf, nm, 1.0, S->B + (size_t)ns * nz, ns, FC, nm, 0.0, Bw, ns);
    mm(nz, nf, nm, 1.0, S->D + (size_t)nz * nz, nz, FC, nm, 0.0, Dw, nz);
    for (int j = 0; j < ns; j++)
        for (int i = 0; i < ns; i++)
            A[i + (size_t)nx * j] = S->A[i + (size_t)ns * j];
    for (int j = 0; j < nf; j++) {
        for (int i = 0; i < ns; i++)
            A[i + (size_t)nx * (ns + j)] = Bw[i + (size_t)ns * j];
        for (int i = 0; i < nf; i++)
            A[ns + i + (size_t)nx * (ns + j)] = Ad[i + (size_t)nf * j];
    }
    mm(nf, ns, nz, 1.0, Bd, nf, S->C, nz, 0.0, A + ns, nx);
    mm(nf, nf, nz, 1.0, Bd, nf, Dw, nz, 1.0, A + ns + (size_t)nx * ns, nx);
    for (int j = 0; j < nz; j++)
        for (int i = 0; i < ns; i++)
            B[i + (size_t)nx * j] = S->B[i + (size_t)ns * j];
    mm(nf, nz, nz, 1.0, Bd, nf, S->D, nz, 0.0, B + ns, nx);
    for (int j = 0; j < nf; j++)
        for (int i = 0; i < ne; i++)
            C[i + (size_t)ne * (ns + j)] = Cd[i + (size_t)ne * j];
    /* the object's inputs: columns cols[0..nu) of B, D */
    double *Bs = malloc(((size_t)nx * nu + (size_t)ne * nu + 1) * sizeof *Bs);
    if (!Bs) {
        free(A);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    }
    double *Ds = Bs + (size_t)nx * nu;
    for (int j = 0; j < nu; j++) {
        memcpy(Bs + (size_t)nx * j, B + (size_t)nx * cols[j], (size_t)nx * sizeof *Bs);
        memcpy(Ds + (size_t)ne * j, D + (size_t)ne * cols[j], (size_t)ne * sizeof *Ds);
    }
    place(rt, A, Bs, C, Ds);
    free(Bs);
    free(A);
    return GFST_OK;
}

static gfst_status build(gfst_rt *rt, const gfst_rt_aero *a, const gfst_rt_ctrl *c, double fs, const gfst_rt_opts *o,
                         gfst_err *err)
{
    int ns = a->ns, nc = c->nc, ne = a->ne, nm = a->nm, nz = 3 * nm, n0 = ns + nc, delay = o->compute_delay;
    int nf = n0 + (delay ? ne : 0);
    double T = 1.0 / fs, tau;
    gfst_rt_ss *S = NULL;
    int rc = gfst_rt_sensing(nm, T, o, &S, &tau, err);
    if (rc)
        return rc;
    int comp = S && o->compensate;
    size_t nw = (size_t)ns * ns + (size_t)ns * nz + (size_t)ne * ns + (size_t)ne * nz + (size_t)n0 * n0 +
                (size_t)n0 * nz + (size_t)ne * n0 + (size_t)ne * nz + (size_t)nf * nf + (size_t)nf * nz +
                (size_t)ne * nf + (size_t)ne * nz;
    double *w = malloc((nw + 1) * sizeof *w);
    int *cols = malloc((size_t)nz * sizeof *cols);
    if (!w || !cols) {
        free(w);
        free(cols);
        gfst_rt_ss_free(S);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    }
    double *ws = w, *A = ws + (size_t)ns * ns + (size_t)ns * nz + (size_t)ne * ns + (size_t)ne * nz,
           *B = A + (size_t)n0 * n0, *C = B + (size_t)n0 * nz, *D = C + (size_t)ne * n0,
           *Ad = D + (size_t)ne * nz, *Bd = Ad + (size_t)nf * nf, *Cd = Bd + (size_t)nf * nz,
           *Dd = Cd + (size_t)ne * nf;
    /* the inputs kept: all, or the measured signals only */
    int c0 = 0;
    if (o->measured_inputs && o->sensors == GFST_RT_SENSORS_ACCELERATION)
        c0 = 2 * nm;
    for (int j = 0; j < rt->nu; j++)
        cols[j] = c0 + j;
    if (!(rc = series_ct(a, c, A, B, C, D, ws, err)) &&
        !(rc = discrete_path(n0, ne, nm, A, B, C, D, T, delay, comp, Ad, Bd, Cd, Dd, err))) {
        if (S)
            rc = with_sensing(rt, S, o->feedthrough, nf, ne, nm, Ad, Bd, Cd, cols, err);
        else {
            /* Bd, Dd's kept columns in place (cols ascending from c0 >= 0) */
            for (int j = 0; j < rt->nu; j++) {
                memmove(Bd + (size_t)nf * j, Bd + (size_t)nf * cols[j], (size_t)nf * sizeof *Bd);
                memmove(Dd + (size_t)ne * j, Dd + (size_t)ne * cols[j], (size_t)ne * sizeof *Dd);
            }
            place(rt, Ad, Bd, Cd, Dd);
        }
    }
    free(w);
    free(cols);
    gfst_rt_ss_free(S);
    return rc;
}

/* the states of the object: the path's, its held output, the sensing's */
static int sensing_states(int nm, double fs, const gfst_rt_opts *o, int *ns, gfst_err *err)
{
    gfst_rt_ss *S = NULL;
    double tau;
    int rc = gfst_rt_sensing(nm, 1.0 / fs, o, &S, &tau, err);
    *ns = S ? S->n : 0;
    gfst_rt_ss_free(S);
    return rc;
}

gfst_status gfst_rt_create(const gfst_rt_aero *aero, const gfst_rt_ctrl *ctrl, double fs, const gfst_rt_opts *opts,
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
    gfst_rt_opts od;
    if (!opts) {
        gfst_rt_opts_default(&od);
        opts = &od;
    }
    int ne = aero->ne, nm = aero->nm, n0 = aero->ns + ctrl->nc, ns;
    if ((rc = check_opts(opts, fs, nm, ne, err)) || (rc = sensing_states(nm, fs, opts, &ns, err)))
        return rc;
    gfst_rt *rt = calloc(1, sizeof *rt);
    if (!rt)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    int kind = opts->sensors;
    rt->ny = ne;
    rt->nu = opts->measured_inputs && kind != GFST_RT_SENSORS_IDEAL ? nm : 3 * nm;
    rt->nm = rt->nu == 3 * nm ? nm : 0;
    rt->nx = ns + n0 + (opts->compute_delay ? ne : 0);
    size_t ld = (size_t)rt->ny + rt->nx;
    rt->M = malloc(ld * ((size_t)rt->nx + rt->nu) * sizeof *rt->M);
    rt->w = calloc((size_t)rt->nx + rt->nu, sizeof *rt->w);
    rt->r = calloc(ld, sizeof *rt->r);
    if (!rt->M || !rt->w || !rt->r)
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for the real-time step");
    else
        rc = build(rt, aero, ctrl, fs, opts, err);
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
    place(rt, A, B, C, D);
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
