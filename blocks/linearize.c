/* Linearisation of a diagram at its initial point.
 *
 * Blocks, stacked: x' = Ab x + Bb U, Y = Cb x + Db U; wiring U = P (Y + S w)
 * with w additive perturbations of the chosen signals and z = T (Y + S w) the
 * measured ones.  With G = (I - Db P)^-1 (invertible when there is no algebraic
 * loop: Db P is nilpotent),  Y + S w = G (Cb x + S w), hence
 *   A = Ab + Bb P G Cb,  B = Bb P G S,  C = T G Cb,  D = T G S. */
#include "engine_internal.h"
#include "blas_threads_internal.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Central differences of outputs and derivatives in x and u; the inputs are
 * redirected to a private copy so that a signal feeding two inputs moves one. */
static gfst_status numeric_jacobian(gfst_block *b, double t, double *A, double *B, double *C, double *D,
                                    gfst_err *err)
{
    int nx = b->nx, nu = REC(b)->nu_tot, ny = REC(b)->ny_tot;
    size_t nwork = (size_t)nu + 2 * (size_t)ny + 2 * (size_t)nx + 1;
    double *w = calloc(nwork, sizeof *w);
    const double **usave = malloc(((size_t)b->nin + 1) * sizeof *usave);
    if (!w || !usave) {
        free(w);
        free(usave);
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    }
    double *ub = w, *yp = ub + nu, *ym = yp + ny, *fp = ym + ny, *fm = fp + nx;
    double *y0 = malloc(((size_t)ny + 1) * sizeof *y0);
    if (!y0) {
        free(w);
        free(usave);
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    }
    double *ybase = b->nout ? b->y[0] : NULL;   /* outputs are contiguous */
    if (ny)
        memcpy(y0, ybase, (size_t)ny * sizeof *y0);
    int off = 0;
    for (int k = 0; k < b->nin; k++) {
        usave[k] = b->u[k];
        memcpy(ub + off, b->u[k], (size_t)b->in[k].width * sizeof *ub);
        b->u[k] = ub + off;
        off += b->in[k].width;
    }
    int hold = b->hit;
    b->hit = 1;
    for (int j = 0; j < nx + nu; j++) {
        double *v = j < nx ? &b->x[j] : &ub[j - nx];
        double v0 = *v, h = 1e-6 * fmax(1.0, fabs(v0));
        *v = v0 + h;
        if (ny && b->type->outputs)
            b->type->outputs(b, t);
        if (ny)
            memcpy(yp, ybase, (size_t)ny * sizeof *yp);
        if (nx)
            b->type->derivatives(b, t, fp);
        *v = v0 - h;
        if (ny && b->type->outputs)
            b->type->outputs(b, t);
        if (ny)
            memcpy(ym, ybase, (size_t)ny * sizeof *ym);
        if (nx)
            b->type->derivatives(b, t, fm);
        *v = v0;
        for (int i = 0; i < nx; i++) {
            double g = (fp[i] - fm[i]) / (2.0 * h);
            if (j < nx)
                A[i + (size_t)nx * j] = g;
            else
                B[i + (size_t)nx * (j - nx)] = g;
        }
        for (int i = 0; i < ny; i++) {
            double g = (yp[i] - ym[i]) / (2.0 * h);
            if (j < nx)
                C[i + (size_t)ny * j] = g;
            else
                D[i + (size_t)ny * (j - nx)] = g;
        }
    }
    b->hit = hold;
    for (int k = 0; k < b->nin; k++)
        b->u[k] = usave[k];
    if (ny)
        memcpy(ybase, y0, (size_t)ny * sizeof *y0);
    free(y0);
    free(w);
    free(usave);
    return GFST_OK;
}

typedef struct point {
    int off, w;
} point;

