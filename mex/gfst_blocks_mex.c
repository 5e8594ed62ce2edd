/* Block diagrams: one gateway, a command dispatcher over the C engine.
 *   gfst_blocks_mex('check', type, params[, fn, name]) -> validates one block
 *   r = gfst_blocks_mex('simulate', d, tfinal, dt, opts)
 *   lin = gfst_blocks_mex('linearise', d, inputs, outputs[, opts])
 * opts.algebraic = 1 solves algebraic loops (GFST_ALGEBRAIC_SOLVE).
 *   c = gfst_blocks_mex('types') -> n x 2 cell {name, help} of the built-in types
 * d is the struct of gfst_diagram: blocks (name, type, params) and links (n x 2 cell). */
#include "gfst_mex.h"
#include "gfst/blocks.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define NAMELEN 128

/* Raise after freeing the diagram (the error record is copied first). */
static void fail_free(const char *fn, gfst_diagram *d, const gfst_err *e)
{
    gfst_err copy = *e;
    gfst_diagram_free(d);
    gfst_mex_raise(fn, &copy);
}

static void set_params(const char *fn, gfst_diagram *d, const char *bname, const mxArray *ps)
{
    gfst_err e;
    gfst_err_clear(&e);
    if (!ps || mxIsEmpty(ps))
        return;
    if (!mxIsStruct(ps) || mxGetNumberOfElements(ps) != 1) {
        gfst_diagram_free(d);
        gfst_mex_error(fn, "gfst:badType", "parameters of block '%s' must be a scalar struct", bname);
    }
    int nf = mxGetNumberOfFields(ps);
    for (int f = 0; f < nf; f++) {
        const char *pn = mxGetFieldNameByNumber(ps, f);
        const mxArray *v = mxGetFieldByNumber(ps, 0, f);
        int rc;
        if (v && mxIsChar(v)) {
            char buf[NAMELEN];
            int sr = gfst_mex_string_get(v, buf, sizeof buf);
            if (sr != GFST_MEX_STR_OK) {
                gfst_diagram_free(d);
                gfst_mex_error(fn, "gfst:badValue", "parameter '%s' of block '%s' must be %s", pn, bname,
                               sr == GFST_MEX_STR_NUL ? "a string without NUL characters"
                               : sr == GFST_MEX_STR_LONG ? "a shorter string" : "a row string");
            }
            rc = gfst_diagram_set_param_str(d, bname, pn, buf, &e);
        } else if (v && mxIsDouble(v) && !mxIsComplex(v) && !mxIsSparse(v) &&
                   mxGetNumberOfDimensions(v) == 2) {
            rc = gfst_diagram_set_param(d, bname, pn, (int)mxGetM(v), (int)mxGetN(v),
                                        mxGetDoubles(v), &e);
        } else {
            gfst_diagram_free(d);
            gfst_mex_error(fn, "gfst:badType",
                           "parameter '%s' of block '%s' must be a real full matrix or a string", pn, bname);
            return;
        }
        if (rc)
            fail_free(fn, d, &e);
    }
}

/* opts.algebraic (GFST_ALGEBRAIC_ERROR or _SOLVE), read before the diagram is built. */
static int algebraic_mode(const char *fn, const mxArray *opts)
{
    return (int)gfst_mex_opt_int(fn, opts, "algebraic", GFST_ALGEBRAIC_ERROR, GFST_ALGEBRAIC_ERROR,
                                 GFST_ALGEBRAIC_SOLVE);
}

static void set_algebraic(const char *fn, gfst_diagram *d, int mode)
{
    gfst_err e;
    gfst_err_clear(&e);
    if (gfst_diagram_set_algebraic(d, mode, &e))
        fail_free(fn, d, &e);
}

