/* Unit tests: p-k and state-space flutter on cases with closed-form answers. */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "gfst/gfst.h"

/* A progress callback: counts its calls (done = 1, 2, ... of total = 40). */
static void count_calls(void *ctx, int done, int total)
{
    int *nc = ctx;
    assert_int_equal(done, nc[0] + 1);
    assert_int_equal(total, 40);
    nc[0]++;
}

/* M = I, C = 0, K = diag(1, 4), Q = [0 1; -1 0] (k-independent circulatory stiffness):
 * eigenvalues of K - qinf Q are 5/2 +- sqrt(9/4 - qinf^2): coalescence flutter at
 * qinf = 3/2 with w^2 = 5/2. */
static void test_coalescence_pk_ss(void **state)
{
    (void)state;
    const double M[4] = {1, 0, 0, 1}, C[4] = {0}, K[4] = {1, 0, 0, 4}, rho = 1.2, b = 0.5;
    enum { NK = 4, NV = 40 };
    double k[NK] = {0, 0.5, 1, 2}, V[NV];
    double complex Q[4 * NK], s[2 * NV];
    for (int q = 0; q < NK; q++) {
        Q[0 + 4 * q] = 0; Q[1 + 4 * q] = -1; Q[2 + 4 * q] = 1; Q[3 + 4 * q] = 0;
    }
    for (int i = 0; i < NV; i++)
        V[i] = 0.1 + 0.05 * i;
    double Vexact = sqrt(2.0 * 1.5 / rho), fexact = sqrt(2.5) / (2 * M_PI);
    gfst_flutter_res r;
    gfst_err e;
    assert_int_equal(gfst_flutter_pk(2, M, C, K, NK, k, Q, NV, V, rho, b, s, &r, &e), GFST_OK);
    assert_close(r.Vf, Vexact, 1e-9);
    assert_close(r.ff, fexact, 1e-5);
    assert_int_equal(r.nfail, 0);
    assert_int_equal(r.nsteps, NV);
    /* below the flutter speed the frequencies are sqrt of eig(K - qinf Q) */
    double q = 0.5 * rho * V[3] * V[3], d = sqrt(2.25 - q * q);
    assert_close(cimag(s[0 + 2 * 3]), sqrt(2.5 - d), 1e-10);
    assert_close(cimag(s[1 + 2 * 3]), sqrt(2.5 + d), 1e-10);
    /* the same as a state space without lag states (A0 = Q) */
    double A0[4] = {0, -1, 1, 0}, Z[4] = {0}, dummy = 0;
    double complex s2[2 * NV];
    gfst_flutter_res r2;
    gfst_flutter_ss_opts o;
    gfst_flutter_ss_opts_default(&o);
    int ncalls = 0;
    o.progress = count_calls;
    o.progress_ctx = &ncalls;
    assert_int_equal(gfst_flutter_ss(2, M, C, K, 0, A0, Z, Z, &dummy, &dummy, &dummy, NV, V, rho, b, &o, s2, &r2, &e),
                     GFST_OK);
    assert_int_equal(ncalls, NV);
    assert_int_equal(r2.nsteps, NV);
    assert_close(r2.Vf, Vexact, 1e-9);
    assert_close(r2.ff, fexact, 1e-5);
    assert_int_equal(r2.mode, r.mode);
}

