/* Block-diagram engine: building, compiling (ports, widths, execution order,
 * algebraic loops) and the run loop (RK4, Dormand-Prince 5(4), multi-rate). */
#include "engine_internal.h"

#include <ctype.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "nonnull_internal.h"

/* ---------------------------------------------------------------- helpers */

/* The block's ports (the kit's) and the engine's wiring of its inputs. */
static void free_ports(gfst_block *b)
{
    gfst_kit_free_ports(b);
    free(REC(b)->src_blk);
    free(REC(b)->src_port);
    REC(b)->src_blk = REC(b)->src_port = NULL;
}

/* After configure: one source (block, port) per input, unset (-1). */
static gfst_status alloc_wiring(gfst_block *b, gfst_err *err)
{
    free(REC(b)->src_blk);
    free(REC(b)->src_port);
    REC(b)->src_blk = malloc(((size_t)b->nin + 1) * sizeof *REC(b)->src_blk);
    REC(b)->src_port = malloc(((size_t)b->nin + 1) * sizeof *REC(b)->src_port);
    if (!REC(b)->src_blk || !REC(b)->src_port)
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    for (int k = 0; k < b->nin; k++)
        REC(b)->src_blk[k] = REC(b)->src_port[k] = -1;
    return GFST_OK;
}

/* ---------------------------------------------------------------- diagram */

gfst_diagram *gfst_diagram_new(void)
{
    return calloc(1, sizeof(gfst_diagram));
}

static void free_compiled(gfst_diagram *d)
{
    free(d->order);
    free(d->sig);
    free(d->x);
    free(d->xd);
    free(d->ws);
    gfst_alg_free(d);
    gfst_fuse_free(d);
    d->order = NULL;
    d->sig = d->x = d->xd = d->ws = NULL;
    d->started = 0;
}

static void free_block(gfst_block *b)
{
    if (!b)
        return;
    if (b->data && b->type && b->type->terminate)
        b->type->terminate(b);
    free(b->data);
    for (int i = 0; i < b->nparam; i++) {
        free(b->param[i].val);
        free(b->param[i].str);
    }
    free(b->param);
    free_ports(b);
    free(b);
}

void gfst_diagram_free(gfst_diagram *d)
{
    if (!d)
        return;
    free_compiled(d);
    for (int i = 0; i < d->nblk; i++)
        free_block(d->blk[i]);
    free(d->blk);
    free(d->links);
    free(d->types);
    free(d);
}

gfst_status gfst_diagram_add_type(gfst_diagram *d, const gfst_block_type *type, gfst_err *err)
{
    if (!d || !type || !type->name || !type->configure)
        return gfst_fail(err, GFST_EARG, "type", "a block type needs a name and a configure function");
    const gfst_block_type **t = realloc(d->types, (size_t)(d->ntypes + 1) * sizeof *t);
    if (!t)
        return gfst_fail(err, GFST_ENOMEM, "type", "out of memory");
    d->types = t;
    d->types[d->ntypes++] = type;
    return GFST_OK;
}

static int valid_name(const char *s)
{
    if (!s || !(isalpha((unsigned char)s[0])))
        return 0;
    size_t n = strlen(s);
    if (n >= GFST_NAME_MAX)
        return 0;
    for (size_t i = 0; i < n; i++)
        if (!(isalnum((unsigned char)s[i]) || s[i] == '_'))
            return 0;
    return 1;
}

static int find_block(const gfst_diagram *d, const char *name)
{
    for (int i = 0; i < d->nblk; i++)
        if (strcmp(d->blk[i]->name, name) == 0)
            return i;
    return -1;
}

gfst_status gfst_diagram_add_block(gfst_diagram *d, const char *name, const char *type, gfst_err *err)
{
    if (!d)
        return gfst_fail(err, GFST_EARG, "d", "no diagram");
    if (!valid_name(name))
        return gfst_fail(err, GFST_EARG, "name",
                         "block name '%.40s' must be an identifier (letter, then letters, digits, _) "
                         "of at most %d characters", name ? name : "", GFST_NAME_MAX - 1);
    if (find_block(d, name) >= 0)
        return gfst_fail(err, GFST_EARG, name, "duplicate block name '%s'", name);
    const gfst_block_type *bt = NULL;
    for (int i = 0; i < d->ntypes && !bt; i++)
        if (strcmp(d->types[i]->name, type ? type : "") == 0)
            bt = d->types[i];
    if (!bt)
        bt = gfst_block_type_find(type ? type : "");
    if (!bt)
        return gfst_fail(err, GFST_ENOTFOUND, "type", "unknown block type '%.40s' for block '%s'",
                         type ? type : "", name);
    if (d->nblk == d->cap) {
        int nc = d->cap ? 2 * d->cap : 16;
        gfst_block **nb = realloc(d->blk, (size_t)nc * sizeof *nb);
        if (!nb)
            return gfst_fail(err, GFST_ENOMEM, name, "out of memory");
        d->blk = nb;
        d->cap = nc;
    }
    gfst_block_rec *r = calloc(1, sizeof *r);
    if (!r)
        return gfst_fail(err, GFST_ENOMEM, name, "out of memory");
    gfst_block *b = &r->b;
    b->type = bt;
    snprintf(b->name, GFST_NAME_MAX, "%s", name);
    d->blk[d->nblk++] = b;
    d->started = 0;
    return GFST_OK;
}

