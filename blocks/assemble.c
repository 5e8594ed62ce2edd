/* The blocks' Jacobians closed over the diagram's wiring, for the
 * linearisation (linearize.c) and the fused stages (fuse.c).
 *
 * Blocks, stacked: x' = Ab x + Bb U, Y = Cb x + Db U; wiring U = P (Y + S w)
 * with w additive perturbations of the chosen signals and z = T (Y + S w) the
 * measured ones.  With G = (I - Db P)^-1 (invertible when there is no algebraic
 * loop: Db P is nilpotent),  Y + S w = G (Cb x + S w), hence
 *   A = Ab + Bb P G Cb,  B = Bb P G S,  C = T G Cb,  D = T G S. */
#include "engine_internal.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* Central differences of outputs and derivatives in x and u.  An input is
 * perturbed where it is (a state-space block reads the signals it cached at
 * init), unless it shares its signal with an earlier input of the block or is
 * its own output: that one reads a private copy, so that one input moves at a
 * time and outputs() cannot overwrite the perturbation. */
gfst_status gfst_numeric_jacobian(gfst_block *b, double t, double *A, double *B, double *C,
                                  double *D, gfst_err *err)
{
    int nx = b->nx, nu = REC(b)->nu_tot, ny = REC(b)->ny_tot;
    size_t nwork = (size_t)nu + 3 * (size_t)ny + 2 * (size_t)nx + 1;
    double *w = calloc(nwork, sizeof *w);
    const double **usave = malloc(((size_t)b->nin + 1) * sizeof *usave);
    double **uat = malloc(((size_t)nu + 1) * sizeof *uat);   /* where input entry j lives */
    if (!w || !usave || !uat) {
        free(w);
        free(usave);
        free(uat);
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    }
    double *ub = w, *yp = ub + nu, *ym = yp + ny, *fp = ym + ny, *fm = fp + nx, *y0 = fm + nx;
    double *ybase = b->nout ? b->y[0] : NULL;   /* outputs are contiguous */
    if (ny)
        memcpy(y0, ybase, (size_t)ny * sizeof *y0);
    int off = 0;
    for (int k = 0; k < b->nin; k++) {
        int wk = b->in[k].width;
        int shared = ny && ybase < b->u[k] + wk && b->u[k] < ybase + ny;   /* its own output */
        usave[k] = b->u[k];
        for (int m = 0; m < k && !shared; m++)
            shared = usave[m] < b->u[k] + wk && b->u[k] < usave[m] + b->in[m].width;
        if (shared) {
            memcpy(ub + off, b->u[k], (size_t)wk * sizeof *ub);
            b->u[k] = ub + off;
        }
        for (int q = 0; q < wk; q++)
            uat[off + q] = (double *)(uintptr_t)(b->u[k] + q);   /* a signal of d->sig */
        off += wk;
    }
    int hold = b->hit;
    b->hit = 1;
    for (int j = 0; j < nx + nu; j++) {
        double *v = j < nx ? &b->x[j] : uat[j - nx];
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
    free(w);
    free(usave);
    free(uat);
    return GFST_OK;
}

/* The blocks' Jacobians stacked and closed (header comment) at time t: blocks
 * where use[i] (use NULL: all but pure sources and sinks), perturbations w at
 * the points pin.  Allocates *A (nx x nx), *B (nx x nw) and *Z = G [Cb S]
 * (nsig x (nx + nw)), the signals' sensitivities to x and w (the signals of
 * blocks left out are 0, unless they are points). */
gfst_status gfst_lin_assemble(gfst_diagram *d, double t, const unsigned char *use, int np_in,
                              const gfst_point *pin, double **A, double **B, double **Z,
                              gfst_err *err)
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
            rc = gfst_numeric_jacobian(b, t, jA, jB, jC, jD, err);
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
