/* Assembly (triplets) and shape-function interpolation for the FE module. */
#include "gfst/fe.h"
#include "fe_internal.h"

#include <math.h>
#include <stddef.h>
#include <string.h>
#include "nonnull_internal.h"

int gfst_fe_ndof_node(int kind)
{
    return kind == GFST_FE_PLATE ? 3 : kind == GFST_FE_BEAM2 ? 2 : kind == GFST_FE_FRAME ? 6 : 0;
}

int gfst_fe_nodes_per_elem(int kind)
{
    return kind == GFST_FE_PLATE ? 4 : (kind == GFST_FE_BEAM2 || kind == GFST_FE_FRAME) ? 2 : 0;
}

int gfst_fe_interp_rows(int kind)
{
    return kind == GFST_FE_PLATE ? 3 : kind == GFST_FE_BEAM2 ? 2 : kind == GFST_FE_FRAME ? 6 : 0;
}

static gfst_status check_mesh(int kind, int nnode, const double *nodes, int nelem, const int *elems,
                              gfst_err *err)
{
    int nen = gfst_fe_nodes_per_elem(kind), dim = kind == GFST_FE_PLATE ? 2 : 3;
    if (nen == 0)
        return gfst_fail(err, GFST_EARG, "kind", "unknown element kind %d", kind);
    if (nnode < nen)
        return gfst_fail(err, GFST_ESIZE, "nodes", "the mesh needs at least %d nodes", nen);
    if (nelem < 1)
        return gfst_fail(err, GFST_ESIZE, "elems", "the mesh needs at least one element");
    for (size_t i = 0; i < (size_t)nnode * dim; i++)
        if (!isfinite(nodes[i]))
            return gfst_fail(err, GFST_ENONFINITE, "nodes", "nodes has a NaN or Inf coordinate");
    for (size_t i = 0; i < (size_t)nelem * nen; i++)
        if (elems[i] < 0 || elems[i] >= nnode)
            return gfst_fail(err, GFST_EARG, "elems",
                             "elems refers to node %d, outside 1..%d", elems[i] + 1, nnode);
    return GFST_OK;
}

gfst_status gfst_fe_assemble(int kind, int nnode, const double *nodes, int nelem, const int *elems,
                             const void *prop, int *ri, int *ci, double *Kv, double *Mv, gfst_err *err)
{
    GFST_NONNULL(err, nodes, elems, prop, ri, ci, Kv);
    int rc = check_mesh(kind, nnode, nodes, nelem, elems, err);
    if (rc)
        return rc;
    if (kind == GFST_FE_PLATE)
        rc = gfst_fe_plate_prop_check(prop, err);
    else
        rc = gfst_fe_beam_prop_check(prop, kind, err);
    if (rc)
        return rc;
    const int nen = gfst_fe_nodes_per_elem(kind), ndn = gfst_fe_ndof_node(kind);
    const int ned = nen * ndn, nn = ned * ned;
    double ke[144], me[144];
    int dof[12];
    for (int e = 0; e < nelem; e++) {
        for (int a = 0; a < nen; a++)
            for (int d = 0; d < ndn; d++)
                dof[a * ndn + d] = elems[e + (size_t)nelem * a] * ndn + d;
        if (kind == GFST_FE_PLATE) {
            double xy[8];
            for (int a = 0; a < 4; a++) {
                xy[2 * a] = nodes[elems[e + (size_t)nelem * a]];
                xy[2 * a + 1] = nodes[elems[e + (size_t)nelem * a] + (size_t)nnode];
            }
            if (gfst_fe_mitc4(xy, prop, ke, Mv ? me : NULL, NULL))
                return gfst_fail(err, GFST_EARG, "nodes",
                                 "element %d is degenerate or clockwise (check the node order)", e + 1);
        } else {
            double p0[3], p1[3];
            for (int c = 0; c < 3; c++) {
                p0[c] = nodes[elems[e] + (size_t)nnode * c];
                p1[c] = nodes[elems[e + nelem] + (size_t)nnode * c];
            }
            const gfst_fe_beam_prop *bp = prop;
            if (kind == GFST_FE_FRAME) {
                rc = gfst_fe_frame(p0, p1, bp, ke, Mv ? me : NULL, err);
            } else {
                double L = sqrt((p1[0] - p0[0]) * (p1[0] - p0[0]) + (p1[1] - p0[1]) * (p1[1] - p0[1]) +
                                (p1[2] - p0[2]) * (p1[2] - p0[2]));
                rc = gfst_fe_beam2(L, bp->E * bp->Iy, bp->rho * bp->A, ke, me, err);
            }
            if (rc)
                return gfst_fail(err, rc, "nodes", "element %d has zero length", e + 1);
        }
        size_t base = (size_t)e * nn;
        for (int b = 0; b < ned; b++)
            for (int a = 0; a < ned; a++) {
                size_t k = base + a + (size_t)ned * b;
                ri[k] = dof[a];
                ci[k] = dof[b];
                Kv[k] = ke[a + ned * b];
                if (Mv)
                    Mv[k] = me[a + ned * b];
            }
    }
    return GFST_OK;
}

gfst_status gfst_fe_interp_matrix(int kind, int nnode, const double *nodes, int nelem, const int *elems,
                                  int npts, const double *pts, double tol, const char *arg,
                                  int *ri, int *ci, double *V, int *elem_of, gfst_err *err)
{
    GFST_NONNULL(err, nodes, elems, pts, ri, ci, V);
    int rc = check_mesh(kind, nnode, nodes, nelem, elems, err);
    if (rc)
        return rc;
    if (!(tol >= 0.0) || !isfinite(tol))
        return gfst_fail(err, GFST_EARG, "tol", "tol must be finite and not negative");
    const int nen = gfst_fe_nodes_per_elem(kind), ndn = gfst_fe_ndof_node(kind);
    const int nr = gfst_fe_interp_rows(kind), ned = nen * ndn, dim = kind == GFST_FE_PLATE ? 2 : 3;
    double rows[72];
    for (int p = 0; p < npts; p++) {
        double x[3] = {0.0, 0.0, 0.0};
        for (int c = 0; c < dim; c++) {
            x[c] = pts[p + (size_t)npts * c];
            if (!isfinite(x[c]))
                return gfst_fail(err, GFST_ENONFINITE, arg, "%s has a NaN or Inf value (point %d)",
                                 arg, p + 1);
        }
        int e = kind == GFST_FE_PLATE
                    ? gfst_fe__plate_locate(nnode, nodes, nelem, elems, x[0], x[1], tol, rows)
                    : gfst_fe__beam_locate(kind, nnode, nodes, nelem, elems, x, tol, rows);
        if (e < 0)
            return gfst_fail(err, GFST_EARG, arg,
                             "%s point %d (%g, %g, %g) is not on the structure", arg, p + 1,
                             x[0], x[1], x[2]);
        if (elem_of)
            elem_of[p] = e;
        size_t base = (size_t)p * nr * ned;
        for (int c = 0; c < ned; c++) {
            int node = elems[e + (size_t)nelem * (c / ndn)];
            for (int r = 0; r < nr; r++) {
                size_t k = base + r + (size_t)nr * c;
                ri[k] = p * nr + r;
                ci[k] = node * ndn + c % ndn;
                V[k] = rows[r + nr * c];
            }
        }
    }
    return GFST_OK;
}
