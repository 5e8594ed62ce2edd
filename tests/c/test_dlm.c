/* Unit tests: DLM mesh, kernel limits, line moments, AIC symmetry and signs, splines. */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"
#include "../../src/dlm_internal.h"

static void test_mesh(void **state)
{
    (void)state;
    gfst_caero p = {{0, 0, 0}, 2.0, {0.5, 3.0, 0.0}, 1.0, 3, 2, NULL, NULL};
    gfst_aero_mesh m;
    gfst_err e;
    assert_int_equal(gfst_dlm_mesh_build(1, &p, &m, &e), GFST_OK);
    assert_int_equal(m.nbox, 6);
    double area = 0.0;
    for (int i = 0; i < m.nbox; i++)
        area += m.area[i];
    assert_close(area, 3.0 * 1.5, 1e-13);          /* trapezoid: span * mean chord */
    /* box 1 (strip 1, row 1): mid-strip chord 2 - 1/6, LE x = 0.5/6 */
    double c = 2.0 - 1.0 / 6.0;
    assert_close(m.load[0], 0.5 / 6.0 + 0.125 * c, 1e-14);
    assert_close(m.ctrl[0], 0.5 / 6.0 + 0.375 * c, 1e-14);
    assert_close(m.normal[2 * 6], 1.0, 1e-15);
    gfst_dlm_mesh_free(&m);
    gfst_caero bad = p;
    bad.c4 = 0.0;
    assert_int_equal(gfst_dlm_mesh_build(1, &bad, &m, &e), GFST_EARG);
    bad = p;
    bad.p4[1] = 0.0;
    assert_int_equal(gfst_dlm_mesh_build(1, &bad, &m, &e), GFST_EARG);
    double div[3] = {0.0, 0.7, 0.5};
    bad = p;
    bad.nspan = 2;
    bad.span_div = div;
    assert_int_equal(gfst_dlm_mesh_build(1, &bad, &m, &e), GFST_EARG);
}

/* Closed-form moments and Gauss quadrature agree where both apply; finite part checks. */
static void test_moments(void **state)
{
    (void)state;
    double Im[5], Jm[5];
    /* planar, receiver at the centre: FP int ds/s^2 over [-1,1] = -2, int s^2/s^2 = 2 */
    assert_int_equal(dlm_moments(0.0, 0.0, 1, Im, Jm), 0);
    assert_close(Im[0], -2.0, 1e-15);
    assert_close(Im[1], 0.0, 1e-15);
    assert_close(Im[2], 2.0, 1e-15);
    assert_close(Im[4], 2.0 / 3.0, 1e-15);
    /* receiver on a side-edge line: refused */
    assert_int_equal(dlm_moments(1.0, 0.0, 1, Im, Jm), -1);
    /* non-planar just inside the Gauss range vs the closed form just outside it */
    double h = 0.3, al = 1.5001, Ia[5], Ja[5];
    assert_int_equal(dlm_moments(h, al, 0, Ia, Ja), 0);      /* Gauss */
    /* closed form evaluated independently: int s^n / ((s-h)^2 + al^2) by Simpson */
    for (int n = 0; n < 5; n++) {
        double sum = 0.0, sj = 0.0;
        const int N = 2000;
        for (int q = 0; q <= N; q++) {
            double s = -1.0 + 2.0 * q / N, wq = (q == 0 || q == N) ? 1 : (q % 2 ? 4 : 2);
            double d = (s - h) * (s - h) + al * al;
            sum += wq * pow(s, n) / d;
            sj += wq * pow(s, n) / (d * d);
        }
        assert_close(Ia[n], sum * 2.0 / (3.0 * N), 1e-9);
        assert_close(Ja[n], sj * 2.0 / (3.0 * N), 1e-9);
    }
    al = 1.4999;
    assert_int_equal(dlm_moments(h, al, 0, Im, Jm), 0);         /* closed form */
    for (int n = 0; n < 5; n++) {
        assert_close(Im[n], Ia[n], 1e-3 * fabs(Ia[0]));
        assert_close(Jm[n], Ja[n], 1e-3 * fabs(Ja[0]));
    }
}

