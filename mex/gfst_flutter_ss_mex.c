/* [sre, sim, Vf, ff, mode] = gfst_flutter_ss_mex(M, C, K, A0, A1, A2, D, E, Rd, V, rho, b, opts):
 * structural roots of the RFA aeroelastic state space over V.  opts (struct or [], may be
 * left out): progress (a function handle called as cb(i) after each speed i, or []). */
#include "gfst_mex.h"
#include "gfst/flutter.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_flutter_ss";
    gfst_mex_nargs(fn, nrhs, 12, 13, nlhs, 5);
    size_t n = mxGetM(prhs[0]);
    const double *M = gfst_mex_real(fn, prhs[0], "Mhh", n, n);
    const double *C = gfst_mex_real(fn, prhs[1], "Chh", n, n);
    const double *K = gfst_mex_real(fn, prhs[2], "Khh", n, n);
    const double *A0 = gfst_mex_real(fn, prhs[3], "rfa.A0", n, n);
    const double *A1 = gfst_mex_real(fn, prhs[4], "rfa.A1", n, n);
    const double *A2 = gfst_mex_real(fn, prhs[5], "rfa.A2", n, n);
    size_t ns = mxGetM(prhs[8]);
    if (mxIsEmpty(prhs[8]))
        ns = 0;
    const double *D = ns ? gfst_mex_real(fn, prhs[6], "rfa.D", n, ns) : NULL;
    const double *E = ns ? gfst_mex_real(fn, prhs[7], "rfa.E", ns, n) : NULL;
    const double *Rd = ns ? gfst_mex_real(fn, prhs[8], "rfa.R", ns, 1) : NULL;
    const double *V = gfst_mex_real(fn, prhs[9], "V", GFST_ANY, 1);
    size_t nv = mxGetM(prhs[9]);
    double rho = gfst_mex_scalar(fn, prhs[10], "rho");
    double b = gfst_mex_scalar(fn, prhs[11], "b");
    static const char *const known[] = {"progress", NULL};
    const mxArray *opts = nrhs > 12 ? prhs[12] : NULL;
    gfst_mex_opts_known(fn, opts, known);
    const mxArray *cb = gfst_mex_opt_handle(fn, opts, "progress");
    gfst_flutter_ss_opts o;
    gfst_flutter_ss_opts_default(&o);
    o.progress = cb ? gfst_mex_progress : NULL;
    o.progress_ctx = (void *)cb;
    if (n < 1 || nv < 1)
        gfst_mex_error(fn, "gfst:badSize", "Mhh and V must not be empty");
    double dummy = 0.0;
    /* Roots come back as real and imaginary parts: Octave 7.3 under-allocates complex
     * arrays created by an interleaved-complex MEX file (heap overflow on write). */
    double *sre, *sim;
    mxArray *sa = gfst_mex_new_real(n, nv, &sre), *sb = gfst_mex_new_real(n, nv, &sim);
    double complex *s = gfst_mex_alloc(fn, n * nv * sizeof *s);
    gfst_flutter_res res;
    gfst_err err;
    gfst_err_clear(&err);
    int st = gfst_flutter_ss((int)n, M, C, K, (int)ns, A0, A1, A2, D ? D : &dummy, E ? E : &dummy,
                             Rd ? Rd : &dummy, (int)nv, V, rho, b, &o, s, &res, &err);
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
    double vals[3] = {res.Vf, res.ff, res.mode};
    for (int i = 0; i < 3 && i + 2 < nlhs; i++)
        plhs[i + 2] = mxCreateDoubleScalar(vals[i]);
}
