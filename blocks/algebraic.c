/* Algebraic loops solved exactly (opt-in, GFST_ALGEBRAIC_SOLVE): blocks that
 * form a cycle through direct-feedthrough ports are evaluated as one group.
 * With S the group's output signals and F(S) the outputs its blocks compute
 * from inputs S, linear feedthrough makes F affine: F(S) = F0 + D S with D the
 * blocks' feedthrough Jacobians wired together.  Then the consistent signals
 * are S = S_old + (I - D)^-1 (F(S_old) - S_old) for any S_old, one LU solve
 * with I - D factorised at start.  The group's blocks read their loop inputs
 * from the copy S_old (gfst_alg_group.sin), so all of them see one S. */
#include "engine_internal.h"

#include <lapacke.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void gfst_alg_free(gfst_diagram *d)
{
    for (int g = 0; g < d->ngrp; g++) {
        free(d->grp[g].sig);
        free(d->grp[g].sin);
        free(d->grp[g].lu);
        free(d->grp[g].piv);
    }
    free(d->grp);
    free(d->grp_of);
    free(d->ws_alg);
    d->ws_alg = NULL;
    d->grp = NULL;
    d->grp_of = NULL;
    d->ngrp = 0;
}

typedef struct tarjan {
    int *idx, *low, *stk, *on, *comp;
    int sp, counter, nout, ncomp;
} tarjan;

/* Tarjan over the reversed feedthrough graph (from a block to the blocks
 * driving its feedthrough inputs): a component is emitted after every
 * component upstream of it, so the emission order is an execution order. */
static void strong(gfst_diagram *d, tarjan *t, int v)
{
    t->idx[v] = t->low[v] = t->counter++;
    t->stk[t->sp++] = v;
    t->on[v] = 1;
    const gfst_block *b = d->blk[v];
    for (int k = 0; k < b->nin; k++) {
        if (!b->feedthrough[k])
            continue;
        int w = REC(b)->src_blk[k];
        if (t->idx[w] < 0) {
            strong(d, t, w);
            if (t->low[w] < t->low[v])
                t->low[v] = t->low[w];
        } else if (t->on[w] && t->idx[w] < t->low[v]) {
            t->low[v] = t->idx[w];
        }
    }
    if (t->low[v] == t->idx[v]) {
        int w;
        do {
            w = t->stk[--t->sp];
            t->on[w] = 0;
            t->comp[w] = t->ncomp;
            d->order[t->nout++] = w;
        } while (w != v);
        t->ncomp++;
    }
}

static int self_loop(const gfst_diagram *d, int v)
{
    const gfst_block *b = d->blk[v];
    for (int k = 0; k < b->nin; k++)
        if (b->feedthrough[k] && REC(b)->src_blk[k] == v)
            return 1;
    return 0;
}

