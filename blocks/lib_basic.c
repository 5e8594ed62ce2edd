/* Sources, static maps, memory blocks and the logger (registered in registry.c). */
#include "block_kit.h"
#include "rng_internal.h"   /* src/ (lib/ in the Octave package) */

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>


/* A vector parameter with a default: scalar or numel == w (w = 0: any length). */
typedef struct vparam {
    int n;
    const double *v;
    double def;
} vparam;

static gfst_status get_vparam(gfst_block *b, const char *name, double def, vparam *p, gfst_err *err)
{
    int r, c;
    int rc = gfst_block_param_num(b, name, &r, &c, &p->v, err);
    if (rc)
        return rc;
    p->n = r * c;
    p->def = def;
    if (gfst_block_param(b, name) && p->n == 0)
        return gfst_block_fail(b, err, GFST_ESIZE, name, "%s must not be empty", name);
    return GFST_OK;
}

static double vp(const vparam *p, int i)
{
    return p->n == 0 ? p->def : p->v[p->n == 1 ? 0 : i];
}

/* The signal width given by vector parameters (each scalar or of one length). */
static gfst_status common_width(gfst_block *b, int np, const vparam *ps, const char *const *names,
                                int *w, gfst_err *err)
{
    *w = 1;
    for (int i = 0; i < np; i++)
        if (ps[i].n > 1) {
            if (*w > 1 && ps[i].n != *w)
                return gfst_block_fail(b, err, GFST_ESIZE, names[i],
                                       "%s has %d entries but another parameter has %d", names[i],
                                       ps[i].n, *w);
            *w = ps[i].n;
        }
    return GFST_OK;
}

/* Parameters of a source live in a small array of vparams in b->data. */
typedef struct source_data {
    vparam p[5];
} source_data;

static gfst_status source_configure(gfst_block *b, const char *const *names, const double *defs, int np,
                                    gfst_err *err)
{
    source_data *s = gfst_kit_data(b, sizeof *s, err);
    if (!s)
        return GFST_ENOMEM;
    int rc, w;
    for (int i = 0; i < np; i++)
        if ((rc = get_vparam(b, names[i], defs[i], &s->p[i], err)))
            return rc;
    if ((rc = common_width(b, np, s->p, names, &w, err)) || (rc = gfst_block_ports(b, 0, 1, err)))
        return rc;
    gfst_kit_port(&b->out[0], "y", w);
    return GFST_OK;
}

/* ---- constant */
static const char *const constant_params[] = {"value", NULL};
static gfst_status constant_configure(gfst_block *b, gfst_err *err)
{
    const double defs[] = {1.0};
    return source_configure(b, constant_params, defs, 1, err);
}
static void constant_outputs(gfst_block *b, double t)
{
    (void)t;
    source_data *s = b->data;
    for (int i = 0; i < b->out[0].width; i++)
        b->y[0][i] = vp(&s->p[0], i);
}
const gfst_block_type gfst_type_constant = {
    .name = "constant", .params = constant_params, .configure = constant_configure,
    .outputs = constant_outputs,
};

/* ---- step: initial before time, final from time on.  Solver stages ending
 * on the step time see the value before it (left limit), so a step on the grid
 * costs RK4 no accuracy. */
static const char *const step_params[] = {"time", "initial", "final", NULL};
static gfst_status step_configure(gfst_block *b, gfst_err *err)
{
    const double defs[] = {0.0, 0.0, 1.0};
    return source_configure(b, step_params, defs, 3, err);
}
static void step_outputs(gfst_block *b, double t)
{
    source_data *s = b->data;
    for (int i = 0; i < b->out[0].width; i++) {
        double ts = vp(&s->p[0], i);
        int on = b->major ? t >= ts : t > ts;
        b->y[0][i] = on ? vp(&s->p[2], i) : vp(&s->p[1], i);
    }
}
const gfst_block_type gfst_type_step = {
    .name = "step", .params = step_params, .configure = step_configure, .outputs = step_outputs,
};

