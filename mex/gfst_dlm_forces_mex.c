/* Q = gfst_dlm_forces_mex(pd, sdiv, cdiv, mach, k, b, opts, Gz, Gx, H):
 * Q(:,:,j) = H' diag(area) D_j^-1 (Gx + i k_j/b Gz); opts: the DLM options of
 * gfst_mex_dlm.h. */
#include "gfst_mex_dlm.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_dlm_forces";
    gfst_mex_nargs(fn, nrhs, 10, 10, nlhs, 1);
    double mach = gfst_mex_scalar(fn, prhs[3], "mach");
    const double *k = gfst_mex_real(fn, prhs[4], "k", GFST_ANY, GFST_ANY);
    size_t nk = mxGetNumberOfElements(prhs[4]);
    double b = gfst_mex_scalar(fn, prhs[5], "b");
    static const char *const names[] = {"sym", "scheme", "approx", "threads", NULL};
    gfst_dlm_opts o;
    gfst_mex_dlm_opts(fn, prhs[6], names, &o);
    if (nk < 1 || !k)
        gfst_mex_error(fn, "gfst:badSize", "k must not be empty");
    gfst_aero_mesh m;
    gfst_mex_mesh(fn, prhs[0], prhs[1], prhs[2], &m);
    size_t n = (size_t)m.nbox, ncol = mxGetN(prhs[7]), nrow = mxGetN(prhs[9]);
    const double *Gz = gfst_mex_real(fn, prhs[7], "Gz", n, GFST_ANY);
    const double *Gx = gfst_mex_real(fn, prhs[8], "Gx", n, ncol);
    const double *H = gfst_mex_real(fn, prhs[9], "H", n, GFST_ANY);
    if (!Gz || !H) {
        gfst_dlm_mesh_free(&m);
        gfst_mex_error(fn, "gfst:badSize", "Gz and H must not be empty");
    }
    double complex *Q;
    mxArray *out = gfst_mex_new_complex3(nrow, ncol, nk, &Q);
    gfst_err err;
    gfst_err_clear(&err);
    int rc = gfst_dlm_forces(&m, mach, (int)nk, k, b, &o, (int)ncol, Gz, Gx, (int)nrow, H, Q, &err);
    gfst_dlm_mesh_free(&m);
    if (rc != GFST_OK) {
        mxDestroyArray(out);
        gfst_mex_raise(fn, &err);
    }
    plhs[0] = out;
}
