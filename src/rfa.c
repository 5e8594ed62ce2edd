/* Rational function approximation of tabulated aerodynamic matrices (paper Eq. 32):
 * Roger's form by linear least squares and Karpel's minimum-state form by alternating
 * least squares on D and E, both with optional equality constraints at k = 0 and k = kc.
 *
 * Every fit reduces to problems sharing one unknown vector theta (lag coefficients of one
 * element, one row of D or one column of E) over a set of elements.  For each element
 * the quadratic part a = [A0 A1 A2]_ij is split as a = P (d - Bl theta) + N t, P the
 * pseudo-inverse of the constraint rows and N their null space; t is eliminated by a QR
 * factorisation of the weighted basis [1, p, p^2] N, and the remaining rows of all the
 * elements are stacked into one dgels problem for theta. */
#include "gfst/rfa.h"

#include "gfst/flutter.h"
#include "gfst/la.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bump_internal.h"
#include "nonnull_internal.h"

/* minimum-state iterations by default, and the relative change of the weighted error
 * that stops them */
#define RFA_MAXITER 200
#define RFA_TOL 1e-10
/* a weighted squared error below this times the data's is an exact fit: no iteration */
#define RFA_EXACT_SSE 1e-28

typedef struct fitctx {
    int nr, nc, nk, L;        /* matrix size, number of k, number of lag roots */
    const double *k;
    const double complex *Q;
    const double *W;          /* NULL: unit weights */
    const double *Q0;         /* constraint data, may be NULL */
    const double complex *Qc;
    int p, nt;                /* number of constraint rows, 3 - p */
    double P[9], N[9];        /* 3 x p pseudo-inverse, 3 x nt null space (ld 3) */
    double *g;                /* 2nk x L: [Re; Im] of i k / (i k - r_l) */
    double gc[2 * 64];        /* Re, Im of the lag terms at kc (row 1, 2 of Bl) */
    int crow[3];              /* constraint kinds: 0 = k0, 1 = Re at kc, 2 = Im at kc */
    /* workspaces (rfa_layout) */
    double *H, *F, *big, *rhs, *bak, *bakr, *scale;
    double tau[3];
    lapack_int *jpvt;
    int mbig;                 /* rows allocated in big */
    double *T;                /* Roger's lag coefficients, L x nr x nc */
    double *Ak, *S, *U, *VT, *sup; /* the SVDs of the minimum-state start */
    double *cl, *theta;       /* lag scales and the shared unknowns (L) */
    gfst_bump mem;            /* the one allocation behind them */
} fitctx;

int gfst_rfa_nstates(int method, int nr, int nlag)
{
    return method == GFST_RFA_ROGER ? nr * nlag : nlag;
}

/* Lag term i k / (i k - r) = (k^2 - i k r) / (k^2 + r^2). */
static double complex lag_term(double k, double r)
{
    double den = k * k + r * r;
    return den > 0.0 ? (k * k - I * k * r) / den : 0.0;
}

static gfst_status setup_constraints(fitctx *c, double kc, gfst_err *err)
{
    double Ba[9];   /* p x 3, ld 3 */
    c->p = 0;
    if (c->Q0) {
        Ba[c->p + 0] = 1.0; Ba[c->p + 3] = 0.0; Ba[c->p + 6] = 0.0;
        c->crow[c->p++] = 0;
    }
    if (c->Qc) {
        Ba[c->p + 0] = 1.0; Ba[c->p + 3] = 0.0; Ba[c->p + 6] = -kc * kc;
        c->crow[c->p++] = 1;
        Ba[c->p + 0] = 0.0; Ba[c->p + 3] = kc; Ba[c->p + 6] = 0.0;
        c->crow[c->p++] = 2;
    }
    c->nt = 3 - c->p;
    memset(c->P, 0, sizeof c->P);
    memset(c->N, 0, sizeof c->N);
    if (c->p == 0) {
        c->N[0] = c->N[4] = c->N[8] = 1.0;
        return GFST_OK;
    }
    /* Ba = U S V': P = V(:,1:p) S^-1 U', N = V(:,p+1:3). */
    double S[3], U[9], VT[9], superb[3], a[9];
    memcpy(a, Ba, sizeof a);
    lapack_int info = LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'A', 'A', c->p, 3, a, 3, S, U, 3, VT, 3, superb);
    if (info != 0 || S[c->p - 1] <= 1e-12 * S[0])
        return gfst_fail(err, GFST_EARG, "kc", "the constraints at k = 0 and k = kc are dependent");
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < c->p; j++) {
            double s = 0.0;
            for (int q = 0; q < c->p; q++)
                s += VT[q + 3 * i] * U[j + 3 * q] / S[q];
            c->P[i + 3 * j] = s;
        }
    for (int q = 0; q < c->nt; q++)
        for (int i = 0; i < 3; i++)
            c->N[i + 3 * q] = VT[(c->p + q) + 3 * i];
    return GFST_OK;
}

