/* The block kit (layer 1 of blocks/, see block_kit.h): parameter access, ports,
 * errors naming the block, the step's matrix-vector product, configure helpers. */
#include "block_kit.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "nonnull_internal.h"

gfst_status gfst_block_fail(const gfst_block *b, gfst_err *err, int code, const char *param,
                            const char *fmt, ...)
{
    char msg[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    char arg[48];
    if (param && param[0])
        snprintf(arg, sizeof arg, "%.20s.%.20s", b->name, param);
    else
        snprintf(arg, sizeof arg, "%s", b->name);
    return gfst_fail(err, code, arg, "block '%s' (%s): %s", b->name,
                     b->type ? b->type->name : "?", msg);
}

const gfst_param *gfst_block_param(const gfst_block *b, const char *name)
{
    for (int i = 0; i < b->nparam; i++)
        if (strcmp(b->param[i].name, name) == 0)
            return &b->param[i];
    return NULL;
}

gfst_status gfst_block_param_num(const gfst_block *b, const char *name, int *rows, int *cols,
                                 const double **val, gfst_err *err)
{
    GFST_NONNULL(err, b, name, rows, cols, val);
    const gfst_param *p = gfst_block_param(b, name);
    *rows = 0;
    *cols = 0;
    *val = NULL;
    if (!p)
        return GFST_OK;
    if (p->str)
        return gfst_block_fail(b, err, GFST_EARG, name, "%s must be numeric, not a string", name);
    *rows = p->rows;
    *cols = p->cols;
    *val = p->val;
    return GFST_OK;
}

gfst_status gfst_block_param_scalar(const gfst_block *b, const char *name, double def, double *v,
                                    gfst_err *err)
{
    GFST_NONNULL(err, b, name, v);
    int r, c;
    const double *x;
    int rc = gfst_block_param_num(b, name, &r, &c, &x, err);
    if (rc)
        return rc;
    if (!x && r * c == 0 && !gfst_block_param(b, name)) {
        *v = def;
        return GFST_OK;
    }
    if (r * c != 1)
        return gfst_block_fail(b, err, GFST_ESIZE, name, "%s must be a scalar (it is %d x %d)",
                               name, r, c);
    *v = x[0];
    return GFST_OK;
}

#if defined(__GNUC__) && !defined(__clang__)   /* clang 14 emits no clone resolver */
__attribute__((target_clones("avx2", "default")))
#endif
void gfst_matvec(int r, int c, const double *restrict A, int lda, const double *restrict x, int add,
                 double *restrict y)
{
    if (!add)
        for (int i = 0; i < r; i++)
            y[i] = 0.0;
    /* four columns per pass: y is read and written once per four products */
    int j = 0;
    for (; j + 4 <= c; j += 4) {
        const double *a0 = A + (size_t)lda * j, *a1 = a0 + lda, *a2 = a1 + lda, *a3 = a2 + lda;
        double x0 = x[j], x1 = x[j + 1], x2 = x[j + 2], x3 = x[j + 3];
        for (int i = 0; i < r; i++)
            y[i] += (a0[i] * x0 + a1[i] * x1) + (a2[i] * x2 + a3[i] * x3);
    }
    for (; j < c; j++) {
        const double *a = A + (size_t)lda * j;
        double v = x[j];
        for (int i = 0; i < r; i++)
            y[i] += a[i] * v;
    }
}

void gfst_block_widths(const gfst_block *b, int *nu, int *ny)
{
    int su = 0, sy = 0;
    for (int k = 0; k < b->nin; k++)
        su += b->in[k].width;
    for (int j = 0; j < b->nout; j++)
        sy += b->out[j].width;
    *nu = su;
    *ny = sy;
}

void gfst_kit_free_ports(gfst_block *b)
{
    free(b->in);
    free(b->out);
    free(b->feedthrough);
    free(b->u);
    free(b->y);
    b->in = b->out = NULL;
    b->feedthrough = NULL;
    b->u = NULL;
    b->y = NULL;
    b->nin = b->nout = 0;
}

gfst_status gfst_block_ports(gfst_block *b, int nin, int nout, gfst_err *err)
{
    GFST_NONNULL(err, b);
    gfst_kit_free_ports(b);
    if (nin < 0 || nout < 0)
        return gfst_block_fail(b, err, GFST_EARG, "", "negative port count");
    size_t ni = (size_t)nin + 1, no = (size_t)nout + 1;
    b->in = calloc(ni, sizeof *b->in);
    b->out = calloc(no, sizeof *b->out);
    b->feedthrough = calloc(ni, 1);
    b->u = calloc(ni, sizeof *b->u);
    b->y = calloc(no, sizeof *b->y);
    if (!b->in || !b->out || !b->feedthrough || !b->u || !b->y) {
        gfst_kit_free_ports(b);
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    }
    b->nin = nin;
    b->nout = nout;
    for (int i = 0; i < nin; i++) {
        snprintf(b->in[i].name, GFST_NAME_MAX, "in%d", i + 1);
        b->in[i].width = GFST_INHERIT;
    }
    for (int j = 0; j < nout; j++) {
        snprintf(b->out[j].name, GFST_NAME_MAX, "out%d", j + 1);
        b->out[j].width = GFST_INHERIT;
    }
    return GFST_OK;
}

/* ---------------------------------------------------------------- configure helpers */

void *gfst_kit_data(gfst_block *b, size_t size, gfst_err *err)
{
    void *p = calloc(1, size ? size : 1);
    if (!p) {
        gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
        return NULL;
    }
    b->data = p;
    return p;
}

void gfst_kit_port(gfst_port *p, const char *name, int width)
{
    snprintf(p->name, GFST_NAME_MAX, "%s", name);
    p->width = width;
}

gfst_status gfst_kit_siso(gfst_block *b, int feedthrough, gfst_err *err)
{
    gfst_status rc = gfst_block_ports(b, 1, 1, err);
    if (rc)
        return rc;
    b->feedthrough[0] = (unsigned char)(feedthrough != 0);
    gfst_kit_port(&b->in[0], "u", GFST_INHERIT);
    gfst_kit_port(&b->out[0], "y", GFST_INHERIT);
    return GFST_OK;
}

gfst_status gfst_kit_need(gfst_block *b, const char *name, int rows, int cols, const double **v,
                          int *r, int *c, gfst_err *err)
{
    int rc = gfst_block_param_num(b, name, r, c, v, err);
    if (rc)
        return rc;
    if (!*v)
        return gfst_block_fail(b, err, GFST_EARG, name, "%s must be given", name);
    if ((rows >= 0 && *r != rows) || (cols >= 0 && *c != cols))
        return gfst_block_fail(b, err, GFST_ESIZE, name, "%s must be %d x %d (it is %d x %d)", name,
                               rows >= 0 ? rows : *r, cols >= 0 ? cols : *c, *r, *c);
    return GFST_OK;
}

gfst_status gfst_kit_need_vec(gfst_block *b, const char *name, int n, const double **v,
                              gfst_err *err)
{
    int r, c;
    int rc = gfst_kit_need(b, name, -1, -1, v, &r, &c, err);
    if (rc == GFST_OK && r * c != n)
        rc = gfst_block_fail(b, err, GFST_ESIZE, name, "%s must have %d entries (it has %d)", name, n,
                             r * c);
    return rc;
}

gfst_status gfst_kit_identity_jacobian(gfst_block *b, double *A, double *B, double *C, double *D,
                                       gfst_err *err)
{
    (void)A;
    (void)B;
    (void)C;
    (void)err;
    int nu, ny;
    gfst_block_widths(b, &nu, &ny);
    for (int i = 0; i < ny && i < nu; i++)
        D[i + (size_t)ny * i] = 1.0;
    return GFST_OK;
}

long gfst_kit_drop_rounding(int rows, int ca, double *A, int lda, int cb, double *B, int ldb)
{
    long dropped = 0;
    for (int i = 0; i < rows; i++) {
        double big = 0.0;
        for (int j = 0; j < ca; j++)
            big = fmax(big, fabs(A[i + (size_t)lda * j]));
        for (int j = 0; j < cb; j++)
            big = fmax(big, fabs(B[i + (size_t)ldb * j]));
        double tol = GFST_KIT_ZERO_REL * big;
        for (int j = 0; j < ca; j++) {
            double *v = &A[i + (size_t)lda * j];
            if (*v != 0.0 && fabs(*v) <= tol) {
                *v = 0.0;
                dropped++;
            }
        }
        for (int j = 0; j < cb; j++) {
            double *v = &B[i + (size_t)ldb * j];
            if (*v != 0.0 && fabs(*v) <= tol) {
                *v = 0.0;
                dropped++;
            }
        }
    }
    return dropped;
}