/* One mode with aerodynamic damping only: Q = -i k c gives s^2 + (qinf b c / V) s + w^2 = 0. */
static void test_sdof_damping(void **state)
{
    (void)state;
    const double M[1] = {2}, C[1] = {0}, K[1] = {50}, rho = 1.0, b = 0.4, c = 3.0;
    enum { NK = 6, NV = 5 };
    double k[NK] = {0, 0.2, 0.4, 0.8, 1.6, 3.2}, V[NV] = {2, 4, 6, 8, 10};
    double complex Q[NK], s[NV];
    for (int q = 0; q < NK; q++)
        Q[q] = -I * k[q] * c;
    gfst_flutter_res r;
    assert_int_equal(gfst_flutter_pk(1, M, C, K, NK, k, Q, NV, V, rho, b, s, &r, NULL), GFST_OK);
    for (int i = 0; i < NV; i++) {
        double cd = 0.5 * rho * V[i] * b * c / M[0], w2 = K[0] / M[0];
        double complex ex = -cd / 2 + I * sqrt(w2 - cd * cd / 4);
        assert_cclose(s[i], ex, 1e-9);
    }
    assert_true(isnan(r.Vf));
    assert_int_equal(r.mode, 0);
    /* g = 2 Re(s) / |s| = -2 zeta, zeta = c_eq / (2 sqrt(k m)) of the same equation */
    for (int i = 0; i < NV; i++) {
        double cd = 0.5 * rho * V[i] * b * c;
        assert_close(gfst_flutter_damping(s[i]), -cd / sqrt(K[0] * M[0]), 1e-9);
    }
    assert_close(gfst_flutter_damping(0.0), 0.0, 0.0);
    assert_close(gfst_flutter_damping(3.0), 2.0, 0.0);
}

static void test_flutter_bad(void **state)
{
    (void)state;
    double M[1] = {1}, K[1] = {1}, C[1] = {0}, k[2] = {0, 1}, V[2] = {1, 2};
    double complex Q[2] = {0, 0}, s[2];
    gfst_flutter_res r;
    gfst_err e;
    assert_int_equal(gfst_flutter_pk(1, M, C, K, 2, k, Q, 2, V, -1.0, 1.0, s, &r, &e), GFST_EARG);
    assert_string_equal(e.arg, "rho");
    double Vb[2] = {2, 1};
    assert_int_equal(gfst_flutter_pk(1, M, C, K, 2, k, Q, 2, Vb, 1.0, 1.0, s, &r, &e), GFST_EARG);
    assert_string_equal(e.arg, "V");
    double kb[2] = {1, 0};
    assert_int_equal(gfst_flutter_pk(1, M, C, K, 2, kb, Q, 2, V, 1.0, 1.0, s, &r, &e), GFST_EARG);
    assert_string_equal(e.arg, "k");
    double Z[1] = {0}, Rpos[1] = {0.3}, one[1] = {1};
    assert_int_equal(gfst_flutter_ss(1, M, C, K, 1, Z, Z, Z, one, one, Rpos, 2, V, 1.0, 1.0, NULL, s, &r, &e), GFST_EARG);
    assert_string_equal(e.arg, "rfa.R");
    double M0[1] = {0};
    assert_int_equal(gfst_flutter_pk(1, M0, C, K, 2, k, Q, 2, V, 1.0, 1.0, s, &r, &e), GFST_ENOTPD);
    double Mneg[1] = {-2};
    assert_int_equal(gfst_flutter_pk(1, Mneg, C, K, 2, k, Q, 2, V, 1.0, 1.0, s, &r, &e), GFST_ENOTPD);
    assert_string_equal(e.arg, "Mhh");
    /* products that would overflow are refused before LAPACK (no XERBLA) */
    assert_int_equal(gfst_flutter_pk(1, M, C, K, 2, k, Q, 2, V, 1e308, 1.0, s, &r, &e), GFST_ENONFINITE);
    assert_string_equal(e.arg, "rho");
    assert_int_equal(gfst_flutter_pk(1, M, C, K, 2, k, Q, 2, V, 1.0, 1e308, s, &r, &e), GFST_ENONFINITE);
    assert_string_equal(e.arg, "b");
}

