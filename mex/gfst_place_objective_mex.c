/* [J, Q] = gfst_place_objective_mex(prob, imeas, iexc): the placement objective of each row
 * of imeas (nsub x nmeas) and iexc (nsub x nexc), 1-based candidate indices; Q, for one
 * subset of a 'gaf' problem, its condensed generalised force (nmodes x nmodes x nk). */
#include "gfst_mex_place.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_place_objective";
    gfst_mex_nargs(fn, nrhs, 3, 3, nlhs, 2);
    gfst_place_data d;
    gfst_mex_place_data(fn, prhs[0], &d);
    size_t ns = mxGetM(prhs[1]), nm = mxGetN(prhs[1]), ne = mxGetN(prhs[2]);
    const double *im = gfst_mex_real(fn, prhs[1], "imeas", ns, GFST_ANY);
    const double *ie = gfst_mex_real(fn, prhs[2], "iexc", ns, GFST_ANY);
    if (!im || !ie)
        gfst_mex_error(fn, "gfst:badSize", "imeas and iexc must not be empty");
    int *m = gfst_mex_alloc(fn, (ns * nm + 1) * sizeof *m), *e = gfst_mex_alloc(fn, (ns * ne + 1) * sizeof *e);
    gfst_mex_place_index(fn, im, ns * nm, (size_t)d.ncand, "imeas", m);
    gfst_mex_place_index(fn, ie, ns * ne, (size_t)d.ncand, "iexc", e);
    double *J;
    plhs[0] = gfst_mex_new_real(ns, 1, &J);
    gfst_err err;
    gfst_err_clear(&err);
    int rc = gfst_place_objective(&d, (int)ns, (int)nm, m, (int)ne, e, J, &err);
    if (d.objective == GFST_PLACE_USER)
        gfst_mex_place_rethrow(fn, d.user_ctx);
    if (rc != GFST_OK)
        gfst_mex_raise(fn, &err);
    if (nlhs > 1) {
        if (ns != 1 || d.objective != GFST_PLACE_GAF)
            gfst_mex_error(fn, "gfst:badValue", "the condensed force (second output) needs one subset of a "
                                                "problem with the 'gaf' objective");
        double complex *Q;
        plhs[1] = gfst_mex_new_complex3((size_t)d.nmodes, (size_t)d.nmodes, (size_t)d.nk, &Q);
        if (gfst_place_condensed(&d, (int)nm, m, (int)ne, e, Q, &err) != GFST_OK)
            gfst_mex_raise(fn, &err);
    }
}
