/* The placement problem struct of gfst_place_problem, read into a gfst_place_data without
 * copying (shared by the placement gateways).  Fields: cand, phi_cand, spline ('ips',
 * 'beam'), objective ('modes', 'gaf'), w_s, factor (Gz Gx Ge Rz Rx Re nz nx ne) and, for
 * 'gaf', gaf (Qc, Qhh). */
#ifndef GFST_MEX_PLACE_H
#define GFST_MEX_PLACE_H

#include <math.h>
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

/* The objective of a problem with a function handle prob.eval, [J, err] = eval (meas, exc)
 * (1-based rows; gfst_place_points wraps the problem's handle so that err is [] or the
 * error struct it caught).  The error is kept and raised by gfst_mex_place_rethrow once the
 * C call has returned (the C library is never unwound through). */
typedef struct gfst_mex_place_user {
    mxArray *fh, *err, *exc;
} gfst_mex_place_user;

static inline int gfst_mex_place_user_J(void *ctx, int nmeas, const int *meas, int nexc, const int *exc,
                                        double *J)
{
    gfst_mex_place_user *u = ctx;
    mxArray *in[3] = {u->fh, mxCreateDoubleMatrix(1, (mwSize)nmeas, mxREAL),
                      mxCreateDoubleMatrix(1, (mwSize)nexc, mxREAL)};
    double *a = mxGetDoubles(in[1]), *b = mxGetDoubles(in[2]);
    for (int i = 0; i < nmeas; i++)
        a[i] = meas[i] + 1;
    for (int i = 0; i < nexc; i++)
        b[i] = exc[i] + 1;
    mxArray *out[2] = {NULL, NULL};
    u->exc = mexCallMATLABWithTrap(2, out, 3, in, "feval");
    mxDestroyArray(in[1]);
    mxDestroyArray(in[2]);
    if (u->exc)
        return 1;
    if (out[1] && mxIsStruct(out[1])) {
        u->err = out[1];
        if (out[0])
            mxDestroyArray(out[0]);
        return 1;
    }
    if (out[1])
        mxDestroyArray(out[1]);
    int bad = !out[0] || !mxIsDouble(out[0]) || mxIsComplex(out[0]) || mxGetNumberOfElements(out[0]) != 1;
    *J = bad ? NAN : mxGetScalar(out[0]);
    if (out[0])
        mxDestroyArray(out[0]);
    return bad;
}

/* After a C call on a user objective: raise the objective's error, if any. */
static inline void gfst_mex_place_rethrow(const char *fn, gfst_mex_place_user *u)
{
    if (u->err) {
        mxArray *e = u->err;
        u->err = NULL;
        mexCallMATLAB(0, NULL, 1, &e, "error");
    }
    if (u->exc) {
        mxDestroyArray(u->exc);
        u->exc = NULL;
        gfst_mex_error(fn, "gfst:internal", "the objective function failed");
    }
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
    const mxArray *ev = mxGetField(prob, 0, "eval");
    if (ev && mxGetClassID(ev) == mxFUNCTION_CLASS) {
        gfst_mex_place_user *u = mxMalloc(sizeof *u);
        u->fh = (mxArray *)ev;
        u->err = u->exc = NULL;
        d->objective = GFST_PLACE_USER;
        d->user = gfst_mex_place_user_J;
        d->user_ctx = u;
        return;
    }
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