static double weight(const fitctx *c, int i, int j, int q)
{
    return c->W ? c->W[i + (size_t)c->nr * j + (size_t)c->nr * c->nc * q] : 1.0;
}

static double complex qdata(const fitctx *c, int i, int j, int q)
{
    return c->Q[i + (size_t)c->nr * j + (size_t)c->nr * c->nc * q];
}

/* Constraint data d_e (p) and lag rows Bl_e (p x L, ld 3) of element (i,j) with lag
 * scale factors cl. */
static void constraint_rows(const fitctx *c, int i, int j, const double *cl, double *d, double *Bl)
{
    size_t e = i + (size_t)c->nr * j;
    for (int r = 0; r < c->p; r++) {
        int kind = c->crow[r];
        d[r] = kind == 0 ? c->Q0[e] : kind == 1 ? creal(c->Qc[e]) : cimag(c->Qc[e]);
        for (int l = 0; l < c->L; l++)
            Bl[r + 3 * l] = kind == 0 ? 0.0 : c->gc[2 * l + (kind - 1)] * cl[l];
    }
}

/* Build F = Q_H' [ytilde Gtilde] for element (i,j) (2nk x (1+L), ld 2nk) and the QR
 * factors of H = W B0 N in c->H.  Also returns P d and P Bl (3 and 3 x L). */
static int element_reduce(fitctx *c, int i, int j, const double *cl, double *Pd, double *PBl)
{
    int nk = c->nk, m2 = 2 * nk, L = c->L;
    double d[3] = {0, 0, 0}, Bl[3 * 64];
    constraint_rows(c, i, j, cl, d, Bl);
    for (int a = 0; a < 3; a++) {
        Pd[a] = 0.0;
        for (int r = 0; r < c->p; r++)
            Pd[a] += c->P[a + 3 * r] * d[r];
        for (int l = 0; l < L; l++) {
            double s = 0.0;
            for (int r = 0; r < c->p; r++)
                s += c->P[a + 3 * r] * Bl[r + 3 * l];
            PBl[a + 3 * l] = s;
        }
    }
    double *F = c->F, *H = c->H;
    for (int q = 0; q < nk; q++) {
        double kq = c->k[q], w = weight(c, i, j, q);
        double complex y = qdata(c, i, j, q);
        /* rows of B0 = [1 0 -k^2] (real part) and [0 k 0] (imaginary part) */
        double b0r[3] = {1.0, 0.0, -kq * kq}, b0i[3] = {0.0, kq, 0.0};
        int rr = q, ri = nk + q;
        F[rr] = w * (creal(y) - (b0r[0] * Pd[0] + b0r[2] * Pd[2]));
        F[ri] = w * (cimag(y) - b0i[1] * Pd[1]);
        for (int l = 0; l < L; l++) {
            F[rr + (size_t)m2 * (1 + l)] = w * (cl[l] * c->g[rr + (size_t)m2 * l] -
                                                (PBl[0 + 3 * l] - kq * kq * PBl[2 + 3 * l]));
            F[ri + (size_t)m2 * (1 + l)] = w * (cl[l] * c->g[ri + (size_t)m2 * l] - kq * PBl[1 + 3 * l]);
        }
        for (int t = 0; t < c->nt; t++) {
            H[rr + (size_t)m2 * t] = w * (c->N[0 + 3 * t] - kq * kq * c->N[2 + 3 * t]);
            H[ri + (size_t)m2 * t] = w * kq * c->N[1 + 3 * t];
        }
    }
    if (c->nt == 0)
        return GFST_OK;
    lapack_int info = LAPACKE_dgeqrf(LAPACK_COL_MAJOR, m2, c->nt, H, m2, c->tau);
    if (info == 0)
        info = LAPACKE_dormqr(LAPACK_COL_MAJOR, 'L', 'T', m2, 1 + L, c->nt, H, m2, c->tau, F, m2);
    return info == 0 ? GFST_OK : GFST_ELAPACK;
}