/* Resolve "blk.port" to a signal: an output port, or the signal driving an input port. */
static gfst_status signal_point(const gfst_diagram *d, const char *spec, point *p, gfst_err *err)
{
    int bi, pi;
    gfst_err e1;
    gfst_err_clear(&e1);
    if (gfst_resolve_port(d, spec, 1, &bi, &pi, &e1) == GFST_OK && d->blk[bi]->nout > 0) {
        p->off = (int)(d->blk[bi]->y[pi] - d->sig);
        p->w = d->blk[bi]->out[pi].width;
        return GFST_OK;
    }
    if (gfst_resolve_port(d, spec, 0, &bi, &pi, NULL) == GFST_OK && d->blk[bi]->nin > 0) {
        const gfst_block *b = d->blk[bi];
        const gfst_block *s = d->blk[REC(b)->src_blk[pi]];
        p->off = (int)(s->y[REC(b)->src_port[pi]] - d->sig);
        p->w = b->in[pi].width;
        return GFST_OK;
    }
    if (err)
        *err = e1;
    return e1.code ? e1.code : gfst_fail(err, GFST_ENOTFOUND, "port", "no signal '%.60s'", spec);
}

void gfst_lin_free(gfst_lin *lin)
{
    if (!lin)
        return;
    free(lin->A);
    free(lin->B);
    free(lin->C);
    free(lin->D);
    free(lin->state_block);
    memset(lin, 0, sizeof *lin);
}

/* The blocks' Jacobians stacked and closed (header comment) at time t: blocks
 * where use[i] (use NULL: all but pure sources and sinks), perturbations w at
 * the points pin.  Allocates *A (nx x nx), *B (nx x nw) and *Z = G [Cb S]
 * (nsig x (nx + nw)), the signals' sensitivities to x and w (the signals of
 * blocks left out are 0, unless they are points). */
static gfst_status lin_assemble(gfst_diagram *d, double t, const unsigned char *use, int np_in,
                                const point *pin, double **A, double **B, double **Z, gfst_err *err)
{
    int nx = d->nx, nY = d->nsig, nw = 0, rc = GFST_OK;
    for (int k = 0; k < np_in; k++)
        nw += pin[k].w;
    int nr = nx + nw;
    double *Ab = calloc((size_t)nx * nx + 1, sizeof(double));
    double *BbP = calloc((size_t)nx * nY + 1, sizeof(double));
    double *DbP = calloc((size_t)nY * nY + 1, sizeof(double));
    double *Cb = calloc((size_t)nY * nr + 1, sizeof(double));
    int *piv = calloc((size_t)nY + 1, sizeof *piv);
    *A = calloc((size_t)nx * nx + 1, sizeof(double));
    *B = calloc((size_t)nx * nw + 1, sizeof(double));
    *Z = NULL;
    if (!Ab || !BbP || !DbP || !Cb || !piv || !*A || !*B) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    for (int c = nx, k = 0; k < np_in; k++)
        for (int q = 0; q < pin[k].w; q++, c++)
            Cb[(pin[k].off + q) + (size_t)nY * c] = 1.0;
    for (int i = 0; i < d->nblk && rc == GFST_OK; i++) {
        gfst_block *b = d->blk[i];
        if (use ? !use[i] : (b->nx == 0 && (b->nout == 0 || b->nin == 0)))
            continue;   /* sources and sinks: nothing depends on x or u */
        int bx = b->nx, bu = REC(b)->nu_tot, by = REC(b)->ny_tot;
        double *jA = calloc((size_t)bx * bx + 1, sizeof(double)), *jB = calloc((size_t)bx * bu + 1, sizeof(double));
        double *jC = calloc((size_t)by * bx + 1, sizeof(double)), *jD = calloc((size_t)by * bu + 1, sizeof(double));
        if (!jA || !jB || !jC || !jD)
            rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        else if (b->type->jacobian)
            rc = b->type->jacobian(b, jA, jB, jC, jD, err);
        else if (b->period > 0 || b->nd > 0)
            rc = gfst_block_fail(b, err, GFST_EUNSUP, "",
                                 "a discrete block cannot enter a continuous-time linearisation");
        else
            rc = numeric_jacobian(b, t, jA, jB, jC, jD, err);
        if (rc == GFST_OK) {
            for (int c = 0; c < bx; c++)
                for (int r = 0; r < bx; r++)
                    Ab[(REC(b)->x_off + r) + (size_t)nx * (REC(b)->x_off + c)] = jA[r + (size_t)bx * c];
            for (int c = 0; c < bx; c++)
                for (int r = 0; r < by; r++)
                    Cb[(REC(b)->y_off + r) + (size_t)nY * (REC(b)->x_off + c)] = jC[r + (size_t)by * c];
            /* Bb P and Db P: input column (k, q) of the block is signal src + q */
            int col = 0;
            for (int k = 0; k < b->nin; k++) {
                int src = (int)(d->blk[REC(b)->src_blk[k]]->y[REC(b)->src_port[k]] - d->sig);
                for (int q = 0; q < b->in[k].width; q++, col++) {
                    for (int r = 0; r < bx; r++)
                        BbP[(REC(b)->x_off + r) + (size_t)nx * (src + q)] += jB[r + (size_t)bx * col];
                    for (int r = 0; r < by; r++)
                        DbP[(REC(b)->y_off + r) + (size_t)nY * (src + q)] += jD[r + (size_t)by * col];
                }
            }
        }
        free(jA);
        free(jB);
        free(jC);
        free(jD);
    }
    if (rc)
        goto done;
    /* (I - Db P) Z = [Cb S] */
    for (size_t i = 0; i < (size_t)nY * nY; i++)
        DbP[i] = -DbP[i];
    for (int i = 0; i < nY; i++)
        DbP[i + (size_t)nY * i] += 1.0;
    if (nY > 0 && nr > 0) {
        lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, nY, nr, DbP, nY, piv, Cb, nY);
        if (info != 0) {
            rc = gfst_fail(err, info > 0 ? GFST_ESINGULAR : GFST_ELAPACK, "",
                           "the interconnection I - D P is singular (info %d)", (int)info);
            goto done;
        }
    }
    /* [A B] = [Ab 0] + Bb P Z */
    memcpy(*A, Ab, (size_t)nx * nx * sizeof(double));
    if (nx > 0 && nY > 0) {
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nx, nx, nY, 1.0, BbP, nx, Cb, nY, 1.0,
                    *A, nx);
        if (nw > 0)
            cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nx, nw, nY, 1.0, BbP, nx,
                        Cb + (size_t)nY * nx, nY, 0.0, *B, nx);
    }
    *Z = Cb;
    Cb = NULL;
