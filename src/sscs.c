/* Shaker-structure coupling system, paper section 2 (PAPER-NOTES.md). */
#include "gfst/sscs.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"
#include "nonnull_internal.h"

#define IDX(i, j, ld) ((size_t)(i) + (size_t)(ld) * (size_t)(j))

static gfst_status check_vec(int n, const double *v, const char *name, int strict, gfst_err *err)
{
    if (!v)
        return gfst_fail(err, GFST_EARG, name, "%s is missing", name);
    for (int i = 0; i < n; i++) {
        if (!isfinite(v[i]))
            return gfst_fail(err, GFST_ENONFINITE, name, "%s(%d) is not finite", name, i + 1);
        if (strict ? !(v[i] > 0.0) : !(v[i] >= 0.0))
            return gfst_fail(err, GFST_EARG, name, "%s(%d) must be %s (it is %g)", name, i + 1,
                             strict ? "positive" : "non-negative", v[i]);
    }
    return GFST_OK;
}

gfst_status gfst_sscs_check(const gfst_sscs *sys, gfst_err *err)
{
    if (!sys)
        return gfst_fail(err, GFST_EARG, "sys", "sys is NULL");
    int nm = sys->nm, n = sys->n, rc;
    if (nm < 1)
        return gfst_fail(err, GFST_ESIZE, "Mq", "the modal model has no modes");
    if (n < 1)
        return gfst_fail(err, GFST_ESIZE, "sh", "at least one shaker is needed");
    if (!sys->Mq || !sys->Cq || !sys->Kq || !sys->Phi_e)
        return gfst_fail(err, GFST_EARG, "sys", "a modal matrix is missing");
    size_t nn = (size_t)nm * nm;
    if ((rc = gfst_la_check_finite(nn, sys->Mq, "Mq", err)) ||
        (rc = gfst_la_check_finite(nn, sys->Cq, "Cq", err)) ||
        (rc = gfst_la_check_finite(nn, sys->Kq, "Kq", err)) ||
        (rc = gfst_la_check_finite((size_t)n * nm, sys->Phi_e, "Phi_e", err)))
        return rc;
    if ((rc = gfst_la_check_symmetric(nm, sys->Mq, 1e-10, "Mq", err)) ||
        (rc = gfst_la_check_symmetric(nm, sys->Kq, 1e-10, "Kq", err)) ||
        (rc = gfst_la_check_symmetric(nm, sys->Cq, 1e-10, "Cq", err)))
        return rc;
    if ((rc = check_vec(n, sys->m, "m", 0, err)) || (rc = check_vec(n, sys->c, "c", 0, err)) ||
        (rc = check_vec(n, sys->k, "k", 0, err)) || (rc = check_vec(n, sys->gain, "gain", 1, err)) ||
        (rc = check_vec(n, sys->fa_hz, "fa", 0, err)))
        return rc;
    double *L = malloc(nn * sizeof *L);
    if (!L)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    memcpy(L, sys->Mq, nn * sizeof *L);
    lapack_int info = LAPACKE_dpotrf(LAPACK_COL_MAJOR, 'U', nm, L, nm);
    free(L);
    if (info != 0)
        return gfst_fail(err, GFST_ENOTPD, "Mq", "Mq must be positive definite");
    return GFST_OK;
}

/* Eq. (10)/(11) on a checked sys (the public functions check once, then call this). */
static void coupled_matrices(const gfst_sscs *sys, double *Mc, double *Cc, double *Kc)
{
    int nm = sys->nm, n = sys->n;
    size_t nn = (size_t)nm * nm;
    memcpy(Mc, sys->Mq, nn * sizeof *Mc);
    memcpy(Cc, sys->Cq, nn * sizeof *Cc);
    memcpy(Kc, sys->Kq, nn * sizeof *Kc);
    /* Eq. (10)/(11): add Phi_e' diag(v) Phi_e for v = m, c, k. */
    for (int i = 0; i < n; i++)
        for (int b = 0; b < nm; b++) {
            double pb = sys->Phi_e[IDX(i, b, n)];
            for (int a = 0; a < nm; a++) {
                double pab = sys->Phi_e[IDX(i, a, n)] * pb;
                Mc[IDX(a, b, nm)] += sys->m[i] * pab;
                Cc[IDX(a, b, nm)] += sys->c[i] * pab;
                Kc[IDX(a, b, nm)] += sys->k[i] * pab;
            }
        }
}

