/* The normal-equation route of the vector fit's relaxed sigma step (src/ctrl.c), for
 * weights common to all entries: the stacked least squares of the entries' sigma
 * blocks solved from its normal equations, formed in closed form from Cauchy sums and
 * refined to the QR route's solution (corrected semi-normal equations).  Chosen by
 * gfst_ctrl_tf_opts.sigma (GFST_CTRL_SIGMA_AUTO, _NORMAL); where it fails the
 * relocation takes the QR route. */
#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <string.h>

#include "ctrl_internal.h"

/* gfst_ctrl_vf_sigma_normal refines its solution until the relative correction is below
 * VF_REFINE_TOL or stops shrinking (a correction above VF_REFINE_SHRINK times the one
 * before), at most VF_REFINE_STEPS times; it accepts the solution when the last
 * correction is below VF_REFINE_ACCEPT */
#define VF_REFINE_TOL 1e-10
#define VF_REFINE_ACCEPT 1e-10
#define VF_REFINE_SHRINK 0.25
#define VF_REFINE_STEPS 6

/* cauchy_grams sums an entry directly where |p_b + conj p_a| is below this many
 * frequency steps (the closed form would lose more than ~1e-13) */
#define VF_CAUCHY_MIN 1e-2

/* residue_basis keeps CholeskyQR2 where its first pass leaves Q' Q within this of the
 * identity (columns' condition below ~1e7), else takes Householder */
#define VF_CHOLQR_DEV 1e-3

void gfst_ctrl_vf_normal_layout(vf_work *w, gfst_bump *b)
{
    size_t K = (size_t)w->K, N = (size_t)w->N, Ne = (size_t)w->Ne, N1 = N + 1, K2 = 2 * K,
           nc = (size_t)w->Nc, E1 = Ne + 2;
    w->Hv = gfst_bump_take(b, K * E1, sizeof *w->Hv);
    w->c0 = gfst_bump_take(b, E1, sizeof *w->c0);
    w->c12 = gfst_bump_take(b, 2 * N, sizeof *w->c12);
    w->Gam = gfst_bump_take(b, N1 * N1, sizeof *w->Gam);
    w->invd = gfst_bump_take(b, N * N, sizeof *w->invd);
    w->Q1 = gfst_bump_take(b, K2 * nc, sizeof *w->Q1);
    w->Tall = gfst_bump_take(b, nc * Ne * N1, sizeof *w->Tall);
    w->Nm = gfst_bump_take(b, N1 * N1, sizeof *w->Nm);
    w->Ns = gfst_bump_take(b, N1 * N1, sizeof *w->Ns);
    w->Zr = gfst_bump_take(b, K2 * Ne, sizeof *w->Zr);
    w->Zt = gfst_bump_take(b, nc * Ne, sizeof *w->Zt);
    w->gs = gfst_bump_take(b, N1, sizeof *w->gs);
    w->rr = gfst_bump_take(b, N1, sizeof *w->rr);
    w->gv = gfst_bump_take(b, N1, sizeof *w->gv);
    w->yv = gfst_bump_take(b, N1, sizeof *w->yv);
    w->dy = gfst_bump_take(b, N1, sizeof *w->dy);
    w->somega = gfst_bump_take(b, K, sizeof *w->somega);
    w->Phis = gfst_bump_take(b, K2 * N1, sizeof *w->Phis);
    w->whs = gfst_bump_take(b, K2 * Ne, sizeof *w->whs);
    w->ua = gfst_bump_take(b, 2 * K2, sizeof *w->ua);
    w->om = gfst_bump_take(b, K, sizeof *w->om);
    w->Ps = gfst_bump_take(b, K * 2 * N, sizeof *w->Ps);
    w->Hs = gfst_bump_take(b, K * 2 * E1, sizeof *w->Hs);
    w->Mc = gfst_bump_take(b, 2 * E1 * 2 * N, sizeof *w->Mc);
    w->GA = gfst_bump_take(b, nc * nc, sizeof *w->GA);
    w->Ri = gfst_bump_take(b, nc * nc, sizeof *w->Ri);
    w->R2 = gfst_bump_take(b, nc * nc, sizeof *w->R2);
}

