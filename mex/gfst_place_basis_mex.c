/* [Bz, Bx] = gfst_place_basis_mex(spline, cand, xy_aero): the spline rows of all candidates
 * at the aero points, in the candidates' frame (spline 0 plate, 1 beam). */
#include "gfst_mex.h"
#include "gfst/place.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_place_problem";
    gfst_mex_nargs(fn, nrhs, 3, 3, nlhs, 2);
    int spline = (int)gfst_mex_scalar(fn, prhs[0], "spline");
    size_t nc = mxGetM(prhs[1]), na = mxGetM(prhs[2]);
    const double *cand = gfst_mex_real(fn, prhs[1], "cand", nc, 2);
    const double *xa = gfst_mex_real(fn, prhs[2], "xy_aero", na, 2);
    if (nc > 20000 || na > 1000000)
        gfst_mex_error(fn, "gfst:badSize", "too many candidates or aero points");
    size_t m = (size_t)gfst_place_npoly(spline) + nc;
    double *Bz, *Bx;
    plhs[0] = gfst_mex_new_real(na, m, &Bz);
    mxArray *bx = gfst_mex_new_real(na, m, &Bx);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_place_basis(spline, (int)nc, cand, (int)na, xa, Bz, Bx, &err) != GFST_OK) {
        mxDestroyArray(bx);
        gfst_mex_raise(fn, &err);
    }
    if (nlhs > 1)
        plhs[1] = bx;
    else
        mxDestroyArray(bx);
}
