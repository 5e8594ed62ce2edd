/* State-space core and the linear dynamic blocks built on it: continuous and
 * discrete state space, transfer functions (SISO and MIMO), zero-order hold. */
#include "block_kit.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nonnull_internal.h"

/* x' (or x[k+1]) = A x + B u, y = C x + D u, stored as M = [A B; C D] so one
 * gather of z = [x; u] serves both products.  Sparse M (companion forms,
 * block-diagonal modal models) is kept in compressed rows. */
typedef struct ss_core {
    int nx, nu, ny, discrete, sparse;
    /* SISO observable companion form (A nonzero only in column 1 and on a constant
     * superdiagonal, C = [c 0 ... 0]), the shape of every transfer-function
     * channel: 3 multiply-adds per state, no index arrays. */
    int companion;
    double sup, c1, d1;
    double *M;        /* (nx+ny) x (nx+nu), column-major */
    int *rowptr, *col;
    double *val;
    const double **src;   /* per nonzero: the x or u entry it multiplies (set at init) */
    /* dense M in bands of rows with one span of nonzero columns (the identity and
     * Phi_m rows of a modal model touch a few columns only) */
    int nband;
    int *band;            /* per band: first row, rows, first column, columns */
    double *x0, *z, *xn;
} ss_core;

static void ss_free(ss_core *s)
{
    if (!s)
        return;
    free(s->M);
    free(s->rowptr);
    free(s->col);
    free(s->val);
    free(s->src);
    free(s->band);
    free(s->x0);
    free(s->z);
    free(s->xn);
}

void gfst_block_ss_terminate(gfst_block *b)
{
    ss_free(b->data);
}

/* Bands of consecutive rows of M that share one span of nonzero columns; a row
 * joins the band above when the wider span costs fewer products than a band of
 * its own (plus a call's worth, ~16).  Bands never cross row nx (the derivative
 * and the output products are separate calls). */
static gfst_status ss_bands(ss_core *s)
{
    int R = s->nx + s->ny, K = s->nx + s->nu, nb = 0;
    s->band = calloc(4 * (size_t)R + 4, sizeof *s->band);
    if (!s->band)
        return GFST_ENOMEM;
    for (int i = 0; i < R; i++) {
        int lo = 0, nc = 0;   /* this row's span (nc = 0: a zero row) */
        for (int j = 0; j < K; j++)
            if (s->M[i + (size_t)R * j] != 0.0) {
                if (nc == 0)
                    lo = j;
                nc = j - lo + 1;
            }
        int *cur = s->band + 4 * (nb - 1);
        if (nb > 0 && i != s->nx) {
            int mlo = lo, mnc = nc;
            if (cur[3] > 0 && nc > 0) {
                int hi = lo + nc > cur[2] + cur[3] ? lo + nc : cur[2] + cur[3];
                mlo = lo < cur[2] ? lo : cur[2];
                mnc = hi - mlo;
            } else if (cur[3] > 0) {
                mlo = cur[2];
                mnc = cur[3];
            }
            long merged = (long)(cur[1] + 1) * mnc, apart = (long)cur[1] * cur[3] + nc + 16;
            if (merged <= apart) {
                cur[1]++;
                cur[2] = mlo;
                cur[3] = mnc;
                continue;
            }
        }
        int *nw = s->band + 4 * nb++;
        nw[0] = i;
        nw[1] = 1;
        nw[2] = lo;
        nw[3] = nc;
    }
    s->nband = nb;
    return GFST_OK;
}

