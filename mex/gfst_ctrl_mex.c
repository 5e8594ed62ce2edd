/* Dispatcher over the controller C API (include/gfst/ctrl.h); fn names the caller in errors.
 *   [poles, res, D, stats, A, B, C] = gfst_ctrl_mex('fit', fn, f, H, W, order, poles0, opts)
 *                   opts: a struct of any of the fields strict, stable (logical), maxiter,
 *                   threads (integers), tol (real), sigma ('auto', 'qr', 'normal'),
 *                   progress (a function handle called with the relocations done, or [])
 *                   (A, B, C: the real state space of the fit, as 'ss' gives it)
 *   H             = gfst_ctrl_mex('eval', fn, poles, res, D, f)
 *   [A, B, C, D]  = gfst_ctrl_mex('ss', fn, poles, res, D)
 *   [A, B, C, D]  = gfst_ctrl_mex('inverse', fn, A, B, C, D)
 *   H             = gfst_ctrl_mex('freqresp', fn, A, B, C, D, s)   (s = 2 pi i f)
 * H and res are ny x nu x nf / ny x nu x order; W is [] or ny x nu x nf; poles0 is [] or
 * order x 1; stats = [rms max_err iterations converged normal_steps]. */
#include <string.h>

#include "gfst_mex.h"
#include "gfst/ctrl.h"
#include "gfst/la.h"

/* ny x nu x n3 dimensions of a (2-D arrays have n3 = 1). */
static void dims3(const mxArray *a, size_t *ny, size_t *nu, size_t *n3)
{
    const mwSize *d = mxGetDimensions(a);
    size_t nd = mxGetNumberOfDimensions(a);
    *ny = d[0];
    *nu = d[1];
    *n3 = nd > 2 ? d[2] : 1;
    for (size_t i = 3; i < nd; i++)
        *n3 *= d[i];
}

static void ss_args(const char *fn, const mxArray **p, const double **A, const double **B,
                    const double **C, const double **D, size_t *nx, size_t *nu, size_t *ny)
{
    *nx = mxGetM(p[0]);
    *nu = mxGetN(p[3]);
    *ny = mxGetM(p[3]);
    *A = gfst_mex_real(fn, p[0], "A", *nx, *nx);
    *B = *nx ? gfst_mex_real(fn, p[1], "B", *nx, *nu) : NULL;
    *C = *nx ? gfst_mex_real(fn, p[2], "C", *ny, *nx) : NULL;
    *D = gfst_mex_real(fn, p[3], "D", *ny, *nu);
}

/* The fit's options struct, read by field name over the C defaults. */
static void fit_opts(const char *fn, const mxArray *s, gfst_ctrl_tf_opts *o)
{
    static const char *const names[] = {"strict", "stable", "maxiter", "tol", "threads",
                                        "sigma", "progress", NULL};
    gfst_ctrl_tf_opts_default(o);
    gfst_mex_opts_known(fn, s, names);
    o->strict = gfst_mex_opt_bool(fn, s, "strict", o->strict);
    o->stable = gfst_mex_opt_bool(fn, s, "stable", o->stable);
    o->max_iter = (int)gfst_mex_opt_int(fn, s, "maxiter", o->max_iter, 0, 1000000);
    o->tol = gfst_mex_opt_real(fn, s, "tol", o->tol);
    o->nthreads = (int)gfst_mex_opt_int(fn, s, "threads", o->nthreads, 0, 1024);
    const mxArray *sg = mxIsStruct(s) ? mxGetField(s, 0, "sigma") : NULL;
    if (sg) {
        char v[16];
        gfst_mex_string(fn, sg, "sigma", v, sizeof v);
        if (strcmp(v, "auto") == 0)
            o->sigma = GFST_CTRL_SIGMA_AUTO;
        else if (strcmp(v, "qr") == 0)
            o->sigma = GFST_CTRL_SIGMA_QR;
        else if (strcmp(v, "normal") == 0)
            o->sigma = GFST_CTRL_SIGMA_NORMAL;
        else
            gfst_mex_error(fn, "gfst:badValue", "sigma must be 'auto', 'qr' or 'normal' (got '%s')", v);
    }
    const mxArray *pg = mxIsStruct(s) ? mxGetField(s, 0, "progress") : NULL;
    if (pg && !mxIsEmpty(pg)) {
        if (!mxIsClass(pg, "function_handle"))
            gfst_mex_error(fn, "gfst:badType", "option 'progress' must be a function handle or []");
        o->progress = gfst_mex_progress;
        o->progress_ctx = (void *)pg;
    }
}

