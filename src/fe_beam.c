/* Euler-Bernoulli beam and 3D frame elements (Przemieniecki, Theory of Matrix
 * Structural Analysis, 1968: stiffness and consistent mass of the uniform beam). */
#include "gfst/fe.h"
#include "fe_internal.h"

#include <cblas.h>
#include <math.h>
#include <string.h>
#include "nonnull_internal.h"

gfst_status gfst_fe_beam_prop_check(const gfst_fe_beam_prop *p, int kind, gfst_err *err)
{
    if (!p)
        return gfst_fail(err, GFST_EARG, "section", "beam properties are missing");
    struct { double v; const char *name, *what; int need; } f[] = {
        {p->A, "section.A", "area", 1},
        {p->Iy, "section.Iy", "second moment about the local y axis", 1},
        {p->Iz, "section.Iz", "second moment about the local z axis", kind == GFST_FE_FRAME},
        {p->J, "section.J", "torsion constant", kind == GFST_FE_FRAME},
        {p->E, "material.E", "Young's modulus", 1},
        {p->G, "material.G", "shear modulus", kind == GFST_FE_FRAME},
        {p->rho, "material.rho", "density", 1},
    };
    for (size_t i = 0; i < sizeof f / sizeof f[0]; i++)
        if (f[i].need && (!(f[i].v > 0.0) || !isfinite(f[i].v)))
            return gfst_fail(err, GFST_EARG, f[i].name, "%s (%s) must be positive and finite",
                             f[i].name, f[i].what);
    return GFST_OK;
}

gfst_status gfst_fe_beam2(double L, double EI, double rhoA, double *ke, double *me, gfst_err *err)
{
    if (!(L > 0.0) || !isfinite(L))
        return gfst_fail(err, GFST_EARG, "nodes", "beam elements must have a positive length");
    double L2 = L * L;
    if (ke) {
        double c = EI / (L2 * L);
        const double k[16] = {12, 6 * L, -12, 6 * L,   6 * L, 4 * L2, -6 * L, 2 * L2,
                              -12, -6 * L, 12, -6 * L, 6 * L, 2 * L2, -6 * L, 4 * L2};
        for (int i = 0; i < 16; i++)
            ke[i] = c * k[i];
    }
    if (me) {
        double c = rhoA * L / 420.0;
        const double m[16] = {156, 22 * L, 54, -13 * L,  22 * L, 4 * L2, 13 * L, -3 * L2,
                              54, 13 * L, 156, -22 * L,  -13 * L, -3 * L2, -22 * L, 4 * L2};
        for (int i = 0; i < 16; i++)
            me[i] = c * m[i];
    }
    return GFST_OK;
}

gfst_status gfst_fe_frame_axes(const double p0[3], const double p1[3], double T[9], gfst_err *err)
{
    GFST_NONNULL(err, p0, p1);
    double e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    double L = sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    if (!(L > 0.0) || !isfinite(L))
        return gfst_fail(err, GFST_EARG, "nodes", "frame elements must have a positive length");
    for (int i = 0; i < 3; i++)
        e1[i] /= L;
    double Z[3] = {0.0, 0.0, 1.0};
    if (hypot(e1[0], e1[1]) < 1e-6) {
        Z[1] = 1.0;
        Z[2] = 0.0;
    }
    double e2[3] = {Z[1] * e1[2] - Z[2] * e1[1], Z[2] * e1[0] - Z[0] * e1[2], Z[0] * e1[1] - Z[1] * e1[0]};
    double n2 = sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
    for (int i = 0; i < 3; i++)
        e2[i] /= n2;
    double e3[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    /* row-major rows e1, e2, e3 stored column-major: T[r + 3 c] */
    for (int c = 0; c < 3; c++) {
        T[0 + 3 * c] = e1[c];
        T[1 + 3 * c] = e2[c];
        T[2 + 3 * c] = e3[c];
    }
    return GFST_OK;
}

/* 12 x 12 block-diagonal transformation local = Tb * global. */
static void frame_tb(const double T[9], double Tb[144])
{
    memset(Tb, 0, 144 * sizeof *Tb);
    for (int b = 0; b < 4; b++)
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++)
                Tb[(3 * b + r) + 12 * (3 * b + c)] = T[r + 3 * c];
}

/* Add the 4 x 4 beam block k2 (DOFs w1 theta1 w2 theta2) into the 12 x 12 matrix at
 * local indices idx with signs sg (theta_y = -dw/dx in the x-z plane). */
static void add_bending(double *A, const double k2[16], const int idx[4], const double sg[4])
{
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++)
            A[idx[a] + 12 * idx[b]] += sg[a] * sg[b] * k2[a + 4 * b];
}