/* The not-a-knot spline reproduces a cubic exactly, so do its k derivatives. */
static void test_ktable_derivative(void **state)
{
    (void)state;
    enum { N = 7 };
    double k[N] = {0, 0.1, 0.3, 0.4, 0.8, 1.3, 2.0};
    double complex Q[2 * N];
    for (int q = 0; q < N; q++) {
        double x = k[q];
        Q[0 + 2 * q] = (1 + 2 * x - x * x + 0.5 * x * x * x) + I * (3 - x * x * x);
        Q[1 + 2 * q] = -x + I * (0.25 * x * x);
    }
    gfst_flutter_ktable t;
    assert_int_equal(gfst_flutter_ktable_init(&t, 2, N, k, Q, NULL), GFST_OK);
    const double xs[] = {0.0, 0.05, 0.35, 1.0, 2.0, 2.5};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
        double x = xs[i], re[2], im[2], dre[2], dim[2], re2[2], im2[2];
        gfst_flutter_ktable_eval_d(&t, x, re, im, dre, dim);
        gfst_flutter_ktable_eval(&t, x, re2, im2);
        assert_close(re[0], re2[0], 1e-14);
        assert_close(im[1], im2[1], 1e-14);
        assert_close(dre[0], 2 - 2 * x + 1.5 * x * x, 1e-10);
        assert_close(dim[0], -3 * x * x, 1e-10);
        assert_close(dre[1], -1.0, 1e-10);
        assert_close(dim[1], 0.5 * x, 1e-10);
    }
    gfst_flutter_ktable_free(&t);
}

/* Progress callback: counts the calls and checks their order. */

/* Root tracking finds the roots of the k iteration (coalescence case) and the
 * closed-form roots of the damped single mode. */
static void test_track(void **state)
{
    (void)state;
    const double M[4] = {1, 0, 0, 1}, C[4] = {0}, K[4] = {1, 0, 0, 4}, rho = 1.2, b = 0.5;
    enum { NK = 4, NV = 40, MAXS = 400 };
    double k[NK] = {0, 0.5, 1, 2}, V[NV], steps[MAXS];
    double complex Q[4 * NK], s[2 * NV], se[2 * NV];
    for (int q = 0; q < NK; q++) {
        Q[0 + 4 * q] = 0; Q[1 + 4 * q] = -1; Q[2 + 4 * q] = 1; Q[3 + 4 * q] = 0;
    }
    for (int i = 0; i < NV; i++)
        V[i] = 0.1 + 0.05 * i;
    gfst_flutter_res r, re;
    gfst_err e;
    int followed[2], ncalls = 0;
    gfst_flutter_pk_track_opts ot;
    gfst_flutter_pk_track_opts_default(&ot);
    ot.maxsteps = MAXS;
    ot.steps = steps;
    ot.progress = count_calls;
    ot.progress_ctx = &ncalls;
    assert_int_equal(gfst_flutter_pk_track(2, M, C, K, NK, k, Q, NV, V, rho, b, &ot, s, followed, &r, &e), GFST_OK);
    int ns = r.nsteps;
    assert_int_equal(gfst_flutter_pk(2, M, C, K, NK, k, Q, NV, V, rho, b, se, &re, &e), GFST_OK);
    /* the same roots; past the exact double root at qinf = 3/2 (V > 1.58) the pair
     * belongs to either mode, so there as a set */
    for (int i = 0; i < NV; i++) {
        const double complex *a = s + 2 * i, *x = se + 2 * i;
        double tol = 1e-9 * cabs(x[0]);
        if (V[i] < 1.55)
            assert_true(cabs(a[0] - x[0]) <= tol && cabs(a[1] - x[1]) <= tol);
        else
            assert_true((cabs(a[0] - x[0]) <= tol && cabs(a[1] - x[1]) <= tol) ||
                        (cabs(a[0] - x[1]) <= tol && cabs(a[1] - x[0]) <= tol));
    }
    assert_int_equal(ncalls, NV);
    assert_close(r.Vf, sqrt(2.0 * 1.5 / rho), 1e-9);
    assert_close(r.ff, sqrt(2.5) / (2 * M_PI), 1e-5);   /* at a double root: as test_coalescence_pk_ss */
    assert_true(ns >= NV && ns <= MAXS);
    assert_close(steps[0], V[0], 0.0);
    assert_close(steps[ns - 1], V[NV - 1], 0.0);
    for (int i = 1; i < ns; i++)
        assert_true(steps[i] > steps[i - 1]);

    const double M1[1] = {2}, C1[1] = {0}, K1[1] = {50}, c = 3.0;
    double k1[6] = {0, 0.2, 0.4, 0.8, 1.6, 3.2}, V1[5] = {2, 4, 6, 8, 10};
    double complex Q1[6], s1[5];
    for (int q = 0; q < 6; q++)
        Q1[q] = -I * k1[q] * c;
    assert_int_equal(gfst_flutter_pk_track(1, M1, C1, K1, 6, k1, Q1, 5, V1, 1.0, 0.4, NULL, s1, followed, &r, NULL), GFST_OK);
    assert_int_equal(followed[0], 1);
    for (int i = 0; i < 5; i++) {
        double cd = 0.5 * V1[i] * 0.4 * c / M1[0], w2 = K1[0] / M1[0];
        double complex ex = -cd / 2 + I * sqrt(w2 - cd * cd / 4);
        assert_true(cabs(s1[i] - ex) <= 1e-10 * cabs(ex));
    }
    gfst_flutter_pk_track_opts obad;
    gfst_flutter_pk_track_opts_default(&obad);
    obad.maxsteps = 5;   /* and no steps array */
    assert_int_equal(gfst_flutter_pk_track(1, M1, C1, K1, 6, k1, Q1, 5, V1, 1.0, 0.4, &obad, s1, followed, &r, &e), GFST_EARG);
    assert_string_equal(e.arg, "steps");
}