done:
    if (rc) {
        free(*A);
        free(*B);
        *A = *B = NULL;
    }
    free(Ab);
    free(BbP);
    free(DbP);
    free(Cb);
    free(piv);
    return rc;
}

gfst_status gfst_diagram_linearize(gfst_diagram *d, int nin, const char *const *inputs, int nout,
                                   const char *const *outputs, gfst_lin *lin, gfst_err *err)
{
    if (!d || !lin)
        return gfst_fail(err, GFST_EARG, !d ? "d" : "lin", "gfst_diagram_linearize: %s must not be NULL",
                         !d ? "d" : "lin");
    if ((nin > 0 && !inputs) || (nout > 0 && !outputs))
        return gfst_fail(err, GFST_EARG, nin > 0 && !inputs ? "inputs" : "outputs",
                         "gfst_diagram_linearize: %s must not be NULL when its count is positive",
                         nin > 0 && !inputs ? "inputs" : "outputs");
    memset(lin, 0, sizeof *lin);
    double dt = d->dt > 0.0 ? d->dt : 1.0;
    int rc = gfst_diagram_compile(d, dt, 0, 1, err);
    if (rc)
        return rc;
    if ((rc = gfst_diagram_init_states(d, err)))
        return rc;
    double t = d->opts.t0;
    for (int i = 0; i < d->nblk; i++)
        d->blk[i]->hit = d->blk[i]->period > 0;
    gfst_eval_outputs(d, t);

    int nx = d->nx, nY = d->nsig;
    /* the chosen points */
    int np_in = 0, np_out = 0, cap_in = nin, cap_out = nout;
    if (nin == 0)
        for (int i = 0; i < d->nblk; i++)
            if (d->blk[i]->nin == 0 && d->blk[i]->nx == 0)
                cap_in += d->blk[i]->nout;
    if (nout == 0)
        for (int i = 0; i < d->nblk; i++)
            if (gfst_block_is_logger(d->blk[i]))
                cap_out++;
    point *pin = calloc((size_t)cap_in + 1, sizeof *pin), *pout = calloc((size_t)cap_out + 1, sizeof *pout);
    double *Z = NULL;
    lin->state_block = calloc((size_t)nx + 1, sizeof *lin->state_block);
    if (!pin || !pout || !lin->state_block) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    for (int k = 0; k < nin && rc == GFST_OK; k++)
        rc = signal_point(d, inputs[k], &pin[np_in++], err);
    for (int k = 0; k < nout && rc == GFST_OK; k++)
        rc = signal_point(d, outputs[k], &pout[np_out++], err);
    if (rc)
        goto done;
    if (nin == 0)
        for (int i = 0; i < d->nblk; i++) {
            gfst_block *b = d->blk[i];
            if (b->nin == 0 && b->nx == 0)
                for (int j = 0; j < b->nout; j++)
                    pin[np_in++] = (point){(int)(b->y[j] - d->sig), b->out[j].width};
        }
    if (nout == 0)
        for (int i = 0; i < d->nblk; i++) {
            gfst_block *b = d->blk[i];
            if (gfst_block_is_logger(b)) {
                const gfst_block *s = d->blk[REC(b)->src_blk[0]];
                pout[np_out++] = (point){(int)(s->y[REC(b)->src_port[0]] - d->sig), b->in[0].width};
            }
        }
    int nw = 0, nz = 0;
    for (int k = 0; k < np_in; k++)
        nw += pin[k].w;
    for (int k = 0; k < np_out; k++)
        nz += pout[k].w;
    for (int i = 0; i < d->nblk; i++)
        for (int q = 0; q < d->blk[i]->nx; q++)
            lin->state_block[REC(d->blk[i])->x_off + q] = i;
    lin->nx = nx;
    lin->nu = nw;
    lin->ny = nz;
    lin->C = calloc((size_t)nz * nx + 1, sizeof(double));
    lin->D = calloc((size_t)nz * nw + 1, sizeof(double));
    if (!lin->C || !lin->D) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    if ((rc = lin_assemble(d, t, NULL, np_in, pin, &lin->A, &lin->B, &Z, err)))
        goto done;
    /* [C D] = T Z */
    for (int r = 0, k = 0; k < np_out; k++)
        for (int q = 0; q < pout[k].w; q++, r++) {
            for (int c = 0; c < nx; c++)
                lin->C[r + (size_t)nz * c] = Z[(pout[k].off + q) + (size_t)nY * c];
            for (int c = 0; c < nw; c++)
                lin->D[r + (size_t)nz * c] = Z[(pout[k].off + q) + (size_t)nY * (nx + c)];
        }
done:
    if (rc)
        gfst_lin_free(lin);
    free(pin);
    free(pout);
    free(Z);
    d->started = 0;
    return rc;
}

