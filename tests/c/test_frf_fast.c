/* The optimised Welch / H1 paths (gfst_frf_welch, gfst_frf_welch_spectra: batched in-place
 * FFTs, blocked accumulation, in-house blocked Cholesky) against a straightforward
 * computation: one FFT per segment and channel, per-bin sums, and the per-bin LAPACK
 * estimators of gfst_frf_from_spectra.  Agreement to round-off (1e-12). */
#include "testutil.h"

#include <fftw3.h>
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

/* Plain Welch: segment by segment, channel by channel, bin by bin. */
static void ref_spectra(int nu, int ny, int n, const double *u, const double *y, double fs,
                        const gfst_frf_welch_opts *o, double complex *Guu, double complex *Gyu,
                        double complex *Gyy)
{
    const int nfft = o->nfft, nf = nfft / 2 + 1, nch = nu + ny, hop = nfft - o->noverlap;
    const int nseg = gfst_frf_welch_nseg(n, o);
    double *in = fftw_malloc(nfft * sizeof *in), wss = 0.0;
    fftw_complex *X = fftw_malloc((size_t)nf * nch * sizeof *X);
    fftw_plan p = fftw_plan_dft_r2c_1d(nfft, in, X, FFTW_ESTIMATE);
    memset(Guu, 0, (size_t)nu * nu * nf * sizeof *Guu);
    memset(Gyu, 0, (size_t)ny * nu * nf * sizeof *Gyu);
    memset(Gyy, 0, (size_t)ny * ny * nf * sizeof *Gyy);
    for (int i = 0; i < nfft; i++) {
        double w = o->window == GFST_FRF_WINDOW_HANN ? 0.5 - 0.5 * cos(2.0 * M_PI * i / nfft) : 1.0;
        wss += w * w;
    }
    for (int s = 0; s < nseg; s++) {
        for (int c = 0; c < nch; c++) {
            const double *x = (c < nu ? u + (size_t)c * n : y + (size_t)(c - nu) * n) + (size_t)s * hop;
            for (int i = 0; i < nfft; i++)
                in[i] = (o->window == GFST_FRF_WINDOW_HANN ? 0.5 - 0.5 * cos(2.0 * M_PI * i / nfft) : 1.0) * x[i];
            fftw_execute_dft_r2c(p, in, X + (size_t)c * nf);
        }
        for (int j = 0; j < nf; j++)
            for (int a = 0; a < nch; a++)
                for (int b = 0; b < nch; b++) {
                    /* fftw_complex is double complex after <complex.h> */
                    double complex xa = X[(size_t)a * nf + j], xb = X[(size_t)b * nf + j];
                    double complex g = xa * conj(xb);
                    if (a < nu && b < nu)
                        Guu[(size_t)nu * nu * j + a + nu * b] += g;
                    else if (a >= nu && b < nu)
                        Gyu[(size_t)ny * nu * j + (a - nu) + ny * b] += g;
                    else if (a >= nu && b >= nu)
                        Gyy[(size_t)ny * ny * j + (a - nu) + ny * (b - nu)] += g;
                }
    }
    for (int j = 0; j < nf; j++) {
        double sc = (j == 0 || (nfft % 2 == 0 && j == nf - 1) ? 1.0 : 2.0) / (fs * wss * nseg);
        for (int q = 0; q < nu * nu; q++)
            Guu[(size_t)nu * nu * j + q] *= sc;
        for (int q = 0; q < ny * nu; q++)
            Gyu[(size_t)ny * nu * j + q] *= sc;
        for (int q = 0; q < ny * ny; q++)
            Gyy[(size_t)ny * ny * j + q] *= sc;
    }
    fftw_destroy_plan(p);
    fftw_free(in), fftw_free(X);
}

static double cmaxabs(size_t n, const double complex *a)
{
    double m = 0.0;
    for (size_t i = 0; i < n; i++)
        if (isfinite(cabs(a[i])))
            m = fmax(m, cabs(a[i]));
    return m;
}

/* Same NaN pattern, and |a - b| <= tol elsewhere. */
static void assert_cmatch(size_t n, const double complex *a, const double complex *b, double tol)
{
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(isnan(creal(a[i])), isnan(creal(b[i])));
        if (!isnan(creal(b[i])))
            assert_true(cabs(a[i] - b[i]) <= tol);
    }
}

static void assert_match(size_t n, const double *a, const double *b, double tol)
{
    for (size_t i = 0; i < n; i++) {
        assert_int_equal(isnan(a[i]), isnan(b[i]));
        if (!isnan(b[i]))
            assert_true(fabs(a[i] - b[i]) <= tol);
    }
}

/* y = mixing of u through first-order filters plus noise; input channel `dup` (if >= 0)
 * copies input 0 (Guu singular at every bin); input `dead` (if >= 0) is periodic with
 * the frame, so that most bins are unexcited under a rectangular window. */