static void cmd_fit(const char *fn, int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    gfst_mex_nargs(fn, nrhs, 8, 8, nlhs, 7);
    size_t nf = mxGetNumberOfElements(prhs[2]), ny, nu, n3;
    const double *f = gfst_mex_real(fn, prhs[2], "f", mxGetM(prhs[2]), mxGetN(prhs[2]));
    dims3(prhs[3], &ny, &nu, &n3);
    if (n3 != nf)
        gfst_mex_error(fn, "gfst:badSize", "H must be ny x nu x %zu (one page per frequency)", nf);
    double complex *H = gfst_mex_complex_copy(fn, prhs[3], "H", ny, GFST_ANY);
    const double *W = NULL;
    if (mxGetNumberOfElements(prhs[4]) > 0) {
        if (mxGetNumberOfElements(prhs[4]) != ny * nu * nf)
            gfst_mex_error(fn, "gfst:badSize", "weights must be the size of H");
        W = gfst_mex_real(fn, prhs[4], "weights", mxGetM(prhs[4]), mxGetN(prhs[4]));
    }
    double ord = gfst_mex_scalar(fn, prhs[5], "order");
    if (ord != (int)ord)
        gfst_mex_error(fn, "gfst:badValue", "order must be an integer");
    int N = (int)ord;
    double complex *p0 = NULL;
    if (mxGetNumberOfElements(prhs[6]) > 0) {
        if (N < 1 || mxGetNumberOfElements(prhs[6]) != (size_t)N)
            gfst_mex_error(fn, "gfst:badSize", "poles must have order (%d) elements", N);
        p0 = gfst_mex_complex_copy(fn, prhs[6], "poles", mxGetM(prhs[6]), GFST_ANY);
    }
    gfst_ctrl_tf_opts o;
    fit_opts(fn, prhs[7], &o);
    size_t Nz = N > 0 ? (size_t)N : 0;
    double complex *poles, *res;
    double *D, *st;
    mxArray *out[7] = {NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    out[0] = gfst_mex_new_complex3(Nz, 1, 1, &poles);
    out[1] = gfst_mex_new_complex3(ny, nu, Nz, &res);
    out[2] = gfst_mex_new_real(ny, nu, &D);
    out[3] = gfst_mex_new_real(1, 5, &st);
    gfst_ctrl_tf_stats stats;
    gfst_err err;
    gfst_err_clear(&err);
    int rc = gfst_ctrl_tf_fit((int)nu, (int)ny, (int)nf, f, H, W, N, p0, &o, poles, res, D,
                              &stats, &err);
    if (!rc) {
        st[0] = stats.rms;
        st[1] = stats.max_err;
        st[2] = stats.iterations;
        st[3] = stats.converged;
        st[4] = stats.normal_steps;
    }
    if (!rc && nlhs > 4) {
        size_t nx = Nz * nu;
        double *A, *B, *C;
        out[4] = gfst_mex_new_real(nx, nx, &A);
        out[5] = gfst_mex_new_real(nx, nu, &B);
        out[6] = gfst_mex_new_real(ny, nx, &C);
        rc = gfst_ctrl_tf_ss((int)nu, (int)ny, N, poles, res, D, A, B, C, NULL, &err);
    }
    if (rc != GFST_OK)
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 7);
}

/* The fit struct's poles, residues and D (the arguments of 'eval' and 'ss'). */
static void fit_args(const char *fn, const mxArray *prhs[], double complex **p, double complex **R,
                     const double **D, size_t *N, size_t *nu, size_t *ny)
{
    *N = mxGetNumberOfElements(prhs[2]);
    *p = gfst_mex_complex_copy(fn, prhs[2], "fit.poles", *N ? *N : GFST_ANY, GFST_ANY);
    *D = gfst_mex_real(fn, prhs[4], "fit.D", GFST_ANY, GFST_ANY);
    *ny = mxGetM(prhs[4]);
    *nu = mxGetN(prhs[4]);
    if (mxGetNumberOfElements(prhs[3]) != *ny * *nu * *N)
        gfst_mex_error(fn, "gfst:badSize", "fit.residues must be %zu x %zu x %zu", *ny, *nu, *N);
    *R = gfst_mex_complex_copy(fn, prhs[3], "fit.residues", GFST_ANY, GFST_ANY);
}

