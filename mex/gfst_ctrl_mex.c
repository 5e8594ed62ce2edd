/* Dispatcher over the controller C API (include/gfst/ctrl.h); fn names the caller in errors.
 *   [poles, res, D, stats, A, B, C] = gfst_ctrl_mex('fit', fn, f, H, W, order, poles0,
 *                                        [strict stable iters tol threads sigma_qr])
 *                   (A, B, C: the real state space of the fit, as 'ss' gives it)
 *   H             = gfst_ctrl_mex('eval', fn, poles, res, D, f)
 *   [A, B, C, D]  = gfst_ctrl_mex('ss', fn, poles, res, D)
 *   [A, B, C, D]  = gfst_ctrl_mex('inverse', fn, A, B, C, D)
 *   H             = gfst_ctrl_mex('freqresp', fn, A, B, C, D, s)   (s = 2 pi i f)
 * H and res are no x ni x nf / no x ni x order; W is [] or no x ni x nf; poles0 is [] or order x 1;
 * stats = [rms max_err iterations converged]. */
#include <string.h>

#include "gfst_mex.h"
#include "gfst/ctrl.h"
#include "gfst/la.h"

/* no x ni x n3 dimensions of a (2-D arrays have n3 = 1). */
static void dims3(const mxArray *a, size_t *no, size_t *ni, size_t *n3)
{
    const mwSize *d = mxGetDimensions(a);
    size_t nd = mxGetNumberOfDimensions(a);
    *no = d[0];
    *ni = d[1];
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

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    gfst_mex_nargs("gfst_ctrl", nrhs, 2, 8, nlhs, 7);
    char cmd[16], fn[48];
    gfst_mex_string("gfst_ctrl", prhs[0], "command", cmd, sizeof cmd);
    gfst_mex_string("gfst_ctrl", prhs[1], "fn", fn, sizeof fn);
    gfst_err err;
    gfst_err_clear(&err);
    int rc = GFST_OK;
    mxArray *out[7] = {NULL, NULL, NULL, NULL, NULL, NULL, NULL};

    if (strcmp(cmd, "fit") == 0) {
        gfst_mex_nargs(fn, nrhs, 8, 8, nlhs, 7);
        size_t nf = mxGetNumberOfElements(prhs[2]), no, ni, n3;
        const double *f = gfst_mex_real(fn, prhs[2], "f", mxGetM(prhs[2]), mxGetN(prhs[2]));
        dims3(prhs[3], &no, &ni, &n3);
        if (n3 != nf)
            gfst_mex_error(fn, "gfst:badSize", "H must be no x ni x %zu (one page per frequency)", nf);
        double complex *H = gfst_mex_complex_copy(fn, prhs[3], "H", no, GFST_ANY);
        const double *W = NULL;
        if (mxGetNumberOfElements(prhs[4]) > 0) {
            if (mxGetNumberOfElements(prhs[4]) != no * ni * nf)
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
        const double *ov = gfst_mex_real(fn, prhs[7], "opts", 1, 6);
        gfst_tf_opts o = {.strict = ov[0] != 0.0, .stable = ov[1] != 0.0,
                          .max_iter = (int)ov[2], .tol = ov[3], .nthreads = (int)ov[4],
                          .sigma_qr = ov[5] != 0.0};
        size_t Nz = N > 0 ? (size_t)N : 0;
        double complex *poles, *res;
        double *D, *st;
        out[0] = gfst_mex_new_complex3(Nz, 1, 1, &poles);
        out[1] = gfst_mex_new_complex3(no, ni, Nz, &res);
        out[2] = gfst_mex_new_real(no, ni, &D);
        out[3] = gfst_mex_new_real(1, 4, &st);
        gfst_tf_stats stats;
        rc = gfst_tf_fit((int)no, (int)ni, (int)nf, f, H, W, N, p0, &o, poles, res, D, &stats,
                         &err);
        if (!rc) {
            st[0] = stats.rms;
            st[1] = stats.max_err;
            st[2] = stats.iterations;
            st[3] = stats.converged;
        }
        if (!rc && nlhs > 4) {
            size_t nx = Nz * ni;
            double *A, *B, *C;
            out[4] = gfst_mex_new_real(nx, nx, &A);
            out[5] = gfst_mex_new_real(nx, ni, &B);
            out[6] = gfst_mex_new_real(no, nx, &C);
            rc = gfst_tf_ss((int)no, (int)ni, N, poles, res, D, A, B, C, NULL, &err);
        }
    } else if (strcmp(cmd, "eval") == 0 || strcmp(cmd, "ss") == 0) {
        gfst_mex_nargs(fn, nrhs, 5, 6, nlhs, 4);
        size_t N = mxGetNumberOfElements(prhs[2]);
        double complex *p = gfst_mex_complex_copy(fn, prhs[2], "fit.poles", N ? N : GFST_ANY,
                                                  GFST_ANY);
        const double *D = gfst_mex_real(fn, prhs[4], "fit.D", GFST_ANY, GFST_ANY);
        size_t no = mxGetM(prhs[4]), ni = mxGetN(prhs[4]);
        if (mxGetNumberOfElements(prhs[3]) != no * ni * N)
            gfst_mex_error(fn, "gfst:badSize", "fit.residues must be %zu x %zu x %zu", no, ni, N);
        double complex *R = gfst_mex_complex_copy(fn, prhs[3], "fit.residues", GFST_ANY, GFST_ANY);
        if (cmd[0] == 'e') {
            if (nrhs < 6)
                gfst_mex_error(fn, "gfst:badArgCount", "'eval' needs f");
            size_t nf = mxGetNumberOfElements(prhs[5]);
            const double *f = gfst_mex_real(fn, prhs[5], "f", mxGetM(prhs[5]), mxGetN(prhs[5]));
            double complex *H;
            out[0] = gfst_mex_new_complex3(no, ni, nf, &H);
            rc = gfst_tf_eval((int)no, (int)ni, (int)N, p, R, D, (int)nf, f, H, &err);
        } else {
            size_t nx = N * ni;
            double *A, *B, *C, *Dm;
            out[0] = gfst_mex_new_real(nx, nx, &A);
            out[1] = gfst_mex_new_real(nx, ni, &B);
            out[2] = gfst_mex_new_real(no, nx, &C);
            out[3] = gfst_mex_new_real(no, ni, &Dm);
            rc = gfst_tf_ss((int)no, (int)ni, (int)N, p, R, D, A, B, C, Dm, &err);
        }
    } else if (strcmp(cmd, "inverse") == 0 || strcmp(cmd, "freqresp") == 0) {
        gfst_mex_nargs(fn, nrhs, 6, 7, nlhs, 4);
        const double *A, *B, *C, *D;
        size_t nx, nu, ny;
        ss_args(fn, prhs + 2, &A, &B, &C, &D, &nx, &nu, &ny);
        if (cmd[0] == 'i') {
            if (nu != ny)
                gfst_mex_error(fn, "gfst:badSize", "D must be square to invert the system");
            double *Ai, *Bi, *Ci, *Di;
            out[0] = gfst_mex_new_real(nx, nx, &Ai);
            out[1] = gfst_mex_new_real(nx, nu, &Bi);
            out[2] = gfst_mex_new_real(ny, nx, &Ci);
            out[3] = gfst_mex_new_real(ny, nu, &Di);
            rc = gfst_ss_inverse((int)nx, (int)nu, A, B, C, D, Ai, Bi, Ci, Di, &err);
        } else {
            if (nrhs < 7)
                gfst_mex_error(fn, "gfst:badArgCount", "'freqresp' needs s");
            size_t nf = mxGetNumberOfElements(prhs[6]);
            double complex *s = gfst_mex_complex_copy(fn, prhs[6], "s", mxGetM(prhs[6]), GFST_ANY), *H;
            out[0] = gfst_mex_new_complex3(ny, nu, nf, &H);
            rc = gfst_la_ss_freqresp((int)nx, (int)nu, (int)ny, A, B, C, D, (int)nf, s, H, &err);
        }
    } else {
        gfst_mex_error(fn, "gfst:badValue", "unknown command '%s'", cmd);
    }
    if (rc != GFST_OK)
        gfst_mex_raise(fn, &err);
    gfst_mex_outputs(nlhs, plhs, out, 7);
}