/* ---------------------------------------------------------------- fused stages */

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
 * loop's solve, the fused product) adds FUSE_CALL_COST.  Measured on
 * bench/bench_blocks.m (118 states, fused sparse and block by block within
 * 20 %) and bench/bench_loop.m (33 states, fused dense 1.7 times faster). */
#define FUSE_CALL_COST 16

static long product_cost(long nnz, long r, long c)
{
    long dense = (r * c + 2) / 3;
    return nnz < dense ? nnz : dense;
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
    point *pin = calloc((size_t)d->nsig + 1, sizeof *pin);
    double *A = NULL, *B = NULL, *Z = NULL;
    if (!src || !lti || !seen || !pin) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    for (int changed = 1; changed;) {
        changed = 0;
        for (int i = 0; i < nb; i++) {
            gfst_block *b = d->blk[i];
            if (src[i] || b->nx > 0 || gfst_block_is_logger(b))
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
        if (src[i] || gfst_block_is_logger(b))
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
            pin[np++] = (point){off, b->in[k].width};
            nw += b->in[k].width;
        }
    }
    long cost_blk = 0;
    if ((rc = blocks_cost(d, lti, &cost_blk, err)) != GFST_OK)
        goto done;
    int nthr = gfst_blas_threads_one();
    rc = lin_assemble(d, d->opts.t0, lti, np, pin, &A, &B, &Z, err);
    gfst_blas_threads_restore(nthr);
    if (rc)
        goto done;
    int nx = d->nx, ns = 0, K = nx + nw;
    long nnz = count_nnz(A, (size_t)nx * nx) + count_nnz(B, (size_t)nx * nw);
    long cost_fused = product_cost(nnz, nx, K) + FUSE_CALL_COST;
    d->fuse_cost[0] = cost_blk;
    d->fuse_cost[1] = cost_fused;
    if (d->opts.fuse == GFST_FUSE_AUTO && cost_fused >= cost_blk)
        goto done;   /* the blocks are cheaper */
    int sparse = nnz < ((long)nx * K + 2) / 3;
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
