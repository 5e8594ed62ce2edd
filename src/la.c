/* Dense linear-algebra helpers (LAPACKE, CBLAS). */
#include "gfst/la.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nonnull_internal.h"

gfst_status gfst_la_check_finite(size_t n, const double *x, const char *arg, gfst_err *err)
{
    if (n > 0)   /* an empty array may be NULL */
        GFST_NONNULL(err, x);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return gfst_fail(err, GFST_ENONFINITE, arg,
                             "%s has a NaN or Inf value (element %zu)", arg, i + 1);
    return GFST_OK;
}

gfst_status gfst_la_check_symmetric(int n, const double *A, double rtol, const char *arg, gfst_err *err)
{
    GFST_NONNULL_IF(n > 0, err, A);
    double amax = 0.0;
    for (size_t i = 0; i < (size_t)n * (size_t)n; i++)
        amax = fmax(amax, fabs(A[i]));
    for (int j = 0; j < n; j++)
        for (int i = j + 1; i < n; i++)
            if (fabs(A[i + (size_t)n * j] - A[j + (size_t)n * i]) > rtol * amax)
                return gfst_fail(err, GFST_ENOTSYM, arg,
                                 "%s must be symmetric (element (%d,%d) differs from (%d,%d))",
                                 arg, i + 1, j + 1, j + 1, i + 1);
    return GFST_OK;
}

gfst_status gfst_la_sym_eig_gen(int n, const double *K, const double *M, int nev,
                                double *w2, double *Phi, gfst_err *err)
{
    GFST_NONNULL(err, K, M, w2, Phi);
    if (n < 1 || nev < 1 || nev > n)
        return gfst_fail(err, GFST_EARG, "nmodes",
                         "nmodes must be between 1 and the number of DOFs (%d)", n);
    size_t nn = (size_t)n * n;
    double *a = malloc(nn * sizeof *a);
    double *b = malloc(nn * sizeof *b);
    double *w = malloc((size_t)n * sizeof *w);
    lapack_int *ifail = malloc((size_t)n * sizeof *ifail);
    int rc = GFST_OK;
    if (!a || !b || !w || !ifail) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for a %d-DOF eigenproblem", n);
        goto done;
    }
    memcpy(a, K, nn * sizeof *a);
    memcpy(b, M, nn * sizeof *b);
    lapack_int m = 0;
    /* dsygvx: type 1 problem A x = lambda B x, eigenvalues il..iu, B-orthonormal vectors. */
    lapack_int info = LAPACKE_dsygvx(LAPACK_COL_MAJOR, 1, 'V', 'I', 'U', n, a, n, b, n,
                                     0.0, 0.0, 1, nev, 2.0 * LAPACKE_dlamch('S'), &m, w,
                                     Phi, n, ifail);
    if (info > n) {
        rc = gfst_fail(err, GFST_ENOTPD, "M", "M must be positive definite "
                       "(its leading minor of order %d is not positive)", (int)(info - n));
    } else if (info != 0 || m != nev) {
        rc = gfst_fail(err, GFST_ELAPACK, "K", "dsygvx failed (info %d)", (int)info);
    } else {
        memcpy(w2, w, (size_t)nev * sizeof *w2);
    }
done:
    free(a);
    free(b);
    free(w);
    free(ifail);
    return rc;
}

void gfst_la_pr_free(gfst_la_pr *pr)
{
    if (!pr)
        return;
    free(pr->lambda);
    free(pr->res);
    free(pr->D);
    memset(pr, 0, sizeof *pr);
}

