/* The optimised AIC build equals the reference formulation (the build as first committed,
 * tests/c/dlm_ref.h) to round-off on a non-planar configuration: dihedral wing, winglet
 * and a tail offset in z, at M > 0, both kernel schemes and integral fits, with images. */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"
#include "dlm_ref.h"

static double compare(const gfst_aero_mesh *m, double mach, int nk, const double *k, double b,
                      gfst_dlm_opts o)
{
    const size_t nn = (size_t)m->nbox * m->nbox;
    double complex *D = malloc(nn * nk * sizeof *D), *R = malloc(nn * nk * sizeof *R);
    assert_non_null(D);
    assert_non_null(R);
    gfst_err e;
    assert_int_equal(ref_dlm_aic(m, mach, nk, k, b, &o, R, &e), GFST_OK);
    assert_int_equal(gfst_dlm_aic(m, mach, nk, k, b, &o, D, &e), GFST_OK);
    double worst = 0.0;
    for (int j = 0; j < nk; j++) {
        double scale = 0.0;
        for (size_t q = 0; q < nn; q++)
            scale = fmax(scale, cabs(R[nn * j + q]));
        assert_true(scale > 0.0);
        worst = fmax(worst, gfst_test_cmaxdiff(nn, D + nn * j, R + nn * j) / scale);
    }
    free(D);
    free(R);
    return worst;
}

static void test_fast_equals_reference(void **state)
{
    (void)state;
    /* wing with 6 deg dihedral, a 75 deg winglet at its tip, a tail 0.3 above and behind */
    double tip_y = 2.0, tip_z = 2.0 * tan(6.0 * M_PI / 180.0);
    gfst_caero p[3] = {
        {{0.0, 0.0, 0.0}, 1.0, {0.4, tip_y, tip_z}, 0.6, 7, 4, NULL, NULL},
        {{0.4, tip_y, tip_z}, 0.6, {0.6, tip_y + 0.5 * cos(75.0 * M_PI / 180.0),
                                     tip_z + 0.5 * sin(75.0 * M_PI / 180.0)}, 0.4, 3, 4, NULL, NULL},
        {{2.5, 0.0, 0.3}, 0.5, {2.7, 0.8, 0.35}, 0.3, 4, 3, NULL, NULL}};
    gfst_aero_mesh m;
    gfst_err e;
    assert_int_equal(gfst_dlm_mesh_build(3, p, &m, &e), GFST_OK);
    const double k[4] = {0.0, 0.05, 0.6, 2.5};
    const double mach[3] = {0.0, 0.45, 0.85};
    double worst = 0.0;
    for (int im = 0; im < 3; im++)
        for (int scheme = 0; scheme < 2; scheme++)
            for (int approx = 0; approx < 2; approx++)
                for (int sym = -1; sym <= 1; sym++) {
                    gfst_dlm_opts o = {sym, scheme, approx, 1 + (sym == 1)};
                    double d = compare(&m, mach[im], 4, k, 0.5, o);
                    worst = fmax(worst, d);
                    if (d > 1e-12)
                        fail_msg("M %g scheme %d approx %d sym %d: relative difference %.3e",
                                 mach[im], scheme, approx, sym, d);
                    /* one k at a time: the same columns */
                    d = compare(&m, mach[im], 1, k + 2, 0.5, o);
                    if (d > 1e-12)
                        fail_msg("single k, M %g: relative difference %.3e", mach[im], d);
                    worst = fmax(worst, d);
                }
    print_message("largest relative difference to the reference build: %.2e\n", worst);
    gfst_dlm_mesh_free(&m);
}

/* The point-wise kernel (vectorised path) against the reference scalar kernel: points on and
 * off the doublet line, upstream and downstream, and phases beyond the inline sin/cos range. */
