/* Unit tests: free-decay fits (matrix pencil + Levenberg-Marquardt), Eq. 26-28. */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"

static double gauss(unsigned long long *s)
{
    double u1, u2;
    do {
        *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
        u1 = ((*s >> 11) + 0.5) / 9007199254740992.0;
        *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
        u2 = ((*s >> 11) + 0.5) / 9007199254740992.0;
    } while (u1 <= 0.0);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

/* Velocity of an SDOF (m, k, c) released from rest, plus offset and noise (noise_rms). */
static void decay(int n, double fs, double m, double k, double c, double offset,
                  double noise_rms, unsigned long long seed, double *t, double *y)
{
    double wn = sqrt(k / m), z = c / (2.0 * sqrt(k * m)), wd = wn * sqrt(1.0 - z * z);
    for (int i = 0; i < n; i++) {
        t[i] = i / fs;
        y[i] = -wn / sqrt(1.0 - z * z) * exp(-z * wn * t[i]) * sin(wd * t[i]) + offset +
               noise_rms * gauss(&seed);
    }
}

static void test_fit_exact(void **state)
{
    (void)state;
    enum { N = 3000 };
    double t[N], y[N], r[N];
    const double m = 0.153, k = 6340.5, c = 2.056; /* paper Table 1, shaker 1 */
    decay(N, 2000.0, m, k, c, 0.5, 0.0, 1, t, y);
    gfst_ident_decay_fit f;
    gfst_err e;
    assert_int_equal(gfst_ident_free_decay(N, t, y, 0, &f, r, &e), GFST_OK);
    assert_close(f.f_hz, sqrt(k / m) / (2.0 * M_PI), 1e-9);
    assert_close(f.zeta, c / (2.0 * sqrt(k * m)), 1e-10);
    assert_close(f.offset, 0.5, 1e-9);
    assert_close(f.phase, M_PI / 2.0, 1e-9);
    assert_true(gfst_test_maxdiff(N, r, (double[N]){0}) < 1e-9);
}

static void test_fit_noise_transient(void **state)
{
    (void)state;
    enum { N = 3072 };
    double t[N], y[N];
    const double m = 0.238, k = 8439.8, c = 3.048; /* paper Table 1, shaker 2 */
    /* amplitude about 188, decaying over 0.15 s: noise rms 1 is about 30 dB down */
    decay(N, 2048.0, m, k, c, -1.0, 1.0, 5, t, y);
    y[0] = 500.0, y[1] = -300.0, y[2] = 400.0;
    gfst_ident_decay_fit f;
    assert_int_equal(gfst_ident_free_decay(N, t, y, -1, &f, NULL, NULL), GFST_OK);
    assert_int_equal(f.skip, 3);
    assert_close(f.f_hz / (sqrt(k / m) / (2.0 * M_PI)), 1.0, 1e-3);
    assert_close(f.zeta / (c / (2.0 * sqrt(k * m))), 1.0, 0.03);
    assert_close(f.rms_resid, 1.0, 0.05);
}

static void test_fit_errors(void **state)
{
    (void)state;
    enum { N = 1000 };
    double t[N], y[N];
    gfst_ident_decay_fit f;
    gfst_err e;
    for (int i = 0; i < N; i++)
        t[i] = i * 1e-3, y[i] = sin(2.0 * M_PI * 30.0 * t[i] + 0.2);
    assert_int_equal(gfst_ident_free_decay(N, t, y, -1, &f, NULL, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "does not decay"));
    for (int i = 0; i < N; i++)
        y[i] = exp(-3.0 * t[i]) * sin(2.0 * M_PI * 2.0 * t[i]);
    assert_int_equal(gfst_ident_free_decay(N, t, y, 0, &f, NULL, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "too short"));
    assert_int_equal(gfst_ident_free_decay(10, t, y, 0, &f, NULL, &e), GFST_EARG);
    unsigned long long seed = 3;
    for (int i = 0; i < N; i++)
        y[i] = gauss(&seed);
    assert_int_equal(gfst_ident_free_decay(N, t, y, -1, &f, NULL, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "above the noise"));
    t[5] = t[4];
    assert_int_equal(gfst_ident_free_decay(N, t, y, 0, &f, NULL, &e), GFST_EARG);
    assert_string_equal(e.arg, "t");
}

static void test_shaker_from_decay(void **state)
{
    (void)state;
    const double m = 0.153, k = 6340.5, c = 2.056, dm = 0.1;
    double f1 = sqrt(k / m) / (2.0 * M_PI), f2 = sqrt(k / (m + dm)) / (2.0 * M_PI);
    double z1 = c / (2.0 * sqrt(k * m)), mm, kk, cc;
    assert_int_equal(gfst_ident_shaker_from_decay(f1, f2, z1, dm, &mm, &kk, &cc, NULL), GFST_OK);
    assert_close(mm, m, 1e-13);
    assert_close(kk, k, 1e-9);
    assert_close(cc, c, 1e-12);
    gfst_err e;
    assert_int_equal(gfst_ident_shaker_from_decay(f2, f1, z1, dm, &mm, &kk, &cc, &e), GFST_EARG);
    assert_string_equal(e.arg, "f2");
    assert_int_equal(gfst_ident_shaker_from_decay(f1, f2, z1, 0.0, &mm, &kk, &cc, &e), GFST_EARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fit_exact),
        cmocka_unit_test(test_fit_noise_transient),
        cmocka_unit_test(test_fit_errors),
        cmocka_unit_test(test_shaker_from_decay),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