gfst_status gfst_la_pr_from_ss(int nx, int nu, int ny, const double *A, const double *B,
                               const double *C, const double *D, double rcond_min,
                               gfst_la_pr *pr, gfst_err *err)
{
    GFST_NONNULL(err, pr);
    GFST_NONNULL_IF(nx > 0, err, A);
    GFST_NONNULL_IF(nx > 0 && nu > 0, err, B);
    GFST_NONNULL_IF(nx > 0 && ny > 0, err, C);
    GFST_NONNULL_IF(nu > 0 && ny > 0, err, D);
    memset(pr, 0, sizeof *pr);
    if (nx < 0 || nu < 1 || ny < 1)
        return gfst_fail(err, GFST_ESIZE, "A", "state space needs nx >= 0, nu >= 1, ny >= 1");
    size_t nxs = (size_t)nx;
    int rc = GFST_OK;
    double *a = malloc((nxs * nxs + 1) * sizeof *a);
    double *wr = malloc((nxs + 1) * sizeof *wr);
    double *wi = malloc((nxs + 1) * sizeof *wi);
    double *vr = malloc((nxs * nxs + 1) * sizeof *vr);
    double complex *V = malloc((nxs * nxs + 1) * sizeof *V);
    double complex *W = malloc((nxs * nu + 1) * sizeof *W);   /* V^-1 B */
    double complex *Ct = malloc((nxs * ny + 1) * sizeof *Ct); /* C V */
    lapack_int *ipiv = malloc((nxs + 1) * sizeof *ipiv);
    pr->lambda = malloc((nxs + 1) * sizeof *pr->lambda);
    pr->res = malloc(((size_t)ny * nu * nxs + 1) * sizeof *pr->res);
    pr->D = malloc((size_t)ny * nu * sizeof *pr->D);
    if (!a || !wr || !wi || !vr || !V || !W || !Ct || !ipiv || !pr->lambda || !pr->res || !pr->D) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for a %d-state system", nx);
        goto done;
    }
    pr->nx = nx;
    pr->nu = nu;
    pr->ny = ny;
    memcpy(pr->D, D, (size_t)ny * nu * sizeof *pr->D);
    pr->rcond = 1.0;
    if (nx == 0)
        goto done;
    memcpy(a, A, nxs * nxs * sizeof *a);
    lapack_int info = LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'V', nx, a, nx, wr, wi,
                                    NULL, 1, vr, nx);
    if (info != 0) {
        rc = gfst_fail(err, GFST_ELAPACK, "A", "dgeev failed (info %d)", (int)info);
        goto done;
    }
    /* Unpack dgeev's real storage of complex-conjugate eigenvector pairs. */
    for (int k = 0; k < nx; k++) {
        pr->lambda[k] = wr[k] + I * wi[k];
        if (wi[k] == 0.0) {
            for (int i = 0; i < nx; i++)
                V[i + nxs * k] = vr[i + nxs * k];
        } else if (wi[k] > 0.0 && k + 1 < nx) {
            for (int i = 0; i < nx; i++) {
                double re = vr[i + nxs * k], im = vr[i + nxs * (k + 1)];
                V[i + nxs * k] = re + I * im;
                V[i + nxs * (k + 1)] = re - I * im;
            }
            pr->lambda[k + 1] = wr[k + 1] + I * wi[k + 1];
            k++;
        }
    }
    double anorm = LAPACKE_zlange(LAPACK_COL_MAJOR, '1', nx, nx, V, nx);
    info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, nx, nx, V, nx, ipiv);
    double rcond = 0.0;
    if (info == 0)
        LAPACKE_zgecon(LAPACK_COL_MAJOR, '1', nx, V, nx, anorm, &rcond);
    pr->rcond = rcond;
    if (info != 0 || !(rcond >= rcond_min)) {
        rc = gfst_fail(err, GFST_ESINGULAR, "A",
                       "the state matrix is too close to defective for a pole-residue form "
                       "(eigenvector rcond %.3g)", rcond);
        goto done;
    }
    for (int j = 0; j < nu; j++)
        for (int i = 0; i < nx; i++)
            W[i + nxs * j] = B[i + nxs * j];
    LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', nx, nu, V, nx, ipiv, W, nx);
    /* Ct = C V: rebuild V (LU overwrote it). */
    for (int k = 0; k < nx; k++) {
        for (int i = 0; i < ny; i++) {
            double complex sum = 0.0;
            for (int l = 0; l < nx; l++) {
                double complex v;
                if (wi[k] == 0.0)
                    v = vr[l + nxs * k];
                else if (wi[k] > 0.0)
                    v = vr[l + nxs * k] + I * vr[l + nxs * (k + 1)];
                else
                    v = vr[l + nxs * (k - 1)] - I * vr[l + nxs * k];
                sum += C[i + (size_t)ny * l] * v;
            }
            Ct[i + (size_t)ny * k] = sum;
        }
    }
    for (int k = 0; k < nx; k++)
        for (int j = 0; j < nu; j++)
            for (int i = 0; i < ny; i++)
                pr->res[(size_t)(i + ny * j) + (size_t)ny * nu * k] =
                    Ct[i + (size_t)ny * k] * W[k + nxs * j];
done:
    free(a);
    free(wr);
    free(wi);
    free(vr);
    free(V);
    free(W);
    free(Ct);
    free(ipiv);
    if (rc != GFST_OK)
        gfst_la_pr_free(pr);
    return rc;
}

/* 1/z: conj(z)/|z|^2 where |z|^2 is safely in range, else C's division (which scales
 * against overflow, and is several times slower) */
static inline double complex recip(double complex z)
{
    double re = creal(z), im = cimag(z), d = re * re + im * im;
    if (d > 1e-300 && d < 1e300)
        return CMPLX(re / d, -im / d);
    return 1.0 / z;
}

