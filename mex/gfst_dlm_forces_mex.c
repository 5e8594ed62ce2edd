/* Q = gfst_dlm_forces_mex(pd, sdiv, cdiv, mach, k, b, sym, scheme, approx, nthreads, Gz, Gx, H):
 * Q(:,:,j) = H' diag(area) D_j^-1 (Gx + i k_j/b Gz). */
#include "gfst_mex_dlm.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_dlm_forces";
    gfst_mex_nargs(fn, nrhs, 13, 13, nlhs, 1);
    double mach = gfst_mex_scalar(fn, prhs[3], "mach");
    const double *k = gfst_mex_real(fn, prhs[4], "k", GFST_ANY, GFST_ANY);
    size_t nk = mxGetNumberOfElements(prhs[4]);
    double b = gfst_mex_scalar(fn, prhs[5], "b");
    gfst_dlm_opts o;
    gfst_dlm_opts_default(&o);
    o.sym = (int)gfst_mex_scalar(fn, prhs[6], "sym");
    o.scheme = (int)gfst_mex_scalar(fn, prhs[7], "scheme");
    o.approx = (int)gfst_mex_scalar(fn, prhs[8], "approx");
    o.nthreads = (int)gfst_mex_scalar(fn, prhs[9], "nthreads");
    if (nk < 1 || !k)
        gfst_mex_error(fn, "gfst:badSize", "k must not be empty");
    if (o.nthreads < 0 || o.nthreads > 64)
        gfst_mex_error(fn, "gfst:badValue", "nthreads must lie in [0, 64]");
    gfst_aero_mesh m;
    gfst_mex_mesh(fn, prhs[0], prhs[1], prhs[2], &m);
    size_t n = (size_t)m.nbox, ncol = mxGetN(prhs[10]), nrow = mxGetN(prhs[12]);
    const double *Gz = gfst_mex_real(fn, prhs[10], "Gz", n, GFST_ANY);
    const double *Gx = gfst_mex_real(fn, prhs[11], "Gx", n, ncol);
    const double *H = gfst_mex_real(fn, prhs[12], "H", n, GFST_ANY);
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