/* ---- sine: amplitude sin(2 pi frequency t + phase) + bias */
static const char *const sine_params[] = {"amplitude", "frequency", "phase", "bias", NULL};
static gfst_status sine_configure(gfst_block *b, gfst_err *err)
{
    const double defs[] = {1.0, 1.0, 0.0, 0.0};
    return source_configure(b, sine_params, defs, 4, err);
}
static void sine_outputs(gfst_block *b, double t)
{
    source_data *s = b->data;
    for (int i = 0; i < b->out[0].width; i++)
        b->y[0][i] = vp(&s->p[0], i) * sin(2.0 * M_PI * vp(&s->p[1], i) * t + vp(&s->p[2], i)) +
                     vp(&s->p[3], i);
}
const gfst_block_type gfst_type_sine = {
    .name = "sine", .params = sine_params, .configure = sine_configure, .outputs = sine_outputs,
};

/* ---- chirp: linear sweep f(t) = f0 + (f1 - f0) t / t1, phase 2 pi (f0 t + (f1 - f0) t^2 / (2 t1)) */
static const char *const chirp_params[] = {"amplitude", "f0", "f1", "t1", "phase", NULL};
static gfst_status chirp_configure(gfst_block *b, gfst_err *err)
{
    const double defs[] = {1.0, 0.0, 10.0, 1.0, 0.0};
    int rc = source_configure(b, chirp_params, defs, 5, err);
    if (rc)
        return rc;
    source_data *s = b->data;
    for (int i = 0; i < b->out[0].width; i++)
        if (!(vp(&s->p[3], i) > 0.0))
            return gfst_block_fail(b, err, GFST_EARG, "t1", "t1 (the sweep time) must be positive");
    return GFST_OK;
}
static void chirp_outputs(gfst_block *b, double t)
{
    source_data *s = b->data;
    for (int i = 0; i < b->out[0].width; i++) {
        double f0 = vp(&s->p[1], i), f1 = vp(&s->p[2], i), t1 = vp(&s->p[3], i);
        double ph = 2.0 * M_PI * (f0 * t + 0.5 * (f1 - f0) * t * t / t1);
        b->y[0][i] = vp(&s->p[0], i) * sin(ph + vp(&s->p[4], i));
    }
}
const gfst_block_type gfst_type_chirp = {
    .name = "chirp", .params = chirp_params, .configure = chirp_configure, .outputs = chirp_outputs,
};

/* ---- white_noise: Gaussian samples held over sample_time (band-limited to
 * 1/(2 sample_time)), one generator per block: xoshiro256** seeded by splitmix64
 * (Blackman & Vigna, "Scrambled linear pseudorandom number generators", 2021). */
typedef struct noise_data {
    vparam var;
    uint64_t seed, s[4];
    int have_spare;
    double spare;
} noise_data;

static double uniform01(uint64_t *s)
{
    return ((double)(gfst_rng_next(s) >> 11) + 0.5) * 0x1.0p-53;   /* (0, 1) */
}
/* Marsaglia polar method. */
static double gauss(noise_data *n)
{
    if (n->have_spare) {
        n->have_spare = 0;
        return n->spare;
    }
    double u, v, q;
    do {
        u = 2.0 * uniform01(n->s) - 1.0;
        v = 2.0 * uniform01(n->s) - 1.0;
        q = u * u + v * v;
    } while (q >= 1.0 || q == 0.0);
    double f = sqrt(-2.0 * log(q) / q);
    n->spare = v * f;
    n->have_spare = 1;
    return u * f;
}

