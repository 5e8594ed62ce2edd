/* The GFST blocks, thin over the C modules: 'sscs' (the shaker-structure
 * coupling system of src/sscs.c, Eq. 16-18 with the amplifiers) and 'rfa_aero'
 * (the condensed aerodynamic force of a minimum-state RFA at speed V, Eq. 33,
 * src/rfa.c).  Both are linear with feedthrough, so in the GFST loop they form
 * an algebraic loop that the engine solves (GFST_ALGEBRAIC_SOLVE). */
#include "block_kit.h"

#include <cblas.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/rfa.h"
#include "gfst/sscs.h"

/* ---- sscs: input u_c (n), outputs f_er (n), z_m, zdot_m, zddot_m (nz each),
 * z_m = Phi_m q.  zdot_m and zddot_m are Phi_m times the q and qdot rows of
 * x' = A x + B u_c (zddot_m has feedthrough from u_c through M_c^-1, Eq. 36). */
static const char *const sscs_params[] = {"Mq", "Cq", "Kq", "Phi_e", "m", "c", "k", "gain", "fa",
                                          "Phi_m", NULL};

static gfst_status sscs_configure(gfst_block *b, gfst_err *err)
{
    int nm, n, nz, r, c, rc;
    gfst_sscs sys;
    const double *Phi_m;
    if ((rc = gfst_kit_need(b, "Mq", -1, -1, &sys.Mq, &nm, &c, err)))
        return rc;
    if (nm != c || nm < 1)
        return gfst_block_fail(b, err, GFST_ESIZE, "Mq", "Mq must be square and not empty");
    if ((rc = gfst_kit_need(b, "Cq", nm, nm, &sys.Cq, &r, &c, err)) ||
        (rc = gfst_kit_need(b, "Kq", nm, nm, &sys.Kq, &r, &c, err)) ||
        (rc = gfst_kit_need(b, "Phi_e", -1, nm, &sys.Phi_e, &n, &c, err)) ||
        (rc = gfst_kit_need(b, "Phi_m", -1, nm, &Phi_m, &nz, &c, err)) ||
        (rc = gfst_kit_need_vec(b, "m", n, &sys.m, err)) || (rc = gfst_kit_need_vec(b, "c", n, &sys.c, err)) ||
        (rc = gfst_kit_need_vec(b, "k", n, &sys.k, err)) || (rc = gfst_kit_need_vec(b, "gain", n, &sys.gain, err)) ||
        (rc = gfst_kit_need_vec(b, "fa", n, &sys.fa_hz, err)))
        return rc;
    sys.nm = nm;
    sys.n = n;
    gfst_err e;
    if (gfst_sscs_check(&sys, &e))
        return gfst_block_fail(b, err, e.code, e.arg, "%s", e.msg);
    int nx = gfst_sscs_nstates(&sys), ny = n + 3 * nz, ns = n + nz;
    double *w = calloc((size_t)nx * nx + (size_t)nx * n + (size_t)ns * nx + (size_t)ns * n +
                           (size_t)ny * nx + (size_t)ny * n + 1, sizeof *w);
    if (!w)
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    double *A = w, *B = A + (size_t)nx * nx, *Cs = B + (size_t)nx * n, *Ds = Cs + (size_t)ns * nx;
    double *C = Ds + (size_t)ns * n, *D = C + (size_t)ny * nx;
    rc = gfst_sscs_state_space(&sys, nz, Phi_m, A, B, Cs, Ds, &e);
    if (rc) {
        free(w);
        return gfst_block_fail(b, err, rc, e.arg, "%s", e.msg);
    }
    for (int j = 0; j < nx; j++)
        for (int i = 0; i < ns; i++)
            C[i + (size_t)ny * j] = Cs[i + (size_t)ns * j];
    for (int j = 0; j < n; j++)
        for (int i = 0; i < ns; i++)
            D[i + (size_t)ny * j] = Ds[i + (size_t)ns * j];
    /* [zdot; zddot] = Phi_m [A; B](rows of q, then of qdot) */
    for (int s = 0; s < 2; s++) {
        double *Cr = C + ns + (size_t)s * nz, *Dr = D + ns + (size_t)s * nz;
        const double *Ar = A + (size_t)s * nm, *Br = B + (size_t)s * nm;
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nz, nx, nm, 1.0, Phi_m, nz, Ar, nx,
                    0.0, Cr, ny);
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nz, n, nm, 1.0, Phi_m, nz, Br, nx,
                    0.0, Dr, ny);
    }
    rc = gfst_block_ss_set(b, nx, n, ny, A, B, C, D, NULL, 0, err);
    free(w);
    if (rc)
        return rc;
    /* one state space, its output rows split into the four ports (outputs are contiguous) */
    unsigned char feed = b->feedthrough[0];
    if ((rc = gfst_block_ports(b, 1, 4, err)))
        return rc;
    b->feedthrough[0] = feed;
    gfst_kit_port(&b->in[0], "u_c", n);
    gfst_kit_port(&b->out[0], "f_er", n);
    gfst_kit_port(&b->out[1], "z_m", nz);
    gfst_kit_port(&b->out[2], "zdot_m", nz);
    gfst_kit_port(&b->out[3], "zddot_m", nz);
    return GFST_OK;
}