static gfst_status param_slot(gfst_diagram *d, const char *block, const char *param, gfst_param **slot,
                              gfst_err *err)
{
    int i = d ? find_block(d, block ? block : "") : -1;
    if (i < 0)
        return gfst_fail(err, GFST_ENOTFOUND, "block", "no block named '%.40s'", block ? block : "");
    gfst_block *b = d->blk[i];
    int known = 0;
    for (const char *const *p = b->type->params; p && *p && param; p++)
        if (strcmp(*p, param) == 0)
            known = 1;
    if (!known)
        return gfst_block_fail(b, err, GFST_ENOTFOUND, param,
                               "unknown parameter '%.40s'", param ? param : "");
    for (int k = 0; k < b->nparam; k++)
        if (strcmp(b->param[k].name, param) == 0) {
            free(b->param[k].val);
            free(b->param[k].str);
            b->param[k].val = NULL;
            b->param[k].str = NULL;
            *slot = &b->param[k];
            return GFST_OK;
        }
    gfst_param *np = realloc(b->param, (size_t)(b->nparam + 1) * sizeof *np);
    if (!np)
        return gfst_fail(err, GFST_ENOMEM, param, "out of memory");
    b->param = np;
    memset(&np[b->nparam], 0, sizeof *np);
    snprintf(np[b->nparam].name, GFST_NAME_MAX, "%s", param);
    *slot = &np[b->nparam++];
    return GFST_OK;
}

gfst_status gfst_diagram_set_param(gfst_diagram *d, const char *block, const char *param, int rows,
                                   int cols, const double *val, gfst_err *err)
{
    GFST_NONNULL(err, d, block);
    if (rows < 0 || cols < 0 || (rows * cols > 0 && !val))
        return gfst_fail(err, GFST_EARG, param ? param : "", "bad parameter size");
    for (long i = 0; i < (long)rows * cols; i++)
        if (!isfinite(val[i]))
            return gfst_fail(err, GFST_ENONFINITE, param, "parameter '%s' of block '%s' must be finite",
                             param, block);
    gfst_param *p;
    int rc = param_slot(d, block, param, &p, err);
    if (rc)
        return rc;
    size_t n = (size_t)rows * cols;
    if (n) {
        p->val = malloc(n * sizeof *p->val);
        if (!p->val) {
            p->rows = p->cols = 0;
            return gfst_fail(err, GFST_ENOMEM, param, "out of memory");
        }
        memcpy(p->val, val, n * sizeof *val);
    }
    p->rows = rows;
    p->cols = cols;
    d->started = 0;
    return GFST_OK;
}

gfst_status gfst_diagram_set_param_str(gfst_diagram *d, const char *block, const char *param,
                                       const char *str, gfst_err *err)
{
    GFST_NONNULL(err, d, block, param);
    gfst_param *p;
    int rc = param_slot(d, block, param, &p, err);
    if (rc)
        return rc;
    size_t n = strlen(str ? str : "");
    p->str = malloc(n + 1);
    if (!p->str)
        return gfst_fail(err, GFST_ENOMEM, param, "out of memory");
    memcpy(p->str, str ? str : "", n + 1);
    p->rows = 1;
    p->cols = (int)n;
    d->started = 0;
    return GFST_OK;
}

gfst_status gfst_diagram_check_block(gfst_diagram *d, const char *block, gfst_err *err)
{
    int i = d ? find_block(d, block ? block : "") : -1;
    if (i < 0)
        return gfst_fail(err, GFST_ENOTFOUND, "block", "no block named '%.40s'", block ? block : "");
    gfst_block *b = d->blk[i];
    if (b->data && b->type->terminate)
        b->type->terminate(b);
    free(b->data);
    b->data = NULL;
    b->dt = 1.0;
    int rc = b->type->configure(b, err);
    if (b->data && b->type->terminate)
        b->type->terminate(b);
    free(b->data);
    b->data = NULL;
    free_ports(b);
    d->started = 0;
    return rc;
}

gfst_status gfst_diagram_set_algebraic(gfst_diagram *d, int mode, gfst_err *err)
{
    if (!d)
        return gfst_fail(err, GFST_EARG, "d", "no diagram");
    if (mode != GFST_ALGEBRAIC_ERROR && mode != GFST_ALGEBRAIC_SOLVE)
        return gfst_fail(err, GFST_EARG, "algebraic", "unknown algebraic-loop mode %d", mode);
    d->algebraic = mode;
    d->started = 0;
    return GFST_OK;
}

