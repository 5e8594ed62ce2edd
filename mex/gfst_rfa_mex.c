/* [A0, A1, A2, D, E, Rd, rcond, iters] = gfst_rfa_mex(k, Q, roots, opts)
 * opts: a struct of any of the fields method (0 = Roger, 1 = minimum state), Q0, kc, Qc,
 * weights (arrays may be empty: no constraint, unit weights), maxiter, tol.
 * Qfit = gfst_rfa_mex('eval', A0, A1, A2, D, E, Rd, k)             (gfst_rfa_eval)
 * [A, B, C, Dm] = gfst_rfa_mex('ss', A0, A1, A2, D, E, Rd, V, b, qinf)  (gfst_rfa_ss, Eq. 33)
 * Rd is the diagonal of rfa.R (ns x 1). */
#include <string.h>

#include "gfst_mex.h"
#include "gfst/rfa.h"

typedef struct fitted {
    int nr, nc, ns;
    const double *A0, *A1, *A2, *D, *E, *Rd;
} fitted;

/* prhs[1..6] = A0, A1, A2, D, E, Rd */
static fitted get_fitted(const char *fn, const mxArray *prhs[])
{
    fitted f;
    f.nr = (int)mxGetM(prhs[1]);
    f.nc = (int)mxGetN(prhs[1]);
    f.ns = (int)mxGetNumberOfElements(prhs[6]);
    f.A0 = gfst_mex_real(fn, prhs[1], "rfa.A0", GFST_ANY, GFST_ANY);
    f.A1 = gfst_mex_real(fn, prhs[2], "rfa.A1", f.nr, f.nc);
    f.A2 = gfst_mex_real(fn, prhs[3], "rfa.A2", f.nr, f.nc);
    f.D = gfst_mex_real(fn, prhs[4], "rfa.D", f.nr, f.ns);
    f.E = gfst_mex_real(fn, prhs[5], "rfa.E", f.ns, f.nc);
    f.Rd = gfst_mex_real(fn, prhs[6], "rfa.R", f.ns, f.ns > 0 ? 1 : GFST_ANY);
    return f;
}

