/* Dispatcher over the SSCS C API (include/gfst/sscs.h).
 *   [Mc, Cc, Kc]     = gfst_sscs_mex('matrices', sys)
 *   [f, zeta, Phi_g] = gfst_sscs_mex('modes', sys)
 *   [A, B, C, D]     = gfst_sscs_mex('ss', sys, Phi_rows)
 *   G                = gfst_sscs_mex('frf' | 'frf_direct' | 'inverse', sys, f_hz)
 *   [A, B, C, D]     = gfst_sscs_mex('inverse_ss', sys, corner_hz)  (model-based inverse)
 * sys is a struct with Mq, Cq, Kq (nm x nm), Phi_e (n x nm), m, c, k, gain, fa (n each). */
#include <string.h>

#include "gfst_mex.h"
#include "gfst/sscs.h"

static const char *FN = "gfst_sscs";

static const double *vec_field(const mxArray *s, const char *name, size_t n)
{
    const mxArray *f = gfst_mex_field(FN, s, "sys", name);
    if (mxGetNumberOfElements(f) != n)
        gfst_mex_error(FN, "gfst:badSize", "sys.%s must have %zu elements (one per shaker)", name, n);
    return gfst_mex_real(FN, f, name, mxGetM(f), mxGetN(f));
}

static void sys_from_struct(const mxArray *s, gfst_sscs *sys)
{
    const mxArray *Mq = gfst_mex_field(FN, s, "sys", "Mq");
    size_t nm = mxGetM(Mq);
    const mxArray *Pe = gfst_mex_field(FN, s, "sys", "Phi_e");
    size_t n = mxGetM(Pe);
    if (nm < 1 || n < 1)
        gfst_mex_error(FN, "gfst:badSize", "sys needs at least one mode and one shaker");
    sys->nm = (int)nm;
    sys->n = (int)n;
    sys->Mq = gfst_mex_real(FN, Mq, "Mq", nm, nm);
    sys->Cq = gfst_mex_real(FN, gfst_mex_field(FN, s, "sys", "Cq"), "Cq", nm, nm);
    sys->Kq = gfst_mex_real(FN, gfst_mex_field(FN, s, "sys", "Kq"), "Kq", nm, nm);
    sys->Phi_e = gfst_mex_real(FN, Pe, "Phi_e", n, nm);
    sys->m = vec_field(s, "m", n);
    sys->c = vec_field(s, "c", n);
    sys->k = vec_field(s, "k", n);
    sys->gain = vec_field(s, "gain", n);
    sys->fa_hz = vec_field(s, "fa", n);
}

/* One static function per command: the outputs in out (up to 4), the C call's status. */
typedef int (*command_fn)(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], gfst_err *err);

static int cmd_matrices(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], gfst_err *err)
{
    (void)nrhs, (void)prhs;
    size_t nm = (size_t)sys->nm;
    double *Mc, *Cc, *Kc;
    out[0] = gfst_mex_new_real(nm, nm, &Mc);
    out[1] = gfst_mex_new_real(nm, nm, &Cc);
    out[2] = gfst_mex_new_real(nm, nm, &Kc);
    return gfst_sscs_coupled_matrices(sys, Mc, Cc, Kc, err);
}

static int cmd_modes(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], gfst_err *err)
{
    (void)nrhs, (void)prhs;
    size_t nm = (size_t)sys->nm;
    double *f, *z, *P;
    out[0] = gfst_mex_new_real(nm, 1, &f);
    out[1] = gfst_mex_new_real(nm, 1, &z);
    out[2] = gfst_mex_new_real(nm, nm, &P);
    return gfst_sscs_coupled_modes(sys, f, z, P, err);
}