const gfst_block_type gfst_type_sscs = {
    .name = "sscs", .params = sscs_params, .configure = sscs_configure,
    .init = gfst_block_ss_init, .outputs = gfst_block_ss_outputs,
    .derivatives = gfst_block_ss_derivatives, .terminate = gfst_block_ss_terminate,
    .jacobian = gfst_block_ss_jacobian, .lti = 1,
};

/* ---- rfa_aero: inputs z_m, zdot_m, zddot_m (nc each), output f_e (nr);
 * x' = A x + B [z; zdot; zddot], f_e = C x + Dm [z; zdot; zddot] from gfst_rfa_ss
 * at q_inf = rho V^2 / 2 (A diagonal). */
typedef struct aero_data {
    int nr, nc, ns;
    double *A, *B, *C, *Dm;
    double *CD;    /* [C Dm]: nr x (ns + 3 nc), one product with z = [x; z_m; zdot_m; zddot_m] */
    double *z;
    unsigned char useB[3];   /* nonzero blocks of B (B = [0 E 0]) */
} aero_data;

static const char *const aero_params[] = {"A0", "A1", "A2", "D", "E", "R", "b", "rho", "V", NULL};

static gfst_status aero_configure(gfst_block *b, gfst_err *err)
{
    int nr, nc, ns, r, c, rc;
    const double *A0, *A1, *A2, *D, *E, *R;
    double bref, rho, V;
    if ((rc = gfst_kit_need(b, "A0", -1, -1, &A0, &nr, &nc, err)) ||
        (rc = gfst_kit_need(b, "A1", nr, nc, &A1, &r, &c, err)) ||
        (rc = gfst_kit_need(b, "A2", nr, nc, &A2, &r, &c, err)) ||
        (rc = gfst_block_param_num(b, "D", &r, &ns, &D, err)))
        return rc;
    if (ns > 0 && r != nr)
        return gfst_block_fail(b, err, GFST_ESIZE, "D", "D must have %d rows like A0 (it is %d x %d)",
                               nr, r, ns);
    if (ns > 0 && ((rc = gfst_kit_need(b, "E", ns, nc, &E, &r, &c, err)) ||
                   (rc = gfst_kit_need(b, "R", -1, -1, &R, &r, &c, err))))
        return rc;
    if (ns == 0)
        E = R = NULL;
    double *Rd = calloc((size_t)ns + 1, sizeof *Rd);
    if (!Rd)
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    if (ns > 0) {
        if (r * c == ns) {
            memcpy(Rd, R, (size_t)ns * sizeof *Rd);
        } else if (r == ns && c == ns) {
            for (int i = 0; i < ns; i++)
                Rd[i] = R[i + (size_t)ns * i];
        } else {
            free(Rd);
            return gfst_block_fail(b, err, GFST_ESIZE, "R",
                                   "R must be %d x %d diagonal or a vector of %d (it is %d x %d)", ns,
                                   ns, ns, r, c);
        }
    }
    if ((rc = gfst_block_param_scalar(b, "b", -1.0, &bref, err)) ||
        (rc = gfst_block_param_scalar(b, "rho", -1.0, &rho, err)) ||
        (rc = gfst_block_param_scalar(b, "V", -1.0, &V, err))) {
        free(Rd);
        return rc;
    }
    const char *bad = !(bref > 0.0) ? "b" : !(rho > 0.0) ? "rho" : !(V > 0.0) ? "V" : NULL;
    if (bad) {
        free(Rd);
        return gfst_block_fail(b, err, GFST_EARG, bad, "%s must be given and positive", bad);
    }
    aero_data *a = calloc(1, sizeof *a);
    if (!a) {
        free(Rd);
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    }
    b->data = a;
    a->nr = nr;
    a->nc = nc;
    a->ns = ns;
    size_t n3 = 3 * (size_t)nc;
    a->A = calloc((size_t)ns * ns + (size_t)ns * n3 + 2 * ((size_t)nr * ns + (size_t)nr * n3) +
                      (size_t)ns + n3 + 1, sizeof *a->A);
    if (!a->A) {
        free(Rd);
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    }
    a->B = a->A + (size_t)ns * ns;
    a->C = a->B + (size_t)ns * n3;
    a->Dm = a->C + (size_t)nr * ns;
    a->CD = a->Dm + (size_t)nr * n3;
    a->z = a->CD + (size_t)nr * (ns + n3);
    gfst_err e;
    rc = gfst_rfa_ss(nr, nc, ns, A0, A1, A2, D, E, Rd, V, bref, 0.5 * rho * V * V, a->A, a->B,
                     a->C, a->Dm, &e);
    free(Rd);
    if (rc)
        return gfst_block_fail(b, err, rc, e.arg, "%s", e.msg);
    if ((rc = gfst_block_ports(b, 3, 1, err)))
        return rc;
    /* rounding of exact zeros (A2 = 0: no feedthrough from zddot_m) is zero, per
     * row of [C Dm] and of [A B] */
    gfst_kit_drop_rounding(nr, ns, a->C, nr, (int)n3, a->Dm, nr);
    gfst_kit_drop_rounding(ns, ns, a->A, ns, (int)n3, a->B, ns);
    const char *in[] = {"z_m", "zdot_m", "zddot_m"};
    for (int k = 0; k < 3; k++) {
        gfst_kit_port(&b->in[k], in[k], nc);
        for (size_t i = 0; i < (size_t)nr * nc; i++)
            b->feedthrough[k] |= a->Dm[(size_t)nr * nc * k + i] != 0.0;
        for (size_t i = 0; i < (size_t)ns * nc; i++)
            a->useB[k] |= a->B[(size_t)ns * nc * k + i] != 0.0;
    }
    gfst_kit_port(&b->out[0], "f_e", nr);
    b->nx = ns;
    memcpy(a->CD, a->C, (size_t)nr * ns * sizeof *a->CD);
    memcpy(a->CD + (size_t)nr * ns, a->Dm, (size_t)nr * n3 * sizeof *a->CD);
    return GFST_OK;
}

