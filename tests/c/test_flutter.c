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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_coalescence_pk_ss),
        cmocka_unit_test(test_sdof_damping),
        cmocka_unit_test(test_flutter_bad),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