void gfst_ctrl_vf_normal_init(vf_work *w, const double *f_hz)
{
    const int K = w->K, Ne = w->Ne, K2 = 2 * K;
    for (int k = 0; k < K; k++)
        w->om[k] = 2.0 * M_PI * f_hz[k];
    for (int e = 0; e < Ne; e++)
        for (int k = 0; k < K; k++) {
            w->whs[IDX(k, e, K2)] = creal(w->WH[k + (size_t)K * e]);
            w->whs[IDX(K + k, e, K2)] = cimag(w->WH[k + (size_t)K * e]);
        }
    for (int k = 0; k < K; k++) {
        double a = 0.0;
        for (int e = 0; e < Ne; e++)
            a += creal(w->WH[k + (size_t)K * e] * conj(w->WH[k + (size_t)K * e]));
        w->somega[k] = sqrt(a);
    }
    /* the weights of the Cauchy sums: w w h_e (A1' X_e), sum_e |w h_e|^2
     * (sum_e X_e' X_e) and w^2 (A1' A1), and their plain sums */
    for (int e = 0; e < Ne + 2; e++) {
        double complex acc = 0.0;
        for (int k = 0; k < K; k++) {
            double complex v = e < Ne    ? w->wk[k] * w->WH[k + (size_t)K * e]
                               : e == Ne ? w->somega[k] * w->somega[k]
                                         : w->wk[k] * w->wk[k];
            w->Hv[k + (size_t)K * e] = v;
            w->Hs[k + (size_t)K * e] = creal(v);
            w->Hs[k + (size_t)K * (Ne + 2 + e)] = cimag(v);
            acc += v;
        }
        w->c0[e] = acc;
    }
    w->dsmax = 0.0;
    for (int k = 1; k < K; k++)
        w->dsmax = fmax(w->dsmax, 2.0 * M_PI * (f_hz[k] - f_hz[k - 1]));
}

/* The (N + 1) x (N + 1) products Gamma = [Phi, 1]^H diag(v) [Phi, 1] for the Ne + 2
 * weight vectors v of w->Hv, in closed form from Cauchy sums instead of K-term sums
 * for each of the (N + 1)^2 entries.  With psi_n = 1/(s - p_n) and s = i omega,
 * conj(psi_a) psi_b = (psi_b - 1/(s + conj p_a)) / -(p_b + conj p_a), so
 *     Gamma_psi(a, b) = (c(-conj p_a) - c(p_b)) / (p_b + conj p_a),
 *     Gamma_psi(a, N) = -c(-conj p_a),  Gamma_psi(N, b) = c(p_b),  Gamma_psi(N, N) = c0
 * with c(z) = sum_k v_k / (s_k - z): one complex product (Ne + 2) x K x 2N.  The
 * difference loses about eps ln(band / sigma) dw / sigma for a pole at sigma from the
 * axis (dw the frequency step): where |p_b + conj p_a| < VF_CAUCHY_MIN dw the entry is
 * summed directly.  The real
 * basis is Phi = Psi B (B: 1 for a real pole, [1 i; 1 -i] for a pair).  Out: w->Tall
 * (Nc x Ne (N + 1)) = A1' X_e = -Re(B^H Gamma_psi(v_e) B) (rows of the residue
 * columns), the upper triangle of w->Nm = sum_e X_e' X_e = Re(B^H Gamma_psi(v_Ne) B)
 * and that of w->GA = A1' A1 (v = w^2, the residue columns). */
