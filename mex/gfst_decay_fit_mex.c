/* [fit, resid] = gfst_decay_fit_mex(t, y, skip): one free-decay record (skip < 0: automatic).
 * [m, k, c] = gfst_decay_fit_mex('shaker', f1, f2, zeta1, dm): gfst_ident_shaker_from_decay (Eq. 26, 28). */
#include <string.h>

#include "gfst_mex.h"
#include "gfst/ident.h"

static void shaker(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_shaker_identify";
    gfst_mex_nargs(fn, nrhs, 5, 5, nlhs, 3);
    double f1 = gfst_mex_scalar(fn, prhs[1], "f1"), f2 = gfst_mex_scalar(fn, prhs[2], "f2");
    double zeta1 = gfst_mex_scalar(fn, prhs[3], "zeta"), dm = gfst_mex_scalar(fn, prhs[4], "dm");
    double v[3];
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_ident_shaker_from_decay(f1, f2, zeta1, dm, &v[0], &v[1], &v[2], &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    for (int i = 0; i < 3 && i < (nlhs > 1 ? nlhs : 1); i++)
        plhs[i] = mxCreateDoubleScalar(v[i]);
}

/* The free-decay fit of one record. */
static void free_decay(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_shaker_identify";
    gfst_mex_nargs(fn, nrhs, 3, 3, nlhs, 2);
    size_t n = mxGetNumberOfElements(prhs[1]);
    const double *t = gfst_mex_real(fn, prhs[0], "t", GFST_ANY, GFST_ANY);
    const double *y = gfst_mex_real(fn, prhs[1], "y", GFST_ANY, GFST_ANY);
    if (mxGetNumberOfElements(prhs[0]) != n || n > 2147483647u)
        gfst_mex_error(fn, "gfst:badSize", "t and y must have the same number of samples");
    double skip = gfst_mex_scalar(fn, prhs[2], "skip");
    if (skip >= (double)n)
        gfst_mex_error(fn, "gfst:badValue", "skip must be below the number of samples (%zu)", n);
    double *resid;
    mxArray *r = gfst_mex_new_real(n, 1, &resid);
    gfst_ident_decay_fit fit;
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_ident_free_decay((int)n, t, y, skip < 0 ? -1 : (int)skip, &fit, resid, &err))
        gfst_mex_raise(fn, &err);
    const char *names[] = {"f_hz", "zeta", "fd_hz", "sigma", "amplitude", "phase", "offset",
                           "rms_residual", "snr_db", "skip", "iterations"};
    double vals[] = {fit.f_hz, fit.zeta, fit.fd_hz, fit.sigma, fit.amp, fit.phase, fit.offset,
                     fit.rms_resid, fit.snr_db, fit.skip, fit.iterations};
    plhs[0] = mxCreateStructMatrix(1, 1, 11, names);
    for (int i = 0; i < 11; i++)
        mxSetField(plhs[0], 0, names[i], mxCreateDoubleScalar(vals[i]));
    if (nlhs > 1)
        plhs[1] = r;
    else
        mxDestroyArray(r);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    if (nrhs > 0 && mxIsChar(prhs[0])) {
        char mode[8];
        gfst_mex_string("gfst_shaker_identify", prhs[0], "mode", mode, sizeof mode);
        if (strcmp(mode, "shaker") != 0)
            gfst_mex_error("gfst_shaker_identify", "gfst:badValue", "unknown mode '%s'", mode);
        shaker(nlhs, plhs, nrhs, prhs);
    } else {
        free_decay(nlhs, plhs, nrhs, prhs);
    }
}
