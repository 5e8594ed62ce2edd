/* Algebraic loops solved exactly (opt-in, GFST_ALGEBRAIC_SOLVE): blocks that
 * form a cycle through direct-feedthrough ports are evaluated as one group.
 * The group is torn: some of its feedthrough inputs (whole ports, the narrowest
 * first) read their signal from a buffer T instead, so that the rest of the
 * group can run in order (a pass).  With linear feedthrough the pass is affine
 * in T: every output of the group is Y = Y0 + G T, with G (ns x nt) from the
 * blocks' feedthrough Jacobians chained along the pass, and the torn signals
 * come out as T_out = T_out0 + D_T T (their rows of G).  Consistency T_out = T
 * gives, for any buffer value T_old,
 *     dT = (I - D_T)^-1 (T_out(T_old) - T_old),  Y = Y(T_old) + G dT,
 * exact; (I - D_T)^-1 is computed at start (LAPACK), a step costs one pass, an
 * nt x nt and an ns x nt product, and allocates nothing. */
#include "engine_internal.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void gfst_alg_free(gfst_diagram *d)
{
    for (int g = 0; g < d->ngrp; g++) {
        free(d->grp[g].sig);
        free(d->grp[g].tsig);
        free(d->grp[g].sin);
        free(d->grp[g].Kinv);
        free(d->grp[g].G);
        free(d->grp[g].K);
        free(d->grp[g].piv);
        free(d->grp[g].Tout);
        free(d->grp[g].res);
    }
    free(d->grp);
    free(d->grp_of);
    free(d->ws_alg);
    d->ws_alg = NULL;
    d->grp = NULL;
    d->grp_of = NULL;
    d->ngrp = 0;
    d->alg_fail = 0;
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

gfst_status gfst_alg_order(gfst_diagram *d, gfst_err *err)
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

/* Pass order of a group: Kahn over its internal feedthrough inputs; when no
 * block is ready, tear the unresolved internal feedthrough inputs of the block
 * where they are narrowest.  torn[k of block] marks the torn inputs. */
static gfst_status tear_order(gfst_diagram *d, gfst_alg_group *g, unsigned char **torn, gfst_err *err)
{
    int nb = g->nblk, *blk = d->order + g->first;
    int *out = malloc(((size_t)nb + 1) * sizeof *out);
    unsigned char *done = calloc((size_t)nb + 1, 1);
    if (!out || !done) {
        free(out);
        free(done);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    int grp = d->grp_of[blk[0]], nout = 0;
    while (nout < nb) {
        int pick = -1, best = -1;
        for (int i = 0; i < nb && pick < 0; i++) {
            if (done[i])
                continue;
            const gfst_block *b = d->blk[blk[i]];
            int open = 0;
            for (int k = 0; k < b->nin; k++) {
                int s = REC(b)->src_blk[k];
                if (!b->feedthrough[k] || torn[i][k] || d->grp_of[s] != grp)
                    continue;
                int ready = 0;
                for (int m = 0; m < nout; m++)
                    ready |= blk[out[m]] == s;
                open += !ready;
            }
            if (open == 0)
                pick = i;
        }
        if (pick < 0) {
            /* stuck: tear the block whose open internal feedthrough inputs are narrowest */
            for (int i = 0; i < nb; i++) {
                if (done[i])
                    continue;
                const gfst_block *b = d->blk[blk[i]];
                int w = 0;
                for (int k = 0; k < b->nin; k++) {
                    int s = REC(b)->src_blk[k], ready = 0;
                    if (!b->feedthrough[k] || torn[i][k] || d->grp_of[s] != grp)
                        continue;
                    for (int m = 0; m < nout; m++)
                        ready |= blk[out[m]] == s;
                    w += ready ? 0 : b->in[k].width;
                }
                if (best < 0 || w < best) {
                    best = w;
                    pick = i;
                }
            }
            const gfst_block *b = d->blk[blk[pick]];
            for (int k = 0; k < b->nin; k++) {
                int s = REC(b)->src_blk[k], ready = 0;
                if (!b->feedthrough[k] || d->grp_of[s] != grp)
                    continue;
                for (int m = 0; m < nout; m++)
                    ready |= blk[out[m]] == s;
                torn[pick][k] = !ready;
            }
        }
        done[pick] = 1;
        out[nout++] = pick;
    }
    /* permute the group's blocks (and their torn flags) into pass order */
    int *ob = malloc(((size_t)nb + 1) * sizeof *ob);
    unsigned char **ot = malloc(((size_t)nb + 1) * sizeof *ot);
    if (!ob || !ot) {
        free(out);
        free(done);
        free(ob);
        free(ot);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    for (int m = 0; m < nb; m++) {
        ob[m] = blk[out[m]];
        ot[m] = torn[out[m]];
    }
    for (int m = 0; m < nb; m++) {
        blk[m] = ob[m];
        torn[m] = ot[m];
    }
    free(ob);
    free(ot);
    free(out);
    free(done);
    return GFST_OK;
}

static gfst_status setup_group(gfst_diagram *d, gfst_alg_group *g, gfst_err *err)
{
    char names[200];
    int nb = g->nblk, *blk = d->order + g->first, rc = GFST_OK;
    for (int i = 0; i < nb; i++) {
        gfst_block *b = d->blk[blk[i]];
        /* only a type declared linear (.lti) has a constant feedthrough Jacobian: a
         * product's is exact at one point only, and the affine pass would answer
         * y = 1 - y y wrong.  Such a loop is solved by Newton's method instead. */
        if (b->period > 0 || b->nd > 0) {
            group_names(d, g, names, sizeof names);
            return gfst_block_fail(b, err, GFST_ELOOP, "",
                                   "algebraic loop through blocks %s: '%s' (%s) has discrete "
                                   "feedthrough, so the loop cannot be solved (break it with a "
                                   "delay or a state)", names, b->name, b->type->name);
        }
        if (!b->type->lti || !b->type->jacobian)
            g->newton = 1;
    }
    unsigned char **torn = calloc((size_t)nb + 1, sizeof *torn);
    int *pos = malloc(((size_t)d->nsig + 1) * sizeof *pos);    /* signal -> row of G */
    int *tpos = malloc(((size_t)d->nsig + 1) * sizeof *tpos);  /* signal -> torn index */
    if (!torn || !pos || !tpos) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    for (int i = 0; i < nb && rc == GFST_OK; i++)
        if (!(torn[i] = calloc((size_t)d->blk[blk[i]]->nin + 1, 1)))
            rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    if (rc || (rc = tear_order(d, g, torn, err)))
        goto done;
    for (int i = 0; i < d->nsig; i++)
        pos[i] = tpos[i] = -1;
    int ns = 0, nt = 0;
    for (int i = 0; i < nb; i++) {
        const gfst_block *b = d->blk[blk[i]];
        for (int q = 0; q < REC(b)->ny_tot; q++)
            pos[REC(b)->y_off + q] = ns++;
        for (int k = 0; k < b->nin; k++) {
            if (!torn[i][k])
                continue;
            const gfst_block *s = d->blk[REC(b)->src_blk[k]];
            int src = (int)(s->y[REC(b)->src_port[k]] - d->sig);
            if (tpos[src] < 0)
                for (int q = 0; q < b->in[k].width; q++)
                    tpos[src + q] = nt++;
        }
    }
    g->ns = ns;
    g->nt = nt;
    g->sig = malloc(((size_t)ns + 1) * sizeof *g->sig);
    g->tsig = malloc(((size_t)nt + 1) * sizeof *g->tsig);
    g->sin = calloc((size_t)nt + 1, sizeof *g->sin);
    g->Kinv = calloc((size_t)nt * nt + 1, sizeof *g->Kinv);
    g->G = calloc((size_t)ns * nt + 1, sizeof *g->G);
    lapack_int *piv = malloc(((size_t)nt + 1) * sizeof *piv);
    if (g->newton) {
        g->K = calloc((size_t)nt * nt + 1, sizeof *g->K);
        g->piv = calloc((size_t)nt + 1, sizeof *g->piv);
        g->Tout = calloc((size_t)nt + 1, sizeof *g->Tout);
        g->res = calloc((size_t)nt + 1, sizeof *g->res);
    }
    if (!g->sig || !g->tsig || !g->sin || !g->Kinv || !g->G || !piv ||
        (g->newton && (!g->K || !g->piv || !g->Tout || !g->res))) {
        free(piv);
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    for (int i = 0; i < d->nsig; i++) {
        if (pos[i] >= 0)
            g->sig[pos[i]] = i;
        if (tpos[i] >= 0)
            g->tsig[tpos[i]] = i;
    }
    /* G along the pass: rows of block b = D_b (d inputs / dT); a torn input is
     * T itself, an internal one the rows of its source (earlier in the pass) */
    if (g->newton) {   /* only the torn inputs redirected to T; no G */
        for (int i = 0; i < nb; i++) {
            gfst_block *b = d->blk[blk[i]];
            for (int k = 0; k < b->nin; k++)
                if (torn[i][k]) {
                    const gfst_block *s = d->blk[REC(b)->src_blk[k]];
                    b->u[k] = g->sin + tpos[(int)(s->y[REC(b)->src_port[k]] - d->sig)];
                }
        }
        free(piv);
        goto done;
    }
    for (int i = 0; i < nb && rc == GFST_OK; i++) {
        gfst_block *b = d->blk[blk[i]];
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
        int col = 0, y0 = pos[REC(b)->y_off];
        for (int k = 0; k < b->nin && rc == GFST_OK; k++) {
            const gfst_block *s = d->blk[REC(b)->src_blk[k]];
            int src = (int)(s->y[REC(b)->src_port[k]] - d->sig);
            for (int q = 0; q < b->in[k].width; q++, col++) {
                for (int r = 0; r < by; r++) {
                    double v = jD[r + (size_t)by * col];
                    if (v == 0.0)
                        continue;
                    double *Gr = g->G + y0 + r;
                    if (torn[i][k])
                        Gr[(size_t)ns * tpos[src + q]] += v;
                    else if (pos[src + q] >= 0)
                        for (int c = 0; c < nt; c++)
                            Gr[(size_t)ns * c] += v * g->G[pos[src + q] + (size_t)ns * c];
                }
            }
            if (torn[i][k])   /* read the torn signal from T */
                b->u[k] = g->sin + tpos[src];
        }
        free(J);
    }
    if (rc == GFST_OK) {
        /* I - D_T, D_T the rows of G at the torn signals */
        for (int c = 0; c < nt; c++)
            for (int r = 0; r < nt; r++)
                g->Kinv[r + (size_t)nt * c] = (r == c) - g->G[pos[g->tsig[r]] + (size_t)ns * c];
        lapack_int info = nt ? LAPACKE_dgetrf(LAPACK_COL_MAJOR, nt, nt, g->Kinv, nt, piv) : 0;
        if (info == 0 && nt)
            info = LAPACKE_dgetri(LAPACK_COL_MAJOR, nt, g->Kinv, nt, piv);
        if (info != 0) {
            group_names(d, g, names, sizeof names);
            rc = gfst_fail(err, info > 0 ? GFST_ESINGULAR : GFST_ELAPACK,
                           d->blk[blk[0]]->name,
                           "the algebraic loop through blocks %s has no unique solution "
                           "(I - D is singular)", names);
        }
    }
    free(piv);
done:
    if (torn)
        for (int i = 0; i < nb; i++)
            free(torn[i]);
    free(torn);
    free(pos);
    free(tpos);
    return rc;
}

gfst_status gfst_alg_setup(gfst_diagram *d, gfst_err *err)
{
    int rc = GFST_OK, nmax = 0;
    for (int g = 0; g < d->ngrp && rc == GFST_OK; g++) {
        rc = setup_group(d, &d->grp[g], err);
        int need = 2 * d->grp[g].nt + d->grp[g].ns;
        nmax = need > nmax ? need : nmax;
    }
    if (rc == GFST_OK && !(d->ws_alg = calloc((size_t)nmax + 1, sizeof *d->ws_alg)))
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    return rc;
}

/* One pass of the group's blocks at the torn values g->sin; T_out into out. */
static void pass(gfst_diagram *d, const gfst_alg_group *g, double t, double *out)
{
    for (int i = 0; i < g->nblk; i++) {
        gfst_block *b = d->blk[d->order[g->first + i]];
        if (b->type->outputs)
            b->type->outputs(b, t);
    }
    for (int p = 0; p < g->nt; p++)
        out[p] = d->sig[g->tsig[p]];
}

/* Solve K x = r in place (r becomes x), K n x n column-major: Gaussian
 * elimination with partial pivoting (no LAPACK inside a step).  0, or 1 when K
 * is singular to working precision. */
static int lu_solve(int n, double *K, int *piv, double *r)
{
    for (int c = 0; c < n; c++) {
        int p = c;
        for (int i = c + 1; i < n; i++)
            if (fabs(K[i + (size_t)n * c]) > fabs(K[p + (size_t)n * c]))
                p = i;
        piv[c] = p;
        if (!(fabs(K[p + (size_t)n * c]) > 0.0))
            return 1;
        if (p != c) {
            for (int j = 0; j < n; j++) {
                double tmp = K[c + (size_t)n * j];
                K[c + (size_t)n * j] = K[p + (size_t)n * j];
                K[p + (size_t)n * j] = tmp;
            }
            double tmp = r[c];
            r[c] = r[p];
            r[p] = tmp;
        }
        double inv = 1.0 / K[c + (size_t)n * c];
        for (int i = c + 1; i < n; i++) {
            double l = K[i + (size_t)n * c] * inv;
            if (l == 0.0)
                continue;
            for (int j = c + 1; j < n; j++)
                K[i + (size_t)n * j] -= l * K[c + (size_t)n * j];
            r[i] -= l * r[c];
        }
    }
    for (int c = n - 1; c >= 0; c--) {
        double acc = r[c];
        for (int j = c + 1; j < n; j++)
            acc -= K[c + (size_t)n * j] * r[j];
        r[c] = acc / K[c + (size_t)n * c];
    }
    return 0;
}

/* Newton's method on T = T_out(T), from the last solution: the residual
 * T_out - T below NEWTON_TOL (1 + max |T|), at most NEWTON_MAXIT iterations, each
 * one pass plus nt for the differences of I - dT_out/dT.  A failure is kept in
 * d->alg_fail for gfst_alg_check (a solve inside a step cannot return one). */
#define NEWTON_TOL 1e-12
#define NEWTON_MAXIT 50
static void newton_solve(gfst_diagram *d, gfst_alg_group *g, double t)
{
    int nt = g->nt, it = 0, ok = 0;
    double *T = g->sin, *Tout = g->Tout, *r = g->res, rn = 0.0;
    for (;; it++) {
        pass(d, g, t, Tout);
        double tn = 0.0;
        rn = 0.0;
        for (int p = 0; p < nt; p++) {
            r[p] = Tout[p] - T[p];
            rn = fmax(rn, fabs(r[p]));
            tn = fmax(tn, fabs(T[p]));
        }
        if (rn <= NEWTON_TOL * (1.0 + tn)) {
            ok = 1;
            break;
        }
        if (!isfinite(rn) || it == NEWTON_MAXIT)
            break;
        /* K = I - dT_out/dT, column c by a forward difference in T_c */
        for (int c = 0; c < nt; c++) {
            double Tc = T[c], h = 1e-7 * fmax(1.0, fabs(Tc));
            T[c] = Tc + h;
            pass(d, g, t, g->K + (size_t)nt * c);
            T[c] = Tc;
            for (int p = 0; p < nt; p++)
                g->K[p + (size_t)nt * c] = (p == c) - (g->K[p + (size_t)nt * c] - Tout[p]) / h;
        }
        if (lu_solve(nt, g->K, g->piv, r)) {
            pass(d, g, t, Tout);   /* the outputs at T, not at a difference */
            break;
        }
        for (int p = 0; p < nt; p++)
            T[p] += r[p];
    }
    if (!ok && !d->alg_fail) {
        d->alg_fail = (int)(g - d->grp) + 1;
        d->alg_fail_t = t;
        d->alg_fail_res = rn;
    }
    d->stats.newton_iterations += it;
    if (it > d->stats.newton_max)
        d->stats.newton_max = it;
}

gfst_status gfst_alg_check(gfst_diagram *d, gfst_err *err)
{
    if (!d->alg_fail)
        return GFST_OK;
    const gfst_alg_group *g = &d->grp[d->alg_fail - 1];
    char names[200];
    group_names(d, g, names, sizeof names);
    d->alg_fail = 0;
    return gfst_fail(err, GFST_ENOCONV, d->blk[d->order[g->first]]->name,
                     "the algebraic loop through blocks %s did not converge at t = %g (Newton's "
                     "method, %d iterations, residual %g): it may have no solution there, or "
                     "several; break it with a delay or a state",
                     names, d->alg_fail_t, NEWTON_MAXIT, d->alg_fail_res);
}

void gfst_alg_solve(gfst_diagram *d, gfst_alg_group *g, double t)
{
    if (g->newton) {
        newton_solve(d, g, t);
        return;
    }
    for (int i = 0; i < g->nblk; i++) {
        gfst_block *b = d->blk[d->order[g->first + i]];
        if (b->type->outputs)
            b->type->outputs(b, t);
    }
    int ns = g->ns, nt = g->nt;
    double *r = d->ws_alg, *dT = r + nt, *sig = d->sig;
    for (int p = 0; p < nt; p++)
        r[p] = sig[g->tsig[p]] - g->sin[p];
    gfst_matvec(nt, nt, g->Kinv, nt, r, 0, dT);
    /* Y += G dT */
    double *dY = dT + nt;
    gfst_matvec(ns, nt, g->G, ns, dT, 0, dY);
    const int *sg = g->sig;
    for (int p = 0; p < ns; p++)
        sig[sg[p]] += dY[p];
    for (int p = 0; p < nt; p++)
        g->sin[p] += dT[p];
}
