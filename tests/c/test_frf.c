/* Unit tests: Welch spectra, H1/H2 estimators, coherences, discrete simulation. */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"

/* Gaussian noise from a local generator (no global state, reproducible). */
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

/* y[k] = 2 u[k] + 0.5 u[k-1]: H = 2 + 0.5 exp(-i w / fs), noise-free so coherence is 1. */
static void test_h1_fir(void **state)
{
    (void)state;
    enum { N = 16384, NFFT = 256, NF = NFFT / 2 + 1 };
    const double fs = 100.0;
    double *u = malloc(N * sizeof *u), *y = malloc(N * sizeof *y);
    unsigned long long s = 7;
    for (int k = 0; k < N; k++)
        u[k] = gauss(&s);
    for (int k = 0; k < N; k++)
        y[k] = 2.0 * u[k] + (k ? 0.5 * u[k - 1] : 0.0);
    gfst_frf_welch_opts o = {NFFT, NFFT / 2, GFST_FRF_WINDOW_HANN};
    assert_int_equal(gfst_frf_welch_nseg(N, &o), 2 * N / NFFT - 1);
    double complex Guu[NF], Gyu[NF], Gyy[NF], H1[NF], H2[NF];
    double co[NF], cm[NF];
    gfst_err e;
    assert_int_equal(gfst_frf_welch_spectra(1, 1, N, u, y, fs, &o, Guu, Gyu, Gyy, &e), GFST_OK);
    assert_int_equal(gfst_frf_from_spectra(1, 1, NF, Guu, Gyu, Gyy, H1, H2, co, cm, &e), GFST_OK);
    double ms = 0.0, area = 0.0;
    for (int k = 0; k < N; k++)
        ms += u[k] * u[k] / N;
    for (int j = 0; j < NF; j++) {
        double complex h = 2.0 + 0.5 * cexp(-I * 2.0 * M_PI * j / NFFT);
        /* the one-sample delay leaks by about 1/NFFT under the Hann window */
        assert_cclose(H1[j], h, 0.03);
        assert_cclose(H2[j], h, 0.03);
        assert_true(co[j] > 0.99 && co[j] <= 1.0 + 1e-12);
        assert_close(cm[j], co[j], 1e-10);
        area += creal(Guu[j]) * fs / NFFT;
    }
    /* density scaling: the integral of the PSD is the mean square (within 2 % for white noise) */
    assert_close(area / ms, 1.0, 0.02);
    free(u), free(y);
}

/* A static 2 x 2 mixing y = A u: H1 = H2 = A at every bin to round-off. Then noise on
 * y biases H2 upwards and leaves H1 unbiased; the multiple coherence drops to S/(S+N). */
static void test_mimo_static(void **state)
{
    (void)state;
    enum { N = 65536, NFFT = 512, NF = NFFT / 2 + 1 };
    const double A[4] = {1.0, -1.0, 0.5, 2.0}; /* column-major */
    double *u = malloc(2 * N * sizeof *u), *y = malloc(2 * N * sizeof *y);
    unsigned long long s = 11;
    for (int k = 0; k < 2 * N; k++)
        u[k] = gauss(&s);
    for (int k = 0; k < N; k++)
        for (int i = 0; i < 2; i++)
            y[k + N * i] = A[i] * u[k] + A[i + 2] * u[k + N];
    gfst_frf_welch_opts o = {NFFT, 0, GFST_FRF_WINDOW_RECT};
    double complex *G = malloc(3 * 4 * NF * sizeof *G), *H1 = malloc(2 * 4 * NF * sizeof *H1);
    double complex *Guu = G, *Gyu = G + 4 * NF, *Gyy = G + 8 * NF, *H2 = H1 + 4 * NF;
    double *co = malloc(4 * NF * sizeof *co), *cm = malloc(2 * NF * sizeof *cm);
    assert_int_equal(gfst_frf_welch_spectra(2, 2, N, u, y, 1.0, &o, Guu, Gyu, Gyy, NULL), GFST_OK);
    assert_int_equal(gfst_frf_from_spectra(2, 2, NF, Guu, Gyu, Gyy, H1, H2, co, cm, NULL), GFST_OK);
    for (int j = 1; j < NF; j++)
        for (int q = 0; q < 4; q++) {
            assert_cclose(H1[4 * j + q], A[q], 1e-10);
            assert_cclose(H2[4 * j + q], A[q], 1e-10);
        }
    for (int j = 1; j < NF; j++)
        assert_close(cm[2 * j], 1.0, 1e-10);
    /* output noise: SNR 1 on channel 1 (variance of y1 is 1.25, noise variance 1.25) */
    for (int k = 0; k < N; k++)
        y[k] += sqrt(1.25) * gauss(&s);
    assert_int_equal(gfst_frf_welch_spectra(2, 2, N, u, y, 1.0, &o, Guu, Gyu, Gyy, NULL), GFST_OK);
    assert_int_equal(gfst_frf_from_spectra(2, 2, NF, Guu, Gyu, Gyy, H1, H2, co, cm, NULL), GFST_OK);
    double mean_c = 0.0, mean_h1 = 0.0;
    for (int j = 1; j < NF; j++) {
        mean_c += cm[2 * j] / (NF - 1);
        mean_h1 += creal(H1[4 * j]) / (NF - 1);
    }
    assert_close(mean_c, 0.5, 0.03);
    assert_close(mean_h1, 1.0, 0.02);
    free(u), free(y), free(G), free(H1), free(co), free(cm);
}