gfst_status gfst_diagram_connect(gfst_diagram *d, const char *from, const char *to, gfst_err *err)
{
    if (!d || !from || !to)
        return gfst_fail(err, GFST_EARG, "from", "connect needs two port names");
    if (strlen(from) >= GFST_PORTSPEC_MAX || strlen(to) >= GFST_PORTSPEC_MAX)
        return gfst_fail(err, GFST_EARG, "from", "port name too long");
    gfst_link *l = realloc(d->links, (size_t)(d->nlink + 1) * sizeof *l);
    if (!l)
        return gfst_fail(err, GFST_ENOMEM, "from", "out of memory");
    d->links = l;
    snprintf(l[d->nlink].from, GFST_PORTSPEC_MAX, "%s", from);
    snprintf(l[d->nlink].to, GFST_PORTSPEC_MAX, "%s", to);
    d->nlink++;
    d->started = 0;
    return GFST_OK;
}

/* "blk.port" -> block index and port index (outputs if want_out).  A port by name,
 * by number, as inN/outN, or absent (port 1). */
gfst_status gfst_resolve_port(const gfst_diagram *d, const char *spec, int want_out, int *bi, int *pi,
                              gfst_err *err)
{
    char name[GFST_PORTSPEC_MAX];
    snprintf(name, sizeof name, "%s", spec);
    char *dot = strchr(name, '.');
    const char *port = NULL;
    if (dot) {
        *dot = '\0';
        port = dot + 1;
    }
    int i = find_block(d, name);
    if (i < 0)
        return gfst_fail(err, GFST_ENOTFOUND, "port", "no block named '%.40s' (in '%.60s')", name, spec);
    const gfst_block *b = d->blk[i];
    int n = want_out ? b->nout : b->nin;
    const gfst_port *ports = want_out ? b->out : b->in;
    int p = -1;
    if (!port || !port[0]) {
        p = n > 0 ? 0 : -1;
    } else {
        for (int k = 0; k < n && p < 0; k++)
            if (strcmp(ports[k].name, port) == 0)
                p = k;
        if (p < 0) {
            const char *num = port;
            if (strncmp(port, want_out ? "out" : "in", want_out ? 3 : 2) == 0)
                num = port + (want_out ? 3 : 2);
            char *end;
            long v = strtol(num, &end, 10);
            if (end != num && *end == '\0' && v >= 1 && v <= n)
                p = (int)v - 1;
        }
    }
    if (p < 0)
        return gfst_fail(err, GFST_ENOTFOUND, "port", "block '%s' (%s) has no %s port '%.30s' (it has %d)",
                         b->name, b->type->name, want_out ? "output" : "input",
                         port ? port : "1", n);
    *bi = i;
    *pi = p;
    return GFST_OK;
}

/* ---------------------------------------------------------------- compile */

static gfst_status resolve_links(gfst_diagram *d, gfst_err *err)
{
    for (int l = 0; l < d->nlink; l++) {
        int fb, fp, tb, tp, rc;
        if ((rc = gfst_resolve_port(d, d->links[l].from, 1, &fb, &fp, err)) ||
            (rc = gfst_resolve_port(d, d->links[l].to, 0, &tb, &tp, err)))
            return rc;
        gfst_block *t = d->blk[tb];
        if (REC(t)->src_blk[tp] >= 0) {
            const gfst_block *o = d->blk[REC(t)->src_blk[tp]];
            return gfst_fail(err, GFST_EARG, t->name,
                             "input '%s.%s' has two sources: '%s.%s' and '%s.%s'", t->name,
                             t->in[tp].name, o->name, o->out[REC(t)->src_port[tp]].name,
                             d->blk[fb]->name, d->blk[fb]->out[fp].name);
        }
        REC(t)->src_blk[tp] = fb;
        REC(t)->src_port[tp] = fp;
    }
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        for (int k = 0; k < b->nin; k++)
            if (REC(b)->src_blk[k] < 0)
                return gfst_fail(err, GFST_EARG, b->name, "input '%s.%s' (%s) is not connected",
                                 b->name, b->in[k].name, b->type->name);
    }
    return GFST_OK;
}

static void default_propagate(gfst_block *b)
{
    for (int j = 0; j < b->nout; j++)
        if (b->out[j].width == GFST_INHERIT && b->nin > 0)
            b->out[j].width = b->in[0].width;
}

