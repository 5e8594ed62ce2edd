/* [Ad, Bd, Cd, Dd] = gfst_rt_mex(A0, A1, A2, D, E, Rd, V, b, rho, Ac, Bc, Cc, Dc, fs, delay):
 * the discrete force path of gfst_rt_create (condensed RFA + controller, ZOH at fs). */
#include "gfst_mex.h"
#include "gfst/rt.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_rt_discretise";
    gfst_mex_nargs(fn, nrhs, 15, 15, nlhs, 4);
    size_t ne = mxGetM(prhs[0]), nm = mxGetN(prhs[0]), ns = mxGetNumberOfElements(prhs[5]);
    gfst_rt_aero a;
    a.ne = (int)ne;
    a.nm = (int)nm;
    a.ns = (int)ns;
    a.A0 = gfst_mex_real(fn, prhs[0], "rfa.A0", GFST_ANY, GFST_ANY);
    a.A1 = gfst_mex_real(fn, prhs[1], "rfa.A1", ne, nm);
    a.A2 = gfst_mex_real(fn, prhs[2], "rfa.A2", ne, nm);
    a.D = gfst_mex_real(fn, prhs[3], "rfa.D", ne, ns);
    a.E = gfst_mex_real(fn, prhs[4], "rfa.E", ns, nm);
    a.Rd = gfst_mex_real(fn, prhs[5], "rfa.R", ns, ns > 0 ? 1 : GFST_ANY);
    a.V = gfst_mex_scalar(fn, prhs[6], "V");
    a.b = gfst_mex_scalar(fn, prhs[7], "b");
    a.rho = gfst_mex_scalar(fn, prhs[8], "rho");
    size_t nc = mxGetM(prhs[9]);
    gfst_rt_ctrl c;
    c.nc = (int)nc;
    c.Ac = gfst_mex_real(fn, prhs[9], "ctrl.A", nc, nc);
    c.Bc = gfst_mex_real(fn, prhs[10], "ctrl.B", nc, ne);
    c.Cc = gfst_mex_real(fn, prhs[11], "ctrl.C", ne, nc);
    c.Dc = gfst_mex_real(fn, prhs[12], "ctrl.D", ne, ne);
    double fs = gfst_mex_scalar(fn, prhs[13], "fs"), delay = gfst_mex_scalar(fn, prhs[14], "delay");
    gfst_rt *rt;
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_rt_create(&a, &c, fs, delay != 0.0, &rt, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    int nx, nu, ny;
    gfst_rt_dims(rt, &nx, &nu, &ny);
    double *M[4];
    mxArray *out[4];
    out[0] = gfst_mex_new_real((size_t)nx, (size_t)nx, &M[0]);
    out[1] = gfst_mex_new_real((size_t)nx, (size_t)nu, &M[1]);
    out[2] = gfst_mex_new_real((size_t)ny, (size_t)nx, &M[2]);
    out[3] = gfst_mex_new_real((size_t)ny, (size_t)nu, &M[3]);
    gfst_rt_matrices(rt, M[0], M[1], M[2], M[3]);
    gfst_rt_free(rt);
    gfst_mex_outputs(nlhs, plhs, out, 4);
}
