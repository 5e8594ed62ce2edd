/* Unit tests: status codes, dense eigen-solver, modal matrices, freq response helpers. */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "gfst/gfst.h"

static void test_strerror(void **state)
{
    (void)state;
    for (int c = 0; c < GFST_NSTATUS; c++) {
        assert_non_null(gfst_strerror(c));
        assert_true(strncmp(gfst_error_id(c), "gfst:", 5) == 0);
    }
    assert_string_equal(gfst_strerror(-3), "unknown gfst status");
    gfst_err e;
    assert_int_equal(gfst_fail(&e, GFST_ESIZE, "M", "M is %d x %d", 2, 3), GFST_ESIZE);
    assert_string_equal(e.msg, "M is 2 x 3");
    assert_string_equal(e.arg, "M");
    assert_int_equal(gfst_fail(NULL, GFST_EARG, "x", "ignored"), GFST_EARG);
}

/* Chain of n unit masses and unit springs fixed at one end: analytic frequencies
 * w_j^2 = 2 - 2 cos((2j-1) pi / (2n+1)). */
static void chain(int n, double *M, double *K)
{
    memset(M, 0, sizeof(double) * n * n);
    memset(K, 0, sizeof(double) * n * n);
    for (int i = 0; i < n; i++) {
        M[i + n * i] = 1.0;
        K[i + n * i] = (i == n - 1) ? 1.0 : 2.0;
        if (i + 1 < n)
            K[i + n * (i + 1)] = K[(i + 1) + n * i] = -1.0;
    }
}

static void test_modal_chain(void **state)
{
    (void)state;
    enum { N = 8, NM = 4 };
    double M[N * N], K[N * N], w[NM], Phi[N * NM];
    chain(N, M, K);
    gfst_err e;
    assert_int_equal(gfst_modal_fe(N, M, K, NM, w, Phi, &e), GFST_OK);
    for (int j = 0; j < NM; j++)
        assert_close(w[j] * w[j], 2.0 - 2.0 * cos((2.0 * j + 1.0) * M_PI / (2.0 * N + 1.0)), 1e-12);
    /* mass-normalised */
    for (int a = 0; a < NM; a++)
        for (int b = 0; b < NM; b++) {
            double s = 0.0;
            for (int i = 0; i < N; i++)
                s += Phi[i + N * a] * Phi[i + N * b];
            assert_close(s, a == b ? 1.0 : 0.0, 1e-12);
        }
}

static void test_modal_bad(void **state)
{
    (void)state;
    double M[4] = {1, 0, 0, -1}, K[4] = {1, 0, 0, 1}, w[2], Phi[4];
    gfst_err e;
    assert_int_equal(gfst_modal_fe(2, M, K, 1, w, Phi, &e), GFST_ENOTPD);
    assert_string_equal(e.arg, "M");
    double Mn[4] = {1, 2, 0, 1};
    assert_int_equal(gfst_modal_fe(2, Mn, K, 1, w, Phi, &e), GFST_ENOTSYM);
    double Mi[4] = {1, 0, 0, NAN};
    assert_int_equal(gfst_modal_fe(2, Mi, K, 1, w, Phi, &e), GFST_ENONFINITE);
    assert_int_equal(gfst_modal_fe(2, K, K, 3, w, Phi, &e), GFST_EARG);
    assert_string_equal(e.arg, "nmodes");
}

static void test_modal_matrices(void **state)
{
    (void)state;
    double w[2] = {3.0, 5.0}, z[2] = {0.01, 0.02}, mq[2] = {2.0, 4.0}, Mq[4], Cq[4], Kq[4];
    assert_int_equal(gfst_modal_matrices(2, w, 2, z, mq, Mq, Cq, Kq, NULL), GFST_OK);
    assert_close(Kq[3], 4.0 * 25.0, 1e-14);
    assert_close(Cq[0], 2.0 * 0.01 * 2.0 * 3.0, 1e-14);
    assert_close(Mq[1], 0.0, 0.0);
    double zbad = -1.0;
    assert_int_equal(gfst_modal_matrices(2, w, 1, &zbad, NULL, Mq, Cq, Kq, NULL), GFST_EARG);
}

/* Pole-residue and direct frequency responses agree with the analytic SDOF one. */
static void test_freqresp_sdof(void **state)
{
    (void)state;
    const double wn = 7.0, z = 0.05;
    double A[4] = {0.0, -wn * wn, 1.0, -2.0 * z * wn}, B[2] = {0.0, 1.0}, C[2] = {1.0, 0.0}, D[1] = {0.0};
    enum { NF = 50 };
    double complex s[NF], H1[NF], H2[NF];
    for (int j = 0; j < NF; j++)
        s[j] = I * 0.3 * j;
    assert_int_equal(gfst_la_ss_freqresp(2, 1, 1, A, B, C, D, NF, s, H1, NULL), GFST_OK);
    assert_int_equal(gfst_la_ss_freqresp_direct(2, 1, 1, A, B, C, D, NF, s, H2, NULL), GFST_OK);
    for (int j = 0; j < NF; j++) {
        double complex h = 1.0 / (s[j] * s[j] + 2.0 * z * wn * s[j] + wn * wn);
        assert_cclose(H1[j], h, 1e-13);
        assert_cclose(H2[j], h, 1e-13);
    }
}

/* A defective (Jordan) state matrix: the pole-residue form refuses, the
 * dispatcher falls back to the direct solve and stays exact. */
static void test_freqresp_defective(void **state)
{
    (void)state;
    double A[4] = {-1.0, 0.0, 1.0, -1.0}, B[2] = {0.0, 1.0}, C[2] = {1.0, 0.0}, D[1] = {0.5};
    gfst_la_pr pr;
    gfst_err e;
    assert_int_equal(gfst_la_pr_from_ss(2, 1, 1, A, B, C, D, 1e-8, &pr, &e), GFST_ESINGULAR);
    double complex s[3] = {0.0, 2.0 * I, 10.0 * I}, H[3];
    assert_int_equal(gfst_la_ss_freqresp(2, 1, 1, A, B, C, D, 3, s, H, NULL), GFST_OK);
    for (int j = 0; j < 3; j++)
        assert_cclose(H[j], 0.5 + 1.0 / ((s[j] + 1.0) * (s[j] + 1.0)), 1e-13);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_strerror),
        cmocka_unit_test(test_modal_chain),
        cmocka_unit_test(test_modal_bad),
        cmocka_unit_test(test_modal_matrices),
        cmocka_unit_test(test_freqresp_sdof),
        cmocka_unit_test(test_freqresp_defective),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