static gfst_status resolve_widths(gfst_diagram *d, gfst_err *err)
{
    for (int pass = 0; pass <= d->nblk + 1; pass++) {
        int changed = 0;
        for (int i = 0; i < d->nblk; i++) {
            gfst_block *b = d->blk[i];
            for (int k = 0; k < b->nin; k++) {
                const gfst_block *s = d->blk[REC(b)->src_blk[k]];
                int w = s->out[REC(b)->src_port[k]].width;
                if (w == GFST_INHERIT)
                    continue;
                if (b->in[k].width == GFST_INHERIT) {
                    b->in[k].width = w;
                    changed = 1;
                } else if (b->in[k].width != w) {
                    return gfst_fail(err, GFST_ESIZE, b->name,
                                     "width mismatch: '%s.%s' has width %d but '%s.%s' (%s) takes width %d",
                                     s->name, s->out[REC(b)->src_port[k]].name, w, b->name,
                                     b->in[k].name, b->type->name, b->in[k].width);
                }
            }
            int before = 0;
            for (int j = 0; j < b->nout; j++)
                before += b->out[j].width == GFST_INHERIT;
            if (before) {
                if (b->type->propagate)
                    b->type->propagate(b);
                else
                    default_propagate(b);
                int after = 0;
                for (int j = 0; j < b->nout; j++)
                    after += b->out[j].width == GFST_INHERIT;
                changed |= after != before;
            }
        }
        if (!changed)
            break;
    }
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        for (int j = 0; j < b->nout; j++)
            if (b->out[j].width < 0)
                return gfst_fail(err, GFST_ESIZE, b->name,
                                 "cannot determine the width of '%s.%s' (%s): no input fixes it",
                                 b->name, b->out[j].name, b->type->name);
        for (int k = 0; k < b->nin; k++)
            if (b->in[k].width < 0)
                return gfst_fail(err, GFST_ESIZE, b->name, "cannot determine the width of '%s.%s'",
                                 b->name, b->in[k].name);
    }
    return GFST_OK;
}

/* Topological order of blocks over direct-feedthrough inputs (Kahn).  A remaining
 * cycle is an algebraic loop, reported port by port. */