static void test_kernel_equals_reference(void **state)
{
    (void)state;
    enum { N = 203 };
    double x0[N], y0[N], z0[N];
    double complex P1[N], P2[N];
    unsigned seed = 12345;
    for (int i = 0; i < N; i++) {
        seed = seed * 1103515245u + 12345u;
        double r1 = ((seed >> 8) % 10000) / 2500.0 - 2.0;
        seed = seed * 1103515245u + 12345u;
        double r2 = ((seed >> 8) % 10000) / 2500.0 - 2.0;
        seed = seed * 1103515245u + 12345u;
        double r3 = ((seed >> 8) % 10000) / 5000.0 - 1.0;
        x0[i] = 3.0 * r1;
        y0[i] = i % 17 == 0 ? 0.0 : r2;           /* some points on the line (y0 = z0 = 0) */
        z0[i] = i % 17 == 0 ? 0.0 : 0.3 * r3;
    }
    const double kr[4] = {0.0, 0.7, 6.0, 2.0e4};   /* the last: phases > 1e5 (libm path) */
    for (int approx = 0; approx < 2; approx++)
        for (int ik = 0; ik < 4; ik++) {
            const double mach = 0.6, gr = 0.2, gs = -0.4;
            gfst_err e;
            assert_int_equal(gfst_dlm_kernel(mach, kr[ik], approx, N, x0, y0, z0, gr, gs, P1, P2, &e),
                             GFST_OK);
            ref_kconst kc;
            ref_kconst_init(&kc, mach, approx);
            double worst = 0.0, scale = 0.0;
            for (int i = 0; i < N; i++) {
                ref_kpt g;
                ref_kernel_geom(&kc, x0[i], y0[i], z0[i], cos(gr), sin(gr), cos(gs), sin(gs), &g);
                double a, b, c, d;
                ref_kernel_eval(&kc, &g, kr[ik], cos(kr[ik] * x0[i]), -sin(kr[ik] * x0[i]), &a, &b, &c, &d);
                worst = fmax(worst, fmax(cabs(P1[i] - CMPLX(a, b)), cabs(P2[i] - CMPLX(c, d))));
                scale = fmax(scale, fmax(cabs(CMPLX(a, b)), cabs(CMPLX(c, d))));
            }
            if (ik == 0)
                assert_true(scale == 0.0 && worst == 0.0);   /* steady: no increment */
            /* round-off of phases ~ kr |x|, 1e5 at the largest kr, is amplified by kr |x| */
            else if (worst > 1e-12 * scale * fmax(1.0, 1e-3 * kr[ik]))
                fail_msg("kernel, approx %d, kr %g: difference %.3e of %.3e", approx, kr[ik], worst, scale);
        }
}

/* A control point on the side-edge line of another box (planar) is refused, as before. */
static void test_side_edge_refused(void **state)
{
    (void)state;
    gfst_caero p[2] = {{{0.0, 0.0, 0.0}, 1.0, {0.0, 1.0, 0.0}, 1.0, 1, 1, NULL, NULL},
                       {{2.0, 0.0, 0.0}, 1.0, {2.0, 1.0, 0.0}, 1.0, 2, 1, NULL, NULL}};
    gfst_aero_mesh m;
    gfst_err e;
    assert_int_equal(gfst_dlm_mesh_build(2, p, &m, &e), GFST_OK);
    double complex D[9];
    const double k = 0.5;
    gfst_dlm_opts o;
    gfst_dlm_opts_default(&o);
    assert_int_equal(ref_dlm_aic(&m, 0.3, 1, &k, 0.5, &o, D, &e), GFST_EARG);
    assert_int_equal(gfst_dlm_aic(&m, 0.3, 1, &k, 0.5, &o, D, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "side-edge line"));
    o.nthreads = 2;
    assert_int_equal(gfst_dlm_aic(&m, 0.3, 1, &k, 0.5, &o, D, &e), GFST_EARG);
    gfst_dlm_mesh_free(&m);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fast_equals_reference),
        cmocka_unit_test(test_kernel_equals_reference),
        cmocka_unit_test(test_side_edge_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