static gfst_diagram *build(const char *fn, const mxArray *ds)
{
    if (!mxIsStruct(ds) || mxGetNumberOfElements(ds) != 1)
        gfst_mex_error(fn, "gfst:badType", "d must be a diagram (from gfst_diagram)");
    const mxArray *blocks = gfst_mex_field(fn, ds, "d", "blocks");
    const mxArray *links = gfst_mex_field(fn, ds, "d", "links");
    if (!mxIsStruct(blocks) && !mxIsEmpty(blocks))
        gfst_mex_error(fn, "gfst:badType", "d.blocks must be a struct array");
    if (!mxIsCell(links) || (mxGetNumberOfElements(links) > 0 && mxGetN(links) != 2))
        gfst_mex_error(fn, "gfst:badType", "d.links must be an n x 2 cell array");
    gfst_diagram *d = gfst_diagram_new();
    if (!d)
        gfst_mex_error(fn, "gfst:outOfMemory", "out of memory");
    gfst_err e;
    gfst_err_clear(&e);
    size_t nb = mxIsStruct(blocks) ? mxGetNumberOfElements(blocks) : 0;
    for (size_t i = 0; i < nb; i++) {
        char name[NAMELEN], type[NAMELEN];
        const mxArray *n = mxGetField(blocks, i, "name"), *t = mxGetField(blocks, i, "type");
        if (gfst_mex_string_get(n, name, sizeof name) || gfst_mex_string_get(t, type, sizeof type)) {
            gfst_diagram_free(d);
            gfst_mex_error(fn, "gfst:badType", "d.blocks(%zu) needs string fields name and type", i + 1);
        }
        if (gfst_diagram_add_block(d, name, type, &e))
            fail_free(fn, d, &e);
        set_params(fn, d, name, mxGetField(blocks, i, "params"));
    }
    size_t nl = mxGetNumberOfElements(links) / 2;
    for (size_t l = 0; l < nl; l++) {
        char from[NAMELEN], to[NAMELEN];
        const mxArray *a = mxGetCell(links, l), *b = mxGetCell(links, l + nl);
        if (gfst_mex_string_get(a, from, sizeof from) || gfst_mex_string_get(b, to, sizeof to)) {
            gfst_diagram_free(d);
            gfst_mex_error(fn, "gfst:badType", "d.links(%zu, :) must hold two port names", l + 1);
        }
        if (gfst_diagram_connect(d, from, to, &e))
            fail_free(fn, d, &e);
    }
    return d;
}

static void cmd_check(int nrhs, const mxArray *prhs[])
{
    char fn[40] = "gfst_block", name[NAMELEN] = "blk";
    if (nrhs < 3 || nrhs > 5)
        gfst_mex_error(fn, "gfst:badArgCount", "check takes a type, a parameter struct, fn, name");
    if (nrhs >= 4)
        gfst_mex_string(fn, prhs[3], "fn", fn, sizeof fn);
    if (nrhs >= 5)
        gfst_mex_string(fn, prhs[4], "name", name, sizeof name);
    char type[NAMELEN];
    gfst_mex_string(fn, prhs[1], "type", type, sizeof type);
    gfst_diagram *d = gfst_diagram_new();
    if (!d)
        gfst_mex_error(fn, "gfst:outOfMemory", "out of memory");
    gfst_err e;
    gfst_err_clear(&e);
    if (gfst_diagram_add_block(d, name, type, &e))
        fail_free(fn, d, &e);
    set_params(fn, d, name, prhs[2]);
    if (gfst_diagram_check_block(d, name, &e))
        fail_free(fn, d, &e);
    gfst_diagram_free(d);
}