/* a = P d - P Bl theta + N t, with R_H t = F(1:nt,1) - F(1:nt,2:) theta. */
static int element_recover(fitctx *c, int i, int j, const double *cl, const double *theta, double *a)
{
    double Pd[3], PBl[3 * 64], t[3] = {0, 0, 0};
    int m2 = 2 * c->nk;
    if (element_reduce(c, i, j, cl, Pd, PBl) != GFST_OK)
        return GFST_ELAPACK;
    for (int r = 0; r < c->nt; r++) {
        double s = c->F[r];
        for (int l = 0; l < c->L; l++)
            s -= c->F[r + (size_t)m2 * (1 + l)] * theta[l];
        t[r] = s;
    }
    if (c->nt > 0) {
        lapack_int info = LAPACKE_dtrtrs(LAPACK_COL_MAJOR, 'U', 'N', 'N', c->nt, 1, c->H, m2, t, c->nt);
        if (info != 0)   /* weights leave the quadratic part undetermined: keep t = 0 */
            t[0] = t[1] = t[2] = 0.0;
    }
    for (int q = 0; q < 3; q++) {
        double s = Pd[q];
        for (int l = 0; l < c->L; l++)
            s -= PBl[q + 3 * l] * theta[l];
        for (int r = 0; r < c->nt; r++)
            s += c->N[q + 3 * r] * t[r];
        a[q] = s;
    }
    return GFST_OK;
}

/* Append the reduced rows of element (i,j) to the stacked system at row *row. */
static int element_append(fitctx *c, int i, int j, const double *cl, int *row)
{
    double Pd[3], PBl[3 * 64];
    if (element_reduce(c, i, j, cl, Pd, PBl) != GFST_OK)
        return GFST_ELAPACK;
    int m2 = 2 * c->nk, nrow = m2 - c->nt;
    for (int r = 0; r < nrow; r++) {
        c->rhs[*row + r] = c->F[c->nt + r];
        for (int l = 0; l < c->L; l++)
            c->big[*row + r + (size_t)c->mbig * l] = c->F[c->nt + r + (size_t)m2 * (1 + l)];
    }
    *row += nrow;
    return GFST_OK;
}

/* Least squares for theta (L) over the first m rows of big/rhs, columns equilibrated;
 * rcond of the triangular factor (0 if rank-deficient, then a minimum-norm solution). */
static int solve_stacked(fitctx *c, int m, double *theta, double *rcond)
{
    int L = c->L, ld = c->mbig;
    if (L == 0) {
        *rcond = 1.0;
        return GFST_OK;
    }
    for (int l = 0; l < L; l++) {
        double s = 0.0;
        for (int r = 0; r < m; r++)
            s += c->big[r + (size_t)ld * l] * c->big[r + (size_t)ld * l];
        s = sqrt(s);
        c->scale[l] = s > 0.0 ? s : 1.0;
        for (int r = 0; r < m; r++)
            c->big[r + (size_t)ld * l] /= c->scale[l];
    }
    for (int l = 0; l < L; l++)
        memcpy(c->bak + (size_t)m * l, c->big + (size_t)ld * l, (size_t)m * sizeof(double));
    memcpy(c->bakr, c->rhs, (size_t)m * sizeof(double));
    lapack_int info = -1;
    double rc = 0.0;
    if (m >= L) {
        info = LAPACKE_dgels(LAPACK_COL_MAJOR, 'N', m, L, 1, c->big, ld, c->rhs, m > 1 ? m : 1);
        if (info == 0) {
            LAPACKE_dtrcon(LAPACK_COL_MAJOR, '1', 'U', 'N', L, c->big, ld, &rc);
            for (int l = 0; l < L; l++)
                theta[l] = c->rhs[l];
        }
    }
    if (info != 0 || !(rc > 1e-15)) {
        /* rank-deficient: minimum-norm solution by complete orthogonal factorisation */
        int mm = m > L ? m : L;
        double *bb = c->rhs;
        memset(bb, 0, (size_t)mm * sizeof(double));
        memcpy(bb, c->bakr, (size_t)m * sizeof(double));
        for (int l = 0; l < L; l++)
            c->jpvt[l] = 0;
        lapack_int rank = 0;
        info = LAPACKE_dgelsy(LAPACK_COL_MAJOR, m, L, 1, c->bak, m > 1 ? m : 1, bb, mm, c->jpvt,
                              1e-13, &rank);
        if (info != 0)
            return GFST_ELAPACK;
        for (int l = 0; l < L; l++)
            theta[l] = bb[l];
        rc = 0.0;
    }
    for (int l = 0; l < L; l++)
        theta[l] /= c->scale[l];
    *rcond = rc;
    return GFST_OK;
}