static void rfa_eval(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_rfa_eval";
    gfst_mex_nargs(fn, nrhs, 8, 8, nlhs, 1);
    fitted f = get_fitted(fn, prhs);
    const double *k = gfst_mex_real(fn, prhs[7], "k", GFST_ANY, GFST_ANY);
    int nk = (int)mxGetNumberOfElements(prhs[7]);
    double complex *Q;
    plhs[0] = gfst_mex_new_complex3((size_t)f.nr, (size_t)f.nc, (size_t)nk, &Q);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_rfa_eval(f.nr, f.nc, f.ns, f.A0, f.A1, f.A2, f.D, f.E, f.Rd, nk, k, Q, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
}

static void rfa_ss(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_rfa_ss";
    gfst_mex_nargs(fn, nrhs, 10, 10, nlhs, 4);
    fitted f = get_fitted(fn, prhs);
    double V = gfst_mex_scalar(fn, prhs[7], "V"), b = gfst_mex_scalar(fn, prhs[8], "b");
    double qinf = gfst_mex_scalar(fn, prhs[9], "qinf");
    double *A, *B, *C, *Dm;
    mxArray *out[4];
    out[0] = gfst_mex_new_real((size_t)f.ns, (size_t)f.ns, &A);
    out[1] = gfst_mex_new_real((size_t)f.ns, 3 * (size_t)f.nc, &B);
    out[2] = gfst_mex_new_real((size_t)f.nr, (size_t)f.ns, &C);
    out[3] = gfst_mex_new_real((size_t)f.nr, 3 * (size_t)f.nc, &Dm);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_rfa_ss(f.nr, f.nc, f.ns, f.A0, f.A1, f.A2, f.D, f.E, f.Rd, V, b, qinf, A, B, C, Dm, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 4);
}

/* An array option of the fit: NULL when absent or empty. */
static const mxArray *opt_array(const mxArray *o, const char *field)
{
    const mxArray *a = mxIsStruct(o) ? mxGetField(o, 0, field) : NULL;
    return a && !mxIsEmpty(a) ? a : NULL;
}

static void rfa_fit(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_rfa";
    static const char *const names[] = {"method", "Q0", "kc", "Qc", "weights", "maxiter", "tol",
                                        NULL};
    gfst_mex_nargs(fn, nrhs, 4, 4, nlhs, 8);
    const double *k = gfst_mex_real(fn, prhs[0], "k", GFST_ANY, 1);
    size_t nk = mxGetM(prhs[0]);
    const mwSize *dims = mxGetDimensions(prhs[1]);
    size_t nd = mxGetNumberOfDimensions(prhs[1]);
    size_t nr = dims[0], nc = dims[1], nq = nd > 2 ? dims[2] : 1;
    if (nd > 3 || nq != nk || nr < 1 || nc < 1)
        gfst_mex_error(fn, "gfst:badSize", "Q must be nr x nc x numel(k)");
    double complex *Q = gfst_mex_complex_copy(fn, prhs[1], "Q", nr, nc * nk);
    const double *r = gfst_mex_real(fn, prhs[2], "lags", GFST_ANY, 1);
    int nlag = mxIsEmpty(prhs[2]) ? 0 : (int)mxGetM(prhs[2]);
    const mxArray *os = prhs[3];
    gfst_mex_opts_known(fn, os, names);
    gfst_rfa_opts o;
    gfst_rfa_opts_default(&o);
    o.method = (int)gfst_mex_opt_int(fn, os, "method", o.method, GFST_RFA_ROGER, GFST_RFA_MS);
    const mxArray *a;
    if ((a = opt_array(os, "Q0")))
        o.Q0 = gfst_mex_real(fn, a, "Q0", nr, nc);
    o.kc = gfst_mex_opt_real(fn, os, "kc", o.kc);
    if ((a = opt_array(os, "Qc")))
        o.Qc = gfst_mex_complex_copy(fn, a, "Qc", nr, nc);
    if ((a = opt_array(os, "weights")))
        o.W = gfst_mex_real(fn, a, "weights", nr, nc * nk);
    o.maxiter = (int)gfst_mex_opt_int(fn, os, "maxiter", o.maxiter, 0, 100000000);
    o.tol = gfst_mex_opt_real(fn, os, "tol", o.tol);
    if (nlag > 64)
        gfst_mex_error(fn, "gfst:badValue", "at most 64 lag roots are supported");
    int ns = gfst_rfa_nstates(o.method, (int)nr, nlag);
    double *A0, *A1, *A2, *D, *E, *Rd, *rc, *itp;
    mxArray *out[8];
    out[0] = gfst_mex_new_real(nr, nc, &A0);
    out[1] = gfst_mex_new_real(nr, nc, &A1);
    out[2] = gfst_mex_new_real(nr, nc, &A2);
    out[3] = gfst_mex_new_real(nr, (size_t)ns, &D);
    out[4] = gfst_mex_new_real((size_t)ns, nc, &E);
    out[5] = gfst_mex_new_real((size_t)ns, 1, &Rd);
    out[6] = gfst_mex_new_real(1, 1, &rc);
    out[7] = gfst_mex_new_real(1, 1, &itp);
    int iters = 0;
    gfst_err err;
    gfst_err_clear(&err);
    int st = gfst_rfa_fit((int)nr, (int)nc, (int)nk, k, Q, nlag, r, &o, A0, A1, A2, D, E, Rd,
                          rc, &iters, &err);
    mxFree(Q);
    if (o.Qc)
        mxFree((void *)o.Qc);
    if (st != GFST_OK)
        gfst_mex_raise(fn, &err);
    *itp = iters;
    gfst_mex_outputs(nlhs, plhs, out, 8);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_rfa";
    if (nrhs > 0 && mxIsChar(prhs[0])) {
        char mode[8];
        gfst_mex_string(fn, prhs[0], "mode", mode, sizeof mode);
        if (nrhs < 7)
            gfst_mex_error(fn, "gfst:badArgCount", "mode '%s' needs the six fitted matrices", mode);
        if (strcmp(mode, "eval") == 0)
            rfa_eval(nlhs, plhs, nrhs, prhs);
        else if (strcmp(mode, "ss") == 0)
            rfa_ss(nlhs, plhs, nrhs, prhs);
        else
            gfst_mex_error(fn, "gfst:badValue", "unknown mode '%s'", mode);
        return;
    }
    rfa_fit(nlhs, plhs, nrhs, prhs);
}
