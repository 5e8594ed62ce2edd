/* [Gz, Gx, Ge, Rz, Rx, Re, nz, nx, ne] = gfst_place_factor_mex(spline, cand, xy_cp, xy_lp,
 * phi_cp, phi_cpx, phi_lp): the subset-independent data of the placement objective
 * (spline 0 plate, 1 beam). */
#include "gfst_mex.h"
#include "gfst/place.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_place_problem";
    gfst_mex_nargs(fn, nrhs, 7, 7, nlhs, 9);
    int spline = (int)gfst_mex_scalar(fn, prhs[0], "spline");
    size_t nc = mxGetM(prhs[1]), ncp = mxGetM(prhs[2]), nlp = mxGetM(prhs[3]), nm = mxGetN(prhs[4]);
    const double *cand = gfst_mex_real(fn, prhs[1], "cand", nc, 2);
    const double *cp = gfst_mex_real(fn, prhs[2], "xy_cp", ncp, 2);
    const double *lp = gfst_mex_real(fn, prhs[3], "xy_lp", nlp, 2);
    const double *pc = gfst_mex_real(fn, prhs[4], "phi_cp", ncp, nm);
    const double *px = gfst_mex_real(fn, prhs[5], "phi_cpx", ncp, nm);
    const double *pl = gfst_mex_real(fn, prhs[6], "phi_lp", nlp, nm);
    if (nc > 20000 || ncp > 1000000 || nlp > 1000000 || nm > 100000)
        gfst_mex_error(fn, "gfst:badSize", "too many candidates, aero points or modes");
    size_t m = (size_t)gfst_place_npoly(spline) + nc;
    double *out[9];
    size_t rows[9] = {m, m, m, m, m, m, nm, nm, nm}, cols[9] = {m, m, m, nm, nm, nm, 1, 1, 1};
    mxArray *a[9];
    for (int i = 0; i < 9; i++)
        a[i] = gfst_mex_new_real(rows[i], cols[i], &out[i]);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_place_factor(spline, (int)nc, cand, (int)ncp, cp, (int)nlp, lp, (int)nm, pc, px, pl, out[0], out[1],
                          out[2], out[3], out[4], out[5], out[6], out[7], out[8], &err) != GFST_OK) {
        for (int i = 0; i < 9; i++)
            mxDestroyArray(a[i]);
        gfst_mex_raise(fn, &err);
    }
    for (int i = 0; i < 9; i++) {
        if (i < (nlhs > 1 ? nlhs : 1))
            plhs[i] = a[i];
        else
            mxDestroyArray(a[i]);
    }
}