static double complex eval_element(int nr, int nc, int ns, const double *A0, const double *A1,
                                   const double *A2, const double *D, const double *E,
                                   const double *Rd, int i, int j, double k)
{
    size_t e = i + (size_t)nr * j;
    double complex p = I * k, v = A0[e] + A1[e] * p + A2[e] * p * p;
    for (int s = 0; s < ns; s++)
        v += D[i + (size_t)nr * s] * E[s + (size_t)ns * j] * lag_term(k, Rd[s]);
    (void)nc;
    return v;
}

gfst_status gfst_rfa_eval(int nr, int nc, int ns, const double *A0, const double *A1,
                          const double *A2, const double *D, const double *E, const double *Rd,
                          int nk, const double *k, double complex *Qfit, gfst_err *err)
{
    GFST_NONNULL(err, A0, A1, A2, k, Qfit);
    GFST_NONNULL_IF(ns > 0, err, D, E, Rd);
    if (nr < 1 || nc < 1 || ns < 0 || nk < 0)
        return gfst_fail(err, GFST_ESIZE, "rfa", "the fitted matrices have invalid sizes");
    for (int q = 0; q < nk; q++)
        for (int j = 0; j < nc; j++)
            for (int i = 0; i < nr; i++)
                Qfit[i + (size_t)nr * j + (size_t)nr * nc * q] =
                    eval_element(nr, nc, ns, A0, A1, A2, D, E, Rd, i, j, k[q]);
    for (size_t i = 0; i < (size_t)nr * nc * nk; i++)
        if (!isfinite(creal(Qfit[i])) || !isfinite(cimag(Qfit[i])))
            return gfst_fail(err, GFST_ENONFINITE, "Qfit", "Qfit overflows (a NaN or Inf value): scale the units or k");
    return GFST_OK;
}

gfst_status gfst_rfa_ss(int nr, int nc, int ns, const double *A0, const double *A1, const double *A2,
                        const double *D, const double *E, const double *Rd, double V, double b, double qinf,
                        double *A, double *B, double *C, double *Dm, gfst_err *err)
{
    if (nr < 1 || nc < 1 || ns < 0)
        return gfst_fail(err, GFST_ESIZE, "rfa", "the fitted matrices have invalid sizes (%d x %d, %d lag states)",
                         nr, nc, ns);
    if (!A0 || !A1 || !A2 || (ns > 0 && (!D || !E || !Rd)) || !Dm || (ns > 0 && (!A || !B || !C)))
        return gfst_fail(err, GFST_EARG, "rfa", "a matrix pointer is NULL");
    if (!(V > 0.0) || !isfinite(V))
        return gfst_fail(err, GFST_EARG, "V", "V must be positive and finite");
    if (!(b > 0.0) || !isfinite(b))
        return gfst_fail(err, GFST_EARG, "b", "b must be positive and finite");
    if (!(qinf >= 0.0) || !isfinite(qinf))
        return gfst_fail(err, GFST_EARG, "qinf", "qinf must be non-negative and finite");
    size_t na = (size_t)nr * nc, nd = (size_t)nr * ns, ne = (size_t)ns * nc;
    int rc;
    if ((rc = gfst_la_check_finite(na, A0, "rfa.A0", err)) || (rc = gfst_la_check_finite(na, A1, "rfa.A1", err)) ||
        (rc = gfst_la_check_finite(na, A2, "rfa.A2", err)) || (rc = gfst_la_check_finite(nd, D, "rfa.D", err)) ||
        (rc = gfst_la_check_finite(ne, E, "rfa.E", err)) || (rc = gfst_la_check_finite((size_t)ns, Rd, "rfa.R", err)))
        return rc;
    for (int j = 0; j < ns; j++)
        if (!(Rd[j] < 0.0))
            return gfst_fail(err, GFST_EARG, "rfa.R", "the lag roots (diagonal of rfa.R) must be strictly negative");
    /* Eq. 33: p = s b/V, so A1 p z = (b/V) A1 z', A2 p^2 z = (b/V)^2 A2 z'', and the lag
     * states x = (I p - R)^-1 E p z obey x' = (V/b) R x + E z'. */
    double bv = b / V;
    for (int j = 0; j < ns; j++)
        for (int i = 0; i < ns; i++)
            A[i + (size_t)ns * j] = i == j ? Rd[j] / bv : 0.0;
    for (int j = 0; j < 3 * nc; j++)
        for (int i = 0; i < ns; i++)
            B[i + (size_t)ns * j] = j >= nc && j < 2 * nc ? E[i + (size_t)ns * (j - nc)] : 0.0;
    for (size_t i = 0; i < nd; i++)
        C[i] = qinf * D[i];
    for (size_t i = 0; i < na; i++) {
        Dm[i] = qinf * A0[i];
        Dm[na + i] = qinf * bv * A1[i];
        Dm[2 * na + i] = qinf * bv * bv * A2[i];
    }
    for (int j = 0; j < ns; j++)
        if (!isfinite(A[j + (size_t)ns * j]))
            return gfst_fail(err, GFST_ENONFINITE, "V", "the lag-state matrix (V/b) R overflows: scale the units");
    for (size_t i = 0; i < nd; i++)
        if (!isfinite(C[i]))
            return gfst_fail(err, GFST_ENONFINITE, "qinf", "qinf D overflows: scale the units");
    for (size_t i = 0; i < 3 * na; i++)
        if (!isfinite(Dm[i]))
            return gfst_fail(err, GFST_ENONFINITE, "qinf", "qinf [A0, (b/V) A1, (b/V)^2 A2] overflows: scale the units");
    return GFST_OK;
}

