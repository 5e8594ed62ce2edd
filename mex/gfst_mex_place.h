/* The placement problem struct of gfst_place_problem, read into a gfst_place_data without
 * copying (shared by the placement gateways).  Fields: cand, phi_cand, spline ('ips',
 * 'beam'), objective ('modes', 'gaf'), w_s, factor (Gz Gx Ge Rz Rx Re nz nx ne) and, for
 * 'gaf', gaf (Qc, Qhh). */
#ifndef GFST_MEX_PLACE_H
#define GFST_MEX_PLACE_H

#include <string.h>

#include "gfst_mex.h"
#include "gfst/place.h"

/* A complex array of n elements: its data, or an mxMalloc'ed copy if it is stored real. */
static inline const double complex *gfst_mex_place_complex(const char *fn, const mxArray *a, const char *name,
                                                           size_t n)
{
    if (!a || !mxIsDouble(a) || mxIsSparse(a) || mxGetNumberOfElements(a) != n)
        gfst_mex_error(fn, "gfst:badSize", "%s must be a full double array of %zu elements", name, n);
    if (mxIsComplex(a))
        return (const double complex *)mxGetComplexDoubles(a);
    return gfst_mex_complex_copy(fn, a, name, mxGetM(a), GFST_ANY);
}

static inline void gfst_mex_place_data(const char *fn, const mxArray *prob, gfst_place_data *d)
{
    memset(d, 0, sizeof *d);
    const mxArray *cand = gfst_mex_field(fn, prob, "prob", "cand");
    size_t nc = mxGetM(cand);
    d->xy = gfst_mex_real(fn, cand, "prob.cand", nc, 2);
    const mxArray *phi = gfst_mex_field(fn, prob, "prob", "phi_cand");
    size_t nm = mxGetN(phi);
    d->phi = gfst_mex_real(fn, phi, "prob.phi_cand", nc, nm);
    if (nc < 1 || nm < 1 || nc > 1000000 || nm > 100000)
        gfst_mex_error(fn, "gfst:badSize", "prob.cand and prob.phi_cand must not be empty");
    d->ncand = (int)nc;
    d->nmodes = (int)nm;
    char buf[16];
    gfst_mex_string(fn, gfst_mex_field(fn, prob, "prob", "spline"), "prob.spline", buf, sizeof buf);
    d->spline = strcmp(buf, "beam") ? GFST_PLACE_IPS : GFST_PLACE_BEAM;
    size_t m = (size_t)gfst_place_npoly(d->spline) + nc;
    gfst_mex_string(fn, gfst_mex_field(fn, prob, "prob", "objective"), "prob.objective", buf, sizeof buf);
    if (!strcmp(buf, "gaf")) {
        d->objective = GFST_PLACE_GAF;
        const mxArray *g = gfst_mex_field(fn, prob, "prob", "gaf");
        const mxArray *Qc = gfst_mex_field(fn, g, "prob.gaf", "Qc");
        size_t nk = mxGetNumberOfElements(Qc) / (m * m);
        if (nk < 1 || nk > 100000)
            gfst_mex_error(fn, "gfst:badSize", "prob.gaf.Qc must be %zu x %zu x nk", m, m);
        d->nk = (int)nk;
        d->Qc = gfst_mex_place_complex(fn, Qc, "prob.gaf.Qc", m * m * nk);
        d->Qhh = gfst_mex_place_complex(fn, gfst_mex_field(fn, g, "prob.gaf", "Qhh"), "prob.gaf.Qhh", nm * nm * nk);
        return;
    }
    d->objective = GFST_PLACE_MODES;
    d->w_s = gfst_mex_scalar(fn, gfst_mex_field(fn, prob, "prob", "w_s"), "prob.w_s");
    const mxArray *f = gfst_mex_field(fn, prob, "prob", "factor");
    d->Gz = gfst_mex_real_any(fn, gfst_mex_field(fn, f, "prob.factor", "Gz"), "prob.factor.Gz", m, m);
    d->Gx = gfst_mex_real_any(fn, gfst_mex_field(fn, f, "prob.factor", "Gx"), "prob.factor.Gx", m, m);
    d->Ge = gfst_mex_real_any(fn, gfst_mex_field(fn, f, "prob.factor", "Ge"), "prob.factor.Ge", m, m);
    d->Rz = gfst_mex_real_any(fn, gfst_mex_field(fn, f, "prob.factor", "Rz"), "prob.factor.Rz", m, nm);
    d->Rx = gfst_mex_real_any(fn, gfst_mex_field(fn, f, "prob.factor", "Rx"), "prob.factor.Rx", m, nm);
    d->Re = gfst_mex_real_any(fn, gfst_mex_field(fn, f, "prob.factor", "Re"), "prob.factor.Re", m, nm);
    d->nz = gfst_mex_real(fn, gfst_mex_field(fn, f, "prob.factor", "nz"), "prob.factor.nz", nm, 1);
    d->nx = gfst_mex_real(fn, gfst_mex_field(fn, f, "prob.factor", "nx"), "prob.factor.nx", nm, 1);
    d->ne = gfst_mex_real(fn, gfst_mex_field(fn, f, "prob.factor", "ne"), "prob.factor.ne", nm, 1);
}

/* 1-based indices (doubles) into 0-based ints; n entries, checked to be integers in 1..nc. */
static inline void gfst_mex_place_index(const char *fn, const double *x, size_t n, size_t nc, const char *name,
                                        int *out)
{
    for (size_t i = 0; i < n; i++) {
        if (!(x[i] >= 1.0 && x[i] <= (double)nc) || x[i] != (double)(long)x[i])
            gfst_mex_error(fn, "gfst:badValue", "%s must hold candidate indices from 1 to %zu", name, nc);
        out[i] = (int)x[i] - 1;
    }
}

#endif
