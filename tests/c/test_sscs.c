/* SSCS against an independent computation in physical coordinates: each shaker an
 * extra mass, spring and damper on its DOF of a spring-mass chain. */
#include "testutil.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"

enum { N = 6, NSH = 2, NF = 40 };

/* Chain fixed at DOF 0's left end, varied masses/springs; proportional damping
 * C = M Phi diag(2 zeta w) Phi' M so that modal damping is exact. */
typedef struct fixture {
    double M[N * N], K[N * N], C[N * N];
    double w[N], Phi[N * N];
    double Mq[N * N], Cq[N * N], Kq[N * N];
    double Phi_e[NSH * N];
    int exc[NSH];
    double m[NSH], c[NSH], k[NSH], gain[NSH], fa[NSH];
    gfst_sscs sys;
} fixture;

static void build(fixture *fx, int nmodes, double zeta)
{
    memset(fx, 0, sizeof *fx);
    const double mass[N] = {1.0, 1.5, 0.8, 1.2, 0.9, 0.6};
    const double kspr[N] = {900.0, 700.0, 650.0, 500.0, 400.0, 300.0};
    for (int i = 0; i < N; i++) {
        fx->M[i + N * i] = mass[i];
        fx->K[i + N * i] += kspr[i];
        if (i + 1 < N) {
            fx->K[i + N * i] += kspr[i + 1];
            fx->K[i + N * (i + 1)] -= kspr[i + 1];
            fx->K[(i + 1) + N * i] -= kspr[i + 1];
        }
    }
    assert_int_equal(gfst_modal_fe(N, fx->M, fx->K, N, fx->w, fx->Phi, NULL), GFST_OK);
    /* physical damping from all modes */
    for (int a = 0; a < N; a++)
        for (int b = 0; b < N; b++) {
            double s = 0.0;
            for (int r = 0; r < N; r++)
                s += fx->M[a + N * a] * fx->Phi[a + N * r] * 2.0 * zeta * fx->w[r] *
                     fx->Phi[b + N * r] * fx->M[b + N * b];
            fx->C[a + N * b] = s;
        }
    double z1[1] = {zeta};
    assert_int_equal(gfst_modal_matrices(nmodes, fx->w, 1, z1, NULL, fx->Mq, fx->Cq, fx->Kq, NULL),
                     GFST_OK);
    fx->exc[0] = 5;
    fx->exc[1] = 2;
    const double m[NSH] = {0.153, 0.238}, k[NSH] = {6340.5, 8439.8}, c[NSH] = {2.056, 3.048};
    for (int i = 0; i < NSH; i++) {
        fx->m[i] = m[i];
        fx->k[i] = k[i] * 0.05;
        fx->c[i] = c[i];
        fx->gain[i] = 10.0 + 5.0 * i;
        fx->fa[i] = 0.0;
        for (int r = 0; r < nmodes; r++)
            fx->Phi_e[i + NSH * r] = fx->Phi[fx->exc[i] + N * r];
    }
    fx->sys = (gfst_sscs){nmodes, NSH, fx->Mq, fx->Cq, fx->Kq, fx->Phi_e,
                          fx->m, fx->c, fx->k, fx->gain, fx->fa};
}

/* f_er / u_c in physical coordinates: z = (Ms s^2 + Cs s + Ks)^-1 E g u,
 * f_er = g u - (m s^2 + c s + k) z_e, with the shaker added to Ms, Cs, Ks. */
static void physical_frf(const fixture *fx, double complex s, double complex *G)
{
    double complex Z[N * N], X[N * NSH];
    lapack_int ipiv[N];
    for (int i = 0; i < N * N; i++)
        Z[i] = fx->M[i] * s * s + fx->C[i] * s + fx->K[i];
    memset(X, 0, sizeof X);
    for (int j = 0; j < NSH; j++) {
        int e = fx->exc[j];
        Z[e + N * e] += fx->m[j] * s * s + fx->c[j] * s + fx->k[j];
        X[e + N * j] = fx->gain[j];
    }
    assert_int_equal(LAPACKE_zgesv(LAPACK_COL_MAJOR, N, NSH, Z, N, ipiv, X, N), 0);
    for (int j = 0; j < NSH; j++)
        for (int i = 0; i < NSH; i++) {
            double complex zc = fx->m[i] * s * s + fx->c[i] * s + fx->k[i];
            G[i + NSH * j] = (i == j ? fx->gain[j] : 0.0) - zc * X[fx->exc[i] + N * j];
        }
}

static void freqs(double *f)
{
    for (int j = 0; j < NF; j++)
        f[j] = 0.05 + 0.25 * j;
}