gfst_status gfst_la_pr_eval(const gfst_la_pr *pr, int nf, const double complex *s,
                            double complex *H, gfst_err *err)
{
    GFST_NONNULL(err, pr);
    GFST_NONNULL_IF(nf > 0, err, s, H);
    enum { CHUNK = 256 };
    int nx = pr->nx, m = pr->ny * pr->nu;
    double complex *R = malloc(((size_t)nx * CHUNK + 1) * sizeof *R);
    if (!R)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the frequency response");
    const double complex one = 1.0;
    for (int f0 = 0; f0 < nf; f0 += CHUNK) {
        int nc = nf - f0 < CHUNK ? nf - f0 : CHUNK;
        for (int j = 0; j < nc; j++)
            for (int k = 0; k < nx; k++)
                R[k + (size_t)nx * j] = recip(s[f0 + j] - pr->lambda[k]);
        double complex *Hc = H + (size_t)m * f0;
        for (int j = 0; j < nc; j++)
            for (int i = 0; i < m; i++)
                Hc[i + (size_t)m * j] = pr->D[i];
        if (nx > 0)
            cblas_zgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, m, nc, nx, &one, pr->res, m,
                        R, nx, &one, Hc, m);
    }
    free(R);
    return GFST_OK;
}

/* Required pointers of a frequency response (an empty dimension allows NULL). */
static gfst_status freqresp_args(int nx, int nu, int ny, const double *A, const double *B, const double *C,
                                 const double *D, int nf, const double complex *s, double complex *H,
                                 gfst_err *err)
{
    GFST_NONNULL_IF(nx > 0, err, A);
    GFST_NONNULL_IF(nx > 0 && nu > 0, err, B);
    GFST_NONNULL_IF(nx > 0 && ny > 0, err, C);
    GFST_NONNULL_IF(nu > 0 && ny > 0, err, D);
    GFST_NONNULL_IF(nf > 0, err, s);
    GFST_NONNULL_IF(nf > 0 && nu > 0 && ny > 0, err, H);
    return GFST_OK;
}

/* The direct route, arguments checked. */
static gfst_status freqresp_direct(int nx, int nu, int ny, const double *A, const double *B,
                                   const double *C, const double *D, int nf,
                                   const double complex *s, double complex *H, gfst_err *err)
{
    size_t nxs = (size_t)nx;
    double complex *Z = malloc((nxs * nxs + 1) * sizeof *Z);
    double complex *X = malloc((nxs * nu + 1) * sizeof *X);
    lapack_int *ipiv = malloc((nxs + 1) * sizeof *ipiv);
    int rc = GFST_OK;
    if (!Z || !X || !ipiv) {
        rc = gfst_fail(err, GFST_ENOMEM, "", "out of memory for a %d-state system", nx);
        goto done;
    }
    for (int f = 0; f < nf; f++) {
        double complex *Hf = H + (size_t)ny * nu * f;
        for (size_t i = 0; i < (size_t)ny * nu; i++)
            Hf[i] = D[i];
        if (nx == 0)
            continue;
        for (size_t i = 0; i < nxs * nxs; i++)
            Z[i] = -A[i];
        for (int i = 0; i < nx; i++)
            Z[i + nxs * i] += s[f];
        for (size_t i = 0; i < nxs * nu; i++)
            X[i] = B[i];
        lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, nx, nu, Z, nx, ipiv, X, nx);
        if (info != 0) {
            rc = gfst_fail(err, GFST_ESINGULAR, "f_hz",
                           "s I - A is singular at frequency point %d (a pole on the axis)", f + 1);
            goto done;
        }
        for (int j = 0; j < nu; j++)
            for (int i = 0; i < ny; i++) {
                double complex sum = 0.0;
                for (int l = 0; l < nx; l++)
                    sum += C[i + (size_t)ny * l] * X[l + nxs * j];
                Hf[i + (size_t)ny * j] += sum;
            }
    }
done:
    free(Z);
    free(X);
    free(ipiv);
    return rc;
}

gfst_status gfst_la_ss_freqresp_direct(int nx, int nu, int ny, const double *A, const double *B,
                                       const double *C, const double *D, int nf,
                                       const double complex *s, double complex *H, gfst_err *err)
{
    gfst_status rc = freqresp_args(nx, nu, ny, A, B, C, D, nf, s, H, err);
    return rc != GFST_OK ? rc : freqresp_direct(nx, nu, ny, A, B, C, D, nf, s, H, err);
}