/* 1e-15 relative noise on every non-zero input entry (real and imaginary parts apart),
 * from a seeded generator (a state per call, no globals). */
typedef struct noise { unsigned long long st; } noise;
static void perturb(noise *g, size_t n, double *x, double complex *z)
{
    for (size_t i = 0; i < n; i++) {
        double u[2];
        for (int j = 0; j < 2; j++) {
            g->st = g->st * 6364136223846793005ULL + 1442695040888963407ULL;
            u[j] = 2.0 * ((double)(g->st >> 11) / 9007199254740992.0) - 1.0;
        }
        if (x)
            x[i] *= 1.0 + 1e-15 * u[0];
        else
            z[i] = creal(z[i]) * (1.0 + 1e-15 * u[0]) + I * cimag(z[i]) * (1.0 + 1e-15 * u[1]);
    }
}

/* The same roots (to 1e-9 of the largest), followed flags and flutter speed. */
static void assert_same_sweep(int n, int nv, const double complex *s, const double complex *s0,
                              const int *fl, const int *fl0, const gfst_flutter_res *r, const gfst_flutter_res *r0)
{
    double smax = 0.0;
    for (int i = 0; i < n * nv; i++)
        smax = fmax(smax, cabs(s0[i]));
    assert_true(gfst_test_cmaxdiff((size_t)n * nv, s, s0) <= 1e-9 * smax);
    for (int m = 0; fl && m < n; m++)
        assert_int_equal(fl[m], fl0[m]);
    assert_int_equal(r->mode, r0->mode);
    assert_true((isnan(r->Vf) && isnan(r0->Vf)) || fabs(r->Vf - r0->Vf) <= 1e-9 * r0->Vf);
}

/* Decisions on rounding-level quantities (a damping zero in exact arithmetic below a
 * coalescence; which real root a mode follows past a branch point) do not flip under
 * 1e-15 input noise: 10 seeds on the coalescence case and the 3-mode divergence case,
 * whose three pairs all reach the real axis: the same roots, flags and Vf by tracking,
 * by the k iteration on the grid ('eig') and (coalescence) by the state space. */