static void test_frf_all_modes_equals_physical(void **state)
{
    (void)state;
    fixture fx;
    build(&fx, N, 0.02);
    double f[NF];
    freqs(f);
    double complex G[NSH * NSH * NF], Gd[NSH * NSH * NF], Gp[NSH * NSH];
    assert_int_equal(gfst_sscs_force_frf(&fx.sys, NF, f, G, NULL), GFST_OK);
    assert_int_equal(gfst_sscs_force_frf_direct(&fx.sys, NF, f, Gd, NULL), GFST_OK);
    for (int j = 0; j < NF; j++) {
        physical_frf(&fx, I * 2.0 * M_PI * f[j], Gp);
        double scale = 0.0;
        for (int i = 0; i < NSH * NSH; i++)
            scale = fmax(scale, cabs(Gp[i]));
        assert_true(gfst_test_cmaxdiff(NSH * NSH, G + NSH * NSH * j, Gp) < 1e-10 * scale);
        assert_true(gfst_test_cmaxdiff(NSH * NSH, Gd + NSH * NSH * j, Gp) < 1e-10 * scale);
    }
}

static void test_frf_converges_with_modes(void **state)
{
    (void)state;
    /* Truncation error at low frequency falls as modes are added. */
    double f[1] = {0.3};
    double complex Gp[NSH * NSH];
    double prev = INFINITY;
    for (int nm = 2; nm <= N; nm++) {
        fixture fx;
        build(&fx, nm, 0.02);
        double complex G[NSH * NSH];
        assert_int_equal(gfst_sscs_force_frf(&fx.sys, 1, f, G, NULL), GFST_OK);
        physical_frf(&fx, I * 2.0 * M_PI * f[0], Gp);
        double e = gfst_test_cmaxdiff(NSH * NSH, G, Gp);
        assert_true(e <= prev * 1.0000001 + 1e-12);
        prev = e;
    }
    assert_true(prev < 1e-9);
}

static void test_coupled_modes_physical(void **state)
{
    (void)state;
    fixture fx;
    build(&fx, N, 0.02);
    double fz[N], zeta[N], Phi_g[N * N];
    assert_int_equal(gfst_sscs_coupled_modes(&fx.sys, fz, zeta, Phi_g, NULL), GFST_OK);
    /* undamped: physical M, K plus the shakers */
    double M[N * N], K[N * N], w[N], V[N * N];
    memcpy(M, fx.M, sizeof M);
    memcpy(K, fx.K, sizeof K);
    for (int j = 0; j < NSH; j++) {
        M[fx.exc[j] * (N + 1)] += fx.m[j];
        K[fx.exc[j] * (N + 1)] += fx.k[j];
    }
    assert_int_equal(gfst_modal_fe(N, M, K, N, w, V, NULL), GFST_OK);
    for (int i = 0; i < N; i++)
        assert_close(fz[i], w[i] / (2.0 * M_PI), 1e-10 * fz[N - 1]);
    /* damped: eigenvalues of the 2N physical state matrix */
    double A[4 * N * N], wr[2 * N], wi[2 * N];
    double C[N * N];
    memcpy(C, fx.C, sizeof C);
    for (int j = 0; j < NSH; j++)
        C[fx.exc[j] * (N + 1)] += fx.c[j];
    double Mi[N * N];
    memset(Mi, 0, sizeof Mi);
    for (int i = 0; i < N; i++)
        Mi[i * (N + 1)] = 1.0 / M[i * (N + 1)];
    memset(A, 0, sizeof A);
    for (int i = 0; i < N; i++) {
        A[i + 2 * N * (N + i)] = 1.0;
        for (int j = 0; j < N; j++) {
            A[(N + i) + 2 * N * j] = -Mi[i * (N + 1)] * K[i + N * j];
            A[(N + i) + 2 * N * (N + j)] = -Mi[i * (N + 1)] * C[i + N * j];
        }
    }
    assert_int_equal(LAPACKE_dgeev(LAPACK_COL_MAJOR, 'N', 'N', 2 * N, A, 2 * N, wr, wi, NULL, 1,
                                   NULL, 1), 0);
    /* each computed zeta matches one physical eigenvalue with the same |lambda| order */
    double zp[N], wp[N];
    int np = 0;
    for (int i = 0; i < 2 * N; i++)
        if (wi[i] > 0.0) {
            wp[np] = hypot(wr[i], wi[i]);
            zp[np] = -wr[i] / wp[np];
            np++;
        }
    assert_int_equal(np, N);
    for (int a = 0; a < N; a++)
        for (int b = a + 1; b < N; b++)
            if (wp[b] < wp[a]) {
                double t = wp[a]; wp[a] = wp[b]; wp[b] = t;
                t = zp[a]; zp[a] = zp[b]; zp[b] = t;
            }
    for (int i = 0; i < N; i++)
        assert_close(zeta[i], zp[i], 1e-9);
}