static void cmd_simulate(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_simulate";
    if (nrhs != 5)
        gfst_mex_error(fn, "gfst:badArgCount", "simulate takes d, tfinal, dt, opts");
    double tfinal = gfst_mex_scalar(fn, prhs[2], "tfinal");
    double dt = gfst_mex_scalar(fn, prhs[3], "dt");
    static const char *const known[] = {"solver", "rtol", "atol", "hmin", "fuse", "maxsteps",
                                        "algebraic", "progress", NULL};
    const mxArray *opts = prhs[4];
    gfst_mex_opts_known(fn, opts, known);
    gfst_sim_opts o;
    gfst_sim_opts_default(&o);
    o.solver = (int)gfst_mex_opt_int(fn, opts, "solver", o.solver, 0, 1);   /* RK4, DP45 */
    o.rtol = gfst_mex_opt_real(fn, opts, "rtol", o.rtol);
    o.atol = gfst_mex_opt_real(fn, opts, "atol", o.atol);
    o.hmin = gfst_mex_opt_real(fn, opts, "hmin", o.hmin);
    o.fuse = (int)gfst_mex_opt_int(fn, opts, "fuse", o.fuse, 0, 2);   /* GFST_FUSE_OFF, _ON, _AUTO */
    o.maxsteps = gfst_mex_opt_int(fn, opts, "maxsteps", o.maxsteps, 1, (long)1e18);
    const mxArray *cb = mxIsStruct(opts) ? gfst_mex_field_opt(opts, "progress") : NULL;
    if (cb && !mxIsEmpty(cb)) {
        if (mxGetClassID(cb) != mxFUNCTION_CLASS)
            gfst_mex_error(fn, "gfst:badType", "option 'progress' must be a function handle");
        o.progress = gfst_mex_progress;   /* feval(cb, done) between chunks of steps */
        o.progress_ctx = (void *)(uintptr_t)cb;
    }
    int mode = algebraic_mode(fn, opts);
    gfst_diagram *d = build(fn, prhs[1]);
    gfst_err e;
    gfst_err_clear(&e);
    set_algebraic(fn, d, mode);
    if (gfst_diagram_simulate(d, tfinal, dt, &o, &e))
        fail_free(fn, d, &e);
    /* r.t and one field per logger (samples in rows) */
    int nb = gfst_diagram_nblocks(d), nlog = 0;
    const char **names = mxMalloc(((size_t)nb + 1) * sizeof *names);
    names[nlog++] = "t";
    for (int i = 0; i < nb; i++) {
        const gfst_block *b = gfst_diagram_block(d, i);
        if (b->type->records) {   /* a logger */
            if (strcmp(b->name, "t") == 0) {
                gfst_diagram_free(d);
                gfst_mex_error(fn, "gfst:badValue", "a logger must not be named 't' (the time vector)");
            }
            names[nlog++] = b->name;
        }
    }
    mxArray *r = mxCreateStructMatrix(1, 1, nlog, names);
    long nt = lround((tfinal - o.t0) / dt) + 1;
    double *t;
    mxArray *tv = gfst_mex_new_real((size_t)nt, 1, &t);
    for (long k = 0; k < nt; k++)
        t[k] = o.t0 + (double)k * dt;
    mxSetFieldByNumber(r, 0, 0, tv);
    for (int f = 1; f < nlog; f++) {
        long n;
        int w, dec;
        const double *data;
        if (gfst_diagram_log(d, names[f], &n, &w, &dec, &data, &e)) {
            mxDestroyArray(r);
            fail_free(fn, d, &e);
        }
        double *out;
        mxArray *m = gfst_mex_new_real((size_t)n, (size_t)w, &out);
        for (long k = 0; k < n; k++)
            for (int j = 0; j < w; j++)
                out[k + (size_t)n * j] = data[(size_t)k * w + j];
        mxSetFieldByNumber(r, 0, f, m);
    }
    plhs[0] = r;
    if (nlhs > 1) {
        gfst_sim_stats s;
        gfst_diagram_stats(d, &s);
        const char *sf[] = {"steps", "rejected", "rhs_evals", "fused", "cost_blocks", "cost_fused",
                            "newton_iterations", "newton_max"};
        mxArray *st = mxCreateStructMatrix(1, 1, 8, sf);
        mxSetField(st, 0, "steps", mxCreateDoubleScalar((double)s.steps));
        mxSetField(st, 0, "rejected", mxCreateDoubleScalar((double)s.rejected));
        mxSetField(st, 0, "rhs_evals", mxCreateDoubleScalar((double)s.rhs_evals));
        mxSetField(st, 0, "fused", mxCreateLogicalScalar(s.fused != 0));
        mxSetField(st, 0, "cost_blocks", mxCreateDoubleScalar((double)s.cost_blocks));
        mxSetField(st, 0, "cost_fused", mxCreateDoubleScalar((double)s.cost_fused));
        mxSetField(st, 0, "newton_iterations", mxCreateDoubleScalar((double)s.newton_iterations));
        mxSetField(st, 0, "newton_max", mxCreateDoubleScalar((double)s.newton_max));
        plhs[1] = st;
    }
    mxFree(names);
    gfst_diagram_free(d);
}

/* A cellstr (or one string, or empty) into mxMalloc'ed names. */
static int names_of(const char *fn, const mxArray *a, const char *what, char ***out)
{
    *out = NULL;
    if (!a || mxIsEmpty(a))
        return 0;
    if (mxIsChar(a)) {
        char **v = mxMalloc(sizeof *v);
        v[0] = gfst_mex_string_dup(fn, a, what);
        *out = v;
        return 1;
    }
    if (!mxIsCell(a))
        gfst_mex_error(fn, "gfst:badType", "%s must be a string or a cell array of strings", what);
    size_t n = mxGetNumberOfElements(a);
    char **v = mxMalloc((n + 1) * sizeof *v);
    for (size_t i = 0; i < n; i++) {
        const mxArray *c = mxGetCell(a, i);
        if (!c || !mxIsChar(c))
            gfst_mex_error(fn, "gfst:badType", "%s{%zu} must be a string 'block.port'", what, i + 1);
        v[i] = gfst_mex_string_dup(fn, c, what);
    }
    *out = v;
    return (int)n;
}