static const char *const noise_params[] = {"variance", "seed", "sample_time", NULL};
static gfst_status noise_configure(gfst_block *b, gfst_err *err)
{
    noise_data *n = gfst_kit_data(b, sizeof *n, err);
    if (!n)
        return GFST_ENOMEM;
    int rc;
    double seed, st;
    if ((rc = get_vparam(b, "variance", 1.0, &n->var, err)) ||
        (rc = gfst_block_param_scalar(b, "seed", 0.0, &seed, err)) ||
        (rc = gfst_block_param_scalar(b, "sample_time", 0.0, &st, err)) ||
        (rc = gfst_block_ports(b, 0, 1, err)))
        return rc;
    for (int i = 0; i < n->var.n; i++)
        if (n->var.v[i] < 0.0)
            return gfst_block_fail(b, err, GFST_EARG, "variance", "variance must not be negative");
    if (seed < 0.0 || seed != floor(seed) || seed > 9007199254740992.0)
        return gfst_block_fail(b, err, GFST_EARG, "seed", "seed must be a non-negative integer");
    if (st < 0.0)
        return gfst_block_fail(b, err, GFST_EARG, "sample_time", "sample_time must not be negative");
    n->seed = (uint64_t)seed;
    gfst_kit_port(&b->out[0], "y", n->var.n > 1 ? n->var.n : 1);
    b->nd = b->out[0].width;
    b->sample_time = st;
    if (st == 0.0)
        b->period = 1;
    return GFST_OK;
}
static void noise_draw(gfst_block *b)
{
    noise_data *n = b->data;
    for (int i = 0; i < b->nd; i++)
        b->xd[i] = sqrt(vp(&n->var, i)) * gauss(n);
}
static gfst_status noise_init(gfst_block *b, gfst_err *err)
{
    (void)err;
    noise_data *n = b->data;
    gfst_rng_seed(n->s, n->seed);
    n->have_spare = 0;
    noise_draw(b);
    return GFST_OK;
}
static void noise_outputs(gfst_block *b, double t)
{
    (void)t;
    memcpy(b->y[0], b->xd, (size_t)b->nd * sizeof *b->xd);
}
static void noise_update(gfst_block *b, double t)
{
    (void)t;
    noise_draw(b);
}
const gfst_block_type gfst_type_white_noise = {
    .name = "white_noise", .params = noise_params, .configure = noise_configure,
    .init = noise_init, .outputs = noise_outputs, .update = noise_update,
};

/* ---- gain: y = K u (matrix K), or elementwise for a scalar K */
typedef struct gain_data {
    int r, c;
    const double *K;
} gain_data;
static const char *const gain_params[] = {"K", NULL};
static gfst_status gain_configure(gfst_block *b, gfst_err *err)
{
    gain_data *g = gfst_kit_data(b, sizeof *g, err);
    if (!g)
        return GFST_ENOMEM;
    int rc;
    if ((rc = gfst_block_param_num(b, "K", &g->r, &g->c, &g->K, err)) ||
        (rc = gfst_kit_siso(b, 1, err)))
        return rc;
    if (!gfst_block_param(b, "K"))
        return gfst_block_fail(b, err, GFST_EARG, "K", "the gain K must be given");
    if (g->r * g->c == 0)
        return gfst_block_fail(b, err, GFST_ESIZE, "K", "K must not be empty");
    if (g->r * g->c > 1) {
        b->in[0].width = g->c;
        b->out[0].width = g->r;
    }
    return GFST_OK;
}
static void gain_outputs(gfst_block *b, double t)
{
    (void)t;
    gain_data *g = b->data;
    if (g->r * g->c == 1) {
        for (int i = 0; i < b->out[0].width; i++)
            b->y[0][i] = g->K[0] * b->u[0][i];
    } else {
        gfst_matvec(g->r, g->c, g->K, g->r, b->u[0], 0, b->y[0]);
    }
}
static gfst_status gain_jacobian(gfst_block *b, double *A, double *B, double *C, double *D, gfst_err *err)
{
    (void)A;
    (void)B;
    (void)C;
    (void)err;
    gain_data *g = b->data;
    int nu, ny;
    gfst_block_widths(b, &nu, &ny);
    for (int j = 0; j < nu; j++)
        for (int i = 0; i < ny; i++)
            D[i + (size_t)ny * j] = (g->r * g->c == 1) ? (i == j ? g->K[0] : 0.0) : g->K[i + (size_t)ny * j];
    return GFST_OK;
}
const gfst_block_type gfst_type_gain = {
    .name = "gain", .params = gain_params, .configure = gain_configure,
    .outputs = gain_outputs, .jacobian = gain_jacobian, .lti = 1,
};

/* ---- sum with signs ('+-+'), and product with ops ('**', or '*' and '/' mixed) */
typedef struct sum_data {
    double sign[64];
} sum_data;

