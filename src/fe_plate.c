/* MITC4 Mindlin-Reissner plate element and structured quadrilateral meshes. */
#include "gfst/fe.h"
#include "fe_internal.h"

#include <math.h>
#include <string.h>
#include "nonnull_internal.h"

/* Natural coordinates of the corners, counter-clockwise. */
static const double XI_N[4] = {-1.0, 1.0, 1.0, -1.0};
static const double ETA_N[4] = {-1.0, -1.0, 1.0, 1.0};

static void bilinear(double xi, double eta, double N[4], double dxi[4], double deta[4])
{
    for (int i = 0; i < 4; i++) {
        N[i] = 0.25 * (1.0 + xi * XI_N[i]) * (1.0 + eta * ETA_N[i]);
        dxi[i] = 0.25 * XI_N[i] * (1.0 + eta * ETA_N[i]);
        deta[i] = 0.25 * ETA_N[i] * (1.0 + xi * XI_N[i]);
    }
}

/* Jacobian [x,xi y,xi; x,eta y,eta] stored J[0]=x,xi J[1]=y,xi J[2]=x,eta J[3]=y,eta. */
static double jacobian(const double xy[8], const double dxi[4], const double deta[4], double J[4])
{
    J[0] = J[1] = J[2] = J[3] = 0.0;
    for (int i = 0; i < 4; i++) {
        J[0] += dxi[i] * xy[2 * i];
        J[1] += dxi[i] * xy[2 * i + 1];
        J[2] += deta[i] * xy[2 * i];
        J[3] += deta[i] * xy[2 * i + 1];
    }
    return J[0] * J[3] - J[1] * J[2];
}

/* Covariant transverse shear strain e_xi (dir 0) or e_eta (dir 1) at (xi, eta) as a row
 * over the 12 element DOFs (w, rx, ry per node).  With phi = (-ry, rx) ~ grad w:
 * e_xi = w,xi - phi . X,xi  (Bathe & Dvorkin 1985, Int. J. Numer. Meth. Eng. 21). */
static void covariant_shear(const double xy[8], double xi, double eta, int dir, double row[12])
{
    double N[4], dxi[4], deta[4], J[4];
    bilinear(xi, eta, N, dxi, deta);
    jacobian(xy, dxi, deta, J);
    double xs = dir == 0 ? J[0] : J[2], ys = dir == 0 ? J[1] : J[3];
    for (int i = 0; i < 4; i++) {
        row[3 * i] = dir == 0 ? dxi[i] : deta[i];
        row[3 * i + 1] = -N[i] * ys;   /* phi_y = rx */
        row[3 * i + 2] = N[i] * xs;    /* phi_x = -ry */
    }
}

gfst_status gfst_fe_plate_prop_check(const gfst_fe_plate_prop *p, gfst_err *err)
{
    if (!p)
        return gfst_fail(err, GFST_EARG, "prop", "plate properties are missing");
    if (!(p->t > 0.0) || !isfinite(p->t))
        return gfst_fail(err, GFST_EARG, "t", "t (thickness) must be positive and finite");
    if (!(p->E > 0.0) || !isfinite(p->E))
        return gfst_fail(err, GFST_EARG, "E", "E (Young's modulus) must be positive and finite");
    if (!(p->nu > -1.0 && p->nu < 0.5))
        return gfst_fail(err, GFST_EARG, "nu", "nu (Poisson's ratio) must lie in (-1, 0.5)");
    if (!(p->rho > 0.0) || !isfinite(p->rho))
        return gfst_fail(err, GFST_EARG, "rho", "rho (density) must be positive and finite");
    return GFST_OK;
}