static gfst_status order_blocks(gfst_diagram *d, gfst_err *err)
{
    int n = d->nblk;
    int *indeg = calloc((size_t)n + 1, sizeof *indeg);
    int *queue = d->order;
    if (!indeg)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    for (int i = 0; i < n; i++) {
        gfst_block *b = d->blk[i];
        for (int k = 0; k < b->nin; k++)
            if (b->feedthrough[k])
                indeg[i]++;
    }
    int head = 0, tail = 0;
    for (int i = 0; i < n; i++)
        if (indeg[i] == 0)
            queue[tail++] = i;
    while (head < tail) {
        int s = queue[head++];
        for (int i = 0; i < n; i++) {
            gfst_block *b = d->blk[i];
            for (int k = 0; k < b->nin; k++)
                if (b->feedthrough[k] && REC(b)->src_blk[k] == s && --indeg[i] == 0)
                    queue[tail++] = i;
        }
    }
    if (tail == n) {
        free(indeg);
        return GFST_OK;
    }
    if (d->algebraic == GFST_ALGEBRAIC_SOLVE) {
        free(indeg);
        gfst_status rc = gfst_alg_order(d, err);
        return rc ? rc : gfst_alg_setup(d, err);
    }
    /* Walk back along feedthrough inputs of unordered blocks until a block repeats. */
    int *seen = calloc((size_t)n + 1, sizeof *seen), *via = calloc((size_t)n + 1, sizeof *via);
    if (!seen || !via) {
        free(indeg);
        free(seen);
        free(via);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    int cur = -1;
    for (int i = 0; i < n && cur < 0; i++)
        if (indeg[i] > 0)
            cur = i;
    int step = 1;
    while (!seen[cur]) {
        seen[cur] = step++;
        gfst_block *b = d->blk[cur];
        int next = -1;
        for (int k = 0; k < b->nin && next < 0; k++)
            if (b->feedthrough[k] && indeg[REC(b)->src_blk[k]] > 0) {
                next = REC(b)->src_blk[k];
                via[cur] = k;
            }
        cur = next;
    }
    /* cur starts the cycle; list it forwards (source -> destination). */
    char path[300] = "";
    int start = cur, len = 0;
    int cyc[64], nc = 0;
    do {
        if (nc < 64)
            cyc[nc++] = cur;
        gfst_block *b = d->blk[cur];
        cur = REC(b)->src_blk[via[cur]];
    } while (cur != start && nc < 64);
    for (int m = nc - 1; m >= 0; m--) {
        gfst_block *b = d->blk[cyc[m]];
        gfst_block *s = d->blk[REC(b)->src_blk[via[cyc[m]]]];
        len += snprintf(path + len, len < (int)sizeof path ? sizeof path - (size_t)len : 0,
                        "%s'%s.%s' -> '%s.%s'", m == nc - 1 ? "" : ", ", s->name,
                        s->out[REC(b)->src_port[via[cyc[m]]]].name, b->name, b->in[via[cyc[m]]].name);
        if (len >= (int)sizeof path)
            break;
    }
    int rc = gfst_fail(err, GFST_ELOOP, d->blk[start]->name,
                       "algebraic loop through direct-feedthrough ports: %s", path);
    free(indeg);
    free(seen);
    free(via);
    return rc;
}

gfst_status gfst_diagram_compile(gfst_diagram *d, double dt, long nsteps, int linearizing, gfst_err *err)
{
    int rc;
    free_compiled(d);
    d->dt = dt;
    d->nsteps = nsteps;
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        if (b->data && b->type->terminate)
            b->type->terminate(b);
        free(b->data);
        b->data = NULL;
        free_ports(b);
        b->nx = b->nd = 0;
        b->sample_time = 0.0;
        b->period = 0;
        b->every_step = 0;
        b->t0 = d->opts.t0;
        b->dt = dt;
        b->nsteps = nsteps;
        b->linearizing = linearizing;
        if ((rc = b->type->configure(b, err)))
            return rc;
        if (!b->in && (rc = gfst_block_ports(b, 0, 0, err)))
            return rc;
        if ((rc = alloc_wiring(b, err)))
            return rc;
    }
    if ((rc = resolve_links(d, err)) || (rc = resolve_widths(d, err)))
        return rc;
    int nsig = 0, nx = 0, nd = 0, nu = 0;
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        if (b->type->setup && (rc = b->type->setup(b, err)))
            return rc;
        if (b->sample_time < 0.0)
            return gfst_block_fail(b, err, GFST_EARG, "sample_time", "sample_time must not be negative");
        if (b->sample_time > 0.0 && b->period == 0) {
            double r = b->sample_time / dt;
            long p = lround(r);
            if (p < 1 || fabs(r - (double)p) > 1e-9 * r) {
                if (!linearizing)
                    return gfst_block_fail(b, err, GFST_EARG, "sample_time",
                                           "sample_time %g is not a multiple of the base step %g",
                                           b->sample_time, dt);
                p = p < 1 ? 1 : p;
            }
            b->period = (int)p;
        }
        REC(b)->y_off = nsig;
        REC(b)->x_off = nx;
        REC(b)->nd_off = nd;
        REC(b)->u_off = nu;
        REC(b)->ny_tot = 0;
        REC(b)->nu_tot = 0;
        for (int j = 0; j < b->nout; j++)
            REC(b)->ny_tot += b->out[j].width;
        for (int k = 0; k < b->nin; k++)
            REC(b)->nu_tot += b->in[k].width;
        nsig += REC(b)->ny_tot;
        nx += b->nx;
        nd += b->nd;
        nu += REC(b)->nu_tot;
    }
    d->nsig = nsig;
    d->nx = nx;
    d->nd = nd;
    d->nu = nu;
    d->order = calloc((size_t)d->nblk + 1, sizeof *d->order);
    d->sig = calloc((size_t)nsig + 1, sizeof *d->sig);
    d->x = calloc((size_t)nx + 1, sizeof *d->x);
    d->xd = calloc((size_t)nd + 1, sizeof *d->xd);
    d->ws = calloc((size_t)GFST_NWORK * nx + 1, sizeof *d->ws);
    if (!d->order || !d->sig || !d->x || !d->xd || !d->ws)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for %d signals and %d states", nsig, nx);
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        b->x = d->x + REC(b)->x_off;
        b->xd = d->xd + REC(b)->nd_off;
        int off = REC(b)->y_off;
        for (int j = 0; j < b->nout; j++) {
            b->y[j] = d->sig + off;
            off += b->out[j].width;
        }
    }
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        for (int k = 0; k < b->nin; k++)
            b->u[k] = d->blk[REC(b)->src_blk[k]]->y[REC(b)->src_port[k]];
    }
    return order_blocks(d, err);
}

/* ---------------------------------------------------------------- running */

void gfst_sim_opts_default(gfst_sim_opts *o)
{
    o->solver = GFST_SOLVER_RK4;
    o->rtol = 1e-6;
    o->atol = 1e-9;
    o->hmin = 0.0;
    o->t0 = 0.0;
    o->maxsteps = 1000000;
    o->fuse = GFST_FUSE_AUTO;
    o->progress = NULL;
    o->progress_ctx = NULL;
}

/* Outputs of every block in execution order; discrete blocks only at hits. */
void gfst_eval_outputs(gfst_diagram *d, double t)
{
    for (int i = 0; i < d->nblk; i++) {
        int bi = d->order[i];
        gfst_block *b = d->blk[bi];
        if (d->grp_of && d->grp_of[bi] >= 0) {
            gfst_alg_group *g = &d->grp[d->grp_of[bi]];
            gfst_alg_solve(d, g, t);
            i += g->nblk - 1;
        } else if (b->type->outputs && (b->period == 0 || b->hit)) {
            b->type->outputs(b, t);
        }
    }
}

static void eval_derivs(gfst_diagram *d, double t, double *dx)
{
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        if (b->nx > 0)
            b->type->derivatives(b, t, dx + REC(b)->x_off);
    }
    d->stats.rhs_evals++;
}

