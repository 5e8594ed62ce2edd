/* [Ad, Bd, Cd, Dd, tau] = gfst_rt_mex(A0, A1, A2, D, E, Rd, V, b, rho, Ac, Bc, Cc, Dc, fs, opts):
 * the discrete force path of gfst_rt_create (condensed RFA + controller, ZOH at fs, with
 * the sensors' estimators and delay compensation of opts) and the known delay tau.  opts:
 * a struct of gfst_rt_opts' fields by name (sensors 0 ideal, 1 displacement,
 * 2 acceleration; sensor_bandwidth may be Inf; tau absent or NaN: the known delay;
 * feedthrough nm x ne or absent). */
#include <math.h>

#include "gfst_mex.h"
#include "gfst/rt.h"

/* a real scalar option that may be Inf or NaN */
static double opt_any(const char *fn, const mxArray *s, const char *field, double dflt)
{
    const mxArray *a = s && mxIsStruct(s) ? gfst_mex_field_opt(s, field) : NULL;
    if (!a)
        return dflt;
    if (!mxIsDouble(a) || mxIsComplex(a) || mxIsSparse(a) || mxGetNumberOfElements(a) != 1)
        gfst_mex_error(fn, "gfst:badType", "option '%s' must be a real scalar", field);
    return mxGetScalar(a);
}

static void read_opts(const char *fn, const mxArray *s, int ne, int nm, gfst_rt_opts *o)
{
    static const char *const names[] = {"compute_delay", "sensors", "sensor_bandwidth", "sensor_order",
                                        "sensor_highpass", "compensate", "tau", "transport_delay",
                                        "feedthrough", "measured_inputs", NULL};
    gfst_rt_opts_default(o);
    gfst_mex_opts_known(fn, s, names);
    o->compute_delay = gfst_mex_opt_bool(fn, s, "compute_delay", o->compute_delay);
    o->sensors = (gfst_rt_sensors)gfst_mex_opt_int(fn, s, "sensors", o->sensors, 0, 2);
    o->sensor_bandwidth = opt_any(fn, s, "sensor_bandwidth", o->sensor_bandwidth);
    o->sensor_order = (int)gfst_mex_opt_int(fn, s, "sensor_order", o->sensor_order, 1, 8);
    o->sensor_highpass = gfst_mex_opt_real(fn, s, "sensor_highpass", o->sensor_highpass);
    o->compensate = gfst_mex_opt_bool(fn, s, "compensate", o->compensate);
    o->tau = opt_any(fn, s, "tau", o->tau);
    o->transport_delay = gfst_mex_opt_real(fn, s, "transport_delay", o->transport_delay);
    o->measured_inputs = gfst_mex_opt_bool(fn, s, "measured_inputs", o->measured_inputs);
    const mxArray *F = s && mxIsStruct(s) ? gfst_mex_field_opt(s, "feedthrough") : NULL;
    if (F && !mxIsEmpty(F))
        o->feedthrough = gfst_mex_real(fn, F, "feedthrough", (size_t)nm, (size_t)ne);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_rt_discretise";
    gfst_mex_nargs(fn, nrhs, 15, 15, nlhs, 5);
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
    double fs = gfst_mex_scalar(fn, prhs[13], "fs");
    gfst_rt_opts o;
    read_opts(fn, prhs[14], (int)ne, (int)nm, &o);
    gfst_rt *rt;
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_rt_create(&a, &c, fs, &o, &rt, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    int nx, nu, ny;
    gfst_rt_dims(rt, &nx, &nu, &ny);
    double *M[5];
    mxArray *out[5];
    out[0] = gfst_mex_new_real((size_t)nx, (size_t)nx, &M[0]);
    out[1] = gfst_mex_new_real((size_t)nx, (size_t)nu, &M[1]);
    out[2] = gfst_mex_new_real((size_t)ny, (size_t)nx, &M[2]);
    out[3] = gfst_mex_new_real((size_t)ny, (size_t)nu, &M[3]);
    out[4] = gfst_mex_new_real(1, 1, &M[4]);
    gfst_rt_matrices(rt, M[0], M[1], M[2], M[3]);
    M[4][0] = gfst_rt_known_delay(fs, &o);
    gfst_rt_free(rt);
    gfst_mex_outputs(nlhs, plhs, out, 5);
}