gfst_status gfst_block_ss_set(gfst_block *b, int nx, int nu, int ny, const double *A,
                              const double *B, const double *C, const double *D,
                              const double *x0, int discrete, gfst_err *err)
{
    GFST_NONNULL(err, b);
    if (nx < 0 || nu < 0 || ny < 0)
        return gfst_block_fail(b, err, GFST_ESIZE, "", "negative state-space dimension");
    if (b->data) {
        ss_free(b->data);
        free(b->data);
        b->data = NULL;
    }
    ss_core *s = calloc(1, sizeof *s);
    if (!s)
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    b->data = s;
    s->nx = nx;
    s->nu = nu;
    s->ny = ny;
    s->discrete = discrete;
    int R = nx + ny, K = nx + nu;
    s->M = calloc((size_t)R * K + 1, sizeof *s->M);
    s->x0 = calloc((size_t)nx + 1, sizeof *s->x0);
    s->z = calloc((size_t)K + 1, sizeof *s->z);
    s->xn = calloc((size_t)nx + 1, sizeof *s->xn);
    if (!s->M || !s->x0 || !s->z || !s->xn)
        return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    for (int j = 0; j < K; j++)
        for (int i = 0; i < R; i++) {
            double v = 0.0;
            if (i < nx && j < nx)
                v = A ? A[i + (size_t)nx * j] : 0.0;
            else if (i < nx)
                v = B ? B[i + (size_t)nx * (j - nx)] : 0.0;
            else if (j < nx)
                v = C ? C[(i - nx) + (size_t)ny * j] : 0.0;
            else
                v = D ? D[(i - nx) + (size_t)ny * (j - nx)] : 0.0;
            if (!isfinite(v))
                return gfst_block_fail(b, err, GFST_ENONFINITE, "", "state-space matrices must be finite");
            s->M[i + (size_t)R * j] = v;
        }
    /* rounding of exact zeros is zero: feedthrough, sparsity and bands are
     * decided on the cleaned rows, and the products use them too */
    gfst_kit_drop_rounding(R, K, s->M, R, 0, NULL, 0);
    int feed = 0;
    for (int j = nx; j < K; j++)
        for (int i = nx; i < R; i++)
            feed |= s->M[i + (size_t)R * j] != 0.0;
    if (x0)
        memcpy(s->x0, x0, (size_t)nx * sizeof *x0);
    gfst_status rc0;
    size_t nnz = 0;
    for (size_t i = 0; i < (size_t)R * K; i++)
        nnz += s->M[i] != 0.0;
    /* Dense products (gfst_matvec: loops when small, BLAS when large) win
     * unless most entries are zero (measured in bench/bench_blocks.m). */
    if (R > 0 && K > 0 && nnz <= (size_t)R * K / 3) {
        s->sparse = 1;
        s->rowptr = calloc((size_t)R + 1, sizeof *s->rowptr);
        s->col = calloc(nnz + 1, sizeof *s->col);
        s->val = calloc(nnz + 1, sizeof *s->val);
        s->src = calloc(nnz + 1, sizeof *s->src);
        if (!s->rowptr || !s->col || !s->val || !s->src)
            return gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
        int p = 0;
        for (int i = 0; i < R; i++) {
            s->rowptr[i] = p;
            for (int j = 0; j < K; j++) {
                double v = s->M[i + (size_t)R * j];
                if (v != 0.0) {
                    s->col[p] = j;
                    s->val[p++] = v;
                }
            }
        }
        s->rowptr[R] = p;
    }
    if (!s->sparse && (rc0 = ss_bands(s)) != GFST_OK)
        return gfst_fail(err, rc0, b->name, "out of memory");
    if (nx > 1 && nu == 1 && ny == 1) {
        int ok = 1;
        double sup = s->M[0 + (size_t)R * 1];
        for (int j = 1; j < nx && ok; j++)
            for (int i = 0; i < nx && ok; i++) {
                double v = s->M[i + (size_t)R * j];
                ok = (i == j - 1) ? v == sup : v == 0.0;
            }
        for (int j = 1; j < nx && ok; j++)
            ok = s->M[nx + (size_t)R * j] == 0.0;
        if (ok) {
            s->companion = 1;
            s->sup = sup;
            s->c1 = s->M[nx];
            s->d1 = s->M[nx + (size_t)R * nx];
        }
    }
    int rc = gfst_block_ports(b, nu > 0 ? 1 : 0, ny > 0 ? 1 : 0, err);
    if (rc)
        return rc;
    if (nu > 0) {
        gfst_kit_port(&b->in[0], "u", nu);
        b->feedthrough[0] = (unsigned char)feed;
    }
    if (ny > 0) {
        gfst_kit_port(&b->out[0], "y", ny);
    }
    if (discrete)
        b->nd = nx;
    else
        b->nx = nx;
    return GFST_OK;
}