gfst_status gfst_fe_mitc4(const double xy[8], const gfst_fe_plate_prop *p, double *ke, double *me,
                          gfst_err *err)
{
    GFST_NONNULL(err, xy, p);
    int rc = gfst_fe_plate_prop_check(p, err);
    if (rc)
        return rc;
    const double t = p->t, nu = p->nu;
    const double D = p->E * t * t * t / (12.0 * (1.0 - nu * nu));
    const double kGt = (5.0 / 6.0) * p->E / (2.0 * (1.0 + nu)) * t;   /* shear correction 5/6 */
    const double Db[9] = {D, D * nu, 0.0, D * nu, D, 0.0, 0.0, 0.0, D * 0.5 * (1.0 - nu)};
    const double mt = p->rho * t, mr = p->rho * t * t * t / 12.0;

    /* Tying points: e_xi at (0, -1), (0, 1); e_eta at (-1, 0), (1, 0). */
    double exA[12], exC[12], eeB[12], eeD[12];
    covariant_shear(xy, 0.0, -1.0, 0, exA);
    covariant_shear(xy, 0.0, 1.0, 0, exC);
    covariant_shear(xy, -1.0, 0.0, 1, eeB);
    covariant_shear(xy, 1.0, 0.0, 1, eeD);

    if (ke)
        memset(ke, 0, 144 * sizeof *ke);
    if (me)
        memset(me, 0, 144 * sizeof *me);
    const double g = 1.0 / sqrt(3.0);
    for (int q = 0; q < 4; q++) {
        double xi = g * XI_N[q], eta = g * ETA_N[q];
        double N[4], dxi[4], deta[4], J[4];
        bilinear(xi, eta, N, dxi, deta);
        double det = jacobian(xy, dxi, deta, J);
        if (!(det > 0.0))
            return gfst_fail(err, GFST_EARG, "nodes",
                             "an element is degenerate or clockwise (Jacobian %.3g)", det);
        if (ke) {
            double Bb[3][12] = {{0}}, Bs[2][12], gx[12], ge[12];
            for (int i = 0; i < 4; i++) {
                double dx = (J[3] * dxi[i] - J[1] * deta[i]) / det;
                double dy = (-J[2] * dxi[i] + J[0] * deta[i]) / det;
                Bb[0][3 * i + 2] = -dx;   /* kappa_x = phi_x,x */
                Bb[1][3 * i + 1] = dy;    /* kappa_y = phi_y,y */
                Bb[2][3 * i + 1] = dx;    /* kappa_xy = phi_x,y + phi_y,x */
                Bb[2][3 * i + 2] = -dy;
            }
            for (int k = 0; k < 12; k++) {
                gx[k] = 0.5 * (1.0 - eta) * exA[k] + 0.5 * (1.0 + eta) * exC[k];
                ge[k] = 0.5 * (1.0 - xi) * eeB[k] + 0.5 * (1.0 + xi) * eeD[k];
                /* Cartesian shear = J^-1 [e_xi; e_eta] */
                Bs[0][k] = (J[3] * gx[k] - J[1] * ge[k]) / det;
                Bs[1][k] = (-J[2] * gx[k] + J[0] * ge[k]) / det;
            }
            for (int b = 0; b < 12; b++) {
                double DBb[3];
                for (int r = 0; r < 3; r++)
                    DBb[r] = Db[r] * Bb[0][b] + Db[r + 3] * Bb[1][b] + Db[r + 6] * Bb[2][b];
                for (int a = 0; a < 12; a++) {
                    double s = Bb[0][a] * DBb[0] + Bb[1][a] * DBb[1] + Bb[2][a] * DBb[2];
                    s += kGt * (Bs[0][a] * Bs[0][b] + Bs[1][a] * Bs[1][b]);
                    ke[a + 12 * b] += det * s;
                }
            }
        }
        if (me) {
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) {
                    double nn = det * N[i] * N[j];
                    me[3 * i + 12 * (3 * j)] += mt * nn;
                    me[3 * i + 1 + 12 * (3 * j + 1)] += mr * nn;
                    me[3 * i + 2 + 12 * (3 * j + 2)] += mr * nn;
                }
        }
    }
    return GFST_OK;
}

