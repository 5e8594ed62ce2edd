/* [H1, coh_mult, coh_ord, H2, Guu, Gyu, Gyy, nseg] = gfst_frf_mex(u, y, fs, opts):
 * Welch spectra and FRF estimators.  opts (read by field name): nfft, noverlap, window
 * (0 Hann, 1 rectangular), h2 (true: compute H2).  Only the outputs asked for are computed. */
#include "gfst_mex.h"
#include "gfst/frf.h"

/* Arrays whose every element the library writes: created empty, then given an
 * mxMalloc'ed buffer that is not zero-filled and their dimensions (mxSetDimensions does not
 * allocate), so that no buffer is allocated, zeroed and freed in between. */
static mxArray *new_uninit(const char *fn, size_t d1, size_t d2, size_t d3, mxComplexity cx,
                           void **data)
{
    mwSize d0[3] = {0, 0, 0}, d[3] = {d1, d2, d3};
    mxArray *a = mxCreateNumericArray(3, d0, mxDOUBLE_CLASS, cx);
    size_t N = d1 * d2 * d3;
    if (cx == mxCOMPLEX) {
        mxComplexDouble *buf = gfst_mex_alloc(fn, (N ? N : 1) * sizeof *buf);
        mxFree(mxGetComplexDoubles(a));
        mxSetComplexDoubles(a, buf);
        *data = buf;
    } else {
        double *buf = gfst_mex_alloc(fn, (N ? N : 1) * sizeof *buf);
        mxFree(mxGetDoubles(a));
        mxSetDoubles(a, buf);
        *data = buf;
    }
    if (mxSetDimensions(a, d, d3 == 1 ? 2 : 3))
        gfst_mex_error(fn, "gfst:outOfMemory", "cannot size an output array");
    return a;
}

static mxArray *new_complex3_uninit(const char *fn, size_t d1, size_t d2, size_t d3,
                                    double complex **data)
{
    void *p;
    mxArray *a = new_uninit(fn, d1, d2, d3, mxCOMPLEX, &p);
    *data = p;
    return a;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_frf_estimate";
    gfst_mex_nargs(fn, nrhs, 4, 4, nlhs, 8);
    size_t n = mxGetM(prhs[0]);
    /* NaN and Inf are rejected by gfst_frf_welch; the records are read in place */
    const double *u = gfst_mex_real_any(fn, prhs[0], "u", GFST_ANY, GFST_ANY);
    const double *y = gfst_mex_real_any(fn, prhs[1], "y", n, GFST_ANY);
    size_t nu = mxGetN(prhs[0]), ny = mxGetN(prhs[1]);
    if (!u || !y || n > 2147483647u || nu > 4096 || ny > 4096)
        gfst_mex_error(fn, "gfst:badSize", "u and y must be non-empty records of fewer than 2^31 samples");
    gfst_frf_welch_opts o;
    double fs = gfst_mex_scalar(fn, prhs[2], "fs");
    static const char *const names[] = {"nfft", "noverlap", "window", "h2", NULL};
    gfst_mex_opts_known(fn, prhs[3], names);
    long nfft = gfst_mex_opt_int(fn, prhs[3], "nfft", 0, 0, 2147483647L);
    long nov = gfst_mex_opt_int(fn, prhs[3], "noverlap", 0, 0, 2147483647L);
    int want_h2 = gfst_mex_opt_bool(fn, prhs[3], "h2", 0);
    if (!(nfft >= 2 && (size_t)nfft <= n) || !(nov < nfft))
        gfst_mex_error(fn, "gfst:badValue", "nfft must lie in [2, %zu] and the overlap in [0, nfft)", n);
    o.nfft = (int)nfft, o.noverlap = (int)nov;
    o.window = (int)gfst_mex_opt_int(fn, prhs[3], "window", 0, 0, 1);
    size_t nf = (size_t)o.nfft / 2 + 1;
    /* Outputs not asked for are not computed (H2 only as the 4th output when wanted). */
    gfst_frf_out r = {0};
    mxArray *out[8] = {NULL};
    out[0] = new_complex3_uninit(fn, ny, nu, nf, &r.H1);
    if (nlhs > 1) {
        void *p;
        out[1] = new_uninit(fn, ny, nf, 1, mxREAL, &p);
        r.coh_mult = p;
    }
    if (nlhs > 2) {
        void *p;
        out[2] = new_uninit(fn, ny, nu, nf, mxREAL, &p);
        r.coh_ord = p;
    }
    if (nlhs > 3)
        out[3] = want_h2 ? new_complex3_uninit(fn, ny, nu, nf, &r.H2)
                         : mxCreateDoubleMatrix(0, 0, mxREAL);
    if (nlhs > 4) {
        out[4] = new_complex3_uninit(fn, nu, nu, nf, &r.Guu);
        out[5] = new_complex3_uninit(fn, ny, nu, nf, &r.Gyu);
        out[6] = new_complex3_uninit(fn, ny, ny, nf, &r.Gyy);
    }
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_frf_welch((int)nu, (int)ny, (int)n, u, y, fs, &o, &r, &err))
        gfst_mex_raise(fn, &err);
    if (nlhs > 7)
        out[7] = mxCreateDoubleScalar(gfst_frf_welch_nseg((int)n, &o));
    for (int i = 0; i < 8; i++)
        if (out[i])
            plhs[i] = out[i];
}