static void cauchy_grams(vf_work *w, const double complex *p)
{
    const int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, N1 = N + 1, N2 = 2 * N, E1 = Ne + 2,
              E2 = 2 * E1;
    /* psi_n = 1/(i om - p_n) = (-pr - i (om - pi)) / (pr^2 + (om - pi)^2): real parts in
     * columns 0..N-1 of Ps, imaginary parts in N..2N-1 */
    double *Ps = w->Ps;
    for (int n = 0; n < N; n++) {
        double *cr = Ps + IDX(0, n, K), *ci = Ps + IDX(0, N + n, K);
        const double *om = w->om;
        double pr = creal(p[n]), pi = cimag(p[n]);
#pragma omp simd
        for (int k = 0; k < K; k++) {
            double y = om[k] - pi, d = pr * pr + y * y;
            cr[k] = -pr / d;
            ci[k] = -y / d;
        }
    }
    /* 1 / (p_b + conj p_a), or 0 where the closed form would cancel (summed directly) */
    double complex *inv = w->invd;
    for (int b = 0; b < N; b++)
        for (int a = 0; a < N; a++) {
            double complex d = p[b] + conj(p[a]);
            double dr = creal(d), di = cimag(d), m2 = dr * dr + di * di;
            inv[IDX(a, b, N)] = m2 > VF_CAUCHY_MIN * VF_CAUCHY_MIN * w->dsmax * w->dsmax
                                    ? (dr - I * di) / m2 : 0.0;
        }
    /* c(p_n) = sum v psi_n and c(-conj p_n) = -sum v conj(psi_n) (1/(s + conj p) =
     * -conj(psi) on the axis) from the four real sums of [vr vi]' [psr psi]: one real
     * product of half the work of the complex one */
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, E2, N2, K, 1.0, w->Hs, K, Ps, K, 0.0,
                w->Mc, E2);
    /* the assembly in real arithmetic (split parts: no complex-multiply NaN branches) */
    double *Gr = (double *)w->Gam, *Gi = Gr + (size_t)N1 * N1;
    double *c1r = (double *)w->c12, *c1i = c1r + N, *c2r = c1i + N, *c2i = c2r + N;
    const double *ir = (const double *)inv; /* interleaved: ir[2 m], ir[2 m + 1] */
    for (int e = 0; e < E1; e++) {
        /* c1 = c(p_n), c2 = c(-conj p_n) */
        for (int n = 0; n < N; n++) {
            double A = w->Mc[IDX(e, n, E2)], B = w->Mc[IDX(E1 + e, N + n, E2)],
                   C = w->Mc[IDX(e, N + n, E2)], D = w->Mc[IDX(E1 + e, n, E2)];
            c1r[n] = A - B;
            c1i[n] = C + D;
            c2r[n] = -(A + B);
            c2i[n] = C - D;
        }
        for (int b = 0; b < N; b++) {
            for (int a = 0; a < N; a++) {
                size_t m = IDX(a, b, N);
                double yr = ir[2 * m], yi = ir[2 * m + 1];
                if (yr != 0.0 || yi != 0.0) {
                    double xr = c2r[a] - c1r[b], xi = c2i[a] - c1i[b];
                    Gr[IDX(a, b, N1)] = xr * yr - xi * yi;
                    Gi[IDX(a, b, N1)] = xr * yi + xi * yr;
                } else {
                    const double *ar = Ps + IDX(0, a, K), *ai = Ps + IDX(0, N + a, K),
                                 *br = Ps + IDX(0, b, K), *bi = Ps + IDX(0, N + b, K);
                    const double complex *v = w->Hv + (size_t)K * e;
                    double complex acc = 0.0;
                    for (int k = 0; k < K; k++)
                        acc += (ar[k] - I * ai[k]) * v[k] * (br[k] + I * bi[k]);
                    Gr[IDX(a, b, N1)] = creal(acc);
                    Gi[IDX(a, b, N1)] = cimag(acc);
                }
            }
            Gr[IDX(N, b, N1)] = c1r[b];
            Gi[IDX(N, b, N1)] = c1i[b];
        }
        for (int a = 0; a < N; a++) {
            Gr[IDX(a, N, N1)] = -c2r[a];
            Gi[IDX(a, N, N1)] = -c2i[a];
        }
        Gr[IDX(N, N, N1)] = creal(w->c0[e]);
        Gi[IDX(N, N, N1)] = cimag(w->c0[e]);
        /* G B (columns: g1 + g2, i (g1 - g2)), then B^H G (rows: g1 + g2, -i (g1 - g2)) */
        for (int n = 0; n < N; n++)
            if (w->kind[n] == 1)
                for (int r = 0; r < N1; r++) {
                    size_t i1 = IDX(r, n, N1), i2 = IDX(r, n + 1, N1);
                    double ar = Gr[i1], ai = Gi[i1], br = Gr[i2], bi = Gi[i2];
                    Gr[i1] = ar + br;
                    Gi[i1] = ai + bi;
                    Gr[i2] = bi - ai;
                    Gi[i2] = ar - br;
                }
        for (int n = 0; n < N; n++)
            if (w->kind[n] == 1)
                for (int c = 0; c < N1; c++) {
                    size_t i1 = IDX(n, c, N1), i2 = IDX(n + 1, c, N1);
                    double ar = Gr[i1], ai = Gi[i1], br = Gr[i2], bi = Gi[i2];
                    Gr[i1] = ar + br;
                    Gi[i1] = ai + bi;
                    Gr[i2] = ai - bi;
                    Gi[i2] = br - ar;
                }
        if (e < Ne) {
            for (int c = 0; c < N1; c++)
                for (int r = 0; r < Nc; r++)
                    w->Tall[IDX(r, e * N1 + c, Nc)] = -Gr[IDX(r, c, N1)];
        } else if (e == Ne) {
            for (int c = 0; c < N1; c++)
                for (int r = 0; r <= c; r++)
                    w->Nm[IDX(r, c, N1)] = Gr[IDX(r, c, N1)];
        } else {
            for (int c = 0; c < Nc; c++)
                for (int r = 0; r < Nc; r++)
                    w->GA[IDX(r, c, Nc)] = r <= c ? Gr[IDX(r, c, N1)] : 0.0;
        }
    }
}

