/* Fused stages (gfst_sim_opts.fuse): when every block is a source, a logger
 * or linear time-invariant, a solver stage is the sources' outputs and one
 * product by the closed loop [A B] assembled at start (assemble.c). */
#include "engine_internal.h"
#include "blas_threads_internal.h"

#include <stdlib.h>
#include <string.h>

void gfst_fuse_free(gfst_diagram *d)
{
    free(d->fuse_src);
    free(d->fuse_w);
    free(d->fuse_M);
    free(d->fuse_rowptr);
    free(d->fuse_col);
    free(d->fuse_val);
    d->fuse_src = d->fuse_w = d->fuse_rowptr = d->fuse_col = NULL;
    d->fuse_M = d->fuse_val = NULL;
    d->fused = 0;
    d->fuse_cost[0] = d->fuse_cost[1] = 0;
}

/* The cost model, in multiply-adds of one stage.  A product by an r x c matrix
 * with nnz nonzeros costs min(nnz, r c / 3): stored in compressed rows it
 * gathers each operand (about three times a streamed dense multiply-add, the
 * threshold lib_ss.c stores a state space sparse at), dense it streams all
 * r c entries.  Every call (a block's outputs and derivatives, an algebraic
 * loop's solve, the fused product) adds FUSE_CALL_COST.  The fused [A B] in
 * compressed rows costs FUSE_GATHER (5/4) per nonzero: its rows gather from z,
 * all the diagram's states, where a block's rows gather from its own few.
 * Measured (CPU time of 2 s runs): bench/bench_blocks.m, 118 states, block by
 * block 608 against fused sparse 649 (506 nonzeros), and 15 % faster; bench_loop.m,
 * fused dense 250 against 399 (25 states) and 562 against 601 (39 states), 1.7
 * and 1.4 times faster. */
#define FUSE_CALL_COST 16
#define FUSE_GATHER_NUM 5   /* FUSE_GATHER = 5 / 4 */
#define FUSE_GATHER_DEN 4

static long product_cost(long nnz, long r, long c)
{
    long dense = (r * c + 2) / 3;
    return nnz < dense ? nnz : dense;
}

/* The fused [A B] (r x c, nnz nonzeros): sparse (compressed rows) when that is
 * cheaper; *sparse says which. */
static long fused_cost(long nnz, long r, long c, int *sparse)
{
    long dense = (r * c + 2) / 3, gather = (FUSE_GATHER_NUM * nnz + FUSE_GATHER_DEN - 1) / FUSE_GATHER_DEN;
    *sparse = gather < dense;
    return *sparse ? gather : dense;
}

static long count_nnz(const double *M, size_t n)
{
    long nnz = 0;
    for (size_t i = 0; i < n; i++)
        nnz += M[i] != 0.0;
    return nnz;
}

/* Block by block: each lti block's [A B; C D] (its Jacobian), each algebraic
 * loop's (I - D_T)^-1 and G (blocks/algebraic.c). */
static gfst_status blocks_cost(gfst_diagram *d, const unsigned char *lti, long *cost, gfst_err *err)
{
    long c = 0;
    for (int i = 0; i < d->nblk; i++) {
        gfst_block *b = d->blk[i];
        if (!lti[i])
            continue;
        int bx = b->nx, bu = REC(b)->nu_tot, by = REC(b)->ny_tot;
        size_t na = (size_t)bx * bx, nb = (size_t)bx * bu, nc = (size_t)by * bx, nd = (size_t)by * bu;
        double *J = calloc(na + nb + nc + nd + 1, sizeof *J);
        if (!J)
            return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        gfst_status rc = b->type->jacobian(b, J, J + na, J + na + nb, J + na + nb + nc, err);
        if (rc == GFST_OK)
            c += product_cost(count_nnz(J, na + nb + nc + nd), bx + by, bx + bu) + FUSE_CALL_COST;
        free(J);
        if (rc)
            return rc;
    }
    for (int g = 0; g < d->ngrp; g++) {
        const gfst_alg_group *gr = &d->grp[g];
        c += product_cost((long)gr->nt * (gr->nt + gr->ns), gr->nt + gr->ns, gr->nt) + FUSE_CALL_COST;
    }
    *cost = c;
    return GFST_OK;
}