/* Weighted sum of squared errors of the current fit. */
static double weighted_sse(const fitctx *c, int ns, const double *A0, const double *A1,
                           const double *A2, const double *D, const double *E, const double *Rd)
{
    double s = 0.0;
    for (int q = 0; q < c->nk; q++)
        for (int j = 0; j < c->nc; j++)
            for (int i = 0; i < c->nr; i++) {
                double complex d = eval_element(c->nr, c->nc, ns, A0, A1, A2, D, E, Rd, i, j, c->k[q]) -
                                   qdata(c, i, j, q);
                double w = weight(c, i, j, q);
                s += w * w * (creal(d) * creal(d) + cimag(d) * cimag(d));
            }
    return s;
}

static void store_a(int nr, int i, int j, const double *a, double *A0, double *A1, double *A2)
{
    size_t e = i + (size_t)nr * j;
    A0[e] = a[0];
    A1[e] = a[1];
    A2[e] = a[2];
}

static gfst_status check_inputs(int nr, int nc, int nk, const double *k, const double complex *Q,
                                int nlag, const double *r, const gfst_rfa_opts *o, gfst_err *err)
{
    if (nr < 1 || nc < 1)
        return gfst_fail(err, GFST_ESIZE, "Q", "Q must not be empty");
    if (nk < 2)
        return gfst_fail(err, GFST_ESIZE, "k", "at least two reduced frequencies are needed");
    if (nlag < 0 || nlag > 64)
        return gfst_fail(err, GFST_EARG, "lags", "the number of lag roots must be 0 to 64, got %d", nlag);
    if (o->method != GFST_RFA_ROGER && o->method != GFST_RFA_MS)
        return gfst_fail(err, GFST_EARG, "method", "method must be Roger or minimum-state");
    int rc;
    if ((rc = gfst_flutter_check_kgrid(nk, k, err)) != GFST_OK)
        return rc;
    size_t nq = (size_t)nr * nc * nk;
    for (size_t i = 0; i < nq; i++)
        if (!isfinite(creal(Q[i])) || !isfinite(cimag(Q[i])))
            return gfst_fail(err, GFST_ENONFINITE, "Q", "Q has a NaN or Inf value (element %zu)", i + 1);
    for (int l = 0; l < nlag; l++)
        if (!(r[l] < 0.0) || !isfinite(r[l]))
            return gfst_fail(err, GFST_EARG, "lags", "lag roots must be finite and strictly negative "
                             "(root %d is %g)", l + 1, r[l]);
    if (o->W)
        for (size_t i = 0; i < nq; i++)
            if (!(o->W[i] >= 0.0) || !isfinite(o->W[i]))
                return gfst_fail(err, GFST_EARG, "weights", "weights must be finite and >= 0");
    if (o->Qc && (!(o->kc > 0.0) || !isfinite(o->kc)))
        return gfst_fail(err, GFST_EARG, "kc", "the constrained reduced frequency must be positive");
    if (o->Q0)
        for (size_t i = 0; i < (size_t)nr * nc; i++)
            if (!isfinite(o->Q0[i]))
                return gfst_fail(err, GFST_ENONFINITE, "Q0", "Q0 has a NaN or Inf value");
    if (o->Qc)
        for (size_t i = 0; i < (size_t)nr * nc; i++)
            if (!isfinite(creal(o->Qc[i])) || !isfinite(cimag(o->Qc[i])))
                return gfst_fail(err, GFST_ENONFINITE, "Qc", "Qc has a NaN or Inf value");
    return GFST_OK;
}