/* S x for the normal-equation route: w->Zr(:, e) = P X_e x (P = I - Q1 Q1', the
 * projection off the residue columns), with X_e x = -w h_e u, u = [Phi, 1] x. */
static void sigma_apply(vf_work *w, const double *x)
{
    const int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, K2 = 2 * K;
    const double *ur = w->ua, *ui = w->ua + K;
    cblas_dgemv(CblasColMajor, CblasNoTrans, K2, N + 1, 1.0, w->Phis, K2, x, 1, 0.0, w->ua, 1);
    for (int e = 0; e < Ne; e++) {
        const double *hr = w->whs + IDX(0, e, K2), *hi = hr + K;
        double *zr = w->Zr + IDX(0, e, K2), *zi = zr + K;
        #pragma omp simd
        for (int k = 0; k < K; k++) {
            zr[k] = hi[k] * ui[k] - hr[k] * ur[k];
            zi[k] = -(hr[k] * ui[k] + hi[k] * ur[k]);
        }
    }
    /* Q1' (X_e x) itself, not T_e x: the residual must not inherit T's rounding */
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, Nc, Ne, K2, 1.0, w->Q1, K2, w->Zr, K2,
                0.0, w->Zt, Nc);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2, Ne, Nc, -1.0, w->Q1, K2, w->Zt,
                Nc, 1.0, w->Zr, K2);
}

/* g = sum_e X_e' z_e for z_e = w->Zr(:, e): -[Phi, 1]' (sum_e conj(w h_e) z_e) in real
 * and imaginary rows. */
static void sigma_adjoint(vf_work *w, double *g)
{
    const int K = w->K, N = w->N, Ne = w->Ne, K2 = 2 * K;
    double *ar = w->ua + K2, *ai = ar + K;
    memset(ar, 0, (size_t)K2 * sizeof *ar);
    for (int e = 0; e < Ne; e++) {
        const double *hr = w->whs + IDX(0, e, K2), *hi = hr + K;
        const double *zr = w->Zr + IDX(0, e, K2), *zi = zr + K;
        #pragma omp simd
        for (int k = 0; k < K; k++) {
            ar[k] += hr[k] * zr[k] + hi[k] * zi[k];
            ai[k] += hr[k] * zi[k] - hi[k] * zr[k];
        }
    }
    cblas_dgemv(CblasColMajor, CblasTrans, K2, N + 1, -1.0, w->Phis, K2, ar, 1, 0.0, g, 1);
}

