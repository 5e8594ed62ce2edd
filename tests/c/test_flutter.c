/* Unit tests: p-k and state-space flutter on cases with closed-form answers. */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "gfst/gfst.h"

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
    /* below the flutter speed the frequencies are sqrt of eig(K - qinf Q) */
    double q = 0.5 * rho * V[3] * V[3], d = sqrt(2.25 - q * q);
    assert_close(cimag(s[0 + 2 * 3]), sqrt(2.5 - d), 1e-10);
    assert_close(cimag(s[1 + 2 * 3]), sqrt(2.5 + d), 1e-10);
    /* the same as a state space without lag states (A0 = Q) */
    double A0[4] = {0, -1, 1, 0}, Z[4] = {0}, dummy = 0;
    double complex s2[2 * NV];
    gfst_flutter_res r2;
    assert_int_equal(gfst_flutter_ss(2, M, C, K, 0, A0, Z, Z, &dummy, &dummy, &dummy, NV, V, rho, b, s2, &r2, &e),
                     GFST_OK);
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
    assert_int_equal(gfst_flutter_ss(1, M, C, K, 1, Z, Z, Z, one, one, Rpos, 2, V, 1.0, 1.0, s, &r, &e), GFST_EARG);
    assert_string_equal(e.arg, "rfa.R");
    double M0[1] = {0};
    assert_int_equal(gfst_flutter_pk(1, M0, C, K, 2, k, Q, 2, V, 1.0, 1.0, s, &r, &e), GFST_ESINGULAR);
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
    gfst_ktable t;
    assert_int_equal(gfst_ktable_init(&t, 2, N, k, Q, NULL), GFST_OK);
    const double xs[] = {0.0, 0.05, 0.35, 1.0, 2.0, 2.5};
    for (size_t i = 0; i < sizeof xs / sizeof *xs; i++) {
        double x = xs[i], re[2], im[2], dre[2], dim[2], re2[2], im2[2];
        gfst_ktable_eval_d(&t, x, re, im, dre, dim);
        gfst_ktable_eval(&t, x, re2, im2);
        assert_close(re[0], re2[0], 1e-14);
        assert_close(im[1], im2[1], 1e-14);
        assert_close(dre[0], 2 - 2 * x + 1.5 * x * x, 1e-10);
        assert_close(dim[0], -3 * x * x, 1e-10);
        assert_close(dre[1], -1.0, 1e-10);
        assert_close(dim[1], 0.5 * x, 1e-10);
    }
    gfst_ktable_free(&t);
}

/* Progress callback: counts the calls and checks their order. */
static void count_calls(void *ctx, int done, int total)
{
    int *nc = ctx;
    assert_int_equal(done, nc[0] + 1);
    assert_int_equal(total, 40);
    nc[0]++;
}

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
    int followed[2], ns = 0, ncalls = 0;
    assert_int_equal(gfst_flutter_pk_track(2, M, C, K, NK, k, Q, NV, V, rho, b, s, followed, MAXS, steps, &ns,
                                           count_calls, &ncalls, &r, &e), GFST_OK);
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
    assert_int_equal(gfst_flutter_pk_track(1, M1, C1, K1, 6, k1, Q1, 5, V1, 1.0, 0.4, s1, followed, 0, NULL, &ns,
                                           NULL, NULL, &r, NULL), GFST_OK);
    assert_int_equal(followed[0], 1);
    for (int i = 0; i < 5; i++) {
        double cd = 0.5 * V1[i] * 0.4 * c / M1[0], w2 = K1[0] / M1[0];
        double complex ex = -cd / 2 + I * sqrt(w2 - cd * cd / 4);
        assert_true(cabs(s1[i] - ex) <= 1e-10 * cabs(ex));
    }
    assert_int_equal(gfst_flutter_pk_track(1, M1, C1, K1, 6, k1, Q1, 5, V1, 1.0, 0.4, s1, followed, 5, NULL, &ns,
                                           NULL, NULL, &r, &e), GFST_EARG);
    assert_string_equal(e.arg, "steps");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_coalescence_pk_ss),
        cmocka_unit_test(test_sdof_damping),
        cmocka_unit_test(test_flutter_bad),
        cmocka_unit_test(test_ktable_derivative),
        cmocka_unit_test(test_track),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