gfst_status gfst_block_ss_init(gfst_block *b, gfst_err *err)
{
    GFST_NONNULL(err, b);
    (void)err;
    ss_core *s = b->data;
    double *x = s->discrete ? b->xd : b->x;
    memcpy(x, s->x0, (size_t)s->nx * sizeof *s->x0);
    /* the state and input arrays stay put during a run: point at them directly */
    if (s->sparse)
        for (int p = 0; p < s->rowptr[s->nx + s->ny]; p++)
            s->src[p] = s->col[p] < s->nx ? x + s->col[p] : b->u[0] + (s->col[p] - s->nx);
    return GFST_OK;
}

/* out = M(r0 : r0+nr-1, :) * z */
static void ss_rows(const ss_core *s, int r0, int nr, double *out)
{
    int R = s->nx + s->ny;
    if (nr == 0)
        return;
    if (s->sparse) {
        const int *rp = s->rowptr + r0;
        const double *v = s->val;
        const double *const *src = s->src;
        for (int i = 0; i < nr; i++) {
            double acc = 0.0;
            for (int p = rp[i]; p < rp[i + 1]; p++)
                acc += v[p] * *src[p];
            out[i] = acc;
        }
    } else {
        for (int k = 0; k < s->nband; k++) {
            const int *bd = s->band + 4 * k;
            if (bd[0] < r0 || bd[0] >= r0 + nr)
                continue;   /* bands start and end inside [0, nx) or [nx, R) */
            double *o = out + (bd[0] - r0);
            if (bd[3] == 0)
                memset(o, 0, (size_t)bd[1] * sizeof *o);
            else
                gfst_matvec(bd[1], bd[3], s->M + bd[0] + (size_t)R * bd[2], R, s->z + bd[2], 0, o);
        }
    }
}

static void ss_gather(gfst_block *b, ss_core *s)
{
    if (s->sparse)
        return;
    const double *x = s->discrete ? b->xd : b->x;
    memcpy(s->z, x, (size_t)s->nx * sizeof *x);
    if (s->nu > 0)
        memcpy(s->z + s->nx, b->u[0], (size_t)s->nu * sizeof *x);
}

void gfst_block_ss_outputs(gfst_block *b, double t)
{
    (void)t;
    ss_core *s = b->data;
    if (s->ny == 0)
        return;
    if (s->companion) {
        const double *x = s->discrete ? b->xd : b->x;
        b->y[0][0] = s->c1 * x[0] + s->d1 * b->u[0][0];
        return;
    }
    ss_gather(b, s);
    ss_rows(s, s->nx, s->ny, b->y[0]);
}

static void companion_rows(const ss_core *s, const double *x, double u, double *out)
{
    int n = s->nx, R = s->nx + s->ny;
    const double *a = s->M, *bb = s->M + (size_t)R * n;   /* column 1 of A; B */
    for (int i = 0; i < n - 1; i++)
        out[i] = a[i] * x[0] + s->sup * x[i + 1] + bb[i] * u;
    out[n - 1] = a[n - 1] * x[0] + bb[n - 1] * u;
}

void gfst_block_ss_derivatives(gfst_block *b, double t, double *dx)
{
    (void)t;
    ss_core *s = b->data;
    if (s->companion) {
        companion_rows(s, b->x, b->u[0][0], dx);
        return;
    }
    ss_gather(b, s);
    ss_rows(s, 0, s->nx, dx);
}

void gfst_block_ss_update(gfst_block *b, double t)
{
    (void)t;
    ss_core *s = b->data;
    if (s->companion) {
        companion_rows(s, b->xd, b->u[0][0], s->xn);
        memcpy(b->xd, s->xn, (size_t)s->nx * sizeof *s->xn);
        return;
    }
    ss_gather(b, s);
    ss_rows(s, 0, s->nx, s->xn);
    memcpy(b->xd, s->xn, (size_t)s->nx * sizeof *s->xn);
}