/* Every workspace array of a fit, in one pass of the bump allocator (measure, then place). */
static void rfa_layout(fitctx *c, gfst_bump *b)
{
    size_t m2 = 2 * (size_t)c->nk, L1 = (size_t)(c->L > 0 ? c->L : 1), mb = (size_t)c->mbig;
    size_t nr = (size_t)c->nr, nc = (size_t)c->nc, nmax = nr > nc ? nr : nc;
    c->g = gfst_bump_take(b, m2 * L1, sizeof *c->g);
    c->H = gfst_bump_take(b, m2 * 3, sizeof *c->H);
    c->F = gfst_bump_take(b, m2 * (L1 + 1), sizeof *c->F);
    c->big = gfst_bump_take(b, mb * L1, sizeof *c->big);
    c->rhs = gfst_bump_take(b, mb, sizeof *c->rhs);
    c->bak = gfst_bump_take(b, mb * L1, sizeof *c->bak);
    c->bakr = gfst_bump_take(b, mb, sizeof *c->bakr);
    c->scale = gfst_bump_take(b, L1, sizeof *c->scale);
    c->jpvt = gfst_bump_take(b, L1, sizeof *c->jpvt);
    c->T = gfst_bump_take(b, L1 * nr * nc, sizeof *c->T);
    c->Ak = gfst_bump_take(b, nr * nc, sizeof *c->Ak);
    c->S = gfst_bump_take(b, nmax, sizeof *c->S);
    c->U = gfst_bump_take(b, nr * nmax, sizeof *c->U);
    c->VT = gfst_bump_take(b, nmax * nc, sizeof *c->VT);
    c->sup = gfst_bump_take(b, nmax, sizeof *c->sup);
    c->cl = gfst_bump_take(b, L1, sizeof *c->cl);
    c->theta = gfst_bump_take(b, L1, sizeof *c->theta);
}

/* Roger fit of every element: lag coefficients into T (L x nr x nc) and the quadratic part. */
static gfst_status fit_roger_all(fitctx *c, double *T, double *A0, double *A1, double *A2,
                                 double *rcond, gfst_err *err)
{
    double cl[64], theta[64], a[3], rc;
    for (int l = 0; l < c->L; l++)
        cl[l] = 1.0;
    *rcond = 1.0;
    for (int j = 0; j < c->nc; j++)
        for (int i = 0; i < c->nr; i++) {
            int row = 0;
            if (element_append(c, i, j, cl, &row) != GFST_OK || solve_stacked(c, row, theta, &rc) != GFST_OK ||
                element_recover(c, i, j, cl, theta, a) != GFST_OK)
                return gfst_fail(err, GFST_ELAPACK, "Q", "a LAPACK least-squares solve failed");
            *rcond = fmin(*rcond, rc);
            store_a(c->nr, i, j, a, A0, A1, A2);
            for (int l = 0; l < c->L; l++)
                T[l + (size_t)c->L * (i + (size_t)c->nr * j)] = theta[l];
        }
    return GFST_OK;
}

/* Minimum-state half step: theta shared by the elements of row idx (by_row, theta = row
 * of D, lag scales from E) or of column idx (theta = column of E, scales from D). */
static int solve_shared(fitctx *c, int by_row, int idx, int ns, const double *D, const double *E, double *cl,
                        double *theta, double *rcond)
{
    int row = 0, n = by_row ? c->nc : c->nr;
    for (int t = 0; t < n; t++) {
        int i = by_row ? idx : t, j = by_row ? t : idx;
        for (int l = 0; l < c->L; l++)
            cl[l] = by_row ? E[l + (size_t)ns * j] : D[i + (size_t)c->nr * l];
        if (element_append(c, i, j, cl, &row) != GFST_OK)
            return GFST_ELAPACK;
    }
    return solve_stacked(c, row, theta, rcond);
}

/* Roger's form from the lag coefficients T: D = [I I ... I], R = blkdiag(r_l I), E the
 * coefficients. */
static void roger_form(const fitctx *c, const double *r, int ns, double *D, double *E, double *Rd)
{
    int nr = c->nr, nc = c->nc, nlag = c->L;
    memset(D, 0, (size_t)nr * ns * sizeof *D);
    memset(E, 0, (size_t)ns * nc * sizeof *E);
    for (int l = 0; l < nlag; l++)
        for (int i = 0; i < nr; i++) {
            int s = l * nr + i;
            D[i + (size_t)nr * s] = 1.0;
            Rd[s] = r[l];
            for (int j = 0; j < nc; j++)
                E[s + (size_t)ns * j] = c->T[l + (size_t)nlag * (i + (size_t)nr * j)];
        }
}