gfst_status gfst_la_ss_freqresp(int nx, int nu, int ny, const double *A, const double *B,
                                const double *C, const double *D, int nf,
                                const double complex *s, double complex *H, gfst_err *err)
{
    gfst_status rc0 = freqresp_args(nx, nu, ny, A, B, C, D, nf, s, H, err);
    if (rc0 != GFST_OK)
        return rc0;
    gfst_la_pr pr;
    /* Below ~1e-8 the residues lose more digits than a direct solve would. */
    int rc = gfst_la_pr_from_ss(nx, nu, ny, A, B, C, D, 1e-8, &pr, NULL);
    if (rc == GFST_OK) {
        rc = gfst_la_pr_eval(&pr, nf, s, H, err);
        gfst_la_pr_free(&pr);
        return rc;
    }
    if (rc == GFST_ENOMEM)
        return gfst_fail(err, rc, "", "out of memory for a %d-state system", nx);
    return freqresp_direct(nx, nu, ny, A, B, C, D, nf, s, H, err);
}

gfst_status gfst_la_expm(int n, const double *A, double *E, gfst_err *err)
{
    /* Pade [13/13] coefficients b_0..b_13 and theta_13 (Higham 2005, Table 2.3). */
    static const double b[14] = {64764752532480000.0, 32382376266240000.0, 7771770303897600.0,
                                 1187353796428800.0, 129060195264000.0, 10559470521600.0,
                                 670442572800.0, 33522128640.0, 1323241920.0, 40840800.0,
                                 960960.0, 16380.0, 182.0, 1.0};
    const double theta13 = 5.371920351148152;
    if (n < 1)
        return gfst_fail(err, GFST_ESIZE, "A", "A must be a non-empty square matrix");
    if (!A || !E)
        return gfst_fail(err, GFST_EARG, "A", "A and E must not be NULL");
    size_t nn = (size_t)n * n;
    int rc = gfst_la_check_finite(nn, A, "A", err);
    if (rc)
        return rc;
    double *w = malloc(7 * nn * sizeof *w);
    lapack_int *ipiv = malloc((size_t)n * sizeof *ipiv);
    if (!w || !ipiv) {
        free(w);
        free(ipiv);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the matrix exponential");
    }
    double *As = w, *A2 = w + nn, *A4 = w + 2 * nn, *A6 = w + 3 * nn, *U = w + 4 * nn, *V = w + 5 * nn,
           *T = w + 6 * nn;
    double nrm = LAPACKE_dlange(LAPACK_COL_MAJOR, '1', n, n, A, n);
    int s = nrm > theta13 ? (int)ceil(log2(nrm / theta13)) : 0;
    double sc = ldexp(1.0, -s);
    for (size_t i = 0; i < nn; i++)
        As[i] = sc * A[i];
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, As, n, As, n, 0.0, A2, n);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, A2, n, A2, n, 0.0, A4, n);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, A2, n, A4, n, 0.0, A6, n);
    /* U = A [A6 (b13 A6 + b11 A4 + b9 A2) + b7 A6 + b5 A4 + b3 A2 + b1 I],
     * V = A6 (b12 A6 + b10 A4 + b8 A2) + b6 A6 + b4 A4 + b2 A2 + b0 I */
    for (size_t i = 0; i < nn; i++) {
        T[i] = b[13] * A6[i] + b[11] * A4[i] + b[9] * A2[i];
        E[i] = b[12] * A6[i] + b[10] * A4[i] + b[8] * A2[i];
    }
    for (size_t i = 0; i < nn; i++) {
        U[i] = b[7] * A6[i] + b[5] * A4[i] + b[3] * A2[i];
        V[i] = b[6] * A6[i] + b[4] * A4[i] + b[2] * A2[i];
    }
    for (int i = 0; i < n; i++) {
        U[i + (size_t)n * i] += b[1];
        V[i + (size_t)n * i] += b[0];
    }
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, A6, n, T, n, 1.0, U, n);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, A6, n, E, n, 1.0, V, n);
    cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, As, n, U, n, 0.0, T, n);
    /* (V - U) E = V + U */
    for (size_t i = 0; i < nn; i++) {
        E[i] = V[i] + T[i];
        A2[i] = V[i] - T[i];
    }
    lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, n, n, A2, n, ipiv, E, n);
    if (info != 0) {
        free(w);
        free(ipiv);
        return gfst_fail(err, GFST_ESINGULAR, "A", "the Pade denominator of exp(A) is singular");
    }
    for (int k = 0; k < s; k++) {
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, n, n, n, 1.0, E, n, E, n, 0.0, T, n);
        memcpy(E, T, nn * sizeof *E);
    }
    free(w);
    free(ipiv);
    return GFST_OK;
}