static gfst_status signed_inputs(gfst_block *b, const char *param, const char *def, char plus, char minus,
                                 gfst_err *err)
{
    const gfst_param *p = gfst_block_param(b, param);
    const char *s = def;
    if (p) {
        if (!p->str)
            return gfst_block_fail(b, err, GFST_EARG, param, "%s must be a string such as '%s'", param, def);
        s = p->str;
    }
    int n = (int)strlen(s);
    if (n < 1 || n > 64)
        return gfst_block_fail(b, err, GFST_EARG, param, "%s must have 1 to 64 characters", param);
    sum_data *sd = gfst_kit_data(b, sizeof *sd, err);
    if (!sd)
        return GFST_ENOMEM;
    for (int i = 0; i < n; i++) {
        if (s[i] != plus && s[i] != minus)
            return gfst_block_fail(b, err, GFST_EARG, param, "%s may hold only '%c' and '%c' (got '%s')",
                                   param, plus, minus, s);
        sd->sign[i] = s[i] == plus ? 1.0 : -1.0;
    }
    int rc = gfst_block_ports(b, n, 1, err);
    if (rc)
        return rc;
    for (int i = 0; i < n; i++)
        b->feedthrough[i] = 1;
    gfst_kit_port(&b->out[0], "y", GFST_INHERIT);
    return GFST_OK;
}

static void first_known_propagate(gfst_block *b)
{
    for (int k = 0; k < b->nin && b->out[0].width == GFST_INHERIT; k++)
        b->out[0].width = b->in[k].width;
}

static gfst_status same_width_setup(gfst_block *b, gfst_err *err)
{
    for (int k = 0; k < b->nin; k++)
        if (b->in[k].width != b->out[0].width)
            return gfst_block_fail(b, err, GFST_ESIZE, "",
                                   "width mismatch: input '%s.%s' has width %d but the output has width %d",
                                   b->name, b->in[k].name, b->in[k].width, b->out[0].width);
    return GFST_OK;
}

static const char *const sum_params[] = {"signs", NULL};
static gfst_status sum_configure(gfst_block *b, gfst_err *err)
{
    return signed_inputs(b, "signs", "++", '+', '-', err);
}
static void sum_outputs(gfst_block *b, double t)
{
    (void)t;
    sum_data *s = b->data;
    int w = b->out[0].width;
    double *y = b->y[0];
    for (int i = 0; i < w; i++)
        y[i] = s->sign[0] * b->u[0][i];
    for (int k = 1; k < b->nin; k++) {
        const double *u = b->u[k];
        double sg = s->sign[k];
        for (int i = 0; i < w; i++)
            y[i] += sg * u[i];
    }
}
static gfst_status sum_jacobian(gfst_block *b, double *A, double *B, double *C, double *D, gfst_err *err)
{
    (void)A;
    (void)B;
    (void)C;
    (void)err;
    sum_data *s = b->data;
    int w = b->out[0].width;
    for (int k = 0; k < b->nin; k++)
        for (int i = 0; i < w; i++)
            D[i + (size_t)w * (k * w + i)] = s->sign[k];
    return GFST_OK;
}
const gfst_block_type gfst_type_sum = {
    .name = "sum", .params = sum_params, .configure = sum_configure,
    .propagate = first_known_propagate, .setup = same_width_setup, .outputs = sum_outputs,
    .jacobian = sum_jacobian, .lti = 1,
};

static const char *const product_params[] = {"ops", NULL};
static gfst_status product_configure(gfst_block *b, gfst_err *err)
{
    return signed_inputs(b, "ops", "**", '*', '/', err);
}
static void product_outputs(gfst_block *b, double t)
{
    (void)t;
    sum_data *s = b->data;
    int w = b->out[0].width;
    for (int i = 0; i < w; i++) {
        double y = 1.0;
        for (int k = 0; k < b->nin; k++)
            y = s->sign[k] > 0 ? y * b->u[k][i] : y / b->u[k][i];
        b->y[0][i] = y;
    }
}
/* d y / d u_k = prod over the other inputs, times -1/u_k^2 for a divisor. */
static gfst_status product_jacobian(gfst_block *b, double *A, double *B, double *C, double *D, gfst_err *err)
{
    (void)A;
    (void)B;
    (void)C;
    (void)err;
    sum_data *s = b->data;
    int w = b->out[0].width;
    for (int k = 0; k < b->nin; k++)
        for (int i = 0; i < w; i++) {
            double g = 1.0;
            for (int m = 0; m < b->nin; m++) {
                double u = b->u[m][i];
                if (m == k)
                    g = s->sign[m] > 0 ? g : -g / (u * u);
                else
                    g = s->sign[m] > 0 ? g * u : g / u;
            }
            D[i + (size_t)w * (k * w + i)] = g;
        }
    return GFST_OK;
}
const gfst_block_type gfst_type_product = {
    .name = "product", .params = product_params, .configure = product_configure,
    .propagate = first_known_propagate, .setup = same_width_setup, .outputs = product_outputs,
    .jacobian = product_jacobian,
};