gfst_status gfst_block_ss_jacobian(gfst_block *b, double *A, double *B, double *C, double *D,
                                   gfst_err *err)
{
    GFST_NONNULL(err, b);
    ss_core *s = b->data;
    if (s->discrete)
        return gfst_block_fail(b, err, GFST_EUNSUP, "",
                               "discrete states cannot enter a continuous-time linearisation");
    int R = s->nx + s->ny, nx = s->nx, nu = s->nu, ny = s->ny;
    for (int j = 0; j < nx + nu; j++)
        for (int i = 0; i < R; i++) {
            double v = s->M[i + (size_t)R * j];
            if (i < nx && j < nx)
                A[i + (size_t)nx * j] = v;
            else if (i < nx)
                B[i + (size_t)nx * (j - nx)] = v;
            else if (j < nx)
                C[(i - nx) + (size_t)ny * j] = v;
            else
                D[(i - nx) + (size_t)ny * (j - nx)] = v;
        }
    return GFST_OK;
}

/* ------------------------------------------------------------ state_space */

static gfst_status ss_from_params(gfst_block *b, int discrete, gfst_err *err)
{
    int ra, ca, rb, cb, rc_, cc, rd, cd, r0, c0, rc;
    const double *A, *B, *C, *D, *x0;
    if ((rc = gfst_block_param_num(b, "A", &ra, &ca, &A, err)) ||
        (rc = gfst_block_param_num(b, "B", &rb, &cb, &B, err)) ||
        (rc = gfst_block_param_num(b, "C", &rc_, &cc, &C, err)) ||
        (rc = gfst_block_param_num(b, "D", &rd, &cd, &D, err)) ||
        (rc = gfst_block_param_num(b, "x0", &r0, &c0, &x0, err)))
        return rc;
    if (ra != ca)
        return gfst_block_fail(b, err, GFST_ESIZE, "A", "A must be square (it is %d x %d)", ra, ca);
    int nx = ra;
    int nu = (nx > 0 && rb * cb > 0) ? cb : cd;
    int ny = (nx > 0 && rc_ * cc > 0) ? rc_ : rd;
    if (nx > 0 && rb * cb > 0 && rb != nx)
        return gfst_block_fail(b, err, GFST_ESIZE, "B", "B must have %d rows like A (it is %d x %d)",
                               nx, rb, cb);
    if (nx > 0 && rc_ * cc > 0 && cc != nx)
        return gfst_block_fail(b, err, GFST_ESIZE, "C", "C must have %d columns like A (it is %d x %d)",
                               nx, rc_, cc);
    if (rd * cd > 0 && (rd != ny || cd != nu))
        return gfst_block_fail(b, err, GFST_ESIZE, "D", "D must be %d x %d (it is %d x %d)", ny, nu,
                               rd, cd);
    if (r0 * c0 > 0 && r0 * c0 != nx)
        return gfst_block_fail(b, err, GFST_ESIZE, "x0", "x0 must have %d entries (it has %d)", nx,
                               r0 * c0);
    if (nu == 0 && ny == 0 && nx == 0)
        return gfst_block_fail(b, err, GFST_ESIZE, "A", "give A, B, C or D");
    if (nx > 0 && ny == 0 && nu == 0)
        return gfst_block_fail(b, err, GFST_ESIZE, "C", "a state space needs an input (B) or an output (C)");
    return gfst_block_ss_set(b, nx, nu, ny, A, (rb * cb > 0) ? B : NULL, (rc_ * cc > 0) ? C : NULL,
                             (rd * cd > 0) ? D : NULL, (r0 * c0 > 0) ? x0 : NULL, discrete, err);
}

static gfst_status discrete_sample_time(gfst_block *b, int required, gfst_err *err)
{
    double st;
    int rc = gfst_block_param_scalar(b, "sample_time", 0.0, &st, err);
    if (rc)
        return rc;
    if (st < 0.0 || (required && !(st > 0.0)))
        return gfst_block_fail(b, err, GFST_EARG, "sample_time", "sample_time must be positive");
    b->sample_time = st;
    if (st == 0.0)
        b->period = 1;   /* default: the base step */
    return GFST_OK;
}