static void test_perturbed(void **state)
{
    (void)state;
    enum { NK = 4, NV = 40, NK3 = 12, NV3 = 60, NSEED = 10 };
    const double M0[4] = {1, 0, 0, 1}, K0[4] = {1, 0, 0, 4}, A00[4] = {0, -1, 1, 0}, rho = 1.2, b = 0.5;
    double C[9] = {0}, k[NK] = {0, 0.5, 1, 2}, V[NV], Z[4] = {0}, dummy = 0;
    double complex Q0[4 * NK];
    for (int q = 0; q < NK; q++) {
        Q0[0 + 4 * q] = 0; Q0[1 + 4 * q] = -1; Q0[2 + 4 * q] = 1; Q0[3 + 4 * q] = 0;
    }
    for (int i = 0; i < NV; i++)
        V[i] = 0.1 + 0.05 * i;
    /* divergence: M = diag(1 2 1), K = diag(4 50 300), Q = diag(-i k c - 0.1 k^2) + 0.02 on mode 2 */
    const double M30[9] = {1, 0, 0, 0, 2, 0, 0, 0, 1}, K30[9] = {4, 0, 0, 0, 50, 0, 0, 0, 300}, cd[3] = {0.5, 1, 2};
    double k3[NK3], V3[NV3];
    double complex Q30[9 * NK3];
    for (int j = 0; j < NK3; j++) {
        k3[j] = 2.0 * j / (NK3 - 1);
        for (int i = 0; i < 9; i++)
            Q30[i + 9 * j] = 0;
        for (int i = 0; i < 3; i++)
            Q30[4 * i + 9 * j] = -I * k3[j] * cd[i] - 0.1 * k3[j] * k3[j];
        Q30[4 + 9 * j] += 0.02;
    }
    for (int i = 0; i < NV3; i++)
        V3[i] = 1 + 199.0 * i / (NV3 - 1);
    double complex st0[2 * NV], se0[2 * NV], ss0[2 * NV], s30[3 * NV3], s3e0[3 * NV3];
    gfst_flutter_res rt0, re0, rs0, r30, r3e0;
    int ft0[2], f30[3];
    assert_int_equal(gfst_flutter_pk_track(2, M0, C, K0, NK, k, Q0, NV, V, rho, b, NULL, st0, ft0, &rt0, NULL), GFST_OK);
    assert_int_equal(gfst_flutter_pk(2, M0, C, K0, NK, k, Q0, NV, V, rho, b, se0, &re0, NULL), GFST_OK);
    assert_int_equal(gfst_flutter_ss(2, M0, C, K0, 0, A00, Z, Z, &dummy, &dummy, &dummy, NV, V, rho, b, NULL, ss0, &rs0, NULL), GFST_OK);
    assert_int_equal(gfst_flutter_pk_track(3, M30, C, K30, NK3, k3, Q30, NV3, V3, 1.2, 0.3, NULL, s30, f30, &r30, NULL), GFST_OK);
    assert_int_equal(gfst_flutter_pk(3, M30, C, K30, NK3, k3, Q30, NV3, V3, 1.2, 0.3, s3e0, &r3e0, NULL), GFST_OK);
    /* the reference answers: Vf exact; past the branch points the less stable real root,
     * mode 2 diverged (its real root > 0 at the end), on both methods ('eig' on this coarse
     * grid lets mode 3 jump between real roots, tracking does not) */
    double Vexact = sqrt(2.0 * 1.5 / rho);
    assert_close(rt0.Vf, Vexact, 1e-9);
    assert_close(re0.Vf, Vexact, 1e-9);
    assert_close(rs0.Vf, Vexact, 1e-9);
    assert_true(creal(s30[3 * NV3 - 2]) > 0.0 && cimag(s30[3 * NV3 - 2]) == 0.0);
    assert_int_equal(f30[0] + f30[1] + f30[2], 0);   /* all three pairs became real */
    assert_true(creal(s3e0[3 * NV3 - 2]) > 0.0 && cimag(s3e0[3 * NV3 - 2]) == 0.0);
    assert_cclose(s3e0[3 * NV3 - 2], s30[3 * NV3 - 2], 1e-9 * cabs(s30[3 * NV3 - 2]));
    for (int seed = 1; seed <= NSEED; seed++) {
        noise g = {0x9e3779b97f4a7c15ULL * (unsigned long long)seed};
        double M[4], K[4], A0[4], M3[9], K3[9];
        double complex Q[4 * NK], Q3[9 * NK3], st[2 * NV], se[2 * NV], ss[2 * NV], s3[3 * NV3], s3e[3 * NV3];
        memcpy(M, M0, sizeof M); memcpy(K, K0, sizeof K); memcpy(A0, A00, sizeof A0); memcpy(Q, Q0, sizeof Q);
        memcpy(M3, M30, sizeof M3); memcpy(K3, K30, sizeof K3); memcpy(Q3, Q30, sizeof Q3);
        perturb(&g, 4, M, NULL); perturb(&g, 4, K, NULL); perturb(&g, 4, A0, NULL); perturb(&g, 4 * NK, NULL, Q);
        perturb(&g, 9, M3, NULL); perturb(&g, 9, K3, NULL); perturb(&g, 9 * NK3, NULL, Q3);
        gfst_flutter_res rt, re, rs, r3, r3e;
        int ft[2], f3[3];
        assert_int_equal(gfst_flutter_pk_track(2, M, C, K, NK, k, Q, NV, V, rho, b, NULL, st, ft, &rt, NULL), GFST_OK);
        assert_same_sweep(2, NV, st, st0, ft, ft0, &rt, &rt0);
        assert_int_equal(gfst_flutter_pk(2, M, C, K, NK, k, Q, NV, V, rho, b, se, &re, NULL), GFST_OK);
        assert_same_sweep(2, NV, se, se0, NULL, NULL, &re, &re0);
        assert_int_equal(gfst_flutter_ss(2, M, C, K, 0, A0, Z, Z, &dummy, &dummy, &dummy, NV, V, rho, b, NULL, ss, &rs, NULL), GFST_OK);
        assert_same_sweep(2, NV, ss, ss0, NULL, NULL, &rs, &rs0);
        assert_int_equal(gfst_flutter_pk_track(3, M3, C, K3, NK3, k3, Q3, NV3, V3, 1.2, 0.3, NULL, s3, f3, &r3, NULL), GFST_OK);
        assert_same_sweep(3, NV3, s3, s30, f3, f30, &r3, &r30);
        assert_int_equal(gfst_flutter_pk(3, M3, C, K3, NK3, k3, Q3, NV3, V3, 1.2, 0.3, s3e, &r3e, NULL), GFST_OK);
        assert_same_sweep(3, NV3, s3e, s3e0, NULL, NULL, &r3e, &r3e0);
    }
}