/* ---- mux (inputs stacked) and demux (split by widths) */
static const char *const mux_params[] = {"inputs", NULL};
static gfst_status mux_configure(gfst_block *b, gfst_err *err)
{
    double n;
    int rc = gfst_block_param_scalar(b, "inputs", 2.0, &n, err);
    if (rc)
        return rc;
    if (n < 1 || n > 256 || n != floor(n))
        return gfst_block_fail(b, err, GFST_EARG, "inputs", "inputs must be an integer from 1 to 256");
    if ((rc = gfst_block_ports(b, (int)n, 1, err)))
        return rc;
    for (int k = 0; k < b->nin; k++)
        b->feedthrough[k] = 1;
    gfst_kit_port(&b->out[0], "y", GFST_INHERIT);
    return GFST_OK;
}
static void mux_propagate(gfst_block *b)
{
    int w = 0;
    for (int k = 0; k < b->nin; k++) {
        if (b->in[k].width == GFST_INHERIT)
            return;
        w += b->in[k].width;
    }
    b->out[0].width = w;
}
static void concat_outputs(gfst_block *b, double t)
{
    (void)t;
    /* mux: many inputs into y[0]; demux: u[0] into many outputs (same memory order) */
    if (b->nout == 1) {
        double *y = b->y[0];
        for (int k = 0; k < b->nin; k++) {
            memcpy(y, b->u[k], (size_t)b->in[k].width * sizeof *y);
            y += b->in[k].width;
        }
    } else {
        const double *u = b->u[0];
        for (int j = 0; j < b->nout; j++) {
            memcpy(b->y[j], u, (size_t)b->out[j].width * sizeof *u);
            u += b->out[j].width;
        }
    }
}
const gfst_block_type gfst_type_mux = {
    .name = "mux", .params = mux_params, .configure = mux_configure, .propagate = mux_propagate,
    .outputs = concat_outputs, .jacobian = gfst_kit_identity_jacobian, .lti = 1,
};

static const char *const demux_params[] = {"widths", NULL};
static gfst_status demux_configure(gfst_block *b, gfst_err *err)
{
    int r, c, rc;
    const double *w;
    if ((rc = gfst_block_param_num(b, "widths", &r, &c, &w, err)))
        return rc;
    int n = r * c;
    if (n < 1 || n > 256)
        return gfst_block_fail(b, err, GFST_EARG, "widths", "widths must list 1 to 256 output widths");
    if ((rc = gfst_block_ports(b, 1, n, err)))
        return rc;
    int tot = 0;
    for (int j = 0; j < n; j++) {
        if (w[j] < 1 || w[j] != floor(w[j]) || w[j] > 1e6)
            return gfst_block_fail(b, err, GFST_EARG, "widths", "widths must be positive integers");
        b->out[j].width = (int)w[j];
        tot += (int)w[j];
    }
    b->feedthrough[0] = 1;
    gfst_kit_port(&b->in[0], "u", tot);
    return GFST_OK;
}
const gfst_block_type gfst_type_demux = {
    .name = "demux", .params = demux_params, .configure = demux_configure,
    .outputs = concat_outputs, .jacobian = gfst_kit_identity_jacobian, .lti = 1,
};