/* Sources: blocks without states whose inputs all come from sources (found to a
 * fixed point, any order of the blocks).  The rest must be loggers, or
 * continuous lti blocks; then x' = A x + B w, w the source signals that the lti
 * blocks read.  Anything else (a delay, a product of states, a discrete block)
 * leaves d->fused 0 and the stages block by block; so does GFST_FUSE_AUTO when
 * the cost model finds the blocks cheaper.  [A B] is stored in compressed rows
 * when that is cheaper than dense. */
gfst_status gfst_fuse_setup(gfst_diagram *d, gfst_err *err)
{
    gfst_fuse_free(d);
    if (d->opts.fuse == GFST_FUSE_OFF || d->nx == 0)
        return GFST_OK;
    int nb = d->nblk, rc = GFST_OK;
    unsigned char *src = calloc((size_t)nb + 1, 1), *lti = calloc((size_t)nb + 1, 1);
    int *seen = calloc((size_t)d->nsig + 1, sizeof *seen);
    gfst_point *pin = calloc((size_t)d->nsig + 1, sizeof *pin);
    double *A = NULL, *B = NULL, *Z = NULL;
    if (!src || !lti || !seen || !pin) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    for (int changed = 1; changed;) {
        changed = 0;
        for (int i = 0; i < nb; i++) {
            gfst_block *b = d->blk[i];
            if (src[i] || b->nx > 0 || gfst_is_logger(b))
                continue;
            int ok = 1;
            for (int k = 0; k < b->nin && ok; k++)
                ok = src[REC(b)->src_blk[k]];
            if (ok)
                src[i] = changed = 1;
        }
    }
    for (int i = 0; i < nb; i++) {
        const gfst_block *b = d->blk[i];
        if (src[i] || gfst_is_logger(b))
            continue;
        if (!b->type->lti || !b->type->jacobian || b->nd > 0 || b->period > 0)
            goto done;   /* not fusable: block by block */
        lti[i] = 1;
    }
    /* the source signals the lti blocks read, each once */
    int np = 0, nw = 0;
    for (int i = 0; i < nb; i++) {
        const gfst_block *b = d->blk[i];
        if (!lti[i])
            continue;
        for (int k = 0; k < b->nin; k++) {
            const gfst_block *s = d->blk[REC(b)->src_blk[k]];
            if (!src[REC(b)->src_blk[k]])
                continue;
            int off = (int)(s->y[REC(b)->src_port[k]] - d->sig);
            if (seen[off])
                continue;
            seen[off] = 1;
            pin[np++] = (gfst_point){off, b->in[k].width};
            nw += b->in[k].width;
        }
    }
    long cost_blk = 0;
    if ((rc = blocks_cost(d, lti, &cost_blk, err)) != GFST_OK)
        goto done;
    int nthr = gfst_blas_threads_one();
    rc = gfst_lin_assemble(d, d->opts.t0, lti, np, pin, &A, &B, &Z, err);
    gfst_blas_threads_restore(nthr);
    if (rc)
        goto done;
    int nx = d->nx, ns = 0, K = nx + nw;
    gfst_kit_drop_rounding(nx, nx, A, nx, nw, B, nx);   /* rounding of structural zeros */
    long nnz = count_nnz(A, (size_t)nx * nx) + count_nnz(B, (size_t)nx * nw);
    int sparse;
    long cost_fused = fused_cost(nnz, nx, K, &sparse) + FUSE_CALL_COST;
    d->fuse_cost[0] = cost_blk;
    d->fuse_cost[1] = cost_fused;
    if (d->opts.fuse == GFST_FUSE_AUTO && cost_fused >= cost_blk)
        goto done;   /* the blocks are cheaper */
    for (int i = 0; i < nb; i++)
        ns += src[i];
    d->fuse_M = calloc(sparse ? (size_t)K + 1 : (size_t)nx * K + (size_t)K + 1, sizeof *d->fuse_M);
    d->fuse_w = calloc((size_t)nw + 1, sizeof *d->fuse_w);
    d->fuse_src = calloc((size_t)ns + 1, sizeof *d->fuse_src);
    int ok = d->fuse_M && d->fuse_w && d->fuse_src;
    if (ok && sparse) {
        d->fuse_rowptr = calloc((size_t)nx + 1, sizeof *d->fuse_rowptr);
        d->fuse_col = calloc((size_t)nnz + 1, sizeof *d->fuse_col);
        d->fuse_val = calloc((size_t)nnz + 1, sizeof *d->fuse_val);
        ok = d->fuse_rowptr && d->fuse_col && d->fuse_val;
    }
    if (!ok) {
        gfst_fuse_free(d);
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    if (sparse) {
        int p = 0;
        for (int i = 0; i < nx; i++) {
            d->fuse_rowptr[i] = p;
            for (int j = 0; j < K; j++) {
                double v = j < nx ? A[i + (size_t)nx * j] : B[i + (size_t)nx * (j - nx)];
                if (v != 0.0) {
                    d->fuse_col[p] = j;
                    d->fuse_val[p++] = v;
                }
            }
        }
        d->fuse_rowptr[nx] = p;
    } else {
        memcpy(d->fuse_M, A, (size_t)nx * nx * sizeof *A);
        memcpy(d->fuse_M + (size_t)nx * nx, B, (size_t)nx * nw * sizeof *B);
    }
    for (int k = 0, c = 0; k < np; k++)
        for (int q = 0; q < pin[k].w; q++)
            d->fuse_w[c++] = pin[k].off + q;
    d->fuse_nw = nw;
    d->fuse_nsrc = 0;
    for (int i = 0; i < nb; i++)   /* in execution order */
        if (src[d->order[i]])
            d->fuse_src[d->fuse_nsrc++] = d->order[i];
    d->fused = 1;
done:
    free(src);
    free(lti);
    free(seen);
    free(pin);
    free(A);
    free(B);
    free(Z);
    return rc;
}

/* A fused stage at t: the sources' outputs (when eval_src), then dx = A x + B w
 * (compressed rows or gfst_matvec: single-threaded loops, no BLAS in a step). */
void gfst_fuse_stage(gfst_diagram *d, double t, int eval_src, double *dx)
{
    if (eval_src)
        for (int i = 0; i < d->fuse_nsrc; i++) {
            gfst_block *b = d->blk[d->fuse_src[i]];
            if (b->type->outputs && (b->period == 0 || b->hit))
                b->type->outputs(b, t);
        }
    int nx = d->nx, nw = d->fuse_nw;
    double *z = d->fuse_rowptr ? d->fuse_M : d->fuse_M + (size_t)nx * (nx + nw);
    memcpy(z, d->x, (size_t)nx * sizeof *z);
    for (int c = 0; c < nw; c++)
        z[nx + c] = d->sig[d->fuse_w[c]];
    if (d->fuse_rowptr) {
        const int *rp = d->fuse_rowptr, *col = d->fuse_col;
        const double *v = d->fuse_val;
        for (int i = 0; i < nx; i++) {
            double acc = 0.0;
            for (int p = rp[i]; p < rp[i + 1]; p++)
                acc += v[p] * z[col[p]];
            dx[i] = acc;
        }
    } else {
        gfst_matvec(nx, nx + nw, d->fuse_M, nx, z, 0, dx);
    }
    d->stats.rhs_evals++;
}
