/* Unit tests: rational function approximation (Roger, minimum state), k splines. */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "gfst/gfst.h"

enum { NR = 3, NC = 2, NK = 14, NL = 2 };

/* A known minimum-state function, tabulated. */
static const double A0t[NR * NC] = {1, 0.5, -1, -2, 3, 0.2};
static const double A1t[NR * NC] = {0.3, -0.2, 0.05, 0.1, 0.4, -0.6};
static const double A2t[NR * NC] = {-0.1, 0.03, 0.1, 0.02, -0.2, 0.05};
static const double Dt[NR * NL] = {1, -0.3, 0.7, 0.5, 2, -1};
static const double Et[NL * NC] = {0.4, 2, -1.1, 0.3};
static const double Rt[NL] = {-0.2, -0.9};

static void table(double *k, double complex *Q)
{
    for (int q = 0; q < NK; q++)
        k[q] = 0.1 * q;
    assert_int_equal(gfst_rfa_eval(NR, NC, NL, A0t, A1t, A2t, Dt, Et, Rt, NK, k, Q, NULL), GFST_OK);
}

static void test_eval_by_hand(void **state)
{
    (void)state;
    double k[NK];
    double complex Q[NR * NC * NK];
    table(k, Q);
    /* element (2,1) at k = 0.5 written out */
    double complex p = 0.5 * I, v = A0t[1] + A1t[1] * p + A2t[1] * p * p;
    for (int l = 0; l < NL; l++)
        v += Dt[1 + NR * l] * Et[l] * p / (p - Rt[l]);
    assert_cclose(Q[1 + NR * NC * 5], v, 1e-14);
}

static void test_roger_exact(void **state)
{
    (void)state;
    double k[NK], A0[6], A1[6], A2[6], D[NR * NR * NL], E[NR * NL * NC], Rd[NR * NL], rc;
    double complex Q[NR * NC * NK], Qf[NR * NC * NK];
    table(k, Q);
    gfst_rfa_opts o;
    gfst_rfa_opts_default(&o);
    o.method = GFST_RFA_ROGER;
    int it;
    assert_int_equal(gfst_rfa_fit(NR, NC, NK, k, Q, NL, Rt, &o, A0, A1, A2, D, E, Rd, &rc, &it, NULL), GFST_OK);
    int ns = gfst_rfa_nstates(GFST_RFA_ROGER, NR, NL);
    assert_int_equal(ns, 6);
    assert_int_equal(it, 0);
    assert_true(rc > 1e-6);
    for (int i = 0; i < NR * NC; i++) {
        assert_close(A0[i], A0t[i], 1e-10);
        assert_close(A1[i], A1t[i], 1e-10);
        assert_close(A2[i], A2t[i], 1e-10);
    }
    assert_int_equal(gfst_rfa_eval(NR, NC, ns, A0, A1, A2, D, E, Rd, NK, k, Qf, NULL), GFST_OK);
    assert_true(gfst_test_cmaxdiff(NR * NC * NK, Q, Qf) < 1e-10);
}

static void test_ms_exact_and_constrained(void **state)
{
    (void)state;
    double k[NK], A0[6], A1[6], A2[6], D[NR * NL], E[NL * NC], Rd[NL], rc;
    double complex Q[NR * NC * NK], Qf[NR * NC * NK];
    table(k, Q);
    gfst_rfa_opts o;
    gfst_rfa_opts_default(&o);
    o.method = GFST_RFA_MS;
    assert_int_equal(gfst_rfa_fit(NR, NC, NK, k, Q, NL, Rt, &o, A0, A1, A2, D, E, Rd, &rc, NULL, NULL), GFST_OK);
    assert_int_equal(gfst_rfa_eval(NR, NC, NL, A0, A1, A2, D, E, Rd, NK, k, Qf, NULL), GFST_OK);
    assert_true(gfst_test_cmaxdiff(NR * NC * NK, Q, Qf) < 1e-9);
    /* one wrong root: inexact, but exact at k = 0 and at kc = 0.7 */
    double Q0[6], r1 = -0.5;
    for (int i = 0; i < 6; i++)
        Q0[i] = creal(Q[i]);
    o.Q0 = Q0;
    o.kc = 0.7;
    o.Qc = Q + NR * NC * 7;
    int it;
    assert_int_equal(gfst_rfa_fit(NR, NC, NK, k, Q, 1, &r1, &o, A0, A1, A2, D, E, Rd, &rc, &it, NULL), GFST_OK);
    assert_true(it >= 1);
    assert_int_equal(gfst_rfa_eval(NR, NC, 1, A0, A1, A2, D, E, Rd, NK, k, Qf, NULL), GFST_OK);
    for (int i = 0; i < 6; i++) {
        assert_close(A0[i], Q0[i], 1e-12);
        assert_cclose(Qf[i + NR * NC * 7], Q[i + NR * NC * 7], 1e-10);
    }
    assert_true(gfst_test_cmaxdiff(NR * NC * NK, Q, Qf) > 1e-6);
}

