/* [X, times] = gfst_dlm_mex(pd, sdiv, cdiv, mach, k, b, opts)
 * opts: the DLM options of gfst_mex_dlm.h and output: 0 (default): A = D^-1
 * (dCp = A w/V); 1: the AIC D (w/V = D dCp); 2: D then its LU factorisation in place,
 * returned as D's LU factors (for benchmarks).
 * times = [AIC build, factorisation or inversion] wall-clock seconds. */
#include <string.h>
#include <omp.h>

#include "gfst_mex_dlm.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_dlm";
    gfst_mex_nargs(fn, nrhs, 7, 7, nlhs, 2);
    double mach = gfst_mex_scalar(fn, prhs[3], "mach");
    const double *k = gfst_mex_real(fn, prhs[4], "k", GFST_ANY, GFST_ANY);
    size_t nk = mxGetNumberOfElements(prhs[4]);
    double b = gfst_mex_scalar(fn, prhs[5], "b");
    static const char *const names[] = {"sym", "scheme", "approx", "threads", "output", NULL};
    gfst_dlm_opts o;
    gfst_mex_dlm_opts(fn, prhs[6], names, &o);
    int what = (int)gfst_mex_opt_int(fn, prhs[6], "output", 0, 0, 2);
    if (nk < 1 || !k)
        gfst_mex_error(fn, "gfst:badSize", "k must not be empty");
    gfst_aero_mesh m;
    gfst_mex_mesh(fn, prhs[0], prhs[1], prhs[2], &m);
    size_t n = (size_t)m.nbox;
    if ((double)n * n * nk * 16.0 > 8e9) {
        gfst_dlm_mesh_free(&m);
        gfst_mex_error(fn, "gfst:badSize", "%zu boxes x %zu frequencies is too large", n, nk);
    }
    double complex *X;
    mxArray *out = gfst_mex_new_complex3(n, n, nk, &X);
    gfst_err err;
    gfst_err_clear(&err);
    int rc;
    double t0 = omp_get_wtime(), t1 = t0;
    if (what == 0) {
        double complex *D = mxMalloc(n * n * nk * sizeof *D + 1);
        rc = gfst_dlm_aic(&m, mach, (int)nk, k, b, &o, D, &err);
        t1 = omp_get_wtime();
        if (rc == GFST_OK)
            rc = gfst_dlm_invert((int)n, (int)nk, D, X, &err);
        mxFree(D);
    } else {
        rc = gfst_dlm_aic(&m, mach, (int)nk, k, b, &o, X, &err);
        t1 = omp_get_wtime();
        if (rc == GFST_OK && what == 2) {
            int *ipiv = mxMalloc(n * nk * sizeof *ipiv + 1);
            rc = gfst_dlm_factor((int)n, (int)nk, X, ipiv, &err);
            mxFree(ipiv);
        }
    }
    double t2 = omp_get_wtime();
    gfst_dlm_mesh_free(&m);
    if (rc != GFST_OK) {
        mxDestroyArray(out);
        gfst_mex_raise(fn, &err);
    }
    plhs[0] = out;
    if (nlhs > 1) {
        double *t;
        plhs[1] = gfst_mex_new_real(1, 2, &t);
        t[0] = t1 - t0;
        t[1] = t2 - t1;
    }
}
