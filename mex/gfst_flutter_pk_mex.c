/* [sre, sim, Vf, ff, mode, nfail, followed, steps] = gfst_flutter_pk_mex(M, C, K, k, Q, V, rho, b, opts):
 * p-k roots by the k iteration or by root tracking (followed, steps).  opts (struct or []):
 * track (0/1, default 0), progress (a function handle called as cb(i) after each speed i
 * of the tracking, or []). */
#include "gfst_mex.h"
#include "gfst/flutter.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_flutter_pk";
    gfst_mex_nargs(fn, nrhs, 8, 9, nlhs, 8);
    size_t n = mxGetM(prhs[0]);
    const double *M = gfst_mex_real(fn, prhs[0], "Mhh", n, n);
    const double *C = gfst_mex_real(fn, prhs[1], "Chh", n, n);
    const double *K = gfst_mex_real(fn, prhs[2], "Khh", n, n);
    const double *k = gfst_mex_real(fn, prhs[3], "k", GFST_ANY, 1);
    size_t nk = mxGetM(prhs[3]);
    if (mxGetNumberOfElements(prhs[4]) != n * n * nk || mxGetM(prhs[4]) != n)
        gfst_mex_error(fn, "gfst:badSize", "Qhh must be n x n x numel(k)");
    double complex *Q = gfst_mex_complex_copy(fn, prhs[4], "Qhh", n, n * nk);
    const double *V = gfst_mex_real(fn, prhs[5], "V", GFST_ANY, 1);
    size_t nv = mxGetM(prhs[5]);
    double rho = gfst_mex_scalar(fn, prhs[6], "rho");
    double b = gfst_mex_scalar(fn, prhs[7], "b");
    static const char *const known[] = {"track", "progress", NULL};
    const mxArray *opts = nrhs > 8 ? prhs[8] : NULL;
    gfst_mex_opts_known(fn, opts, known);
    int track = gfst_mex_opt_bool(fn, opts, "track", 0);
    const mxArray *cb = gfst_mex_opt_handle(fn, opts, "progress");
    if (n < 1 || nk < 1 || nv < 1)
        gfst_mex_error(fn, "gfst:badSize", "Mhh, k and V must not be empty");
    /* Roots come back as real and imaginary parts: Octave 7.3 under-allocates complex
     * arrays created by an interleaved-complex MEX file (heap overflow on write). */
    double *sre, *sim;
    mxArray *sa = gfst_mex_new_real(n, nv, &sre), *sb = gfst_mex_new_real(n, nv, &sim);
    double complex *s = gfst_mex_alloc(fn, n * nv * sizeof *s);
    /* speeds taken: the grid plus halvings; more are counted but not recorded */
    gfst_flutter_pk_track_opts o;
    gfst_flutter_pk_track_opts_default(&o);
    o.maxsteps = track ? (int)(64 * nv) : 0;
    o.steps = track ? gfst_mex_alloc(fn, (size_t)o.maxsteps * sizeof *o.steps) : NULL;
    o.progress = cb ? gfst_mex_progress : NULL;
    o.progress_ctx = (void *)cb;
    int *followed = gfst_mex_alloc(fn, n * sizeof *followed);
    gfst_flutter_res res;
    gfst_err err;
    gfst_err_clear(&err);
    int st = track ? gfst_flutter_pk_track((int)n, M, C, K, (int)nk, k, Q, (int)nv, V, rho, b, &o, s, followed,
                                           &res, &err)
                   : gfst_flutter_pk((int)n, M, C, K, (int)nk, k, Q, (int)nv, V, rho, b, s, &res, &err);
    mxFree(Q);
    if (st != GFST_OK) {
        mxDestroyArray(sa);
        mxDestroyArray(sb);
        gfst_mex_raise(fn, &err);
    }
    for (size_t i = 0; i < n * nv; i++) {
        sre[i] = creal(s[i]);
        sim[i] = cimag(s[i]);
    }
    mxFree(s);
    plhs[0] = sa;
    if (nlhs > 1)
        plhs[1] = sb;
    else
        mxDestroyArray(sb);
    double vals[4] = {res.Vf, res.ff, res.mode, res.nfail};
    for (int i = 0; i < 4 && i + 2 < nlhs; i++)
        plhs[i + 2] = mxCreateDoubleScalar(vals[i]);
    if (nlhs > 6) {
        double *f;
        plhs[6] = gfst_mex_new_real(n, 1, &f);
        for (size_t i = 0; i < n; i++)
            f[i] = track ? followed[i] : 1.0;
    }
    if (nlhs > 7) {
        size_t nr = track ? (size_t)(res.nsteps < o.maxsteps ? res.nsteps : o.maxsteps) : nv;
        double *d;
        plhs[7] = gfst_mex_new_real(1, nr, &d);
        for (size_t i = 0; i < nr; i++)
            d[i] = track ? o.steps[i] : V[i];
    }
    mxFree(followed);
    mxFree(o.steps);
}