/* Q1 R1 = A1, A1 = [Phi_w, 1_w] the residue columns (2K x Nc), for the normal route: Q1 into
 * w->Q1, R1^-1 into w->Ri.  By CholeskyQR2 (Yamamoto et al. 2015) from the Gram A1' A1
 * of cauchy_grams: R from its Cholesky factor, Q = A1 R^-1, repeated once on Q, which
 * makes Q1 orthonormal to rounding while A1 is far from rank deficient (the first Q
 * orthonormal within VF_CHOLQR_DEV; columns of partial fractions have condition
 * numbers in the tens to thousands).  Otherwise, or if a Cholesky fails, by Householder
 * (gfst_ctrl_vf_residue_reflectors).  Returns nonzero only if both fail. */
static int residue_basis(vf_work *w)
{
    const int K = w->K, Nc = w->Nc, K2 = 2 * K;
    double *Q = w->Q1, *Ri = w->Ri, *R2 = w->R2;
    memcpy(Ri, w->GA, (size_t)Nc * Nc * sizeof *Ri);
    int ok = LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', Nc, Ri, Nc) == 0 &&
             LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', Nc, Ri, Nc) == 0;
    if (ok) {
        /* Q = A1 R^-1 (A1 = [Phi, 1] itself with uniform weights) */
        if (w->unitw) {
            for (int j = 0; j < Nc; j++)
                for (int i = j + 1; i < Nc; i++)
                    Ri[IDX(i, j, Nc)] = 0.0;
            cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2, Nc, Nc, 1.0, w->Phis, K2, Ri,
                        Nc, 0.0, Q, K2);
        } else {
            for (int n = 0; n < Nc; n++) {
                const double *b = w->Phis + IDX(0, n, K2);
                double *q = Q + IDX(0, n, K2);
                for (int k = 0; k < K; k++) {
                    q[k] = w->wk[k] * b[k];
                    q[K + k] = w->wk[k] * b[K + k];
                }
            }
            cblas_dtrmm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, K2, Nc,
                        1.0, Ri, Nc, Q, K2);
        }
        /* once more on Q: R2 = chol(Q' Q), Q1 = Q R2^-1, R1^-1 = R^-1 R2^-1 */
        cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, Nc, Nc, K2, 1.0, Q, K2, Q, K2, 0.0, R2,
                    Nc);
        /* the first pass must have left Q near orthonormal (the Gram's conditioning) */
        double dev = 0.0;
        for (int j = 0; j < Nc; j++)
            for (int i = 0; i < Nc; i++) {
                dev = fmax(dev, fabs(R2[IDX(i, j, Nc)] - (i == j)));
                if (i > j)
                    R2[IDX(i, j, Nc)] = 0.0;
            }
        ok = dev < VF_CHOLQR_DEV && LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', Nc, R2, Nc) == 0 &&
             LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', Nc, R2, Nc) == 0;
        if (ok) {
            cblas_dtrmm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, K2, Nc,
                        1.0, R2, Nc, Q, K2);
            cblas_dtrmm(CblasColMajor, CblasRight, CblasUpper, CblasNoTrans, CblasNonUnit, Nc, Nc,
                        1.0, R2, Nc, Ri, Nc);
            return 0;
        }
    }
    /* Householder: Q1 = the first Nc columns of I - V T V' = E - V (T V1'), V = [V1; V2]
     * the reflectors below the diagonal of w->M (V1 unit lower triangular) */
    if (gfst_ctrl_vf_residue_reflectors(w, 0) != 0)
        return 1;
    const double *A1 = w->M;
    double *TV = R2; /* Nc x Nc scratch */
    for (int j = 0; j < Nc; j++)
        memcpy(TV + IDX(0, j, Nc), w->Tv + IDX(0, j, Nc), (size_t)Nc * sizeof *TV);
    cblas_dtrmm(CblasColMajor, CblasRight, CblasLower, CblasTrans, CblasUnit, Nc, Nc, 1.0, A1, K2,
                TV, Nc);
    for (int j = 0; j < Nc; j++)
        memcpy(Q + IDX(0, j, K2), TV + IDX(0, j, Nc), (size_t)Nc * sizeof *TV);
    cblas_dtrmm(CblasColMajor, CblasLeft, CblasLower, CblasNoTrans, CblasUnit, Nc, Nc, -1.0, A1, K2,
                Q, K2);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2 - Nc, Nc, Nc, -1.0, A1 + Nc, K2, TV,
                Nc, 0.0, Q + Nc, K2);
    for (int j = 0; j < Nc; j++)
        Q[IDX(j, j, K2)] += 1.0;
    for (int j = 0; j < Nc; j++)
        for (int i = 0; i < Nc; i++)
            Ri[IDX(i, j, Nc)] = i <= j ? A1[IDX(i, j, K2)] : 0.0;
    return LAPACKE_dtrtri_work(LAPACK_COL_MAJOR, 'U', 'N', Nc, Ri, Nc) != 0;
}