gfst_status gfst_sscs_coupled_matrices(const gfst_sscs *sys, double *Mc, double *Cc, double *Kc,
                                       gfst_err *err)
{
    GFST_NONNULL(err, sys, Mc, Cc, Kc);
    int rc = gfst_sscs_check(sys, err);
    if (rc)
        return rc;
    coupled_matrices(sys, Mc, Cc, Kc);
    return GFST_OK;
}

/* Second-order modal system M qdd + C qd + K q = P' F with P (np x nm):
 * A = [0 I; -M\K -M\C] (2nm x 2nm), B = [0; M\P'] (2nm x np).  Also returns
 * X = M \ [K C P'] (nm x (2nm+np)) when X is not NULL. */
static gfst_status modal_first_order(int nm, int np, const double *M, const double *C, const double *K,
                                     const double *P, double *A, double *B, double *X, gfst_err *err)
{
    size_t nn = (size_t)nm * nm;
    int nrhs = 2 * nm + np, n2 = 2 * nm;
    double *L = malloc(nn * sizeof *L);
    double *R = malloc((size_t)nm * nrhs * sizeof *R);
    int rc = GFST_OK;
    if (!L || !R) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    memcpy(L, M, nn * sizeof *L);
    memcpy(R, K, nn * sizeof *R);
    memcpy(R + nn, C, nn * sizeof *R);
    for (int j = 0; j < np; j++)
        for (int a = 0; a < nm; a++)
            R[IDX(a, 2 * nm + j, nm)] = P[IDX(j, a, np)];
    lapack_int info = LAPACKE_dposv(LAPACK_COL_MAJOR, 'U', nm, nrhs, L, nm, R, nm);
    if (info != 0) {
        rc = gfst_fail(err, GFST_ENOTPD, "Mq", "the mass matrix is not positive definite");
        goto done;
    }
    memset(A, 0, (size_t)n2 * n2 * sizeof *A);
    memset(B, 0, (size_t)n2 * np * sizeof *B);
    for (int a = 0; a < nm; a++)
        A[IDX(a, nm + a, n2)] = 1.0;
    for (int b = 0; b < nm; b++)
        for (int a = 0; a < nm; a++) {
            A[IDX(nm + a, b, n2)] = -R[IDX(a, b, nm)];
            A[IDX(nm + a, nm + b, n2)] = -R[IDX(a, nm + b, nm)];
        }
    for (int j = 0; j < np; j++)
        for (int a = 0; a < nm; a++)
            B[IDX(nm + a, j, n2)] = R[IDX(a, 2 * nm + j, nm)];
    if (X)
        memcpy(X, R, (size_t)nm * nrhs * sizeof *X);
done:
    free(L);
    free(R);
    return rc;
}

int gfst_sscs_nstates(const gfst_sscs *sys)
{
    int na = 0;
    for (int i = 0; i < sys->n; i++)
        na += sys->fa_hz[i] > 0.0;
    return 2 * sys->nm + na;
}

/* Rows of r = Z_c Phi_e q = k Phi_e q + c Phi_e qdot + m Phi_e qddot for the modal system
 * M qddot + C qdot + K q = Phi_e' F, with X = M \ [K C Phi_e'] (modal_first_order):
 * r = [k Phi_e - m Phi_e Xk, c Phi_e - m Phi_e Xc] x + m Phi_e Xp F,  x = [q; qdot].
 * Writes Cx = sign r_x (rows 0..n-1 of an ldc-row matrix, 2nm columns) and
 * Df = I + sign r_F (n x n, leading dimension ldd). */