/* The minimum-state start: rank-one approximations (SVD) of Roger's lag matrices. */
static gfst_status ms_start(fitctx *c, const double *r, int ns, double *D, double *E, double *Rd,
                            gfst_err *err)
{
    int nr = c->nr, nc = c->nc, nlag = c->L, mn = nr < nc ? nr : nc;
    for (int l = 0; l < nlag; l++) {
        Rd[l] = r[l];
        for (int j = 0; j < nc; j++)
            for (int i = 0; i < nr; i++)
                c->Ak[i + (size_t)nr * j] = c->T[l + (size_t)nlag * (i + (size_t)nr * j)];
        lapack_int info = LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'S', 'S', nr, nc, c->Ak, nr, c->S,
                                         c->U, nr, c->VT, mn, c->sup);
        if (info != 0)
            return gfst_fail(err, GFST_ELAPACK, "Q", "dgesvd failed (info %d)", (int)info);
        double sq = sqrt(c->S[0]);
        for (int i = 0; i < nr; i++)
            D[i + (size_t)nr * l] = c->S[0] > 0.0 ? sq * c->U[i] : (i == l % nr ? 1.0 : 0.0);
        for (int j = 0; j < nc; j++)
            E[l + (size_t)ns * j] = c->S[0] > 0.0 ? sq * c->VT[(size_t)mn * j] : 0.0;
    }
    return GFST_OK;
}

/* Balances the scale shared by column l of D and row l of E. */
static void ms_balance(const fitctx *c, int ns, double *D, double *E)
{
    int nr = c->nr, nc = c->nc;
    for (int l = 0; l < c->L; l++) {
        double dn = 0.0, en = 0.0;
        for (int i = 0; i < nr; i++)
            dn += D[i + (size_t)nr * l] * D[i + (size_t)nr * l];
        for (int j = 0; j < nc; j++)
            en += E[l + (size_t)ns * j] * E[l + (size_t)ns * j];
        if (dn > 0.0 && en > 0.0) {
            double f = pow(en / dn, 0.25);
            for (int i = 0; i < nr; i++)
                D[i + (size_t)nr * l] *= f;
            for (int j = 0; j < nc; j++)
                E[l + (size_t)ns * j] /= f;
        }
    }
}

/* One minimum-state iteration: the D step (row i of D shared by the elements (i, :)),
 * the E step (column j of E shared by (:, j)) with the quadratic part, the balance.
 * *rcond: the smallest reciprocal condition number of its solves. */
static gfst_status ms_step(fitctx *c, int ns, double *A0, double *A1, double *A2, double *D,
                           double *E, double *rcond, gfst_err *err)
{
    int nr = c->nr, nc = c->nc, nlag = c->L;
    double rcs, *cl = c->cl, *theta = c->theta;
    *rcond = 1.0;
    for (int i = 0; i < nr; i++) {
        if (solve_shared(c, 1, i, ns, D, E, cl, theta, &rcs) != GFST_OK)
            return gfst_fail(err, GFST_ELAPACK, "Q", "a LAPACK least-squares solve failed");
        *rcond = fmin(*rcond, rcs);
        for (int l = 0; l < nlag; l++)
            D[i + (size_t)nr * l] = theta[l];
    }
    for (int j = 0; j < nc; j++) {
        if (solve_shared(c, 0, j, ns, D, E, cl, theta, &rcs) != GFST_OK)
            return gfst_fail(err, GFST_ELAPACK, "Q", "a LAPACK least-squares solve failed");
        *rcond = fmin(*rcond, rcs);
        for (int l = 0; l < nlag; l++)
            E[l + (size_t)ns * j] = theta[l];
        for (int i = 0; i < nr; i++) {
            double a[3];
            for (int l = 0; l < nlag; l++)
                cl[l] = D[i + (size_t)nr * l];
            element_recover(c, i, j, cl, theta, a);
            store_a(nr, i, j, a, A0, A1, A2);
        }
    }
    ms_balance(c, ns, D, E);
    return GFST_OK;
}

void gfst_rfa_opts_default(gfst_rfa_opts *o)
{
    if (o)
        *o = (gfst_rfa_opts){.method = GFST_RFA_ROGER, .Q0 = NULL, .kc = 0.0, .Qc = NULL,
                             .W = NULL, .maxiter = RFA_MAXITER, .tol = RFA_TOL};
}