/* The relaxed sigma step by the normal equations of the stacked blocks, for common
 * weights: sum_e R22_e' R22_e = sum_e X_e' P X_e = G - sum_e T_e' T_e with
 * G = sum_e X_e' X_e = Re([Phi, 1]^H diag(sum_e |w h_e|^2) [Phi, 1]) and
 * T_e = Q1' X_e = R1^-T A1' X_e, the Gram-type products G and A1' X_e in closed form
 * from Cauchy sums (cauchy_grams: O(K N Ne) work instead of O(K N^2 Ne)) and Q1 R1 = A1
 * by residue_basis.  The normal equations lose accuracy (they square the condition
 * number, and G - T'T cancels), so the solution is refined with residuals computed
 * through P = I - Q1 Q1' itself (corrected semi-normal equations, Bjorck 1996, section
 * 6.6.5) until the correction is below VF_REFINE_TOL: the least-squares solution of the
 * QR route to its accuracy.  Returns 0 with ct (N) and *dt, or 1 when this route does
 * not apply (a Cholesky fails, the refinement stalls above VF_REFINE_ACCEPT, or d~ is
 * degenerate): the caller then takes the QR route.  *sse as r22_common's, from
 * explicit residuals. */
int gfst_ctrl_vf_sigma_normal(vf_work *w, const double complex *p, double *sse, double *ct,
                              double *dt)
{
    const int K = w->K, N = w->N, Ne = w->Ne, Nc = w->Nc, N1 = N + 1, K2 = 2 * K;
    const int NN = Ne * N1;
    for (int n = 0; n <= N; n++) {
        const double complex *ph = w->Phi + (size_t)K * n;
        double *b = w->Phis + IDX(0, n, K2);
        for (int k = 0; k < K; k++) {
            b[k] = n < N ? creal(ph[k]) : 1.0;
            b[K + k] = n < N ? cimag(ph[k]) : 0.0;
        }
    }
    /* A1' X_e (in Tall), sum_e X_e' X_e (in Nm) and A1' A1 (in GA) from Cauchy sums */
    cauchy_grams(w, p);
    /* Q1 R1 = A1, and R1^-1 in w->Ri */
    if (residue_basis(w) != 0)
        return 1;
    /* T_e = Q1' X_e = R1^-T A1' X_e (R1^-1 written out: a product beats a triangular
     * solve for this small triangle) */
    memcpy(w->X, w->Tall, (size_t)Nc * NN * sizeof *w->X);
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, Nc, NN, Nc, 1.0, w->Ri, Nc, w->X, Nc, 0.0,
                w->Tall, Nc);
    /* residue-fit errors P w h_e, explicitly (no cancellation) */
    for (int e = 0; e < Ne; e++) {
        for (int k = 0; k < K2; k++)
            w->Zr[IDX(k, e, K2)] = -w->whs[IDX(k, e, K2)];
        memcpy(w->Zt + IDX(0, e, Nc), w->Tall + IDX(0, e * N1 + N, Nc), (size_t)Nc * sizeof *w->Zt);
    }
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, K2, Ne, Nc, -1.0, w->Q1, K2, w->Zt, Nc,
                1.0, w->Zr, K2);
    *sse = cblas_ddot(K2 * Ne, w->Zr, 1, w->Zr, 1);
    /* G (from cauchy_grams, in Nm), minus T_e' T_e */
    for (int e = 0; e < Ne; e++)
        cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, N1, Nc, -1.0, w->Tall + IDX(0, e * N1, Nc),
                    Nc, 1.0, w->Nm, N1);
    /* the relaxation row, as in vf_relocate's QR route */
    double scl = sqrt(w->hn2) / K, bK = scl * K;
    for (int n = 0; n < N; n++) {
        double sum = 0.0;
        for (int k = 0; k < K; k++)
            sum += creal(w->Phi[IDX(k, n, K)]);
        w->rr[n] = scl * sum;
    }
    w->rr[N] = bK;
    cblas_dsyr(CblasColMajor, CblasUpper, N1, 1.0, w->rr, 1, w->Nm, N1);
    /* column scaling (the QR route's), Cholesky of the scaled matrix */
    for (int c = 0; c < N1; c++) {
        if (!(w->Nm[IDX(c, c, N1)] > 0.0))
            return 1;
        w->gs[c] = 1.0 / sqrt(w->Nm[IDX(c, c, N1)]);
    }
    for (int j = 0; j < N1; j++)
        for (int i = 0; i <= j; i++)
            w->Ns[IDX(i, j, N1)] = w->gs[i] * w->Nm[IDX(i, j, N1)] * w->gs[j];
    if (LAPACKE_dpotrf_work(LAPACK_COL_MAJOR, 'U', N1, w->Ns, N1) != 0)
        return 1;
    for (int c = 0; c < N1; c++)
        w->yv[c] = w->gs[c] * w->rr[c] * bK;
    if (LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', N1, 1, w->Ns, N1, w->yv, N1) != 0)
        return 1;
    /* refinement: y += Ns^-1 D S~' (b - S~ D y), S~ = [S; relaxation row] */
    double step = INFINITY;
    for (int it = 0; it < VF_REFINE_STEPS; it++) {
        double prev = step;
        for (int c = 0; c < N1; c++)
            w->gv[c] = w->gs[c] * w->yv[c];
        double rho_r = bK - cblas_ddot(N1, w->rr, 1, w->gv, 1);
        sigma_apply(w, w->gv);
        sigma_adjoint(w, w->dy);
        for (int c = 0; c < N1; c++)
            w->dy[c] = w->gs[c] * (rho_r * w->rr[c] - w->dy[c]);
        if (LAPACKE_dpotrs_work(LAPACK_COL_MAJOR, 'U', N1, 1, w->Ns, N1, w->dy, N1) != 0)
            return 1;
        double dmax = 0.0, ymax = 0.0;
        for (int c = 0; c < N1; c++) {
            w->yv[c] += w->dy[c];
            dmax = fmax(dmax, fabs(w->dy[c]));
            ymax = fmax(ymax, fabs(w->yv[c]));
        }
        step = ymax > 0.0 ? dmax / ymax : INFINITY;
        /* done once the correction is below VF_REFINE_TOL, or where the corrections
         * stop shrinking (the least squares' own sensitivity to rounding) */
        if (step <= VF_REFINE_TOL || step > VF_REFINE_SHRINK * prev)
            break;
    }
    if (!(step <= VF_REFINE_ACCEPT))
        return 1;
    for (int c = 0; c < N1; c++)
        w->gv[c] = w->gs[c] * w->yv[c];
    if (fabs(w->gv[N]) < VF_DTILDE_MIN)
        return 1;
    memcpy(ct, w->gv, (size_t)N * sizeof *ct);
    *dt = w->gv[N];
    return 0;
}

