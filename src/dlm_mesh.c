/* Box geometry of CAERO1-like trapezoidal panels for the doublet-lattice method. */
#include "gfst/dlm.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nonnull_internal.h"

void gfst_dlm_mesh_free(gfst_aero_mesh *m)
{
    if (!m)
        return;
    free(m->area);
    free(m->load);
    free(m->ctrl);
    free(m->normal);
    free(m->chord);
    free(m->edge_a);
    free(m->edge_b);
    free(m->dihedral);
    free(m->panel_off);
    free(m->panel_nspan);
    free(m->panel_nchord);
    memset(m, 0, sizeof *m);
}

static gfst_status check_div(const double *d, int n, const char *arg, int p, gfst_err *err)
{
    if (!d)
        return GFST_OK;
    if (fabs(d[0]) > 1e-12 || fabs(d[n] - 1.0) > 1e-12)
        return gfst_fail(err, GFST_EARG, arg, "panel %d: %s must run from 0 to 1", p + 1, arg);
    for (int i = 0; i < n; i++)
        if (!(d[i + 1] > d[i]) || !isfinite(d[i + 1]))
            return gfst_fail(err, GFST_EARG, arg, "panel %d: %s must be strictly increasing", p + 1,
                             arg);
    return GFST_OK;
}

static double frac(const double *d, int n, int i)
{
    return d ? (i == 0 ? 0.0 : (i == n ? 1.0 : d[i])) : (double)i / n;
}

/* Point at chord fraction xi and span fraction eta of a panel. */
static void panel_point(const gfst_caero *pa, double xi, double eta, double out[3])
{
    double c = pa->c1 + eta * (pa->c4 - pa->c1);
    for (int d = 0; d < 3; d++)
        out[d] = pa->p1[d] + eta * (pa->p4[d] - pa->p1[d]);
    out[0] += xi * c;
}

gfst_status gfst_dlm_mesh_build(int npanel, const gfst_caero *pan, gfst_aero_mesh *m, gfst_err *err)
{
    GFST_NONNULL(err, m);
    memset(m, 0, sizeof *m);
    if (npanel < 1 || !pan)
        return gfst_fail(err, GFST_ESIZE, "panels", "at least one panel is needed");
    long nbox = 0;
    for (int p = 0; p < npanel; p++) {
        const gfst_caero *pa = &pan[p];
        int rc;
        if (pa->nspan < 1 || pa->nchord < 1)
            return gfst_fail(err, GFST_EARG, "panels", "panel %d: nspan and nchord must be >= 1", p + 1);
        for (int d = 0; d < 3; d++)
            if (!isfinite(pa->p1[d]) || !isfinite(pa->p4[d]))
                return gfst_fail(err, GFST_ENONFINITE, "panels", "panel %d: p1 and p4 must be finite", p + 1);
        if (!(pa->c1 > 0.0) || !(pa->c4 > 0.0) || !isfinite(pa->c1) || !isfinite(pa->c4))
            return gfst_fail(err, GFST_EARG, "panels", "panel %d: chords c1 and c4 must be positive", p + 1);
        double sy = pa->p4[1] - pa->p1[1], sz = pa->p4[2] - pa->p1[2];
        if (hypot(sy, sz) <= 1e-9 * fmax(pa->c1, pa->c4))
            return gfst_fail(err, GFST_EARG, "panels",
                             "panel %d: p4 - p1 must have a span (y, z) component", p + 1);
        if ((rc = check_div(pa->span_div, pa->nspan, "span_div", p, err)) ||
            (rc = check_div(pa->chord_div, pa->nchord, "chord_div", p, err)))
            return rc;
        nbox += (long)pa->nspan * pa->nchord;
        if (nbox > 200000)
            return gfst_fail(err, GFST_EARG, "panels", "too many boxes (%ld)", nbox);
    }
    int n = (int)nbox;
    m->nbox = n;
    m->npanel = npanel;
    size_t n3 = (size_t)3 * n * sizeof(double);
    m->area = malloc(n * sizeof(double));
    m->chord = malloc(n * sizeof(double));
    m->dihedral = malloc(n * sizeof(double));
    m->load = malloc(n3);
    m->ctrl = malloc(n3);
    m->normal = malloc(n3);
    m->edge_a = malloc(n3);
    m->edge_b = malloc(n3);
    m->panel_off = malloc((npanel + 1) * sizeof(int));
    m->panel_nspan = malloc(npanel * sizeof(int));
    m->panel_nchord = malloc(npanel * sizeof(int));
    if (!m->area || !m->chord || !m->dihedral || !m->load || !m->ctrl || !m->normal ||
        !m->edge_a || !m->edge_b || !m->panel_off || !m->panel_nspan || !m->panel_nchord) {
        gfst_dlm_mesh_free(m);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for %d boxes", n);
    }
    int box = 0;
    for (int p = 0; p < npanel; p++) {
        const gfst_caero *pa = &pan[p];
        m->panel_off[p] = box;
        m->panel_nspan[p] = pa->nspan;
        m->panel_nchord[p] = pa->nchord;
        double sy = pa->p4[1] - pa->p1[1], sz = pa->p4[2] - pa->p1[2], span = hypot(sy, sz);
        double g = atan2(sz, sy);
        for (int j = 0; j < pa->nspan; j++) {
            double e0 = frac(pa->span_div, pa->nspan, j), e1 = frac(pa->span_div, pa->nspan, j + 1);
            double em = 0.5 * (e0 + e1);
            double cmid = pa->c1 + em * (pa->c4 - pa->c1);
            for (int c = 0; c < pa->nchord; c++, box++) {
                double x0 = frac(pa->chord_div, pa->nchord, c), x1 = frac(pa->chord_div, pa->nchord, c + 1);
                double xq = x0 + 0.25 * (x1 - x0), xc = x0 + 0.75 * (x1 - x0);
                double pt[3];
                panel_point(pa, xq, e0, pt);
                for (int d = 0; d < 3; d++)
                    m->edge_a[box + (size_t)n * d] = pt[d];
                panel_point(pa, xq, e1, pt);
                for (int d = 0; d < 3; d++)
                    m->edge_b[box + (size_t)n * d] = pt[d];
                panel_point(pa, xq, em, pt);
                for (int d = 0; d < 3; d++)
                    m->load[box + (size_t)n * d] = pt[d];
                panel_point(pa, xc, em, pt);
                for (int d = 0; d < 3; d++)
                    m->ctrl[box + (size_t)n * d] = pt[d];
                m->chord[box] = (x1 - x0) * cmid;
                /* trapezoid: mean chord times the width normal to x in the panel plane */
                m->area[box] = m->chord[box] * (e1 - e0) * span;
                m->dihedral[box] = g;
                m->normal[box] = 0.0;
                m->normal[box + (size_t)n] = -sin(g);
                m->normal[box + (size_t)2 * n] = cos(g);
            }
        }
    }
    m->panel_off[npanel] = box;
    return GFST_OK;
}