static void interface_rows(const gfst_sscs *sys, const double *X, double sign, double *Cx, int ldc,
                           double *Df, int ldd)
{
    int nm = sys->nm, n = sys->n;
    size_t nn = (size_t)nm * nm;
    const double *Xk = X, *Xc = X + nn, *Xp = X + 2 * nn;
    for (int i = 0; i < n; i++) {
        for (int b = 0; b < nm; b++) {
            double sk = 0.0, sc = 0.0;
            for (int a = 0; a < nm; a++) {
                sk += sys->Phi_e[IDX(i, a, n)] * Xk[IDX(a, b, nm)];
                sc += sys->Phi_e[IDX(i, a, n)] * Xc[IDX(a, b, nm)];
            }
            Cx[IDX(i, b, ldc)] = sign * (sys->k[i] * sys->Phi_e[IDX(i, b, n)] - sys->m[i] * sk);
            Cx[IDX(i, nm + b, ldc)] = sign * (sys->c[i] * sys->Phi_e[IDX(i, b, n)] - sys->m[i] * sc);
        }
        for (int j = 0; j < n; j++) {
            double sp = 0.0;
            for (int a = 0; a < nm; a++)
                sp += sys->Phi_e[IDX(i, a, n)] * Xp[IDX(a, j, nm)];
            Df[IDX(i, j, ldd)] = (i == j) + sign * sys->m[i] * sp;
        }
    }
}

/* F_c -> [f_er; z_rows] state space of Eq. (16)/(18) without the amplifiers.
 * As (2nm)^2, Bs 2nm x n, Cs (n+nrows) x 2nm, Ds (n+nrows) x n. */