static void test_frf_errors(void **state)
{
    (void)state;
    double u[8] = {0}, y[8] = {0};
    double complex G[16], H[16];
    gfst_err e;
    gfst_frf_welch_opts o = {16, 0, GFST_FRF_WINDOW_HANN};
    assert_int_equal(gfst_frf_welch_spectra(1, 1, 8, u, y, 1.0, &o, G, G, G, &e), GFST_ESIZE);
    o.nfft = 4, o.noverlap = 4;
    assert_int_equal(gfst_frf_welch_spectra(1, 1, 8, u, y, 1.0, &o, G, G, G, &e), GFST_EARG);
    assert_string_equal(e.arg, "overlap");
    o.noverlap = 0;
    assert_int_equal(gfst_frf_welch_spectra(1, 1, 8, u, y, -1.0, &o, G, G, G, &e), GFST_EARG);
    y[3] = NAN;
    assert_int_equal(gfst_frf_welch_spectra(1, 1, 8, u, y, 1.0, &o, G, G, G, &e), GFST_ENONFINITE);
    assert_int_equal(gfst_frf_from_spectra(1, 2, 3, G, G, G, H, H, NULL, NULL, &e), GFST_EUNSUP);
    /* no excitation: NaN, not an error */
    double complex Z[3] = {0}, Hs[3];
    assert_int_equal(gfst_frf_from_spectra(1, 1, 3, Z, Z, Z, Hs, NULL, NULL, NULL, &e), GFST_OK);
    assert_true(isnan(creal(Hs[1])));
}

/* x' = -a x + b u under a zero-order hold: the step response is sampled exactly;
 * under a first-order hold the integrator x' = u of a ramp is exact (x = t^2 / 2). */
static void test_dlsim(void **state)
{
    (void)state;
    enum { N = 50 };
    const double a = 3.0, b = 2.0, T = 0.01, e = exp(-a * T);
    double Ad = e, B0 = b * (1.0 - e) / a, C = 1.0, D = 0.0, u[N], y[N], xend;
    for (int k = 0; k < N; k++)
        u[k] = 1.0;
    assert_int_equal(gfst_lsim_discrete(1, 1, 1, &Ad, &B0, NULL, &C, &D, N, u, NULL, y, &xend, NULL), GFST_OK);
    for (int k = 0; k < N; k++)
        assert_close(y[k], b / a * (1.0 - exp(-a * k * T)), 1e-14);
    assert_close(xend, b / a * (1.0 - exp(-a * N * T)), 1e-14);
    double one = 1.0, half = T / 2.0;
    for (int k = 0; k < N; k++)
        u[k] = k * T;
    assert_int_equal(gfst_lsim_discrete(1, 1, 1, &one, &half, &half, &C, &D, N, u, NULL, y, NULL, NULL), GFST_OK);
    for (int k = 0; k < N; k++)
        assert_close(y[k], 0.5 * (k * T) * (k * T), 1e-14);
    /* feedthrough only, two outputs */
    double D2[2] = {2.0, -1.0}, y2[2 * N];
    assert_int_equal(gfst_lsim_discrete(0, 1, 2, NULL, &one, NULL, &one, D2, N, u, NULL, y2, NULL, NULL), GFST_OK);
    assert_close(y2[N + 7], -7 * T, 1e-15);
    u[3] = NAN;
    gfst_err er;
    assert_int_equal(gfst_lsim_discrete(1, 1, 1, &Ad, &B0, NULL, &C, &D, N, u, NULL, y, NULL, &er), GFST_ENONFINITE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_h1_fir),
        cmocka_unit_test(test_mimo_static),
        cmocka_unit_test(test_frf_errors),
        cmocka_unit_test(test_dlsim),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