gfst_status gfst_fe_check_quad(const double corners[8], const char *arg, gfst_err *err)
{
    GFST_NONNULL(err, corners);
    for (int i = 0; i < 8; i++)
        if (!isfinite(corners[i]))
            return gfst_fail(err, GFST_ENONFINITE, arg, "%s must be finite", arg);
    double area2 = 0.0, lmax = 0.0;
    for (int i = 0; i < 4; i++) {
        int j = (i + 1) % 4;
        area2 += corners[2 * i] * corners[2 * j + 1] - corners[2 * j] * corners[2 * i + 1];
        lmax = fmax(lmax, hypot(corners[2 * j] - corners[2 * i], corners[2 * j + 1] - corners[2 * i + 1]));
    }
    if (!(lmax > 0.0) || fabs(area2) <= 1e-9 * lmax * lmax)
        return gfst_fail(err, GFST_EARG, arg, "%s must span a quadrilateral of non-zero area", arg);
    if (area2 < 0.0)
        return gfst_fail(err, GFST_EARG, arg, "%s must be ordered counter-clockwise", arg);
    for (int i = 0; i < 4; i++) {
        int j = (i + 1) % 4, k = (i + 2) % 4;
        double ax = corners[2 * j] - corners[2 * i], ay = corners[2 * j + 1] - corners[2 * i + 1];
        double bx = corners[2 * k] - corners[2 * j], by = corners[2 * k + 1] - corners[2 * j + 1];
        if (ax * by - ay * bx <= 1e-9 * lmax * lmax)
            return gfst_fail(err, GFST_EARG, arg,
                             "%s must form a strictly convex quadrilateral (corner %d is degenerate or re-entrant)",
                             arg, j + 1);
    }
    return GFST_OK;
}

gfst_status gfst_fe_mesh_quad(const double corners[8], int nx, int ny, double *nodes, int *elems,
                              gfst_err *err)
{
    GFST_NONNULL(err, corners, nodes, elems);
    int rc = gfst_fe_check_quad(corners, "corners", err);
    if (rc)
        return rc;
    if (nx < 1)
        return gfst_fail(err, GFST_EARG, "nx", "nx must be a positive integer");
    if (ny < 1)
        return gfst_fail(err, GFST_EARG, "ny", "ny must be a positive integer");
    size_t nnode = (size_t)(nx + 1) * (size_t)(ny + 1), nelem = (size_t)nx * (size_t)ny;
    for (int j = 0; j <= ny; j++)
        for (int i = 0; i <= nx; i++) {
            double N[4], dxi[4], deta[4];
            bilinear(-1.0 + 2.0 * i / nx, -1.0 + 2.0 * j / ny, N, dxi, deta);
            size_t k = (size_t)j * (nx + 1) + i;
            double x = 0.0, y = 0.0;
            for (int c = 0; c < 4; c++) {
                x += N[c] * corners[2 * c];
                y += N[c] * corners[2 * c + 1];
            }
            nodes[k] = x;
            nodes[k + nnode] = y;
        }
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx; i++) {
            size_t e = (size_t)j * nx + i;
            int n0 = j * (nx + 1) + i;
            elems[e] = n0;
            elems[e + nelem] = n0 + 1;
            elems[e + 2 * nelem] = n0 + nx + 2;
            elems[e + 3 * nelem] = n0 + nx + 1;
        }
    return GFST_OK;
}

/* Inverse bilinear map by Newton's method; returns 1 if converged. */
static int plate_natural(const double xy[8], double x, double y, double *xi, double *eta)
{
    double s = 0.0, r = 0.0;
    for (int it = 0; it < 30; it++) {
        double N[4], dxi[4], deta[4], J[4];
        bilinear(s, r, N, dxi, deta);
        double det = jacobian(xy, dxi, deta, J);
        double fx = -x, fy = -y;
        for (int i = 0; i < 4; i++) {
            fx += N[i] * xy[2 * i];
            fy += N[i] * xy[2 * i + 1];
        }
        if (!(det > 0.0))
            return 0;
        /* [fx fy] = [ds dr] J  ->  solve J' [ds; dr] = [fx; fy] */
        double ds = (J[3] * fx - J[2] * fy) / det;
        double dr = (-J[1] * fx + J[0] * fy) / det;
        s -= ds;
        r -= dr;
        if (fabs(ds) + fabs(dr) < 1e-14) {
            *xi = s;
            *eta = r;
            return 1;
        }
        if (fabs(s) > 10.0 || fabs(r) > 10.0)
            return 0;
    }
    *xi = s;
    *eta = r;
    return 1;
}