static void test_state_space_matches_frf(void **state)
{
    (void)state;
    fixture fx;
    build(&fx, 4, 0.03);
    fx.fa[0] = 2.0;
    fx.fa[1] = 5.0;
    int nx = gfst_sscs_nstates(&fx.sys), nrows = 1;
    assert_int_equal(nx, 10);
    double Pr[4];
    for (int r = 0; r < 4; r++)
        Pr[r] = fx.Phi[3 + N * r];
    int ny = NSH + nrows;
    double *A = malloc(sizeof(double) * nx * nx), *B = malloc(sizeof(double) * nx * NSH);
    double *C = malloc(sizeof(double) * ny * nx), *D = malloc(sizeof(double) * ny * NSH);
    assert_int_equal(gfst_sscs_state_space(&fx.sys, nrows, Pr, A, B, C, D, NULL), GFST_OK);
    double f[NF];
    freqs(f);
    double complex s[NF], H[3 * NSH * NF], G[NSH * NSH * NF];
    for (int j = 0; j < NF; j++)
        s[j] = I * 2.0 * M_PI * f[j];
    assert_int_equal(gfst_la_ss_freqresp_direct(nx, NSH, ny, A, B, C, D, NF, s, H, NULL), GFST_OK);
    assert_int_equal(gfst_sscs_force_frf(&fx.sys, NF, f, G, NULL), GFST_OK);
    for (int j = 0; j < NF; j++)
        for (int b = 0; b < NSH; b++)
            for (int a = 0; a < NSH; a++)
                assert_cclose(H[a + ny * b + ny * NSH * j], G[a + NSH * b + NSH * NSH * j],
                              1e-10 * (1.0 + cabs(G[a + NSH * b + NSH * NSH * j])));
    free(A);
    free(B);
    free(C);
    free(D);
}

static void test_inverse_and_limits(void **state)
{
    (void)state;
    fixture fx;
    build(&fx, 5, 0.02);
    fx.fa[1] = 3.0;
    double f[NF];
    freqs(f);
    double complex G[NSH * NSH * NF], Gi[NSH * NSH * NF];
    assert_int_equal(gfst_sscs_force_frf(&fx.sys, NF, f, G, NULL), GFST_OK);
    assert_int_equal(gfst_sscs_inverse_frf(&fx.sys, NF, f, Gi, NULL), GFST_OK);
    for (int j = 0; j < NF; j++)
        for (int a = 0; a < NSH; a++)
            for (int b = 0; b < NSH; b++) {
                double complex p = 0.0;
                for (int l = 0; l < NSH; l++)
                    p += G[a + NSH * l + NSH * NSH * j] * Gi[l + NSH * b + NSH * NSH * j];
                assert_cclose(p, a == b ? 1.0 : 0.0, 1e-10);
            }
    /* massless, stiffless, undamped shakers: f_er = F_c = g u at every frequency */
    for (int i = 0; i < NSH; i++)
        fx.m[i] = fx.k[i] = fx.c[i] = fx.fa[i] = 0.0;
    assert_int_equal(gfst_sscs_force_frf(&fx.sys, NF, f, G, NULL), GFST_OK);
    for (int j = 0; j < NF; j++)
        for (int a = 0; a < NSH; a++)
            for (int b = 0; b < NSH; b++)
                assert_cclose(G[a + NSH * b + NSH * NSH * j], a == b ? fx.gain[a] : 0.0, 1e-11);
    /* 0 Hz with an amplifier corner has no inverse */
    fx.fa[0] = 1.0;
    double f0[1] = {0.0};
    gfst_err e;
    assert_int_equal(gfst_sscs_inverse_frf(&fx.sys, 1, f0, Gi, &e), GFST_EARG);
    assert_string_equal(e.arg, "f_hz");
}

static void test_bad_input(void **state)
{
    (void)state;
    fixture fx;
    build(&fx, 3, 0.02);
    gfst_err e;
    double Mc[9], Cc[9], Kc[9];
    fx.m[1] = -1.0;
    assert_int_equal(gfst_sscs_coupled_matrices(&fx.sys, Mc, Cc, Kc, &e), GFST_EARG);
    assert_string_equal(e.arg, "m");
    fx.m[1] = 0.2;
    fx.gain[0] = 0.0;
    assert_int_equal(gfst_sscs_coupled_matrices(&fx.sys, Mc, Cc, Kc, &e), GFST_EARG);
    assert_string_equal(e.arg, "gain");
    fx.gain[0] = 1.0;
    fx.Mq[0] = -1.0;
    assert_int_equal(gfst_sscs_coupled_matrices(&fx.sys, Mc, Cc, Kc, &e), GFST_ENOTPD);
    fx.Mq[0] = 1.0;
    fx.Kq[1] = 5.0;
    assert_int_equal(gfst_sscs_coupled_matrices(&fx.sys, Mc, Cc, Kc, &e), GFST_ENOTSYM);
    fx.Kq[1] = 0.0;
    fx.Phi_e[2] = NAN;
    assert_int_equal(gfst_sscs_coupled_matrices(&fx.sys, Mc, Cc, Kc, &e), GFST_ENONFINITE);
    fx.Phi_e[2] = 0.1;
    double fneg[1] = {-1.0};
    double complex G[4];
    assert_int_equal(gfst_sscs_force_frf(&fx.sys, 1, fneg, G, &e), GFST_EARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_frf_all_modes_equals_physical),
        cmocka_unit_test(test_frf_converges_with_modes),
        cmocka_unit_test(test_coupled_modes_physical),
        cmocka_unit_test(test_state_space_matches_frf),
        cmocka_unit_test(test_inverse_and_limits),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