static void make_records(int nu, int ny, int n, int nfft, int dup, double *u, double *y,
                         unsigned long long seed)
{
    unsigned long long s = seed;
    for (size_t k = 0; k < (size_t)n * nu; k++)
        u[k] = gauss(&s);
    if (dup >= 0)
        memcpy(u + (size_t)dup * n, u, (size_t)n * sizeof *u);
    (void)nfft;
    for (int i = 0; i < ny; i++) {
        double st = 0.0;
        for (int k = 0; k < n; k++) {
            double v = 0.0;
            for (int b = 0; b < nu; b++)
                v += (1.0 + 0.3 * i - 0.2 * b + 0.1 * i * b) * u[k + (size_t)n * b];
            st = 0.7 * st + v;
            y[k + (size_t)n * i] = st + 0.05 * gauss(&s);
        }
    }
}

/* One case: every output of gfst_frf_welch and gfst_frf_welch_spectra against the reference. */
static void check_case(int nu, int ny, int n, gfst_frf_welch_opts o, int dup, int want_h2)
{
    const int nf = o.nfft / 2 + 1;
    const size_t Nuu = (size_t)nu * nu * nf, Nyu = (size_t)ny * nu * nf, Nyy = (size_t)ny * ny * nf;
    double *u = malloc((size_t)n * nu * sizeof *u), *y = malloc((size_t)n * ny * sizeof *y);
    make_records(nu, ny, n, o.nfft, dup, u, y, 100 + 7 * nu + ny);
    double complex *G = malloc(2 * (Nuu + Nyu + Nyy) * sizeof *G);
    double complex *rGuu = G, *rGyu = rGuu + Nuu, *rGyy = rGyu + Nyu;
    double complex *Guu = rGyy + Nyy, *Gyu = Guu + Nuu, *Gyy = Gyu + Nyu;
    double complex *H = malloc(5 * Nyu * sizeof *H);
    double complex *rH1 = H, *rH2 = H + Nyu, *H1 = H + 2 * Nyu, *H2 = H + 3 * Nyu, *H1b = H + 4 * Nyu;
    double *co = malloc((2 * Nyu + 3 * (size_t)ny * nf) * sizeof *co);
    double *rco = co + Nyu, *cm = rco + Nyu, *rcm = cm + (size_t)ny * nf, *cmb = rcm + (size_t)ny * nf;
    ref_spectra(nu, ny, n, u, y, 2.0, &o, rGuu, rGyu, rGyy);
    assert_int_equal(gfst_frf_from_spectra(nu, ny, nf, rGuu, rGyu, rGyy, rH1, want_h2 ? rH2 : NULL, rco, rcm, NULL), GFST_OK);
    /* all outputs */
    gfst_frf_out out = {H1, want_h2 ? H2 : NULL, co, cm, Guu, Gyu, Gyy};
    assert_int_equal(gfst_frf_welch(nu, ny, n, u, y, 2.0, &o, &out, NULL), GFST_OK);
    double su = cmaxabs(Nuu, rGuu), sy = cmaxabs(Nyu, rGyu), sh = cmaxabs(Nyu, rH1);
    assert_true(su > 0.0 && (dup >= 0 ? sh == 0.0 : sh > 0.0));  /* dup: all NaN */
    assert_cmatch(Nuu, Guu, rGuu, 1e-12 * su);
    assert_cmatch(Nyu, Gyu, rGyu, 1e-12 * sy);
    assert_cmatch(Nyy, Gyy, rGyy, 1e-12 * cmaxabs(Nyy, rGyy));
    assert_cmatch(Nyu, H1, rH1, 1e-12 * sh);
    if (want_h2)
        assert_cmatch(Nyu, H2, rH2, 1e-12 * cmaxabs(Nyu, rH2));
    assert_match(Nyu, co, rco, 1e-12);
    assert_match((size_t)ny * nf, cm, rcm, 1e-12);
    /* only H1 and the multiple coherence (the default Octave call): the same numbers */
    gfst_frf_out o2 = {0};
    o2.H1 = H1b, o2.coh_mult = cmb;
    assert_int_equal(gfst_frf_welch(nu, ny, n, u, y, 2.0, &o, &o2, NULL), GFST_OK);
    assert_cmatch(Nyu, H1b, rH1, 1e-12 * sh);
    assert_match((size_t)ny * nf, cmb, rcm, 1e-12);
    /* the spectra alone, with and without Gyy */
    assert_int_equal(gfst_frf_welch_spectra(nu, ny, n, u, y, 2.0, &o, Guu, Gyu, Gyy, NULL), GFST_OK);
    assert_cmatch(Nuu, Guu, rGuu, 1e-12 * su);
    assert_cmatch(Nyy, Gyy, rGyy, 1e-12 * cmaxabs(Nyy, rGyy));
    assert_int_equal(gfst_frf_welch_spectra(nu, ny, n, u, y, 2.0, &o, Guu, Gyu, NULL, NULL), GFST_OK);
    assert_cmatch(Nyu, Gyu, rGyu, 1e-12 * sy);
    free(u), free(y), free(G), free(H), free(co);
}