/* ---- saturation: clamp to [lower, upper] (no Jacobian: the engine differentiates) */
typedef struct sat_data {
    vparam lo, hi;
} sat_data;
static const char *const sat_params[] = {"lower", "upper", NULL};
static gfst_status sat_configure(gfst_block *b, gfst_err *err)
{
    sat_data *s = gfst_kit_data(b, sizeof *s, err);
    if (!s)
        return GFST_ENOMEM;
    int rc;
    if ((rc = get_vparam(b, "lower", -1.0, &s->lo, err)) ||
        (rc = get_vparam(b, "upper", 1.0, &s->hi, err)) || (rc = gfst_kit_siso(b, 1, err)))
        return rc;
    vparam ps[2] = {s->lo, s->hi};
    const char *const names[2] = {"lower", "upper"};
    int w;
    if ((rc = common_width(b, 2, ps, names, &w, err)))
        return rc;
    if (w > 1)
        b->in[0].width = b->out[0].width = w;
    for (int i = 0; i < w; i++)
        if (vp(&s->lo, i) > vp(&s->hi, i))
            return gfst_block_fail(b, err, GFST_EARG, "lower", "lower must not exceed upper");
    return GFST_OK;
}
static void sat_outputs(gfst_block *b, double t)
{
    (void)t;
    sat_data *s = b->data;
    for (int i = 0; i < b->out[0].width; i++) {
        double u = b->u[0][i];   /* NaN passes through (fmin/fmax would drop it) */
        b->y[0][i] = isnan(u) ? u : fmin(vp(&s->hi, i), fmax(vp(&s->lo, i), u));
    }
}
const gfst_block_type gfst_type_saturation = {
    .name = "saturation", .params = sat_params, .configure = sat_configure, .outputs = sat_outputs,
};

/* ---- transport_delay: y(t) = u(t - delay), from a ring buffer of the major-step
 * inputs, linearly interpolated; 'initial' before the first delayed sample. */
typedef struct delay_data {
    double delay;
    vparam init;
    int w;
    long cap, nrec;
    double *buf;
} delay_data;
static const char *const delay_params[] = {"delay", "initial", NULL};
static gfst_status delay_configure(gfst_block *b, gfst_err *err)
{
    delay_data *dd = gfst_kit_data(b, sizeof *dd, err);
    if (!dd)
        return GFST_ENOMEM;
    int rc;
    if ((rc = gfst_block_param_scalar(b, "delay", -1.0, &dd->delay, err)) ||
        (rc = get_vparam(b, "initial", 0.0, &dd->init, err)) || (rc = gfst_kit_siso(b, 0, err)))
        return rc;
    if (!gfst_block_param(b, "delay") || !(dd->delay >= 0.0))
        return gfst_block_fail(b, err, GFST_EARG, "delay", "delay must be given and not negative");
    b->every_step = 1;
    return GFST_OK;
}
static gfst_status delay_setup(gfst_block *b, gfst_err *err)
{
    delay_data *dd = b->data;
    dd->w = b->in[0].width;
    if (dd->init.n > 1 && dd->init.n != dd->w)
        return gfst_block_fail(b, err, GFST_ESIZE, "initial", "initial must be a scalar or have %d entries",
                               dd->w);
    if (!b->linearizing && dd->delay < b->dt * (1.0 - 1e-9))
        return gfst_block_fail(b, err, GFST_EARG, "delay",
                               "delay %g must be at least the base step %g (use a gain for no delay)",
                               dd->delay, b->dt);
    dd->cap = (long)ceil(dd->delay / b->dt) + 3;
    if (dd->cap > 100000000L / (dd->w > 0 ? dd->w : 1))
        return gfst_block_fail(b, err, GFST_EARG, "delay", "delay / dt is too large for the buffer");
    dd->buf = calloc((size_t)dd->cap * dd->w + 1, sizeof *dd->buf);
    if (!dd->buf)
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory for the delay buffer");
    return GFST_OK;
}
static gfst_status delay_init(gfst_block *b, gfst_err *err)
{
    (void)err;
    ((delay_data *)b->data)->nrec = 0;
    return GFST_OK;
}
static void delay_outputs(gfst_block *b, double t)
{
    delay_data *dd = b->data;
    double s = (t - dd->delay - b->t0) / b->dt;
    double *y = b->y[0];
    if (dd->nrec == 0 || s < -1e-9) {
        for (int i = 0; i < dd->w; i++)
            y[i] = vp(&dd->init, i);
        return;
    }
    long i0 = (long)floor(s);
    double f = s - (double)i0;
    if (f > 1.0 - 1e-9) {
        i0++;
        f = 0.0;
    } else if (f < 1e-9) {
        f = 0.0;
    }
    if (i0 < 0)
        i0 = 0;
    long last = dd->nrec - 1;
    if (i0 >= last) {
        i0 = last;
        f = 0.0;
    }
    if (i0 < dd->nrec - dd->cap)
        i0 = dd->nrec - dd->cap;
    const double *a = dd->buf + (size_t)(i0 % dd->cap) * dd->w;
    const double *c = dd->buf + (size_t)((i0 + 1) % dd->cap) * dd->w;
    for (int i = 0; i < dd->w; i++)
        y[i] = f == 0.0 ? a[i] : (1.0 - f) * a[i] + f * c[i];
}
static void delay_update(gfst_block *b, double t)
{
    (void)t;
    delay_data *dd = b->data;
    memcpy(dd->buf + (size_t)(dd->nrec % dd->cap) * dd->w, b->u[0], (size_t)dd->w * sizeof(double));
    dd->nrec++;
}
static void delay_terminate(gfst_block *b)
{
    free(((delay_data *)b->data)->buf);
}
static gfst_status delay_jacobian(gfst_block *b, double *A, double *B, double *C, double *D, gfst_err *err)
{
    (void)A;
    (void)B;
    (void)C;
    (void)D;
    return gfst_block_fail(b, err, GFST_EUNSUP, "delay",
                           "a transport delay has no finite state space; replace it by a Pade "
                           "approximation (transfer_function) to linearise");
}
const gfst_block_type gfst_type_transport_delay = {
    .name = "transport_delay", .params = delay_params, .configure = delay_configure,
    .setup = delay_setup, .init = delay_init, .outputs = delay_outputs, .update = delay_update,
    .terminate = delay_terminate, .jacobian = delay_jacobian,
};