static gfst_status state_space_configure(gfst_block *b, gfst_err *err)
{
    return ss_from_params(b, 0, err);
}

static gfst_status dss_configure(gfst_block *b, gfst_err *err)
{
    gfst_status rc = ss_from_params(b, 1, err);
    return rc ? rc : discrete_sample_time(b, 0, err);
}

static const char *const ss_params[] = {"A", "B", "C", "D", "x0", NULL};
static const char *const dss_params[] = {"A", "B", "C", "D", "x0", "sample_time", NULL};

const gfst_block_type gfst_type_state_space = {
    .name = "state_space", .params = ss_params, .configure = state_space_configure,
    .init = gfst_block_ss_init, .outputs = gfst_block_ss_outputs,
    .derivatives = gfst_block_ss_derivatives, .terminate = gfst_block_ss_terminate,
    .jacobian = gfst_block_ss_jacobian, .lti = 1,
};

const gfst_block_type gfst_type_discrete_state_space = {
    .name = "discrete_state_space", .params = dss_params, .configure = dss_configure,
    .init = gfst_block_ss_init, .outputs = gfst_block_ss_outputs,
    .update = gfst_block_ss_update, .terminate = gfst_block_ss_terminate,
    .jacobian = gfst_block_ss_jacobian,
};

/* ------------------------------------------------------- transfer functions */

static int strip(int n, const double *p, const double **out)
{
    int k = 0;
    while (k < n && p[k] == 0.0)
        k++;
    *out = p + k;
    return n - k;
}

gfst_status gfst_block_tf_realise(int nnum, const double *num, int nden, const double *den, int *order,
                            double *A, double *B, double *C, double *D, gfst_err *err)
{
    GFST_NONNULL(err, num, den, order, D);
    const double *a, *bn;
    int na = strip(nden, den, &a), nb = strip(nnum, num, &bn);
    if (na == 0)
        return gfst_fail(err, GFST_EARG, "den", "the denominator must not be zero");
    if (nb > na)
        return gfst_fail(err, GFST_EARG, "num",
                         "the transfer function must be proper (numerator degree %d > denominator degree %d)",
                         nb - 1, na - 1);
    int n = nb == 0 ? 0 : na - 1;
    *order = n;
    if (n == 0) {
        D[0] = nb ? bn[0] / a[0] : 0.0;
        return GFST_OK;
    }
    /* Observable canonical form of (b0 s^n + ... + bn) / (s^n + a1 s^(n-1) + ... + an):
     * x1' = -a1 x1 + x2 + (b1 - a1 b0) u, ..., xn' = -an x1 + (bn - an b0) u, y = x1 + b0 u. */
    double a0 = a[0];
    double b0 = (nb == n + 1) ? bn[0] / a0 : 0.0;
    memset(A, 0, (size_t)n * n * sizeof *A);
    memset(C, 0, (size_t)n * sizeof *C);
    for (int i = 0; i < n; i++) {
        double ai = a[i + 1] / a0;
        int kb = i + 1 - (n + 1 - nb);   /* index into bn of coefficient b_(i+1) */
        double bi = kb >= 0 ? bn[kb] / a0 : 0.0;
        A[i] = -ai;
        if (i + 1 < n)
            A[i + (size_t)n * (i + 1)] = 1.0;
        B[i] = bi - ai * b0;
    }
    C[0] = 1.0;
    D[0] = b0;
    /* Balance: x_i -> x_i / w0^(i-1) with w0 a power of two near the root size
     * (max |a_i|^(1/i)), so every entry is O(w0) instead of up to w0^n; exact in
     * floating point, and it leaves the transfer function unchanged. */
    double w0 = 0.0;
    for (int i = 1; i <= n; i++)
        w0 = fmax(w0, pow(fabs(a[i] / a0), 1.0 / i));
    if (w0 > 0.0 && isfinite(w0)) {
        int ex;
        frexp(w0, &ex);
        double t = ldexp(1.0, ex - 1), ti = 1.0;   /* ti = t^(i) for row i */
        for (int i = 0; i < n; i++, ti /= t) {
            A[i] *= ti;                              /* column 1: t_i / t_1 */
            if (i + 1 < n)
                A[i + (size_t)n * (i + 1)] = t;      /* t_i / t_(i+1) */
            B[i] *= ti;
        }
    }
    return GFST_OK;
}

