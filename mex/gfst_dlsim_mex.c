/* [y, xend] = gfst_dlsim_mex(Ad, B0, B1, C, D, u, x0): discrete recursion of gfst_lsim_discrete
 * (B1 = [] for a zero-order hold, x0 = [] for a zero initial state). */
#include "gfst_mex.h"
#include "gfst/lsim.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_ss_simulate";
    gfst_mex_nargs(fn, nrhs, 7, 7, nlhs, 2);
    size_t nx = mxGetM(prhs[0]);
    const double *Ad = gfst_mex_real(fn, prhs[0], "A", nx, nx);
    size_t nu = mxGetN(prhs[1]);
    const double *B0 = gfst_mex_real(fn, prhs[1], "B", nx, GFST_ANY);
    const double *B1 = mxIsEmpty(prhs[2]) ? NULL : gfst_mex_real(fn, prhs[2], "B", nx, nu);
    size_t ny = mxGetM(prhs[4]);
    const double *C = gfst_mex_real(fn, prhs[3], "C", ny, nx);
    const double *D = gfst_mex_real(fn, prhs[4], "D", ny, nu);
    size_t n = mxGetM(prhs[5]);
    const double *u = gfst_mex_real(fn, prhs[5], "u", GFST_ANY, nu);
    const double *x0 = mxIsEmpty(prhs[6]) ? NULL : gfst_mex_real(fn, prhs[6], "x0", nx, 1);
    if (nu < 1 || ny < 1 || n > 2147483647u)
        gfst_mex_error(fn, "gfst:badSize", "the system needs inputs and outputs");
    double *y, *xend;
    plhs[0] = gfst_mex_new_real(n, ny, &y);
    mxArray *xe = gfst_mex_new_real(nx, 1, &xend);
    /* 1x1 dummies keep B0/C non-NULL for a static system (nx = 0) */
    double dummy = 0.0;
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_lsim_discrete((int)nx, (int)nu, (int)ny, Ad, B0 ? B0 : &dummy, B1, C ? C : &dummy, D,
                   (int)n, u, x0, y, xend, &err))
        gfst_mex_raise(fn, &err);
    if (nlhs > 1)
        plhs[1] = xe;
    else
        mxDestroyArray(xe);
}