static void test_rfa_bad(void **state)
{
    (void)state;
    double k[NK], A[6], D[6], E[6], Rd[6], rc;
    double complex Q[NR * NC * NK];
    table(k, Q);
    gfst_rfa_opts o;
    gfst_rfa_opts_default(&o);
    o.method = GFST_RFA_MS;
    gfst_err e;
    double rbad[2] = {-0.2, 0.0};
    assert_int_equal(gfst_rfa_fit(NR, NC, NK, k, Q, 2, rbad, &o, A, A, A, D, E, Rd, &rc, NULL, &e), GFST_EARG);
    assert_string_equal(e.arg, "lags");
    k[3] = k[2];
    assert_int_equal(gfst_rfa_fit(NR, NC, NK, k, Q, 1, Rt, &o, A, A, A, D, E, Rd, &rc, NULL, &e), GFST_EARG);
    assert_string_equal(e.arg, "k");
    table(k, Q);
    Q[5] = NAN;
    assert_int_equal(gfst_rfa_fit(NR, NC, NK, k, Q, 1, Rt, &o, A, A, A, D, E, Rd, &rc, NULL, &e), GFST_ENONFINITE);
    assert_int_equal(gfst_rfa_fit(NR, NC, 1, k, Q, 1, Rt, &o, A, A, A, D, E, Rd, &rc, NULL, &e), GFST_ESIZE);
}

/* Not-a-knot splines reproduce cubics exactly, inside and beyond the table. */
static void test_ktable_cubic(void **state)
{
    (void)state;
    enum { N = 7 };
    double k[N] = {0, 0.05, 0.2, 0.3, 0.7, 1.1, 2.0};
    double complex Q[2 * N];
    for (int q = 0; q < N; q++) {
        double x = k[q];
        Q[0 + 2 * q] = 1 - 2 * x + 0.5 * x * x * x + I * (x * x);
        Q[1 + 2 * q] = -3 * x * x + x * x * x - I * 4 * x;
    }
    gfst_flutter_ktable t;
    assert_int_equal(gfst_flutter_ktable_init(&t, 2, N, k, Q, NULL), GFST_OK);
    double xs[4] = {0.01, 0.5, 1.9, 2.3}, re[2], im[2];
    for (int j = 0; j < 4; j++) {
        double x = xs[j];
        gfst_flutter_ktable_eval(&t, x, re, im);
        assert_close(re[0], 1 - 2 * x + 0.5 * x * x * x, 1e-12);
        assert_close(im[0], x * x, 1e-12);
        assert_close(re[1], -3 * x * x + x * x * x, 1e-12);
        assert_close(im[1], -4 * x, 1e-12);
    }
    gfst_flutter_ktable_free(&t);
    /* three points: the parabola */
    double k3[3] = {0, 1, 3};
    double complex Q3[3] = {1, 2, 10};   /* y = 1 + x^2 ... at 0,1,3: 1, 2, 10 */
    assert_int_equal(gfst_flutter_ktable_init(&t, 1, 3, k3, Q3, NULL), GFST_OK);
    gfst_flutter_ktable_eval(&t, 2.0, re, im);
    assert_close(re[0], 5.0, 1e-12);
    gfst_flutter_ktable_free(&t);
    double kb[3] = {0, 0.2, 0.1};
    gfst_err e;
    assert_int_equal(gfst_flutter_ktable_init(&t, 1, 3, kb, Q3, &e), GFST_EARG);
}

/* Eq. 33: C (sI - A)^-1 B [I; sI; s^2 I] + Dm [I; sI; s^2 I] at s = i k V/b equals
 * qinf Q(i k); the resolvent by a complex LU solve, not using the diagonal of A. */