/* Add c * w_edge(s) to the w row: cubic Hermite in s in [0, 1] along the straight
 * edge from corner a to corner b, using the nodal slopes dw/ds = grad w . (b - a)
 * with grad w = (-ry, rx). */
static void edge_hermite(const double xy[8], int a, int b, double s, double c, double *row)
{
    double dx = xy[2 * b] - xy[2 * a], dy = xy[2 * b + 1] - xy[2 * a + 1];
    double h1 = 1.0 - 3.0 * s * s + 2.0 * s * s * s, h2 = s - 2.0 * s * s + s * s * s;
    double h3 = 3.0 * s * s - 2.0 * s * s * s, h4 = -s * s + s * s * s;
    row[3 * (3 * a)] += c * h1;
    row[3 * (3 * a + 1)] += c * h2 * dy;
    row[3 * (3 * a + 2)] -= c * h2 * dx;
    row[3 * (3 * b)] += c * h3;
    row[3 * (3 * b + 1)] += c * h4 * dy;
    row[3 * (3 * b + 2)] -= c * h4 * dx;
}

/* Plate interpolation rows (w, dw/dx, dw/dy) at (xi, eta).  w: the bilinearly
 * blended (Coons) patch of the cubic Hermite edge interpolants, which uses the
 * nodal slopes and reproduces quadratic fields on parallelograms (the bilinear
 * w of MITC4 only reproduces linear ones).  dw/dx ~ phi_x = -ry and dw/dy ~
 * phi_y = rx, the bilinear Mindlin normal rotations (the slopes of a thin plate). */
static void plate_rows(const double xy[8], double xi, double eta, double rows[3 * 12])
{
    double N[4], dxi[4], deta[4];
    bilinear(xi, eta, N, dxi, deta);
    memset(rows, 0, 36 * sizeof *rows);
    double s = 0.5 * (xi + 1.0), r = 0.5 * (eta + 1.0);
    edge_hermite(xy, 0, 1, s, 1.0 - r, rows);   /* eta = -1 */
    edge_hermite(xy, 3, 2, s, r, rows);         /* eta = +1 */
    edge_hermite(xy, 0, 3, r, 1.0 - s, rows);   /* xi = -1 */
    edge_hermite(xy, 1, 2, r, s, rows);         /* xi = +1 */
    for (int i = 0; i < 4; i++) {
        rows[0 + 3 * (3 * i)] -= N[i];
        rows[1 + 3 * (3 * i + 2)] = -N[i];
        rows[2 + 3 * (3 * i + 1)] = N[i];
    }
}

int gfst_fe__plate_locate(int nnode, const double *nodes, int nelem, const int *elems,
                          double x, double y, double tol, double rows[36])
{
    for (int e = 0; e < nelem; e++) {
        double xy[8], xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
        for (int i = 0; i < 4; i++) {
            int n = elems[e + (size_t)nelem * i];
            xy[2 * i] = nodes[n];
            xy[2 * i + 1] = nodes[n + nnode];
            xmin = fmin(xmin, xy[2 * i]);
            xmax = fmax(xmax, xy[2 * i]);
            ymin = fmin(ymin, xy[2 * i + 1]);
            ymax = fmax(ymax, xy[2 * i + 1]);
        }
        if (x < xmin - tol || x > xmax + tol || y < ymin - tol || y > ymax + tol)
            continue;
        double xi, eta;
        if (!plate_natural(xy, x, y, &xi, &eta))
            continue;
        double h = fmax(xmax - xmin, ymax - ymin), slack = 1.0 + 2.0 * tol / fmax(h, 1e-300);
        if (fabs(xi) <= slack && fabs(eta) <= slack) {
            plate_rows(xy, fmax(-1.0, fmin(1.0, xi)), fmax(-1.0, fmin(1.0, eta)), rows);
            return e;
        }
    }
    return -1;
}