/* Outputs, logging and discrete updates at major step k. */
static void major_step(gfst_diagram *d)
{
    double t = d->opts.t0 + (double)d->k * d->dt;
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        b->k = d->k;
        b->hit = b->period > 0 && d->k % b->period == 0;
        b->major = 1;
    }
    gfst_eval_outputs(d, t);
    for (int i = 0; i < d->nblk; i++)
        d->blk[i]->major = 0;
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[d->order[i]];
        if (b->type->update && (b->hit || b->every_step))
            b->type->update(b, t);
    }
    for (int i = 0; i < d->nblk; i++)
        d->blk[i]->hit = 0;
}

static gfst_status check_states(gfst_diagram *d, double t, gfst_err *err)
{
    for (int i = 0; i < d->nx; i++)
        if (!isfinite(d->x[i]))
            for (int j = 0; j < d->nblk; j++) {
                gfst_block *b = d->blk[j];
                if (i >= REC(b)->x_off && i < REC(b)->x_off + b->nx)
                    return gfst_fail(err, GFST_ENONFINITE, b->name,
                                     "state %d of block '%s' became NaN or Inf at t = %g",
                                     i - REC(b)->x_off + 1, b->name, t);
            }
    return GFST_OK;
}

/* After a major step: discrete states and outputs must be finite (a discrete block
 * that diverges, or NaN passed on by a block), naming the first block where they are
 * not, in evaluation order (the origin, not a block it feeds). */
static gfst_status check_major(gfst_diagram *d, double t, gfst_err *err)
{
    for (int j = 0; j < d->nblk; j++) {
        const gfst_block *b = d->blk[d->order[j]];
        for (int i = 0; i < b->nd; i++)
            if (!isfinite(b->xd[i]))
                return gfst_fail(err, GFST_ENONFINITE, b->name,
                                 "discrete state %d of block '%s' became NaN or Inf at t = %g",
                                 i + 1, b->name, t);
        for (int p = 0; p < b->nout; p++)
            for (int i = 0; i < b->out[p].width; i++)
                if (!isfinite(b->y[p][i]))
                    return gfst_fail(err, GFST_ENONFINITE, b->name,
                                     "output '%s' of block '%s' became NaN or Inf at t = %g",
                                     b->out[p].name, b->name, t);
    }
    return GFST_OK;
}

/* One solver stage at t: outputs (all blocks, or only the sources when fused;
 * skipped for a stage at the major step, whose outputs are current), then the
 * derivatives. */
static void stage(gfst_diagram *d, double t, int at_major, double *dx)
{
    if (d->fused) {
        gfst_fuse_stage(d, t, !at_major, dx);
        return;
    }
    if (!at_major)
        gfst_eval_outputs(d, t);
    eval_derivs(d, t, dx);
}

static void rk4_step(gfst_diagram *d, double t, double h)
{
    int n = d->nx;
    double *x = d->x, *x0 = d->ws, *k1 = x0 + n, *k2 = k1 + n, *k3 = k2 + n, *k4 = k3 + n;
    memcpy(x0, x, (size_t)n * sizeof *x);
    stage(d, t, 1, k1);
    for (int i = 0; i < n; i++)
        x[i] = x0[i] + 0.5 * h * k1[i];
    stage(d, t + 0.5 * h, 0, k2);
    for (int i = 0; i < n; i++)
        x[i] = x0[i] + 0.5 * h * k2[i];
    stage(d, t + 0.5 * h, 0, k3);
    for (int i = 0; i < n; i++)
        x[i] = x0[i] + h * k3[i];
    stage(d, t + h, 0, k4);
    for (int i = 0; i < n; i++)
        x[i] = x0[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    d->stats.steps++;
}

/* Dormand & Prince (1980) RK5(4)7M coefficients (Hairer, Norsett & Wanner,
 * Solving ODEs I, Table 5.2). */
static const double dp_c[7] = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
static const double dp_a[7][6] = {
    {0},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84},
};
/* 5th-order weights minus 4th-order weights. */
static const double dp_e[7] = {71.0 / 57600, 0.0, -71.0 / 16695, 71.0 / 1920,
                               -17253.0 / 339200, 22.0 / 525, -1.0 / 40};