int gfst_alg_order(gfst_diagram *d, gfst_err *err)
{
    int n = d->nblk, rc = GFST_OK;
    tarjan t = {0};
    int *w = malloc((6 * (size_t)n + 1) * sizeof *w);
    d->grp_of = malloc(((size_t)n + 1) * sizeof *d->grp_of);
    if (!w || !d->grp_of) {
        free(w);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    t.idx = w;
    t.low = w + n;
    t.stk = w + 2 * n;
    t.on = w + 3 * n;
    t.comp = w + 4 * n;
    int *size = w + 5 * n;
    for (int i = 0; i < n; i++) {
        t.idx[i] = -1;
        t.on[i] = 0;
        size[i] = 0;
        d->grp_of[i] = -1;
    }
    for (int i = 0; i < n; i++)
        if (t.idx[i] < 0)
            strong(d, &t, i);
    for (int i = 0; i < n; i++)
        size[t.comp[i]]++;
    int ngrp = 0;
    for (int p = 0; p < n; p++) {
        int v = d->order[p], c = t.comp[v];
        if ((size[c] > 1 || self_loop(d, v)) && (p == 0 || t.comp[d->order[p - 1]] != c))
            ngrp++;
    }
    d->grp = calloc((size_t)ngrp + 1, sizeof *d->grp);
    if (!d->grp) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    for (int p = 0; p < n; p++) {
        int v = d->order[p], c = t.comp[v];
        if (!(size[c] > 1 || self_loop(d, v)))
            continue;
        if (p == 0 || t.comp[d->order[p - 1]] != c) {
            d->grp[d->ngrp].first = p;
            d->grp[d->ngrp].nblk = 0;
            d->ngrp++;
        }
        d->grp[d->ngrp - 1].nblk++;
        d->grp_of[v] = d->ngrp - 1;
    }
done:
    free(w);
    return rc;
}

/* Names of a group's blocks, for messages. */
static void group_names(const gfst_diagram *d, const gfst_alg_group *g, char *buf, size_t len)
{
    size_t at = 0;
    buf[0] = '\0';
    for (int i = 0; i < g->nblk && at + 1 < len; i++) {
        int m = snprintf(buf + at, len - at, "%s'%s'", i ? ", " : "",
                         d->blk[d->order[g->first + i]]->name);
        at += m > 0 ? (size_t)m : 0;
    }
}

static int setup_group(gfst_diagram *d, gfst_alg_group *g, gfst_err *err)
{
    char names[200];
    int ns = 0, rc = GFST_OK;
    for (int i = 0; i < g->nblk; i++)
        ns += REC(d->blk[d->order[g->first + i]])->ny_tot;
    g->ns = ns;
    g->sig = malloc(((size_t)ns + 1) * sizeof *g->sig);
    g->sin = calloc((size_t)ns + 1, sizeof *g->sin);
    g->lu = calloc((size_t)ns * ns + 1, sizeof *g->lu);
    g->piv = malloc(((size_t)ns + 1) * sizeof *g->piv);
    int *pos = malloc(((size_t)d->nsig + 1) * sizeof *pos);   /* signal -> position in S */
    if (!g->sig || !g->sin || !g->lu || !g->piv || !pos) {
        free(pos);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    for (int i = 0; i < d->nsig; i++)
        pos[i] = -1;
    int p = 0;
    for (int i = 0; i < g->nblk; i++) {
        const gfst_block *b = d->blk[d->order[g->first + i]];
        for (int q = 0; q < REC(b)->ny_tot; q++, p++) {
            g->sig[p] = REC(b)->y_off + q;
            pos[REC(b)->y_off + q] = p;
        }
    }
    /* D: rows of block b's outputs, columns of the loop signals driving its inputs */
    for (int i = 0; i < g->nblk && rc == GFST_OK; i++) {
        gfst_block *b = d->blk[d->order[g->first + i]];
        if (!b->type->jacobian || b->period > 0 || b->nd > 0) {
            group_names(d, g, names, sizeof names);
            rc = gfst_block_fail(b, err, GFST_ELOOP, "",
                                 "algebraic loop through blocks %s: '%s' has %s feedthrough, so "
                                 "the loop cannot be solved as a linear system (break it with a "
                                 "delay or a state)", names, b->name,
                                 b->type->jacobian ? "discrete" : "nonlinear");
            break;
        }
        int bx = b->nx, bu = REC(b)->nu_tot, by = REC(b)->ny_tot;
        double *J = calloc((size_t)bx * bx + (size_t)bx * bu + (size_t)by * bx + (size_t)by * bu + 1,
                           sizeof *J);
        if (!J) {
            rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
            break;
        }
        double *jA = J, *jB = jA + (size_t)bx * bx, *jC = jB + (size_t)bx * bu,
               *jD = jC + (size_t)by * bx;
        rc = b->type->jacobian(b, jA, jB, jC, jD, err);
        int col = 0;
        for (int k = 0; k < b->nin && rc == GFST_OK; k++) {
            const gfst_block *s = d->blk[REC(b)->src_blk[k]];
            int src = (int)(s->y[REC(b)->src_port[k]] - d->sig);
            for (int q = 0; q < b->in[k].width; q++, col++) {
                int c = pos[src + q];
                if (c < 0)
                    continue;
                for (int r = 0; r < by; r++)
                    g->lu[pos[REC(b)->y_off + r] + (size_t)ns * c] -= jD[r + (size_t)by * col];
            }
            if (pos[src] >= 0)   /* read the loop signal from S_old */
                b->u[k] = g->sin + pos[src];
        }
        free(J);
    }
    free(pos);
    if (rc)
        return rc;
    for (int i = 0; i < ns; i++)
        g->lu[i + (size_t)ns * i] += 1.0;
    lapack_int info = LAPACKE_dgetrf(LAPACK_COL_MAJOR, ns, ns, g->lu, ns, g->piv);
    if (info != 0) {
        group_names(d, g, names, sizeof names);
        return gfst_fail(err, info > 0 ? GFST_ESINGULAR : GFST_ELAPACK,
                         d->blk[d->order[g->first]]->name,
                         "the algebraic loop through blocks %s has no unique solution "
                         "(I - D is singular)", names);
    }
    return GFST_OK;
}

int gfst_alg_setup(gfst_diagram *d, gfst_err *err)
{
    int rc = GFST_OK, nmax = 0;
    for (int g = 0; g < d->ngrp && rc == GFST_OK; g++) {
        rc = setup_group(d, &d->grp[g], err);
        nmax = d->grp[g].ns > nmax ? d->grp[g].ns : nmax;
    }
    if (rc == GFST_OK && !(d->ws_alg = calloc((size_t)nmax + 1, sizeof *d->ws_alg)))
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    return rc;
}

void gfst_alg_solve(gfst_diagram *d, gfst_alg_group *g, double t)
{
    for (int i = 0; i < g->nblk; i++) {
        gfst_block *b = d->blk[d->order[g->first + i]];
        if (b->type->outputs)
            b->type->outputs(b, t);
    }
    int ns = g->ns;
    double *r = d->ws_alg;
    for (int p = 0; p < ns; p++)
        r[p] = d->sig[g->sig[p]] - g->sin[p];
    LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', ns, 1, g->lu, ns, g->piv, r, ns);
    for (int p = 0; p < ns; p++) {
        double v = g->sin[p] + r[p];
        g->sin[p] = v;
        d->sig[g->sig[p]] = v;
    }
}