static void aero_outputs(gfst_block *b, double t)
{
    (void)t;
    const aero_data *a = b->data;
    int nc = a->nc, ns = a->ns;
    memcpy(a->z, b->x, (size_t)ns * sizeof *a->z);
    for (int k = 0; k < 3; k++)
        memcpy(a->z + ns + (size_t)nc * k, b->u[k], (size_t)nc * sizeof *a->z);
    gfst_matvec(a->nr, ns + 3 * nc, a->CD, a->nr, a->z, 0, b->y[0]);
}

static void aero_derivatives(gfst_block *b, double t, double *dx)
{
    (void)t;
    const aero_data *a = b->data;
    int ns = a->ns, nc = a->nc;
    for (int i = 0; i < ns; i++)
        dx[i] = a->A[i + (size_t)ns * i] * b->x[i];   /* A = (V/b) diag(R) */
    for (int k = 0; k < 3; k++)
        if (a->useB[k])
            gfst_matvec(ns, nc, a->B + (size_t)ns * nc * k, ns, b->u[k], 1, dx);
}

static gfst_status aero_jacobian(gfst_block *b, double *A, double *B, double *C, double *D, gfst_err *err)
{
    (void)err;
    const aero_data *a = b->data;
    size_t n3 = 3 * (size_t)a->nc;
    memcpy(A, a->A, (size_t)a->ns * a->ns * sizeof *A);
    memcpy(B, a->B, (size_t)a->ns * n3 * sizeof *B);
    memcpy(C, a->C, (size_t)a->nr * a->ns * sizeof *C);
    memcpy(D, a->Dm, (size_t)a->nr * n3 * sizeof *D);
    return GFST_OK;
}

static void aero_terminate(gfst_block *b)
{
    free(((aero_data *)b->data)->A);
}

const gfst_block_type gfst_type_rfa_aero = {
    .name = "rfa_aero", .params = aero_params, .configure = aero_configure,
    .outputs = aero_outputs, .derivatives = aero_derivatives, .jacobian = aero_jacobian,
    .terminate = aero_terminate, .lti = 1,
};