static void test_ss_frequency_response(void **state)
{
    (void)state;
    const double V = 80.0, b = 0.6, qinf = 1234.0;
    double A[NL * NL], B[NL * 3 * NC], C[NR * NL], Dm[NR * 3 * NC];
    assert_int_equal(gfst_rfa_ss(NR, NC, NL, A0t, A1t, A2t, Dt, Et, Rt, V, b, qinf, A, B, C, Dm, NULL), GFST_OK);
    const double kk[4] = {0.0, 0.07, 0.8, 3.0};
    double complex Qe[NR * NC * 4];
    assert_int_equal(gfst_rfa_eval(NR, NC, NL, A0t, A1t, A2t, Dt, Et, Rt, 4, kk, Qe, NULL), GFST_OK);
    for (int q = 0; q < 4; q++) {
        double complex s = I * kk[q] * V / b, M[NL * NL], X[NL * 3 * NC];
        lapack_int ipiv[NL];
        for (int i = 0; i < NL * NL; i++)
            M[i] = (i % (NL + 1) == 0 ? s : 0.0) - A[i];
        for (int i = 0; i < NL * 3 * NC; i++)
            X[i] = B[i];
        assert_int_equal(LAPACKE_zgesv(LAPACK_COL_MAJOR, NL, 3 * NC, M, NL, ipiv, X, NL), 0);
        double complex u[3] = {1.0, s, s * s};
        for (int j = 0; j < NC; j++)
            for (int i = 0; i < NR; i++) {
                double complex g = 0.0;
                for (int blk = 0; blk < 3; blk++) {
                    int col = blk * NC + j;
                    double complex h = Dm[i + NR * col];
                    for (int l = 0; l < NL; l++)
                        h += C[i + NR * l] * X[l + NL * col];
                    g += h * u[blk];
                }
                assert_cclose(g, qinf * Qe[i + NR * j + NR * NC * q], 1e-10 * qinf);
            }
    }
    /* no lag states: only the feed-through */
    assert_int_equal(gfst_rfa_ss(NR, NC, 0, A0t, A1t, A2t, NULL, NULL, NULL, V, b, qinf, NULL, NULL, NULL, Dm, NULL),
                     GFST_OK);
    assert_close(Dm[NR * NC + 4], qinf * (b / V) * A1t[4], 1e-12);
}

static void test_ss_bad(void **state)
{
    (void)state;
    double A[NL * NL], B[NL * 3 * NC], C[NR * NL], Dm[NR * 3 * NC];
    gfst_err e;
    assert_int_equal(gfst_rfa_ss(NR, NC, NL, A0t, A1t, A2t, Dt, Et, Rt, -1.0, 1.0, 1.0, A, B, C, Dm, &e), GFST_EARG);
    assert_string_equal(e.arg, "V");
    assert_int_equal(gfst_rfa_ss(NR, NC, NL, A0t, A1t, A2t, Dt, Et, Rt, 1.0, 0.0, 1.0, A, B, C, Dm, &e), GFST_EARG);
    assert_string_equal(e.arg, "b");
    assert_int_equal(gfst_rfa_ss(NR, NC, NL, A0t, A1t, A2t, Dt, Et, Rt, 1.0, 1.0, NAN, A, B, C, Dm, &e), GFST_EARG);
    assert_string_equal(e.arg, "qinf");
    const double Rbad[NL] = {-0.2, 0.0};
    assert_int_equal(gfst_rfa_ss(NR, NC, NL, A0t, A1t, A2t, Dt, Et, Rbad, 1.0, 1.0, 1.0, A, B, C, Dm, &e), GFST_EARG);
    assert_string_equal(e.arg, "rfa.R");
    double A1n[NR * NC];
    memcpy(A1n, A1t, sizeof A1n);
    A1n[3] = INFINITY;
    assert_int_equal(gfst_rfa_ss(NR, NC, NL, A0t, A1n, A2t, Dt, Et, Rt, 1.0, 1.0, 1.0, A, B, C, Dm, &e),
                     GFST_ENONFINITE);
    assert_string_equal(e.arg, "rfa.A1");
    assert_int_equal(gfst_rfa_ss(0, NC, NL, A0t, A1t, A2t, Dt, Et, Rt, 1.0, 1.0, 1.0, A, B, C, Dm, &e), GFST_ESIZE);
    /* finite inputs whose state space overflows */
    assert_int_equal(gfst_rfa_ss(NR, NC, NL, A0t, A1t, A2t, Dt, Et, Rt, 1.0, 1.0, 1e308, A, B, C, Dm, &e),
                     GFST_ENONFINITE);
    assert_string_equal(e.arg, "qinf");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_eval_by_hand),
        cmocka_unit_test(test_roger_exact),
        cmocka_unit_test(test_ms_exact_and_constrained),
        cmocka_unit_test(test_rfa_bad),
        cmocka_unit_test(test_ktable_cubic),
        cmocka_unit_test(test_ss_frequency_response),
        cmocka_unit_test(test_ss_bad),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