/* A free-free pair (a rigid-body mode): its double zero root comes out of the in-vacuo
 * eigenproblem as two reals or as a pair of rounding size; the modes' order (elastic
 * first, by frequency; then the zero root) does not depend on which, under 1e-15 noise. */
static void test_rigid_order(void **state)
{
    (void)state;
    const double K0[4] = {1, -1, -1, 1}, M[4] = {1, 0, 0, 1}, C[4] = {0}, k[3] = {0, 1, 2}, V[3] = {1, 2, 3};
    double complex Q[12] = {0}, s[6];
    for (int q = 0; q < 3; q++)
        Q[0 + 4 * q] = Q[3 + 4 * q] = -I * 0.1 * k[q];
    for (int seed = 0; seed <= 10; seed++) {
        noise g = {0x2545f4914f6cdd1dULL * (unsigned long long)(seed + 1)};
        double K[4];
        memcpy(K, K0, sizeof K);
        if (seed > 0)
            perturb(&g, 4, K, NULL);
        K[2] = K[1];   /* symmetric */
        gfst_flutter_res r;
        for (int track = 0; track < 2; track++) {
            int fl[2];
            assert_int_equal(track ? gfst_flutter_pk_track(2, M, C, K, 3, k, Q, 3, V, 1.0, 1.0, NULL, s, fl, &r, NULL)
                                   : gfst_flutter_pk(2, M, C, K, 3, k, Q, 3, V, 1.0, 1.0, s, &r, NULL), GFST_OK);
            for (int i = 0; i < 3; i++) {
                assert_true(cimag(s[2 * i]) > 1.0);   /* the elastic mode, w ~ sqrt(2) */
                assert_true(cabs(s[2 * i + 1]) < 1e-12);   /* the rigid-body mode */
            }
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_coalescence_pk_ss),
        cmocka_unit_test(test_sdof_damping),
        cmocka_unit_test(test_flutter_bad),
        cmocka_unit_test(test_ktable_derivative),
        cmocka_unit_test(test_track),
        cmocka_unit_test(test_perturbed),
        cmocka_unit_test(test_rigid_order),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
