/* [omega, Phi] = gfst_modal_mex(M, K, nmodes): lowest modes of a dense FE model.
 * [Mq, Cq, Kq] = gfst_modal_mex('matrices', omega, zeta, mq): Eq. 6 (gfst_modal_matrices). */
#include <string.h>

#include "gfst_mex.h"
#include "gfst/modal.h"

static void modal_matrices(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_modal";
    gfst_mex_nargs(fn, nrhs, 4, 4, nlhs, 3);
    size_t nm = mxGetNumberOfElements(prhs[1]), nz = mxGetNumberOfElements(prhs[2]);
    const double *omega = gfst_mex_real(fn, prhs[1], "omega", GFST_ANY, GFST_ANY);
    const double *zeta = gfst_mex_real(fn, prhs[2], "zeta", GFST_ANY, GFST_ANY);
    if (mxGetNumberOfElements(prhs[3]) != nm)
        gfst_mex_error(fn, "gfst:badSize", "mq must have one entry per mode (%zu)", nm);
    const double *mq = gfst_mex_real(fn, prhs[3], "mq", GFST_ANY, GFST_ANY);
    double *M[3];
    mxArray *out[3];
    for (int i = 0; i < 3; i++)
        out[i] = gfst_mex_new_real(nm, nm, &M[i]);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_modal_matrices((int)nm, omega, (int)nz, zeta, mq, M[0], M[1], M[2], &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 3);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_modal";
    if (nrhs > 0 && mxIsChar(prhs[0])) {
        char mode[16];
        gfst_mex_string(fn, prhs[0], "mode", mode, sizeof mode);
        if (strcmp(mode, "matrices") != 0)
            gfst_mex_error(fn, "gfst:badValue", "unknown mode '%s'", mode);
        modal_matrices(nlhs, plhs, nrhs, prhs);
        return;
    }
    gfst_mex_nargs(fn, nrhs, 3, 3, nlhs, 2);
    size_t n = mxGetM(prhs[0]);
    const double *M = gfst_mex_real(fn, prhs[0], "M", n, n);
    const double *K = gfst_mex_real(fn, prhs[1], "K", n, n);
    double nm = gfst_mex_scalar(fn, prhs[2], "nmodes");
    if (n < 1 || !(nm >= 1.0) || nm > (double)n || nm != (int)nm)
        gfst_mex_error(fn, "gfst:badValue", "nmodes must be an integer from 1 to the number of DOFs (%zu)", n);
    int nmodes = (int)nm;
    double *omega, *Phi;
    plhs[0] = gfst_mex_new_real((size_t)nmodes, 1, &omega);
    mxArray *phi = gfst_mex_new_real(n, (size_t)nmodes, &Phi);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_modal_fe((int)n, M, K, nmodes, omega, Phi, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    if (nlhs > 1)
        plhs[1] = phi;
    else
        mxDestroyArray(phi);
}