/* num: one row per channel (channel i + ny*j feeds output i from input j),
 * den: one row, or one per channel.  Channels are realised one by one and
 * placed block-diagonally.  For a discrete (filter-style) tf the rows are padded
 * on the right, which turns them into polynomials in z of one degree. */
static gfst_status tf_configure_common(gfst_block *b, int discrete, gfst_err *err)
{
    int rn, cn, rd, cd, rz, cz, rc;
    const double *num, *den, *dims;
    if ((rc = gfst_block_param_num(b, "num", &rn, &cn, &num, err)) ||
        (rc = gfst_block_param_num(b, "den", &rd, &cd, &den, err)) ||
        (rc = gfst_block_param_num(b, "dims", &rz, &cz, &dims, err)))
        return rc;
    if (rn * cn == 0)
        return gfst_block_fail(b, err, GFST_ESIZE, "num", "num must not be empty");
    if (rd * cd == 0)
        return gfst_block_fail(b, err, GFST_ESIZE, "den", "den must not be empty");
    int ny = rn, nu = 1;
    if (rz * cz > 0) {
        if (rz * cz != 2 || dims[0] < 1 || dims[1] < 1 || dims[0] != floor(dims[0]) ||
            dims[1] != floor(dims[1]))
            return gfst_block_fail(b, err, GFST_EARG, "dims", "dims must be [outputs inputs], positive integers");
        ny = (int)dims[0];
        nu = (int)dims[1];
    }
    int nch = ny * nu;
    if (rn != nch)
        return gfst_block_fail(b, err, GFST_ESIZE, "num", "num must have %d rows (one per channel), it has %d",
                               nch, rn);
    if (rd != 1 && rd != nch)
        return gfst_block_fail(b, err, GFST_ESIZE, "den", "den must have 1 or %d rows, it has %d", nch, rd);
    int L = cn > cd ? cn : cd, nmax = L - 1;
    double *pn = calloc((size_t)L, sizeof *pn), *pd = calloc((size_t)L, sizeof *pd);
    double *Ac = calloc((size_t)nmax * nmax + 1, sizeof *Ac), *Bc = calloc((size_t)nmax + 1, sizeof *Bc);
    double *Cc = calloc((size_t)nmax + 1, sizeof *Cc);
    int *ord = calloc((size_t)nch, sizeof *ord);
    size_t ntot_max = (size_t)nch * nmax;
    double *A = calloc(ntot_max * ntot_max + 1, sizeof *A), *B = calloc(ntot_max * nu + 1, sizeof *B);
    double *C = calloc((size_t)ny * ntot_max + 1, sizeof *C), *D = calloc((size_t)ny * nu, sizeof *D);
    rc = GFST_OK;
    if (!pn || !pd || !Ac || !Bc || !Cc || !ord || !A || !B || !C || !D)
        rc = gfst_fail(err, GFST_ENOMEM, b->name, "out of memory");
    /* first pass: orders */
    int ntot = 0;
    for (int pass = 0; pass < 2 && rc == GFST_OK; pass++) {
        int off = 0;
        for (int c = 0; c < nch && rc == GFST_OK; c++) {
            int i = c % ny, j = c / ny;
            const double *drow = den + (rd == 1 ? 0 : c);
            /* rows of a column-major matrix: stride rn / rd */
            memset(pn, 0, (size_t)L * sizeof *pn);
            memset(pd, 0, (size_t)L * sizeof *pd);
            for (int k = 0; k < cn; k++)
                pn[discrete ? k : L - cn + k] = num[c + (size_t)rn * k];
            for (int k = 0; k < cd; k++)
                pd[discrete ? k : L - cd + k] = drow[(size_t)rd * k];
            if (discrete && pd[0] == 0.0) {
                rc = gfst_block_fail(b, err, GFST_EARG, "den", "den(1) must not be zero (as in filter)");
                break;
            }
            double dch;
            int n;
            rc = gfst_block_tf_realise(L, pn, L, pd, &n, Ac, Bc, Cc, &dch, err);
            if (rc) {
                gfst_err tmp = err ? *err : (gfst_err){0};
                rc = gfst_block_fail(b, err, rc, tmp.arg, "channel %d: %s", c + 1, tmp.msg);
                break;
            }
            if (pass == 0) {
                ord[c] = n;
                ntot += n;
                continue;
            }
            for (int q = 0; q < n; q++) {
                for (int r = 0; r < n; r++)
                    A[(off + r) + (size_t)ntot * (off + q)] = Ac[r + (size_t)n * q];
                B[(off + q) + (size_t)ntot * j] = Bc[q];
                C[i + (size_t)ny * (off + q)] = Cc[q];
            }
            D[i + (size_t)ny * j] += dch;
            off += n;
        }
    }
    if (rc == GFST_OK) {
        const double *x0;
        int r0, c0;
        rc = gfst_block_param_num(b, "x0", &r0, &c0, &x0, err);
        if (rc == GFST_OK && r0 * c0 > 0 && r0 * c0 != ntot)
            rc = gfst_block_fail(b, err, GFST_ESIZE, "x0", "x0 must have %d entries (the order)", ntot);
        if (rc == GFST_OK)
            rc = gfst_block_ss_set(b, ntot, nu, ny, A, B, C, D, (r0 * c0 > 0) ? x0 : NULL, discrete, err);
        if (rc == GFST_OK && b->nin == 0) {
            /* a zero transfer function still has its input */
            rc = gfst_kit_siso(b, 0, err);
            if (rc == GFST_OK) {
                b->in[0].width = nu;
                b->out[0].width = ny;
            }
        }
    }
    free(pn);
    free(pd);
    free(Ac);
    free(Bc);
    free(Cc);
    free(ord);
    free(A);
    free(B);
    free(C);
    free(D);
    return rc;
}

