/* [meas, exc, J, history, nevals, ngen] = gfst_place_ga_mex(prob, nmeas, nexc, opts): the
 * genetic algorithm of gfst_place_points.  opts: population, generations, tournament,
 * elite, stall, local, crossover, mutation, seed, dmin_meas, dmin_exc, allow_meas, allow_exc
 * (ncand flags), fixed_meas, fixed_exc (1-based), progress (a function handle called as
 * progress(g) after each generation g = 0..generations, or [] or absent). */
#include <math.h>

#include "gfst_mex_place.h"

static double opt_num(const char *fn, const mxArray *o, const char *name)
{
    return gfst_mex_scalar(fn, gfst_mex_field(fn, o, "opts", name), name);
}

static int opt_int(const char *fn, const mxArray *o, const char *name)
{
    double v = opt_num(fn, o, name);
    if (v != floor(v) || fabs(v) > 1e9)
        gfst_mex_error(fn, "gfst:badValue", "%s must be an integer", name);
    return (int)v;
}

static const unsigned char *opt_flags(const char *fn, const mxArray *o, const char *name, size_t nc)
{
    const double *x = gfst_mex_real(fn, gfst_mex_field(fn, o, "opts", name), name, nc, 1);
    unsigned char *f = gfst_mex_alloc(fn, nc);
    for (size_t i = 0; i < nc; i++)
        f[i] = x[i] != 0.0;
    return f;
}

static const int *opt_index(const char *fn, const mxArray *o, const char *name, size_t nc, int *n)
{
    const mxArray *a = gfst_mex_field(fn, o, "opts", name);
    *n = (int)mxGetNumberOfElements(a);
    if (*n == 0)
        return NULL;
    const double *x = gfst_mex_real(fn, a, name, GFST_ANY, GFST_ANY);
    int *idx = gfst_mex_alloc(fn, (size_t)*n * sizeof *idx);
    gfst_mex_place_index(fn, x, (size_t)*n, nc, name, idx);
    return idx;
}

static mxArray *index_row(const int *idx, int n)
{
    double *x;
    mxArray *a = gfst_mex_new_real(1, (size_t)n, &x);
    for (int i = 0; i < n; i++)
        x[i] = idx[i] + 1;
    return a;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_place_points";
    gfst_mex_nargs(fn, nrhs, 4, 4, nlhs, 6);
    gfst_place_data d;
    gfst_mex_place_data(fn, prhs[0], &d);
    int nmeas = (int)gfst_mex_scalar(fn, prhs[1], "nmeas"), nexc = (int)gfst_mex_scalar(fn, prhs[2], "nexc");
    const mxArray *o = prhs[3];
    size_t nc = (size_t)d.ncand;
    if (nmeas < 1 || nexc < 1 || (size_t)nmeas > nc || (size_t)nexc > nc)
        gfst_mex_error(fn, "gfst:badValue", "nmeas and nexc must lie from 1 to the number of candidates (%zu)", nc);
    gfst_place_ga_opts g;
    gfst_place_ga_opts_default(&g);
    g.population = opt_int(fn, o, "population");
    g.generations = opt_int(fn, o, "generations");
    g.tournament = opt_int(fn, o, "tournament");
    g.elite = opt_int(fn, o, "elite");
    g.stall = opt_int(fn, o, "stall");
    g.local = opt_int(fn, o, "local");
    g.crossover = opt_num(fn, o, "crossover");
    g.mutation = opt_num(fn, o, "mutation");
    double seed = opt_num(fn, o, "seed");
    if (seed < 0 || seed != floor(seed) || seed > 9007199254740992.0)
        gfst_mex_error(fn, "gfst:badValue", "seed must be a non-negative integer");
    g.seed = (uint64_t)seed;
    g.dmin_meas = opt_num(fn, o, "dmin_meas");
    g.dmin_exc = opt_num(fn, o, "dmin_exc");
    g.allow_meas = opt_flags(fn, o, "allow_meas", nc);
    g.allow_exc = opt_flags(fn, o, "allow_exc", nc);
    g.fixed_meas = opt_index(fn, o, "fixed_meas", nc, &g.nfixed_meas);
    g.fixed_exc = opt_index(fn, o, "fixed_exc", nc, &g.nfixed_exc);
    if (g.generations < 0 || g.generations > 1000000)
        gfst_mex_error(fn, "gfst:badValue", "generations must be an integer from 0 to 1e6");
    const mxArray *cb = gfst_mex_opt_handle(fn, o, "progress");
    if (cb) {
        g.progress = gfst_mex_progress;
        g.progress_ctx = (void *)cb;
    }
    int *meas = gfst_mex_alloc(fn, (size_t)nmeas * sizeof *meas);
    int *exc = gfst_mex_alloc(fn, (size_t)nexc * sizeof *exc);
    double J, *hist;
    mxArray *h = gfst_mex_new_real((size_t)g.generations + 1, 2, &hist);
    int ngen = 0;
    long nev = 0;
    gfst_err err;
    gfst_err_clear(&err);
    int rc = gfst_place_ga(&d, nmeas, nexc, &g, meas, exc, &J, hist, &ngen, &nev, &err);
    if (d.objective == GFST_PLACE_USER)
        gfst_mex_place_rethrow(fn, d.user_ctx);
    if (rc != GFST_OK) {
        mxDestroyArray(h);
        gfst_mex_raise(fn, &err);
    }
    mxArray *out[6] = {index_row(meas, nmeas), index_row(exc, nexc), mxCreateDoubleScalar(J), h,
                       mxCreateDoubleScalar((double)nev), mxCreateDoubleScalar(ngen)};
    gfst_mex_outputs(nlhs, plhs, out, 6);
}