static gfst_status force_ss(const gfst_sscs *sys, int nrows, const double *Phi_rows, double *As,
                            double *Bs, double *Cs, double *Ds, gfst_err *err)
{
    int nm = sys->nm, n = sys->n, ny = n + nrows, rc;
    size_t nn = (size_t)nm * nm;
    double *Mc = malloc(3 * nn * sizeof *Mc);
    double *X = malloc((size_t)nm * (2 * nm + n) * sizeof *X);
    if (!Mc || !X) {
        free(Mc);
        free(X);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    double *Cc = Mc + nn, *Kc = Cc + nn;
    coupled_matrices(sys, Mc, Cc, Kc);
    rc = modal_first_order(nm, n, Mc, Cc, Kc, sys->Phi_e, As, Bs, X, err);
    if (!rc) {
        /* Eq. (18): f_er = F_c - (m s^2 + c s + k) Phi_e q, with qdd from the coupled equation. */
        memset(Cs, 0, (size_t)ny * 2 * nm * sizeof *Cs);
        memset(Ds, 0, (size_t)ny * n * sizeof *Ds);
        interface_rows(sys, X, -1.0, Cs, ny, Ds, ny);
        for (int r = 0; r < nrows; r++)
            for (int b = 0; b < nm; b++)
                Cs[IDX(n + r, b, ny)] = Phi_rows[IDX(r, b, nrows)];
    }
    free(Mc);
    free(X);
    return rc;
}

gfst_status gfst_sscs_state_space(const gfst_sscs *sys, int nrows, const double *Phi_rows,
                                  double *A, double *B, double *C, double *D, gfst_err *err)
{
    GFST_NONNULL(err, A, B, C, D);
    int rc = gfst_sscs_check(sys, err);
    if (rc)
        return rc;
    if (nrows < 0 || (nrows > 0 && !Phi_rows))
        return gfst_fail(err, GFST_EARG, "rows", "rows must select rows of Phi");
    if (nrows > 0 && (rc = gfst_la_check_finite((size_t)nrows * sys->nm, Phi_rows, "Phi", err)))
        return rc;
    int nm = sys->nm, n = sys->n, n2 = 2 * nm, ny = n + nrows;
    int nx = gfst_sscs_nstates(sys);
    double *As = malloc((size_t)n2 * n2 * sizeof *As);
    double *Bs = malloc((size_t)n2 * n * sizeof *Bs);
    double *Cs = malloc((size_t)ny * n2 * sizeof *Cs);
    double *Ds = malloc((size_t)ny * n * sizeof *Ds);
    if (!As || !Bs || !Cs || !Ds) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    rc = force_ss(sys, nrows, Phi_rows, As, Bs, Cs, Ds, err);
    if (rc)
        goto done;
    memset(A, 0, (size_t)nx * nx * sizeof *A);
    memset(B, 0, (size_t)nx * n * sizeof *B);
    memset(C, 0, (size_t)ny * nx * sizeof *C);
    for (int j = 0; j < n2; j++) {
        for (int i = 0; i < n2; i++)
            A[IDX(i, j, nx)] = As[IDX(i, j, n2)];
        for (int i = 0; i < ny; i++)
            C[IDX(i, j, ny)] = Cs[IDX(i, j, ny)];
    }
    /* Amplifier of shaker j (Eq. 2): F_c = g (u - wa x_a), x_a' = -wa x_a + u; fa = 0: F_c = g u. */
    int ia = n2;
    for (int j = 0; j < n; j++) {
        double g = sys->gain[j], wa = 2.0 * M_PI * sys->fa_hz[j];
        for (int i = 0; i < n2; i++)
            B[IDX(i, j, nx)] = g * Bs[IDX(i, j, n2)];
        for (int i = 0; i < ny; i++)
            D[IDX(i, j, ny)] = g * Ds[IDX(i, j, ny)];
        if (wa > 0.0) {
            A[IDX(ia, ia, nx)] = -wa;
            B[IDX(ia, j, nx)] = 1.0;
            for (int i = 0; i < n2; i++)
                A[IDX(i, ia, nx)] = -g * wa * Bs[IDX(i, j, n2)];
            for (int i = 0; i < ny; i++)
                C[IDX(i, ia, ny)] = -g * wa * Ds[IDX(i, j, ny)];
            ia++;
        }
    }
done:
    free(As);
    free(Bs);
    free(Cs);
    free(Ds);
    return rc;
}

/* g_j a_j(s): the amplifier's voltage-to-Lorentz-force factor (Eq. 2-3). */
static double complex amp_factor(const gfst_sscs *sys, int j, double complex s)
{
    double wa = 2.0 * M_PI * sys->fa_hz[j];
    return wa > 0.0 ? sys->gain[j] * s / (s + wa) : sys->gain[j];
}

static gfst_status check_freqs(int nf, const double *f_hz, gfst_err *err)
{
    if (nf < 0 || (nf > 0 && !f_hz))
        return gfst_fail(err, GFST_EARG, "f_hz", "f_hz is missing");
    for (int j = 0; j < nf; j++)
        if (!isfinite(f_hz[j]) || f_hz[j] < 0.0)
            return gfst_fail(err, GFST_EARG, "f_hz",
                             "f_hz must be finite and non-negative (element %d is %g)", j + 1,
                             f_hz[j]);
    return GFST_OK;
}

gfst_status gfst_sscs_force_frf(const gfst_sscs *sys, int nf, const double *f_hz, double complex *G,
                                gfst_err *err)
{
    GFST_NONNULL(err, sys, f_hz, G);
    int rc;
    if ((rc = gfst_sscs_check(sys, err)) || (rc = check_freqs(nf, f_hz, err)))
        return rc;
    int n = sys->n, n2 = 2 * sys->nm;
    double *As = malloc((size_t)n2 * n2 * sizeof *As);
    double *Bs = malloc((size_t)n2 * n * sizeof *Bs);
    double *Cs = malloc((size_t)n * n2 * sizeof *Cs);
    double *Ds = malloc((size_t)n * n * sizeof *Ds);
    double complex *s = malloc(((size_t)nf + 1) * sizeof *s);
    if (!As || !Bs || !Cs || !Ds || !s) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    if ((rc = force_ss(sys, 0, NULL, As, Bs, Cs, Ds, err)))
        goto done;
    for (int j = 0; j < nf; j++)
        s[j] = I * 2.0 * M_PI * f_hz[j];
    /* F_c -> f_er by poles and residues of the coupled state matrix (fast path),
     * then the amplifier factor per input column. */
    if ((rc = gfst_la_ss_freqresp(n2, n, n, As, Bs, Cs, Ds, nf, s, G, err)))
        goto done;
    for (int f = 0; f < nf; f++)
        for (int j = 0; j < n; j++) {
            double complex a = amp_factor(sys, j, s[f]);
            for (int i = 0; i < n; i++)
                G[IDX(i, j, n) + (size_t)n * n * f] *= a;
        }
done:
    free(As);
    free(Bs);
    free(Cs);
    free(Ds);
    free(s);
    return rc;
}

gfst_status gfst_sscs_force_frf_direct(const gfst_sscs *sys, int nf, const double *f_hz,
                                       double complex *G, gfst_err *err)
{
    GFST_NONNULL(err, sys, f_hz, G);
    int rc;
    if ((rc = gfst_sscs_check(sys, err)) || (rc = check_freqs(nf, f_hz, err)))
        return rc;
    int nm = sys->nm, n = sys->n;
    size_t nn = (size_t)nm * nm;
    double *Mc = malloc(3 * nn * sizeof *Mc);
    double complex *Z = malloc(nn * sizeof *Z);
    double complex *X = malloc((size_t)nm * n * sizeof *X);
    lapack_int *ipiv = malloc((size_t)nm * sizeof *ipiv);
    if (!Mc || !Z || !X || !ipiv) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    double *Cc = Mc + nn, *Kc = Cc + nn;
    coupled_matrices(sys, Mc, Cc, Kc);
    for (int f = 0; f < nf; f++) {
        double complex s = I * 2.0 * M_PI * f_hz[f];
        for (size_t i = 0; i < nn; i++)
            Z[i] = Mc[i] * s * s + Cc[i] * s + Kc[i];
        for (int j = 0; j < n; j++)
            for (int a = 0; a < nm; a++)
                X[IDX(a, j, nm)] = sys->Phi_e[IDX(j, a, n)];
        if (LAPACKE_zgesv(LAPACK_COL_MAJOR, nm, n, Z, nm, ipiv, X, nm) != 0) {
            rc = gfst_fail(err, GFST_ESINGULAR, "f_hz",
                           "the coupled dynamic stiffness is singular at %g Hz", f_hz[f]);
            goto done;
        }
        /* Eq. (19): G = [I - Z_c Phi_e (Mc s^2 + Cc s + Kc)^-1 Phi_e'] g a(s). */
        for (int j = 0; j < n; j++) {
            double complex a = amp_factor(sys, j, s);
            for (int i = 0; i < n; i++) {
                double complex h = 0.0;
                for (int b = 0; b < nm; b++)
                    h += sys->Phi_e[IDX(i, b, n)] * X[IDX(b, j, nm)];
                double complex zc = sys->m[i] * s * s + sys->c[i] * s + sys->k[i];
                G[IDX(i, j, n) + (size_t)n * n * f] = ((i == j) - zc * h) * a;
            }
        }
    }
done:
    free(Mc);
    free(Z);
    free(X);
    free(ipiv);
    return rc;
}

gfst_status gfst_sscs_inverse_frf(const gfst_sscs *sys, int nf, const double *f_hz, double complex *Gi,
                                  gfst_err *err)
{
    GFST_NONNULL(err, sys, f_hz, Gi);
    int rc;
    if ((rc = gfst_sscs_check(sys, err)) || (rc = check_freqs(nf, f_hz, err)))
        return rc;
    for (int f = 0; f < nf; f++)
        for (int j = 0; j < sys->n; j++)
            if (f_hz[f] == 0.0 && sys->fa_hz[j] > 0.0)
                return gfst_fail(err, GFST_EARG, "f_hz",
                                 "the inverse is infinite at 0 Hz: shaker %d's amplifier blocks DC",
                                 j + 1);
    int nm = sys->nm, n = sys->n, n2 = 2 * nm;
    double *A = malloc((size_t)n2 * n2 * sizeof *A);
    double *B = malloc((size_t)n2 * n * sizeof *B);
    double *C = calloc((size_t)n * n2, sizeof *C);
    double *D = calloc((size_t)n * n, sizeof *D);
    double complex *s = malloc(((size_t)nf + 1) * sizeof *s);
    if (!A || !B || !C || !D || !s) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    /* H_e(s) = Phi_e (Mq s^2 + Cq s + Kq)^-1 Phi_e': the structure alone, whose poles
     * are the inverse's (section 2.3). */
    if ((rc = modal_first_order(nm, n, sys->Mq, sys->Cq, sys->Kq, sys->Phi_e, A, B, NULL, err)))
        goto done;
    for (int b = 0; b < nm; b++)
        for (int i = 0; i < n; i++)
            C[IDX(i, b, n)] = sys->Phi_e[IDX(i, b, n)];
    for (int j = 0; j < nf; j++)
        s[j] = I * 2.0 * M_PI * f_hz[j];
    if ((rc = gfst_la_ss_freqresp(n2, n, n, A, B, C, D, nf, s, Gi, err)))
        goto done;
    /* Eq. (23)-(24): u_c = (g a)^-1 [Z_c H_e + I] f_e, Z_c = m s^2 + c s + k per shaker. */
    for (int f = 0; f < nf; f++) {
        double complex *Gf = Gi + (size_t)n * n * f;
        for (int i = 0; i < n; i++) {
            double complex zc = sys->m[i] * s[f] * s[f] + sys->c[i] * s[f] + sys->k[i];
            double complex ra = 1.0 / amp_factor(sys, i, s[f]);
            for (int j = 0; j < n; j++)
                Gf[IDX(i, j, n)] = (zc * Gf[IDX(i, j, n)] + (i == j)) * ra;
        }
    }
done:
    free(A);
    free(B);
    free(C);
    free(D);
    free(s);
    return rc;
}

int gfst_sscs_inverse_nstates(const gfst_sscs *sys, double fc_hz)
{
    int nh = 0;
    for (int i = 0; i < sys->n; i++)
        nh += sys->fa_hz[i] > 0.0 || fc_hz > 0.0;
    return 2 * sys->nm + nh;
}

gfst_status gfst_sscs_inverse_state_space(const gfst_sscs *sys, double fc_hz, double *A, double *B,
                                          double *C, double *D, gfst_err *err)
{
    GFST_NONNULL(err, sys, A, B, C, D);
    int rc = gfst_sscs_check(sys, err);
    if (rc)
        return rc;
    int nm = sys->nm, n = sys->n, n2 = 2 * nm, nx = gfst_sscs_inverse_nstates(sys, fc_hz);
    if (!isfinite(fc_hz) || fc_hz < 0.0)
        return gfst_fail(err, GFST_EARG, "corner", "corner must be finite and non-negative");
    for (int i = 0; i < n; i++)
        if (sys->fa_hz[i] > 0.0 && fc_hz >= sys->fa_hz[i])
            return gfst_fail(err, GFST_EARG, "corner",
                             "corner (%g Hz) must lie below every amplifier corner (fa(%d) = %g Hz)",
                             fc_hz, i + 1, sys->fa_hz[i]);
    double *As = malloc((size_t)n2 * n2 * sizeof *As);
    double *Bs = malloc((size_t)n2 * n * sizeof *Bs);
    double *X = malloc((size_t)nm * (2 * nm + n) * sizeof *X);
    double *Cy = malloc((size_t)n * n2 * sizeof *Cy);
    double *Dy = malloc((size_t)n * n * sizeof *Dy);
    if (!As || !Bs || !X || !Cy || !Dy) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    /* Eq. (23): y = [Z_c Phi_e H_q Phi_e' + I] f_e with the structure alone (Mq, Cq, Kq),
     * whose poles are the inverse's (section 2.3). */
    if ((rc = modal_first_order(nm, n, sys->Mq, sys->Cq, sys->Kq, sys->Phi_e, As, Bs, X, err)))
        goto done;
    interface_rows(sys, X, 1.0, Cy, n, Dy, n);
    memset(A, 0, (size_t)nx * nx * sizeof *A);
    memset(B, 0, (size_t)nx * n * sizeof *B);
    memset(C, 0, (size_t)n * nx * sizeof *C);
    for (int j = 0; j < n2; j++)
        for (int i = 0; i < n2; i++)
            A[IDX(i, j, nx)] = As[IDX(i, j, n2)];
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n2; i++)
            B[IDX(i, j, nx)] = Bs[IDX(i, j, n2)];
    /* Eq. (24)-(25): u_i = y_i / (g_i a_i(s)), 1/a = (s + wa)/s, times the high-pass
     * s/(s + wc) common to all channels (so that G_u Gi = s/(s + wc) I):
     * (s + wa)/(s + wc) = 1 + (wa - wc)/(s + wc), one state x_h' = -wc x_h + y_i
     * (wa = 0 for a pure-gain amplifier; no state when wa = wc = 0). */
    double wc = 2.0 * M_PI * fc_hz;
    int ih = n2;
    for (int i = 0; i < n; i++) {
        double rg = 1.0 / sys->gain[i], wa = 2.0 * M_PI * sys->fa_hz[i];
        for (int j = 0; j < n2; j++)
            C[IDX(i, j, n)] = rg * Cy[IDX(i, j, n)];
        for (int j = 0; j < n; j++)
            D[IDX(i, j, n)] = rg * Dy[IDX(i, j, n)];
        if (wa > 0.0 || wc > 0.0) {
            A[IDX(ih, ih, nx)] = -wc;
            for (int j = 0; j < n2; j++)
                A[IDX(ih, j, nx)] = Cy[IDX(i, j, n)];
            for (int j = 0; j < n; j++)
                B[IDX(ih, j, nx)] = Dy[IDX(i, j, n)];
            C[IDX(i, ih, n)] = rg * (wa - wc);
            ih++;
        }
    }
done:
    free(As);
    free(Bs);
    free(X);
    free(Cy);
    free(Dy);
    return rc;
}