/* Adaptive steps from t to t + dt, landing exactly on the grid point. */
static gfst_status dp45_interval(gfst_diagram *d, double t, double dt, gfst_err *err)
{
    int n = d->nx;
    double *x = d->x, *x0 = d->ws, *k[7];
    for (int s = 0; s < 7; s++)
        k[s] = x0 + (size_t)(s + 1) * n;
    double tend = t + dt, h = d->h > 0.0 ? fmin(d->h, dt) : dt;
    double hmin = d->opts.hmin > 0.0 ? d->opts.hmin : 1e-12 * fmax(dt, fabs(tend));
    long maxsteps = d->opts.maxsteps > 0 ? d->opts.maxsteps : 1000000;
    stage(d, t, 1, k[0]);
    while (t < tend - 1e-12 * dt) {
        if (d->stats.steps + d->stats.rejected >= maxsteps)
            return gfst_fail(err, GFST_ENOCONV, "maxsteps",
                             "dp45: %ld steps (maxsteps) reached at t = %g: the diagram is stiff or the "
                             "tolerances are tight (use 'rk4' with a small dt, or raise maxsteps)", maxsteps, t);
        double hh = fmin(h, tend - t);
        if (tend - t - hh < 1e-9 * dt)
            hh = tend - t;
        memcpy(x0, x, (size_t)n * sizeof *x);
        for (int s = 1; s < 7; s++) {
            for (int i = 0; i < n; i++) {
                double acc = 0.0;
                for (int j = 0; j < s; j++)
                    acc += dp_a[s][j] * k[j][i];
                x[i] = x0[i] + hh * acc;
            }
            stage(d, t + dp_c[s] * hh, 0, k[s]);
        }
        /* x now holds the 5th-order solution (stage 7 is evaluated there: FSAL). */
        double e2 = 0.0;
        for (int i = 0; i < n; i++) {
            double ei = 0.0;
            for (int s = 0; s < 7; s++)
                ei += dp_e[s] * k[s][i];
            ei *= hh;
            double sc = d->opts.atol + d->opts.rtol * fmax(fabs(x0[i]), fabs(x[i]));
            e2 += (ei / sc) * (ei / sc);
        }
        double en = sqrt(e2 / (n > 0 ? n : 1));
        double fac = en > 0.0 ? 0.9 * pow(en, -0.2) : 5.0;
        fac = fmin(5.0, fmax(0.2, fac));
        if (en <= 1.0 && isfinite(en)) {
            t += hh;
            memcpy(k[0], k[6], (size_t)n * sizeof *x);
            d->stats.steps++;
            if (hh >= h * (1.0 - 1e-12) || fac < 1.0)
                h = hh * fac;
        } else {
            memcpy(x, x0, (size_t)n * sizeof *x);
            d->stats.rejected++;
            h = hh * (isfinite(en) ? fac : 0.2);
            if (h < hmin)
                return gfst_fail(err, GFST_ENOCONV, "rtol",
                                 "dp45: step size %g fell below %g at t = %g (tolerances rtol %g, atol %g)",
                                 h, hmin, t, d->opts.rtol, d->opts.atol);
        }
    }
    d->h = fmin(h, dt);
    return GFST_OK;
}

gfst_status gfst_diagram_start(gfst_diagram *d, double dt, long nsteps, const gfst_sim_opts *opts,
                               gfst_err *err)
{
    if (!d)
        return gfst_fail(err, GFST_EARG, "d", "no diagram");
    if (!(dt > 0.0) || !isfinite(dt))
        return gfst_fail(err, GFST_EARG, "dt", "the step dt must be positive and finite");
    if (nsteps < 0)
        return gfst_fail(err, GFST_EARG, "tfinal", "the run must not end before it starts");
    if (opts)
        d->opts = *opts;
    else
        gfst_sim_opts_default(&d->opts);
    if (d->opts.solver != GFST_SOLVER_RK4 && d->opts.solver != GFST_SOLVER_DP45)
        return gfst_fail(err, GFST_EARG, "solver", "unknown solver %d", d->opts.solver);
    if (d->opts.fuse != GFST_FUSE_OFF && d->opts.fuse != GFST_FUSE_ON && d->opts.fuse != GFST_FUSE_AUTO)
        return gfst_fail(err, GFST_EARG, "fuse", "fuse must be GFST_FUSE_OFF, _ON or _AUTO (it is %d)",
                         d->opts.fuse);
    if (d->opts.solver == GFST_SOLVER_DP45 &&
        (!(d->opts.rtol > 0.0) || !(d->opts.atol > 0.0) || !isfinite(d->opts.rtol + d->opts.atol)))
        return gfst_fail(err, GFST_EARG, "rtol", "rtol and atol must be positive");
    int rc = gfst_diagram_compile(d, dt, nsteps, 0, err);
    if (rc)
        return rc;
    rc = gfst_diagram_init_states(d, err);
    if (rc == GFST_OK)
        rc = gfst_fuse_setup(d, err);
    if (rc)
        return rc;
    memset(&d->stats, 0, sizeof d->stats);
    d->stats.fused = d->fused;
    d->stats.cost_blocks = d->fuse_cost[0];
    d->stats.cost_fused = d->fuse_cost[1];
    d->k = 0;
    d->h = 0.0;
    d->alg_fail = 0;
    major_step(d);
    if ((rc = gfst_alg_check(d, err)) != GFST_OK || (rc = check_major(d, d->opts.t0, err)) != GFST_OK)
        return rc;
    d->started = 1;
    return GFST_OK;
}