static gfst_status tf_configure(gfst_block *b, gfst_err *err)
{
    return tf_configure_common(b, 0, err);
}

static gfst_status dtf_configure(gfst_block *b, gfst_err *err)
{
    gfst_status rc = tf_configure_common(b, 1, err);
    return rc ? rc : discrete_sample_time(b, 0, err);
}

static const char *const tf_params[] = {"num", "den", "dims", "x0", NULL};
static const char *const dtf_params[] = {"num", "den", "dims", "x0", "sample_time", NULL};

const gfst_block_type gfst_type_transfer_function = {
    .name = "transfer_function", .params = tf_params, .configure = tf_configure,
    .init = gfst_block_ss_init, .outputs = gfst_block_ss_outputs,
    .derivatives = gfst_block_ss_derivatives, .terminate = gfst_block_ss_terminate,
    .jacobian = gfst_block_ss_jacobian, .lti = 1,
};

const gfst_block_type gfst_type_discrete_transfer_function = {
    .name = "discrete_transfer_function", .params = dtf_params, .configure = dtf_configure,
    .init = gfst_block_ss_init, .outputs = gfst_block_ss_outputs,
    .update = gfst_block_ss_update, .terminate = gfst_block_ss_terminate,
    .jacobian = gfst_block_ss_jacobian,
};

/* ---------------------------------------------------------- zero-order hold */

static gfst_status zoh_configure(gfst_block *b, gfst_err *err)
{
    gfst_status rc = gfst_kit_siso(b, 1, err);
    return rc ? rc : discrete_sample_time(b, 1, err);
}

static void zoh_outputs(gfst_block *b, double t)
{
    (void)t;
    memcpy(b->y[0], b->u[0], (size_t)b->out[0].width * sizeof(double));
}

/* Continuous-time linearisation treats the hold as a unit gain. */
static const char *const zoh_params[] = {"sample_time", NULL};

const gfst_block_type gfst_type_zero_order_hold = {
    .name = "zero_order_hold", .params = zoh_params, .configure = zoh_configure,
    .outputs = zoh_outputs, .jacobian = gfst_kit_identity_jacobian,
};