/* ---- logger: records its input every 'decimation' base steps into memory
 * sized for the whole run. */
typedef struct logger_data {
    int dec, w;
    long cap, n;
    double *rec;
} logger_data;
static const char *const logger_params[] = {"decimation", NULL};
static gfst_status logger_configure(gfst_block *b, gfst_err *err)
{
    logger_data *l = gfst_kit_data(b, sizeof *l, err);
    if (!l)
        return GFST_ENOMEM;
    double dec;
    int rc;
    if ((rc = gfst_block_param_scalar(b, "decimation", 1.0, &dec, err)) ||
        (rc = gfst_block_ports(b, 1, 0, err)))
        return rc;
    if (dec < 1 || dec != floor(dec) || dec > 1e9)
        return gfst_block_fail(b, err, GFST_EARG, "decimation", "decimation must be a positive integer");
    l->dec = (int)dec;
    b->period = l->dec;
    gfst_kit_port(&b->in[0], "u", GFST_INHERIT);
    return GFST_OK;
}
static gfst_status logger_setup(gfst_block *b, gfst_err *err)
{
    logger_data *l = b->data;
    l->w = b->in[0].width;
    l->cap = b->nsteps / l->dec + 1;
    if ((double)l->cap * l->w > 2e9)
        return gfst_block_fail(b, err, GFST_EARG, "decimation", "the log would exceed 16 GB; decimate it");
    l->rec = malloc(((size_t)l->cap * l->w + 1) * sizeof *l->rec);
    if (!l->rec)
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory for %ld log records", l->cap);
    return GFST_OK;
}
static gfst_status logger_init(gfst_block *b, gfst_err *err)
{
    (void)err;
    ((logger_data *)b->data)->n = 0;
    return GFST_OK;
}
static void logger_update(gfst_block *b, double t)
{
    (void)t;
    logger_data *l = b->data;
    if (l->n < l->cap)
        memcpy(l->rec + (size_t)l->n++ * l->w, b->u[0], (size_t)l->w * sizeof(double));
}
static void logger_terminate(gfst_block *b)
{
    free(((logger_data *)b->data)->rec);
}
/* The records of a run (gfst_block_type.records): 0 before one. */
static int logger_records(const gfst_block *b, long *n, int *w, int *decimation, const double **data)
{
    if (!b->data || !((logger_data *)b->data)->rec)
        return 0;
    const logger_data *l = b->data;
    *n = l->n;
    *w = l->w;
    *decimation = l->dec;
    *data = l->rec;
    return 1;
}

const gfst_block_type gfst_type_logger = {
    .name = "logger", .params = logger_params, .configure = logger_configure,
    .setup = logger_setup, .init = logger_init, .update = logger_update,
    .terminate = logger_terminate, .records = logger_records,
};