static int cmd_ss(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], gfst_err *err)
{
    if (nrhs < 3)
        gfst_mex_error(FN, "gfst:badArgCount", "'ss' needs Phi_rows");
    size_t nm = (size_t)sys->nm, n = (size_t)sys->n, nrows = mxGetM(prhs[2]);
    const double *Pr = nrows ? gfst_mex_real(FN, prhs[2], "Phi(rows,:)", nrows, nm) : NULL;
    size_t nx = (size_t)gfst_sscs_nstates(sys), ny = n + nrows;
    double *A, *B, *C, *D;
    out[0] = gfst_mex_new_real(nx, nx, &A);
    out[1] = gfst_mex_new_real(nx, n, &B);
    out[2] = gfst_mex_new_real(ny, nx, &C);
    out[3] = gfst_mex_new_real(ny, n, &D);
    return gfst_sscs_state_space(sys, (int)nrows, Pr, A, B, C, D, err);
}

static int cmd_inverse_ss(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], gfst_err *err)
{
    if (nrhs < 3)
        gfst_mex_error(FN, "gfst:badArgCount", "'inverse_ss' needs the corner");
    double fc = gfst_mex_scalar(FN, prhs[2], "corner");
    size_t n = (size_t)sys->n, nx = (size_t)gfst_sscs_inverse_nstates(sys, fc);
    double *A, *B, *C, *D;
    out[0] = gfst_mex_new_real(nx, nx, &A);
    out[1] = gfst_mex_new_real(nx, n, &B);
    out[2] = gfst_mex_new_real(n, nx, &C);
    out[3] = gfst_mex_new_real(n, n, &D);
    return gfst_sscs_inverse_state_space(sys, fc, A, B, C, D, err);
}

/* 'frf', 'frf_direct', 'inverse': n x n x nf at the frequencies prhs[2]. */
static int frf_command(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], const char *cmd,
                       gfst_status (*frf)(const gfst_sscs *, int, const double *, gfst_complex *, gfst_err *),
                       gfst_err *err)
{
    if (nrhs < 3)
        gfst_mex_error(FN, "gfst:badArgCount", "'%s' needs f_hz", cmd);
    size_t n = (size_t)sys->n, nf = mxGetNumberOfElements(prhs[2]);
    const double *f = gfst_mex_real(FN, prhs[2], "f_hz", mxGetM(prhs[2]), mxGetN(prhs[2]));
    double complex *G;
    out[0] = gfst_mex_new_complex3(n, n, nf, &G);
    return frf(sys, (int)nf, f, G, err);
}

static int cmd_frf(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], gfst_err *err)
{
    return frf_command(sys, nrhs, prhs, out, "frf", gfst_sscs_force_frf, err);
}

static int cmd_frf_direct(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], gfst_err *err)
{
    return frf_command(sys, nrhs, prhs, out, "frf_direct", gfst_sscs_force_frf_direct, err);
}

static int cmd_inverse(const gfst_sscs *sys, int nrhs, const mxArray *prhs[], mxArray *out[4], gfst_err *err)
{
    return frf_command(sys, nrhs, prhs, out, "inverse", gfst_sscs_inverse_frf, err);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    static const struct {
        const char *name;
        command_fn fn;
    } commands[] = {{"matrices", cmd_matrices}, {"modes", cmd_modes}, {"ss", cmd_ss},
                    {"inverse_ss", cmd_inverse_ss}, {"frf", cmd_frf}, {"frf_direct", cmd_frf_direct},
                    {"inverse", cmd_inverse}};
    gfst_mex_nargs(FN, nrhs, 2, 3, nlhs, 4);
    char cmd[16];
    gfst_mex_string(FN, prhs[0], "command", cmd, sizeof cmd);
    gfst_sscs sys;
    sys_from_struct(prhs[1], &sys);
    gfst_err err;
    gfst_err_clear(&err);
    mxArray *out[4] = {NULL, NULL, NULL, NULL};
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (strcmp(cmd, commands[i].name) == 0) {
            if (commands[i].fn(&sys, nrhs, prhs, out, &err) != GFST_OK)
                gfst_mex_raise(FN, &err);
            gfst_mex_outputs(nlhs, plhs, out, 4);
            return;
        }
    gfst_mex_error(FN, "gfst:badValue", "unknown command '%s'", cmd);
}