gfst_status gfst_fe_frame(const double p0[3], const double p1[3], const gfst_fe_beam_prop *p,
                          double *ke, double *me, gfst_err *err)
{
    GFST_NONNULL(err, p0, p1, p);
    int rc = gfst_fe_beam_prop_check(p, GFST_FE_FRAME, err);
    double T[9];
    if (rc || (rc = gfst_fe_frame_axes(p0, p1, T, err)))
        return rc;
    double L = sqrt((p1[0] - p0[0]) * (p1[0] - p0[0]) + (p1[1] - p0[1]) * (p1[1] - p0[1]) +
                    (p1[2] - p0[2]) * (p1[2] - p0[2]));
    static const int ixy[4] = {1, 5, 7, 11}, ixz[4] = {2, 4, 8, 10};
    static const double sxy[4] = {1, 1, 1, 1}, sxz[4] = {1, -1, 1, -1};
    double Tb[144], loc[144], tmp[144], k2[16], m2[16];
    frame_tb(T, Tb);
    for (int which = 0; which < 2; which++) {
        double *out = which == 0 ? ke : me;
        if (!out)
            continue;
        memset(loc, 0, sizeof loc);
        double ax, tor;
        if (which == 0) {
            ax = p->E * p->A / L;
            tor = p->G * p->J / L;
            loc[0] = loc[6 + 12 * 6] = ax;
            loc[6] = loc[12 * 6] = -ax;
            loc[3 + 12 * 3] = loc[9 + 12 * 9] = tor;
            loc[3 + 12 * 9] = loc[9 + 12 * 3] = -tor;
            gfst_fe_beam2(L, p->E * p->Iz, 0.0, k2, NULL, NULL);
            add_bending(loc, k2, ixy, sxy);
            gfst_fe_beam2(L, p->E * p->Iy, 0.0, k2, NULL, NULL);
            add_bending(loc, k2, ixz, sxz);
        } else {
            ax = p->rho * p->A * L / 6.0;
            tor = p->rho * (p->Iy + p->Iz) * L / 6.0;
            loc[0] = loc[6 + 12 * 6] = 2.0 * ax;
            loc[6] = loc[12 * 6] = ax;
            loc[3 + 12 * 3] = loc[9 + 12 * 9] = 2.0 * tor;
            loc[3 + 12 * 9] = loc[9 + 12 * 3] = tor;
            gfst_fe_beam2(L, 0.0, p->rho * p->A, NULL, m2, NULL);
            add_bending(loc, m2, ixy, sxy);
            add_bending(loc, m2, ixz, sxz);
        }
        /* global = Tb' * loc * Tb */
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, 12, 12, 12, 1.0, loc, 12, Tb, 12,
                    0.0, tmp, 12);
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, 12, 12, 12, 1.0, Tb, 12, tmp, 12,
                    0.0, out, 12);
    }
    return GFST_OK;
}

/* Cubic Hermite functions on s in [0, 1] for w1, L theta1, w2, L theta2 and their
 * derivatives with respect to the arc length (divided by L). */
static void hermite(double s, double L, double H[4], double dH[4])
{
    H[0] = 1.0 - 3.0 * s * s + 2.0 * s * s * s;
    H[1] = L * (s - 2.0 * s * s + s * s * s);
    H[2] = 3.0 * s * s - 2.0 * s * s * s;
    H[3] = L * (-s * s + s * s * s);
    dH[0] = (-6.0 * s + 6.0 * s * s) / L;
    dH[1] = 1.0 - 4.0 * s + 3.0 * s * s;
    dH[2] = (6.0 * s - 6.0 * s * s) / L;
    dH[3] = -2.0 * s + 3.0 * s * s;
}

int gfst_fe__beam_locate(int kind, int nnode, const double *nodes, int nelem, const int *elems,
                         const double p[3], double tol, double *rows)
{
    for (int e = 0; e < nelem; e++) {
        int na = elems[e], nb = elems[e + nelem];
        double a[3], d[3], dd = 0.0, pd = 0.0;
        for (int c = 0; c < 3; c++) {
            a[c] = nodes[na + (size_t)nnode * c];
            d[c] = nodes[nb + (size_t)nnode * c] - a[c];
            dd += d[c] * d[c];
            pd += (p[c] - a[c]) * d[c];
        }
        if (!(dd > 0.0))
            continue;
        double L = sqrt(dd), s = pd / dd, dist2 = 0.0;
        if (s < -tol / L || s > 1.0 + tol / L)
            continue;
        s = fmax(0.0, fmin(1.0, s));
        for (int c = 0; c < 3; c++) {
            double r = p[c] - (a[c] + s * d[c]);
            dist2 += r * r;
        }
        if (dist2 > tol * tol)
            continue;
        double H[4], dH[4];
        hermite(s, L, H, dH);
        if (kind == GFST_FE_BEAM2) {
            for (int k = 0; k < 4; k++) {
                rows[0 + 2 * k] = H[k];
                rows[1 + 2 * k] = dH[k];
            }
            return e;
        }
        /* Frame: local rows (u v w rx ry rz) over local DOFs, then to global axes. */
        double loc[72] = {0}, T[9], Tb[144], pa[3], pb[3];
        for (int c = 0; c < 3; c++) {
            pa[c] = a[c];
            pb[c] = a[c] + d[c];
        }
        gfst_fe_frame_axes(pa, pb, T, NULL);
        const int iv[4] = {1, 5, 7, 11}, iw[4] = {2, 4, 8, 10};
        const double sw[4] = {1, -1, 1, -1};
        loc[0 + 6 * 0] = 1.0 - s;
        loc[0 + 6 * 6] = s;
        loc[3 + 6 * 3] = 1.0 - s;
        loc[3 + 6 * 9] = s;
        for (int k = 0; k < 4; k++) {
            loc[1 + 6 * iv[k]] = H[k];
            loc[5 + 6 * iv[k]] = dH[k];          /* rz = dv/dx */
            loc[2 + 6 * iw[k]] = sw[k] * H[k];
            loc[4 + 6 * iw[k]] = -sw[k] * dH[k]; /* ry = -dw/dx */
        }
        frame_tb(T, Tb);
        double tmp[72];
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, 6, 12, 12, 1.0, loc, 6, Tb, 12,
                    0.0, tmp, 6);
        /* rows = blockdiag(T', T') * tmp */
        for (int col = 0; col < 12; col++)
            for (int blk = 0; blk < 2; blk++)
                for (int r = 0; r < 3; r++) {
                    double v = 0.0;
                    for (int c = 0; c < 3; c++)
                        v += T[c + 3 * r] * tmp[3 * blk + c + 6 * col];
                    rows[3 * blk + r + 6 * col] = v;
                }
        return e;
    }
    return -1;
}