typedef struct mode_root {
    double w;    /* undamped-equivalent frequency |lambda| [rad/s] */
    double zeta; /* -Re(lambda) / |lambda| */
} mode_root;

static int cmp_root(const void *a, const void *b)
{
    double x = ((const mode_root *)a)->w, y = ((const mode_root *)b)->w;
    return (x > y) - (x < y);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

gfst_status gfst_sscs_coupled_modes(const gfst_sscs *sys, double *f_hz, double *zeta, double *Phi_g,
                                    gfst_err *err)
{
    GFST_NONNULL(err, sys, f_hz, zeta, Phi_g);
    int rc = gfst_sscs_check(sys, err);
    if (rc)
        return rc;
    int nm = sys->nm, n = sys->n, n2 = 2 * nm;
    size_t nn = (size_t)nm * nm;
    double *Mc = malloc(3 * nn * sizeof *Mc);
    double *w2 = malloc((size_t)nm * sizeof *w2);
    double *A = malloc((size_t)n2 * n2 * sizeof *A);
    double *B = malloc((size_t)n2 * n * sizeof *B);
    double *wr = malloc((size_t)n2 * sizeof *wr);
    double *wi = malloc((size_t)n2 * sizeof *wi);
    double *reals = malloc((size_t)n2 * sizeof *reals);
    mode_root *roots = malloc((size_t)n2 * sizeof *roots);
    if (!Mc || !w2 || !A || !B || !wr || !wi || !reals || !roots) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory");
        goto done;
    }
    double *Cc = Mc + nn, *Kc = Cc + nn;
    coupled_matrices(sys, Mc, Cc, Kc);
    /* Eq. (12): Kc Phi_g = w^2 Mc Phi_g. */
    if ((rc = gfst_la_sym_eig_gen(nm, Kc, Mc, nm, w2, Phi_g, err)))
        goto done;
    for (int i = 0; i < nm; i++)
        f_hz[i] = sqrt(fmax(w2[i], 0.0)) / (2.0 * M_PI);
    /* Damping from the eigenvalues of the Eq. (16) state matrix.  Underdamped modes give
     * a conjugate pair; an overdamped mode two real roots l1, l2 with w^2 = l1 l2. */
    if ((rc = modal_first_order(nm, n, Mc, Cc, Kc, sys->Phi_e, A, B, NULL, err)))
        goto done;
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', n2, A, n2, wr, wi, NULL, 1, NULL, 1);
    if (info != 0) {
        rc = gfst_fail(err, GFST_ELAPACK, "sys", "dgeev failed (info %d)", (int)info);
        goto done;
    }
    int nr = 0, nroot = 0;
    for (int i = 0; i < n2; i++) {
        if (wi[i] > 0.0) {
            double w = hypot(wr[i], wi[i]);
            roots[nroot].w = w;
            roots[nroot].zeta = -wr[i] / w;
            nroot++;
        } else if (wi[i] == 0.0) {
            reals[nr++] = wr[i];
        }
    }
    qsort(reals, (size_t)nr, sizeof *reals, cmp_double);
    /* Pair real roots from the slowest decay outward: consecutive in magnitude. */
    for (int i = nr - 1; i >= 1; i -= 2) {
        double l1 = reals[i], l2 = reals[i - 1], w = sqrt(fabs(l1 * l2));
        roots[nroot].w = w;
        roots[nroot].zeta = w > 0.0 ? -(l1 + l2) / (2.0 * w) : (l1 + l2 < 0.0 ? INFINITY : 0.0);
        nroot++;
    }
    qsort(roots, (size_t)nroot, sizeof *roots, cmp_root);
    for (int i = 0; i < nm; i++)
        zeta[i] = i < nroot ? roots[i].zeta : NAN;
done:
    free(Mc);
    free(w2);
    free(A);
    free(B);
    free(wr);
    free(wi);
    free(reals);
    free(roots);
    return rc;
}