static void test_kernel(void **state)
{
    (void)state;
    double x0[3] = {0.7, -0.7, 2.0}, y0[3] = {0.0, 0.0, 0.3}, z0[3] = {0.0, 0.0, 0.1};
    double complex P1[3], P2[3];
    gfst_err e;
    assert_int_equal(gfst_dlm_kernel(0.5, 1.3, GFST_DLM_DESMARAIS, 3, x0, y0, z0, 0.0, 0.0, P1, P2, &e), GFST_OK);
    /* on the doublet line: downstream 2 (1 - e^{-i kr x0}), upstream 0 */
    assert_cclose(P1[0], 2.0 * (1.0 - cexp(-I * 1.3 * 0.7)), 1e-14);
    assert_cclose(P1[1], 0.0, 1e-15);
    assert_cclose(P2[0], 0.0, 1e-15);
    /* steady: no increment */
    assert_int_equal(gfst_dlm_kernel(0.5, 0.0, GFST_DLM_LASCHKA, 3, x0, y0, z0, 0.0, 0.0, P1, P2, &e), GFST_OK);
    assert_cclose(P1[2], 0.0, 0.0);
    assert_int_equal(gfst_dlm_kernel(1.0, 0.1, 0, 3, x0, y0, z0, 0.0, 0.0, P1, P2, &e), GFST_EARG);
    assert_string_equal(e.arg, "mach");
}

/* A one-box wing: normalwash from positive lift is downward; the symmetric image adds lift
 * (less downwash per dCp), the antisymmetric one removes it. */
static void test_aic_signs(void **state)
{
    (void)state;
    gfst_caero p = {{0, 0, 0}, 1.0, {0, 1.0, 0}, 1.0, 4, 3, NULL, NULL};
    gfst_aero_mesh m;
    assert_int_equal(gfst_dlm_mesh_build(1, &p, &m, NULL), GFST_OK);
    int n = m.nbox;
    double k[2] = {0.0, 0.7};
    double complex *D = malloc(sizeof *D * n * n * 2), *Ds = malloc(sizeof *D * n * n * 2),
                   *Da = malloc(sizeof *D * n * n * 2), *A = malloc(sizeof *D * n * n * 2);
    gfst_dlm_opts o;
    gfst_dlm_opts_default(&o);
    assert_int_equal(gfst_dlm_aic(&m, 0.3, 2, k, 0.5, &o, D, NULL), GFST_OK);
    o.sym = GFST_DLM_SYM_SYMMETRIC;
    assert_int_equal(gfst_dlm_aic(&m, 0.3, 2, k, 0.5, &o, Ds, NULL), GFST_OK);
    o.sym = GFST_DLM_SYM_ANTISYMMETRIC;
    assert_int_equal(gfst_dlm_aic(&m, 0.3, 2, k, 0.5, &o, Da, NULL), GFST_OK);
    for (int i = 0; i < n; i++) {
        assert_true(creal(D[i + (size_t)n * i]) < 0.0);   /* self: downwash */
        assert_close(cimag(D[i + (size_t)n * i]), 0.0, 0.0);
        /* the image's contribution is the same size with either sign */
        for (int j = 0; j < n; j++) {
            size_t q = i + (size_t)n * j;
            assert_cclose(Ds[q] - D[q], -(Da[q] - D[q]), 1e-13);
        }
    }
    /* sum over boxes of dCp for w/V = -1 (alpha = 1): the symmetric wing lifts more */
    assert_int_equal(gfst_dlm_invert(n, 2, Ds, A, NULL), GFST_OK);
    double L = 0.0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            L -= creal(A[i + (size_t)n * j]) * m.area[i];
    assert_true(L > 2.3 && L < 2.9);   /* AR 2: CLa about 2.5 (coarse mesh: higher), area 1 */
    free(D);
    free(Ds);
    free(Da);
    free(A);
    gfst_dlm_mesh_free(&m);
}

