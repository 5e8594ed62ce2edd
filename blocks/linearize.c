/* Linearisation of a diagram at its initial point (gfst_diagram_linearise):
 * compile, evaluate the outputs once, then the closed loop of assemble.c
 * between the chosen signals. */
#include "engine_internal.h"

#include <stdlib.h>
#include <string.h>

/* Resolve "blk.port" to a signal: an output port, or the signal driving an input port. */
static gfst_status signal_point(const gfst_diagram *d, const char *spec, gfst_point *p, gfst_err *err)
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

void gfst_diagram_lin_free(gfst_lin *lin)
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

gfst_status gfst_diagram_linearise(gfst_diagram *d, int nin, const char *const *inputs, int nout,
                                   const char *const *outputs, gfst_lin *lin, gfst_err *err)
{
    if (!d || !lin)
        return gfst_fail(err, GFST_EARG, !d ? "d" : "lin", "gfst_diagram_linearise: %s must not be NULL",
                         !d ? "d" : "lin");
    if ((nin > 0 && !inputs) || (nout > 0 && !outputs))
        return gfst_fail(err, GFST_EARG, nin > 0 && !inputs ? "inputs" : "outputs",
                         "gfst_diagram_linearise: %s must not be NULL when its count is positive",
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
    if ((rc = gfst_alg_check(d, err)))
        return rc;

    int nx = d->nx, nY = d->nsig;
    /* the chosen points */
    int np_in = 0, np_out = 0, cap_in = nin, cap_out = nout;
    if (nin == 0)
        for (int i = 0; i < d->nblk; i++)
            if (d->blk[i]->nin == 0 && d->blk[i]->nx == 0)
                cap_in += d->blk[i]->nout;
    if (nout == 0)
        for (int i = 0; i < d->nblk; i++)
            if (gfst_is_logger(d->blk[i]))
                cap_out++;
    gfst_point *pin = calloc((size_t)cap_in + 1, sizeof *pin), *pout = calloc((size_t)cap_out + 1, sizeof *pout);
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
                    pin[np_in++] = (gfst_point){(int)(b->y[j] - d->sig), b->out[j].width};
        }
    if (nout == 0)
        for (int i = 0; i < d->nblk; i++) {
            gfst_block *b = d->blk[i];
            if (gfst_is_logger(b)) {
                const gfst_block *s = d->blk[REC(b)->src_blk[0]];
                pout[np_out++] = (gfst_point){(int)(s->y[REC(b)->src_port[0]] - d->sig), b->in[0].width};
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
    if ((rc = gfst_lin_assemble(d, t, NULL, np_in, pin, &lin->A, &lin->B, &Z, err)))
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
        gfst_diagram_lin_free(lin);
    free(pin);
    free(pout);
    free(Z);
    d->started = 0;
    return rc;
}