static void test_fast_shapes(void **state)
{
    (void)state;
    gfst_frf_welch_opts hann = {256, 128, GFST_FRF_WINDOW_HANN}, rect = {200, 0, GFST_FRF_WINDOW_RECT};
    gfst_frf_welch_opts odd = {255, 100, GFST_FRF_WINDOW_HANN}, rect_ov = {128, 37, GFST_FRF_WINDOW_RECT};
    check_case(1, 1, 4000, hann, -1, 1);
    check_case(3, 3, 4000, hann, -1, 1);
    check_case(3, 3, 4001, rect, -1, 0);
    check_case(2, 3, 3000, odd, -1, 0);
    check_case(4, 2, 2500, rect_ov, -1, 0);  /* odd hop: records read at every alignment */
    check_case(5, 2, 3000, hann, -1, 0);     /* more inputs than the blocked solver takes */
    check_case(3, 3, 3000, hann, 2, 0);      /* singular Guu at every bin: NaN both ways */
}

/* Segments large enough for several FFT batches (the last one shorter). */
static void test_fast_batches(void **state)
{
    (void)state;
    gfst_frf_welch_opts o = {40000, 7001, GFST_FRF_WINDOW_RECT};
    check_case(3, 3, 40000 + 4 * 32999 + 123, o, -1, 0);
}

/* Unexcited bins: input periodic in the frame leaves only its lines excited (NaN elsewhere). */
static void test_fast_unexcited(void **state)
{
    (void)state;
    enum { NFFT = 64, N = 64 * 10, NF = NFFT / 2 + 1 };
    double u[N], y[N];
    for (int k = 0; k < N; k++) {
        u[k] = cos(2.0 * M_PI * 4 * k / NFFT) + sin(2.0 * M_PI * 9 * k / NFFT);
        y[k] = 3.0 * cos(2.0 * M_PI * 4 * k / NFFT - 0.5) + 2.0 * sin(2.0 * M_PI * 9 * k / NFFT + 0.25);
    }
    gfst_frf_welch_opts o = {NFFT, 0, GFST_FRF_WINDOW_RECT};
    double complex H[NF], rG[3 * NF], rH[NF];
    double cm[NF], rcm[NF];
    gfst_frf_out out = {0};
    out.H1 = H, out.coh_mult = cm;
    assert_int_equal(gfst_frf_welch(1, 1, N, u, y, 1.0, &o, &out, NULL), GFST_OK);
    ref_spectra(1, 1, N, u, y, 1.0, &o, rG, rG + NF, rG + 2 * NF);
    assert_int_equal(gfst_frf_from_spectra(1, 1, NF, rG, rG + NF, rG + 2 * NF, rH, NULL, NULL, rcm, NULL), GFST_OK);
    assert_cmatch(NF, H, rH, 1e-12);
    assert_match(NF, cm, rcm, 1e-12);
    assert_cclose(H[4], 3.0 * cexp(-0.5 * I), 1e-10);
    assert_true(isnan(creal(H[5])) && isnan(cm[5]));
}

/* NaN or Inf anywhere, inside a segment or past the last one, is an error naming u or y. */
static void test_fast_nonfinite(void **state)
{
    (void)state;
    enum { N = 1000, NFFT = 128, NF = NFFT / 2 + 1 };
    double *u = calloc(2 * N, sizeof *u), *y = calloc(2 * N, sizeof *y);
    unsigned long long s = 5;
    for (int k = 0; k < 2 * N; k++)
        u[k] = gauss(&s), y[k] = gauss(&s);
    double complex H[4 * NF];
    double cm[2 * NF];
    gfst_frf_out out = {0};
    out.H1 = H, out.coh_mult = cm;
    gfst_frf_welch_opts o = {NFFT, 0, GFST_FRF_WINDOW_RECT};  /* 7 segments: samples 896.. unused */
    gfst_err e;
    const int where[4] = {10, N + 500, N - 3, 2 * N - 1};
    for (int c = 0; c < 4; c++) {
        double *x = c % 2 ? y : u;
        double keep = x[where[c]];
        x[where[c]] = c < 2 ? NAN : INFINITY;
        assert_int_equal(gfst_frf_welch(2, 2, N, u, y, 1.0, &o, &out, &e), GFST_ENONFINITE);
        assert_string_equal(e.arg, c % 2 ? "y" : "u");
        assert_int_equal(gfst_frf_welch_spectra(2, 2, N, u, y, 1.0, &o, (double complex *)H, (double complex *)H, NULL, &e), GFST_ENONFINITE);
        x[where[c]] = keep;
    }
    assert_int_equal(gfst_frf_welch(2, 2, N, u, y, 1.0, &o, &out, &e), GFST_OK);
    assert_int_equal(gfst_frf_welch(2, 2, N, u, y, 1.0, &o, NULL, &e), GFST_EARG);
    out.H2 = H;
    assert_int_equal(gfst_frf_welch(2, 1, N, u, y, 1.0, &o, &out, &e), GFST_EUNSUP);
    free(u), free(y);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fast_shapes),
        cmocka_unit_test(test_fast_batches),
        cmocka_unit_test(test_fast_unexcited),
        cmocka_unit_test(test_fast_nonfinite),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