/* Projected forces (LU solve) equal H' S A W with A from the explicit inverse. */
static void test_forces(void **state)
{
    (void)state;
    gfst_caero p = {{0, 0, 0}, 1.0, {0.2, 1.5, 0}, 0.6, 5, 3, NULL, NULL};
    gfst_aero_mesh m;
    assert_int_equal(gfst_dlm_mesh_build(1, &p, &m, NULL), GFST_OK);
    const int n = m.nbox;
    double k[2] = {0.2, 0.9}, b = 0.4;
    double *Gz = malloc(sizeof *Gz * n * 2), *Gx = malloc(sizeof *Gx * n * 2), *H = malloc(sizeof *H * n);
    for (int i = 0; i < n; i++) {
        Gz[i] = 1.0;                 /* heave */
        Gx[i] = 0.0;
        Gz[i + n] = -m.ctrl[i];      /* pitch about x = 0 */
        Gx[i + n] = -1.0;
        H[i] = 1.0;                  /* total force */
    }
    double complex Q[4], *D = malloc(sizeof *D * n * n * 2), *A = malloc(sizeof *A * n * n * 2);
    gfst_dlm_opts o;
    gfst_dlm_opts_default(&o);
    assert_int_equal(gfst_dlm_forces(&m, 0.3, 2, k, b, &o, 2, Gz, Gx, 1, H, Q, NULL), GFST_OK);
    assert_int_equal(gfst_dlm_aic(&m, 0.3, 2, k, b, &o, D, NULL), GFST_OK);
    assert_int_equal(gfst_dlm_invert(n, 2, D, A, NULL), GFST_OK);
    for (int j = 0; j < 2; j++)
        for (int c = 0; c < 2; c++) {
            double complex f = 0.0;
            for (int i = 0; i < n; i++)
                for (int q = 0; q < n; q++)
                    f += m.area[i] * A[i + (size_t)n * q + (size_t)n * n * j] *
                         CMPLX(Gx[q + n * c], k[j] / b * Gz[q + n * c]);
            assert_cclose(Q[c + 2 * j], f, 1e-10 * cabs(f));
        }
    /* nose-up pitch lifts (real part of the total force at k = 0.2) */
    assert_true(creal(Q[1]) > 0.0);
    free(Gz);
    free(Gx);
    free(H);
    free(D);
    free(A);
    gfst_dlm_mesh_free(&m);
}

static void test_splines(void **state)
{
    (void)state;
    double xs[5] = {0, 1, 0, 1, 0.4}, ys[5] = {0, 0, 1, 1, 0.7}, xa[2] = {0.5, 2.0}, ya[2] = {0.5, -1.0};
    double Gz[10], Gx[10];
    gfst_err e;
    assert_int_equal(gfst_spline_ips(5, xs, ys, 2, xa, ya, Gz, Gx, &e), GFST_OK);
    for (int i = 0; i < 2; i++) {
        double w = 0.0, wx = 0.0;
        for (int j = 0; j < 5; j++) {
            double wj = 1.0 + 2.0 * xs[j] - 3.0 * ys[j];
            w += Gz[i + 2 * j] * wj;
            wx += Gx[i + 2 * j] * wj;
        }
        assert_close(w, 1.0 + 2.0 * xa[i] - 3.0 * ya[i], 1e-12);
        assert_close(wx, 2.0, 1e-12);
    }
    double xl[3] = {0, 1, 2}, yl[3] = {0, 1, 2};
    assert_int_equal(gfst_spline_ips(3, xl, yl, 2, xa, ya, Gz, Gx, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "collinear"));
    assert_int_equal(gfst_spline_beam(3, xl, yl, 2, xa, ya, Gz, Gx, &e), GFST_OK);
    assert_int_equal(gfst_spline_beam(5, xs, ys, 2, xa, ya, Gz, Gx, &e), GFST_EARG);
    double xd[2] = {1, 1}, yd[2] = {2, 2};
    assert_int_equal(gfst_spline_beam(2, xd, yd, 2, xa, ya, Gz, Gx, &e), GFST_EARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mesh),
        cmocka_unit_test(test_moments),
        cmocka_unit_test(test_kernel),
        cmocka_unit_test(test_aic_signs),
        cmocka_unit_test(test_forces),
        cmocka_unit_test(test_splines),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
