/* [y, xend] = gfst_dlsim_mex(Ad, B0, B1, C, D, u, x0): discrete recursion of gfst_lsim_discrete
 *   (B1 = [] for a zero-order hold, x0 = [] for a zero initial state).
 * [Ad, Bd] = gfst_dlsim_mex('zoh', A, B, T): zero-order-hold discretisation (gfst_lsim_zoh),
 *   the one implementation behind octave/private/gfst_zoh.m. */
#include <string.h>

#include "gfst_mex.h"
#include "gfst/lsim.h"

static void dlsim_zoh(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_zoh";
    gfst_mex_nargs(fn, nrhs, 4, 4, nlhs, 2);
    size_t nx = mxGetM(prhs[1]);
    const double *A = gfst_mex_real(fn, prhs[1], "A", nx, nx);
    size_t nu = mxGetN(prhs[2]);
    const double *B = gfst_mex_real(fn, prhs[2], "B", nx, GFST_ANY);
    double T = gfst_mex_scalar(fn, prhs[3], "T");
    if (nx < 1 || nx + nu > 46340u) /* (nx + nu)^2 fits an int */
        gfst_mex_error(fn, "gfst:badSize", "A must be a non-empty square matrix of fewer than 46340 rows");
    double *Ad, *Bd;
    mxArray *out[2];
    out[0] = gfst_mex_new_real(nx, nx, &Ad);
    out[1] = gfst_mex_new_real(nx, nu, &Bd);
    double dummy = 0.0; /* B and Bd stay non-NULL for nu = 0 */
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_lsim_zoh((int)nx, (int)nu, A, B ? B : &dummy, T, Ad, Bd ? Bd : &dummy, &err))
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 2);
}

static void dlsim_run(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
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
    mxArray *out[2];
    out[0] = gfst_mex_new_real(n, ny, &y);
    out[1] = gfst_mex_new_real(nx, 1, &xend);
    /* 1x1 dummies keep B0/C non-NULL for a static system (nx = 0) */
    double dummy = 0.0;
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_lsim_discrete((int)nx, (int)nu, (int)ny, Ad, B0 ? B0 : &dummy, B1, C ? C : &dummy, D,
                   (int)n, u, x0, y, xend, &err))
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 2);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    if (nrhs > 0 && mxIsChar(prhs[0])) {
        char cmd[8];
        gfst_mex_string("gfst_dlsim_mex", prhs[0], "command", cmd, sizeof cmd);
        if (strcmp(cmd, "zoh") != 0)
            gfst_mex_error("gfst_dlsim_mex", "gfst:badValue", "unknown command '%s'", cmd);
        dlsim_zoh(nlhs, plhs, nrhs, prhs);
        return;
    }
    dlsim_run(nlhs, plhs, nrhs, prhs);
}