static void cmd_eval(const char *fn, int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    gfst_mex_nargs(fn, nrhs, 6, 6, nlhs, 1);
    double complex *p, *R, *H;
    const double *D;
    size_t N, nu, ny;
    fit_args(fn, prhs, &p, &R, &D, &N, &nu, &ny);
    size_t nf = mxGetNumberOfElements(prhs[5]);
    const double *f = gfst_mex_real(fn, prhs[5], "f", mxGetM(prhs[5]), mxGetN(prhs[5]));
    mxArray *out[1];
    out[0] = gfst_mex_new_complex3(ny, nu, nf, &H);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_ctrl_tf_eval((int)nu, (int)ny, (int)N, p, R, D, (int)nf, f, H, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 1);
}

static void cmd_ss(const char *fn, int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    gfst_mex_nargs(fn, nrhs, 5, 5, nlhs, 4);
    double complex *p, *R;
    const double *D;
    size_t N, nu, ny;
    fit_args(fn, prhs, &p, &R, &D, &N, &nu, &ny);
    size_t nx = N * nu;
    double *A, *B, *C, *Dm;
    mxArray *out[4];
    out[0] = gfst_mex_new_real(nx, nx, &A);
    out[1] = gfst_mex_new_real(nx, nu, &B);
    out[2] = gfst_mex_new_real(ny, nx, &C);
    out[3] = gfst_mex_new_real(ny, nu, &Dm);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_ctrl_tf_ss((int)nu, (int)ny, (int)N, p, R, D, A, B, C, Dm, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 4);
}

static void cmd_inverse(const char *fn, int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    gfst_mex_nargs(fn, nrhs, 6, 6, nlhs, 4);
    const double *A, *B, *C, *D;
    size_t nx, nu, ny;
    ss_args(fn, prhs + 2, &A, &B, &C, &D, &nx, &nu, &ny);
    if (nu != ny)
        gfst_mex_error(fn, "gfst:badSize", "D must be square to invert the system");
    double *Ai, *Bi, *Ci, *Di;
    mxArray *out[4];
    out[0] = gfst_mex_new_real(nx, nx, &Ai);
    out[1] = gfst_mex_new_real(nx, nu, &Bi);
    out[2] = gfst_mex_new_real(ny, nx, &Ci);
    out[3] = gfst_mex_new_real(ny, nu, &Di);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_ctrl_ss_inverse((int)nx, (int)nu, A, B, C, D, Ai, Bi, Ci, Di, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 4);
}

static void cmd_freqresp(const char *fn, int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    gfst_mex_nargs(fn, nrhs, 7, 7, nlhs, 1);
    const double *A, *B, *C, *D;
    size_t nx, nu, ny;
    ss_args(fn, prhs + 2, &A, &B, &C, &D, &nx, &nu, &ny);
    size_t nf = mxGetNumberOfElements(prhs[6]);
    double complex *s = gfst_mex_complex_copy(fn, prhs[6], "s", mxGetM(prhs[6]), GFST_ANY), *H;
    mxArray *out[1];
    out[0] = gfst_mex_new_complex3(ny, nu, nf, &H);
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_la_ss_freqresp((int)nx, (int)nu, (int)ny, A, B, C, D, (int)nf, s, H, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 1);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    gfst_mex_nargs("gfst_ctrl", nrhs, 2, 8, nlhs, 7);
    char cmd[16], fn[48];
    gfst_mex_string("gfst_ctrl", prhs[0], "command", cmd, sizeof cmd);
    gfst_mex_string("gfst_ctrl", prhs[1], "fn", fn, sizeof fn);
    if (strcmp(cmd, "fit") == 0)
        cmd_fit(fn, nlhs, plhs, nrhs, prhs);
    else if (strcmp(cmd, "eval") == 0)
        cmd_eval(fn, nlhs, plhs, nrhs, prhs);
    else if (strcmp(cmd, "ss") == 0)
        cmd_ss(fn, nlhs, plhs, nrhs, prhs);
    else if (strcmp(cmd, "inverse") == 0)
        cmd_inverse(fn, nlhs, plhs, nrhs, prhs);
    else if (strcmp(cmd, "freqresp") == 0)
        cmd_freqresp(fn, nlhs, plhs, nrhs, prhs);
    else
        gfst_mex_error(fn, "gfst:badValue", "unknown command '%s'", cmd);
}