static void cmd_linearise(mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_linearize";
    if (nrhs != 4 && nrhs != 5)
        gfst_mex_error(fn, "gfst:badArgCount", "linearise takes d, inputs, outputs[, opts]");
    static const char *const known[] = {"algebraic", NULL};
    const mxArray *opts = nrhs == 5 ? prhs[4] : NULL;
    gfst_mex_opts_known(fn, opts, known);
    int mode = algebraic_mode(fn, opts);
    char **in, **out;
    int nin = names_of(fn, prhs[2], "inputs", &in);
    int nout = names_of(fn, prhs[3], "outputs", &out);
    gfst_diagram *d = build(fn, prhs[1]);
    gfst_lin lin;
    gfst_err e;
    gfst_err_clear(&e);
    set_algebraic(fn, d, mode);
    if (gfst_diagram_linearise(d, nin, (const char *const *)in, nout, (const char *const *)out, &lin, &e))
        fail_free(fn, d, &e);
    const char *f[] = {"A", "B", "C", "D", "state_block"};
    mxArray *r = mxCreateStructMatrix(1, 1, 5, f);
    double *p;
    mxArray *m;
    m = gfst_mex_new_real((size_t)lin.nx, (size_t)lin.nx, &p);
    memcpy(p, lin.A, (size_t)lin.nx * lin.nx * sizeof *p);
    mxSetField(r, 0, "A", m);
    m = gfst_mex_new_real((size_t)lin.nx, (size_t)lin.nu, &p);
    memcpy(p, lin.B, (size_t)lin.nx * lin.nu * sizeof *p);
    mxSetField(r, 0, "B", m);
    m = gfst_mex_new_real((size_t)lin.ny, (size_t)lin.nx, &p);
    memcpy(p, lin.C, (size_t)lin.ny * lin.nx * sizeof *p);
    mxSetField(r, 0, "C", m);
    m = gfst_mex_new_real((size_t)lin.ny, (size_t)lin.nu, &p);
    memcpy(p, lin.D, (size_t)lin.ny * lin.nu * sizeof *p);
    mxSetField(r, 0, "D", m);
    mxArray *sb = mxCreateCellMatrix((size_t)lin.nx, 1);
    for (int i = 0; i < lin.nx; i++)
        mxSetCell(sb, (size_t)i, mxCreateString(gfst_diagram_block(d, lin.state_block[i])->name));
    mxSetField(r, 0, "state_block", sb);
    gfst_diagram_lin_free(&lin);
    gfst_diagram_free(d);
    plhs[0] = r;
}

static void cmd_types(mxArray *plhs[])
{
    int n = 0;
    while (gfst_block_type_at(n, NULL))
        n++;
    mxArray *c = mxCreateCellMatrix((size_t)n, 2);
    for (int i = 0; i < n; i++) {
        const char *help;
        const gfst_block_type *t = gfst_block_type_at(i, &help);
        mxSetCell(c, (size_t)i, mxCreateString(t->name));
        mxSetCell(c, (size_t)(i + n), mxCreateString(help));
    }
    plhs[0] = c;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    char cmd[16];
    if (nrhs < 1)
        gfst_mex_error("gfst_blocks", "gfst:badArgCount", "a command is needed");
    gfst_mex_string("gfst_blocks", prhs[0], "command", cmd, sizeof cmd);
    if (strcmp(cmd, "check") == 0)
        cmd_check(nrhs, prhs);
    else if (strcmp(cmd, "simulate") == 0)
        cmd_simulate(nlhs, plhs, nrhs, prhs);
    else if (strcmp(cmd, "linearise") == 0)
        cmd_linearise(plhs, nrhs, prhs);
    else if (strcmp(cmd, "types") == 0)
        cmd_types(plhs);
    else
        gfst_mex_error("gfst_blocks", "gfst:badValue", "unknown command '%s'", cmd);
}