gfst_status gfst_rfa_fit(int nr, int nc, int nk, const double *k, const double complex *Q,
                         int nlag, const double *r, const gfst_rfa_opts *opts,
                         double *A0, double *A1, double *A2, double *D, double *E, double *Rd,
                         double *rcond_out, int *iters_out, gfst_err *err)
{
    GFST_NONNULL(err, k, Q, A0, A1, A2);
    GFST_NONNULL_IF(nlag > 0, err, r, D, E, Rd);
    gfst_rfa_opts o0;
    gfst_rfa_opts_default(&o0);
    const gfst_rfa_opts *o = opts ? opts : &o0;
    int rc = check_inputs(nr, nc, nk, k, Q, nlag, r, o, err);
    if (rc != GFST_OK)
        return rc;
    fitctx c;
    double rcond = 1.0;
    int iters = 0;
    memset(&c, 0, sizeof c);
    c.nr = nr; c.nc = nc; c.nk = nk; c.L = nlag;
    c.k = k; c.Q = Q; c.W = o->W; c.Q0 = o->Q0; c.Qc = o->Qc;
    if ((rc = setup_constraints(&c, o->kc, err)) != GFST_OK)
        return rc;
    int m2 = 2 * nk, per = m2 - c.nt;
    int nmax = nr > nc ? nr : nc;
    int nsolve = o->method == GFST_RFA_ROGER ? 1 : (o->method == GFST_RFA_MS ? nmax : 1);
    /* 2 real equations per k, one at k = 0 (its imaginary part is 0 = 0), for nt free
     * A coefficients and nlag lag coefficients per element: fewer is underdetermined */
    int k0row = k[0] == 0.0 ? 1 : 0;
    if (per - k0row < nlag)
        return gfst_fail(err, GFST_EARG, "lags", "%d lag roots need at least %d reduced frequencies "
                         "(the fit would be underdetermined)", nlag, (nlag + c.nt + k0row + 1) / 2);
    c.mbig = (per * nsolve > nlag ? per * nsolve : nlag) + 1;
    rfa_layout(&c, &c.mem);
    if (gfst_bump_open(&c.mem) != 0)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the RFA fit");
    rfa_layout(&c, &c.mem);
    int ns = gfst_rfa_nstates(o->method, nr, nlag);
    for (int l = 0; l < nlag; l++) {
        for (int q = 0; q < nk; q++) {
            double complex g = lag_term(k[q], r[l]);
            c.g[q + (size_t)m2 * l] = creal(g);
            c.g[nk + q + (size_t)m2 * l] = cimag(g);
        }
        double complex gc = lag_term(o->kc, r[l]);
        c.gc[2 * l] = creal(gc);
        c.gc[2 * l + 1] = cimag(gc);
    }
    if ((rc = fit_roger_all(&c, c.T, A0, A1, A2, &rcond, err)) != GFST_OK)
        goto done;
    if (o->method == GFST_RFA_ROGER) {
        roger_form(&c, r, ns, D, E, Rd);
        goto done;
    }
    if ((rc = ms_start(&c, r, ns, D, E, Rd, err)) != GFST_OK)
        goto done;
    double ynorm = 0.0;
    for (int q = 0; q < nk; q++)
        for (int j = 0; j < nc; j++)
            for (int i = 0; i < nr; i++) {
                double complex y = qdata(&c, i, j, q);
                double w = weight(&c, i, j, q);
                ynorm += w * w * (creal(y) * creal(y) + cimag(y) * cimag(y));
            }
    int maxiter = o->maxiter > 0 ? o->maxiter : RFA_MAXITER;
    double tol = o->tol > 0.0 ? o->tol : RFA_TOL;
    double sse_prev = weighted_sse(&c, ns, A0, A1, A2, D, E, Rd);
    for (iters = 0; iters < maxiter && nlag > 0;) {
        if (sse_prev <= RFA_EXACT_SSE * ynorm)
            break;
        if ((rc = ms_step(&c, ns, A0, A1, A2, D, E, &rcond, err)) != GFST_OK)
            goto done;
        iters++;
        double sse = weighted_sse(&c, ns, A0, A1, A2, D, E, Rd);
        int stop = sse_prev - sse <= tol * sse_prev;
        sse_prev = sse;
        if (stop)
            break;
    }
done:
    if (rc == GFST_OK) {
        if (rcond_out)
            *rcond_out = rcond;
        if (iters_out)
            *iters_out = iters;
    }
    gfst_bump_close(&c.mem);
    return rc;
}