gfst_status gfst_diagram_init_states(gfst_diagram *d, gfst_err *err)
{
    memset(d->sig, 0, (size_t)d->nsig * sizeof *d->sig);
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        int rc;
        if (b->type->init && (rc = b->type->init(b, err)))
            return rc;
    }
    return GFST_OK;
}

gfst_status gfst_diagram_step(gfst_diagram *d, gfst_err *err)
{
    if (!d || !d->started)
        return gfst_fail(err, GFST_ESTATE, "d", "start the diagram before stepping it");
    double t = d->opts.t0 + (double)d->k * d->dt;
    int rc = GFST_OK;
    if (d->nx > 0) {
        if (d->opts.solver == GFST_SOLVER_RK4)
            rk4_step(d, t, d->dt);
        else
            rc = dp45_interval(d, t, d->dt, err);
        if (rc == GFST_OK)
            rc = gfst_alg_check(d, err);
        if (rc == GFST_OK)
            rc = check_states(d, t + d->dt, err);
        if (rc) {
            d->started = 0;
            return rc;
        }
    }
    d->k++;
    major_step(d);
    if ((rc = gfst_alg_check(d, err)) != GFST_OK || (rc = check_major(d, t + d->dt, err)) != GFST_OK)
        d->started = 0;
    return rc;
}

gfst_status gfst_diagram_simulate(gfst_diagram *d, double tfinal, double dt, const gfst_sim_opts *opts,
                                  gfst_err *err)
{
    GFST_NONNULL(err, d);
    double t0 = opts ? opts->t0 : 0.0;
    if (!isfinite(tfinal) || !(tfinal >= t0))
        return gfst_fail(err, GFST_EARG, "tfinal", "tfinal must be finite and not before t0");
    if (!(dt > 0.0) || !isfinite(dt))
        return gfst_fail(err, GFST_EARG, "dt", "the step dt must be positive and finite");
    double r = (tfinal - t0) / dt;
    long n = lround(r);
    if (fabs(r - (double)n) > 1e-6 * fmax(1.0, r))
        return gfst_fail(err, GFST_EARG, "dt", "tfinal - t0 (%g) must be a multiple of dt (%g)",
                         tfinal - t0, dt);
    int rc = gfst_diagram_start(d, dt, n, opts, err);
    gfst_progress_fn progress = opts ? opts->progress : NULL;
    /* about 100 reports, in chunks of steps; counts past INT_MAX are scaled */
    long chunk = n > 100 ? (n + 99) / 100 : 1;
    int total = n > INT_MAX ? INT_MAX : (int)n;
    for (long k = 0; k < n && rc == GFST_OK;) {
        long stop = k + chunk < n ? k + chunk : n;
        for (; k < stop && rc == GFST_OK; k++)
            rc = gfst_diagram_step(d, err);
        if (progress && rc == GFST_OK)
            progress(opts->progress_ctx, n > INT_MAX ? (int)((double)k / (double)n * total) : (int)k,
                     total);
    }
    if (progress && rc == GFST_OK && n == 0)
        progress(opts->progress_ctx, 0, 0);
    return rc;
}

double gfst_diagram_time(const gfst_diagram *d)
{
    return d ? d->opts.t0 + (double)d->k * d->dt : 0.0;
}

void gfst_diagram_stats(const gfst_diagram *d, gfst_sim_stats *s)
{
    if (d && s)
        *s = d->stats;
}

int gfst_diagram_nblocks(const gfst_diagram *d)
{
    return d ? d->nblk : 0;
}

const gfst_block *gfst_diagram_block(const gfst_diagram *d, int i)
{
    return (d && i >= 0 && i < d->nblk) ? d->blk[i] : NULL;
}

gfst_status gfst_diagram_signal(const gfst_diagram *d, const char *port, int *w, const double **val,
                                gfst_err *err)
{
    GFST_NONNULL(err, port, w, val);
    if (!d || !d->sig)
        return gfst_fail(err, GFST_ESTATE, "d", "the diagram has not been started");
    int bi, pi;
    int rc = gfst_resolve_port(d, port, 1, &bi, &pi, err);
    if (rc)
        return rc;
    *w = d->blk[bi]->out[pi].width;
    *val = d->blk[bi]->y[pi];
    return GFST_OK;
}

gfst_status gfst_diagram_log(const gfst_diagram *d, const char *logger, long *n, int *w,
                             int *decimation, const double **data, gfst_err *err)
{
    GFST_NONNULL(err, n, w, decimation, data);
    int i = d ? find_block(d, logger ? logger : "") : -1;
    if (i < 0)
        return gfst_fail(err, GFST_ENOTFOUND, "logger", "no block named '%.40s'", logger ? logger : "");
    const gfst_block *b = d->blk[i];
    if (!b->type->records || !b->type->records(b, n, w, decimation, data))
        return gfst_fail(err, GFST_EARG, "logger", "block '%s' is not a logger of a run", logger);
    return GFST_OK;
}
