/* Arguments shared by the DLM gateways.  Panels: pd is npanel x 10,
 * [p1(1:3) c1 p4(1:3) c4 nspan nchord]; sdiv, cdiv are cell arrays (one entry per panel,
 * empty for uniform divisions).  Options: a struct of any of the fields sym (-1, 0, 1),
 * scheme, approx (the C codes), threads (0: all cores), read by field name. */
#ifndef GFST_MEX_DLM_H
#define GFST_MEX_DLM_H

#include <math.h>

#include "gfst_mex.h"
#include "gfst/dlm.h"

static inline const double *gfst_mex_div(const char *fn, const mxArray *cell, int p, int n, const char *name)
{
    if (!cell || mxIsEmpty(cell))
        return NULL;
    if (!mxIsCell(cell))
        gfst_mex_error(fn, "gfst:badType", "%s must be a cell array", name);
    if ((size_t)p >= mxGetNumberOfElements(cell))
        return NULL;
    const mxArray *d = mxGetCell(cell, p);
    if (!d || mxIsEmpty(d))
        return NULL;
    if (!mxIsDouble(d) || mxIsComplex(d) || mxGetNumberOfElements(d) != (size_t)n + 1)
        gfst_mex_error(fn, "gfst:badSize", "panel %d: %s must have %d entries", p + 1, name, n + 1);
    return mxGetDoubles(d);
}

/* Build the mesh (raises on error; the mesh must be freed by the caller). */
static inline void gfst_mex_mesh(const char *fn, const mxArray *pd_a, const mxArray *sdiv, const mxArray *cdiv,
                          gfst_aero_mesh *mesh)
{
    const double *pd = gfst_mex_real(fn, pd_a, "panels", GFST_ANY, 10);
    size_t np = mxGetM(pd_a);
    if (np < 1 || np > 10000)
        gfst_mex_error(fn, "gfst:badSize", "panels must have 1 to 10000 rows");
    gfst_caero *pa = gfst_mex_alloc(fn, np * sizeof *pa);
    for (size_t p = 0; p < np; p++) {
        for (int d = 0; d < 3; d++) {
            pa[p].p1[d] = pd[p + np * d];
            pa[p].p4[d] = pd[p + np * (4 + d)];
        }
        pa[p].c1 = pd[p + np * 3];
        pa[p].c4 = pd[p + np * 7];
        double ns = pd[p + np * 8], nc = pd[p + np * 9];
        if (ns != floor(ns) || nc != floor(nc) || ns < 1 || nc < 1 || ns > 1e5 || nc > 1e5)
            gfst_mex_error(fn, "gfst:badValue", "panel %zu: nspan and nchord must be positive integers", p + 1);
        pa[p].nspan = (int)ns;
        pa[p].nchord = (int)nc;
        pa[p].span_div = gfst_mex_div(fn, sdiv, (int)p, pa[p].nspan, "span_div");
        pa[p].chord_div = gfst_mex_div(fn, cdiv, (int)p, pa[p].nchord, "chord_div");
    }
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_dlm_mesh_build((int)np, pa, mesh, &err) != GFST_OK) {
        mxFree(pa);
        gfst_mex_raise(fn, &err);
    }
    mxFree(pa);
}

/* The DLM options of struct s (fields sym, scheme, approx, threads) over the defaults;
 * names: every field the gateway accepts (NULL-terminated). */
static inline void gfst_mex_dlm_opts(const char *fn, const mxArray *s, const char *const *names,
                                     gfst_dlm_opts *o)
{
    gfst_dlm_opts_default(o);
    gfst_mex_opts_known(fn, s, names);
    o->sym = (int)gfst_mex_opt_int(fn, s, "sym", o->sym, -1, 1);
    o->scheme = (int)gfst_mex_opt_int(fn, s, "scheme", o->scheme, GFST_DLM_QUARTIC,
                                      GFST_DLM_PARABOLIC);
    o->approx = (int)gfst_mex_opt_int(fn, s, "approx", o->approx, GFST_DLM_DESMARAIS,
                                      GFST_DLM_LASCHKA);
    o->nthreads = (int)gfst_mex_opt_int(fn, s, "threads", o->nthreads, 0, 64);
}

#endif
