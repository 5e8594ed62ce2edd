/* Unit tests: matrix exponential, ZOH discretisation and the real-time force step. */
#include "testutil.h"

#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"

static void test_expm_analytic(void **state)
{
    (void)state;
    double E[9];
    /* rotation: exp([0 w; -w 0]) = [cos w, sin w; -sin w, cos w], small and large norm */
    const double ws[3] = {0.3, 2.0, 40.0};
    for (int q = 0; q < 3; q++) {
        double w = ws[q], A[4] = {0.0, -w, w, 0.0};
        assert_int_equal(gfst_la_expm(2, A, E, NULL), GFST_OK);
        assert_close(E[0], cos(w), 1e-12);
        assert_close(E[1], -sin(w), 1e-12);
        assert_close(E[2], sin(w), 1e-12);
        assert_close(E[3], cos(w), 1e-12);
    }
    /* Jordan block l I + N (non-normal): e^l (I + N + N^2/2) */
    const double l = -1.7;
    double J[9] = {l, 0, 0, 1, l, 0, 0, 1, l};
    assert_int_equal(gfst_la_expm(3, J, E, NULL), GFST_OK);
    const double ref[9] = {1, 0, 0, 1, 1, 0, 0.5, 1, 1};
    for (int i = 0; i < 9; i++)
        assert_close(E[i], exp(l) * ref[i], 1e-14);
    gfst_err e;
    J[4] = NAN;
    assert_int_equal(gfst_la_expm(3, J, E, &e), GFST_ENONFINITE);
    assert_int_equal(gfst_la_expm(0, J, E, &e), GFST_ESIZE);
}

static void test_lsim_zoh(void **state)
{
    (void)state;
    const double T = 0.01;
    /* double integrator: Ad = [1 T; 0 1], Bd = [T^2/2; T] */
    double A[4] = {0, 0, 1, 0}, B[2] = {0, 1}, Ad[4], Bd[2];
    assert_int_equal(gfst_lsim_zoh(2, 1, A, B, T, Ad, Bd, NULL), GFST_OK);
    assert_close(Ad[0], 1.0, 1e-15);
    assert_close(Ad[1], 0.0, 1e-15);
    assert_close(Ad[2], T, 1e-15);
    assert_close(Ad[3], 1.0, 1e-15);
    assert_close(Bd[0], T * T / 2, 1e-15);
    assert_close(Bd[1], T, 1e-15);
    /* first order a, b: Ad = e^(aT), Bd = (e^(aT) - 1) b / a */
    double a = -350.0, b = 2.5, ad, bd;
    assert_int_equal(gfst_lsim_zoh(1, 1, &a, &b, T, &ad, &bd, NULL), GFST_OK);
    assert_close(ad, exp(a * T), 1e-15);
    assert_close(bd, expm1(a * T) * b / a, 1e-15);
    gfst_err e;
    assert_int_equal(gfst_lsim_zoh(1, 1, &a, &b, 0.0, &ad, &bd, &e), GFST_EARG);
    assert_string_equal(e.arg, "T");
}

/* A condensed RFA, 2 excitation x 3 measurement points with 2 lag states, and a stable
 * 3-state controller; made-up numbers. */
enum { NE = 2, NM = 3, NS = 2, NC = 3, NU = 3 * NM, NX = NS + NC };
static const double A0r[NE * NM] = {0.8, -0.3, 0.2, 1.1, -0.5, 0.4};
static const double A1r[NE * NM] = {0.1, 0.05, -0.2, 0.3, 0.0, -0.1};
static const double A2r[NE * NM] = {-0.02, 0.01, 0.03, -0.01, 0.02, 0.0};
static const double Dr[NE * NS] = {1.0, -0.4, 0.6, 0.9};
static const double Er[NS * NM] = {0.3, -0.2, 0.5, 0.1, -0.7, 0.4};
static const double Rr[NS] = {-0.25, -0.9};
static const double Acr[NC * NC] = {-40, 30, 0, -30, -40, 5, 0, 0, -120};
static const double Bcr[NC * NE] = {1, 0, 2, 0, 1, -1};
static const double Ccr[NE * NC] = {10, 0, 0, 8, 4, -6};
static const double Dcr[NE * NE] = {0.02, 0.001, -0.003, 0.015};
static const double Vr = 60.0, br = 0.4, rhor = 1.2, fsr = 2000.0;

/* the options with the compute delay d (0, 1; 2 is refused) */
static const gfst_rt_opts *dl(int d)
{
    static gfst_rt_opts o[3];
    gfst_rt_opts_default(&o[d]);
    o[d].compute_delay = d;
    return &o[d];
}

static gfst_rt_aero aero_of(void)
{
    gfst_rt_aero a = {NE, NM, NS, A0r, A1r, A2r, Dr, Er, Rr, Vr, br, rhor};
    return a;
}

static gfst_rt_ctrl ctrl_of(void)
{
    gfst_rt_ctrl c = {NC, Acr, Bcr, Ccr, Dcr};
    return c;
}

/* The continuous series system, written out state by state from Eq. 33 and the controller. */
static void continuous(double *A, double *B, double *C, double *D)
{
    double q = 0.5 * rhor * Vr * Vr, bv = br / Vr, Fa[NE * NX], Fu[NE * NU];
    memset(A, 0, sizeof(double) * NX * NX);
    memset(B, 0, sizeof(double) * NX * NU);
    memset(Fa, 0, sizeof Fa);
    /* lag states: x_l' = (V/b) r_l x_l + sum_j E_lj zdot_j; f_e = q (D x + A0 z + bv A1 zd + bv^2 A2 zdd) */
    for (int l = 0; l < NS; l++) {
        A[l + NX * l] = Rr[l] / bv;
        for (int j = 0; j < NM; j++)
            B[l + NX * (NM + j)] = Er[l + NS * j];
    }
    for (int i = 0; i < NE; i++) {
        for (int l = 0; l < NS; l++)
            Fa[i + NE * l] = q * Dr[i + NE * l];
        for (int j = 0; j < NM; j++) {
            Fu[i + NE * j] = q * A0r[i + NE * j];
            Fu[i + NE * (NM + j)] = q * bv * A1r[i + NE * j];
            Fu[i + NE * (2 * NM + j)] = q * bv * bv * A2r[i + NE * j];
        }
    }
    /* controller states: xc' = Ac xc + Bc f_e;  u_c = Cc xc + Dc f_e */
    for (int i = 0; i < NC; i++) {
        for (int j = 0; j < NC; j++)
            A[NS + i + NX * (NS + j)] = Acr[i + NC * j];
        for (int e = 0; e < NE; e++) {
            for (int l = 0; l < NS; l++)
                A[NS + i + NX * l] += Bcr[i + NC * e] * Fa[e + NE * l];
            for (int u = 0; u < NU; u++)
                B[NS + i + NX * u] += Bcr[i + NC * e] * Fu[e + NE * u];
        }
    }
    memset(C, 0, sizeof(double) * NE * NX);
    memset(D, 0, sizeof(double) * NE * NU);
    for (int i = 0; i < NE; i++) {
        for (int j = 0; j < NC; j++)
            C[i + NE * (NS + j)] = Ccr[i + NE * j];
        for (int e = 0; e < NE; e++) {
            for (int l = 0; l < NS; l++)
                C[i + NE * l] += Dcr[i + NE * e] * Fa[e + NE * l];
            for (int u = 0; u < NU; u++)
                D[i + NE * u] += Dcr[i + NE * e] * Fu[e + NE * u];
        }
    }
}

static double input(int k, int ch)
{
    return sin(0.37 * k * (ch + 1) + ch) + 0.1 * ((k * 7 + ch * 3) % 5);
}

/* The step's output equals the exact continuous response to the held (piecewise-constant)
 * inputs at the sample instants, here by the eigen-decomposition A = W L W^-1:
 * x(t + T) = W (e^(L T) W^-1 x + (e^(L T) - 1) / L  W^-1 B u). */
static void test_rt_exact_zoh(void **state)
{
    (void)state;
    double A[NX * NX], B[NX * NU], C[NE * NX], D[NE * NU], T = 1.0 / fsr;
    continuous(A, B, C, D);
    double complex Ac[NX * NX], W[NX * NX], Wi[NX * NX], L[NX], vl[1];
    for (int i = 0; i < NX * NX; i++)
        Ac[i] = A[i];
    assert_int_equal(LAPACKE_zgeev(LAPACK_COL_MAJOR, 'N', 'V', NX, Ac, NX, L, vl, 1, W, NX), 0);
    lapack_int ipiv[NX];
    double complex Wc[NX * NX];
    memcpy(Wc, W, sizeof Wc);
    memset(Wi, 0, sizeof Wi);
    for (int i = 0; i < NX; i++)
        Wi[i + NX * i] = 1.0;
    assert_int_equal(LAPACKE_zgesv(LAPACK_COL_MAJOR, NX, NX, Wc, NX, ipiv, Wi, NX), 0);
    gfst_rt_aero a = aero_of();
    gfst_rt_ctrl c = ctrl_of();
    gfst_rt *rt;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(0), &rt, NULL), GFST_OK);
    int nx, nu, ny;
    gfst_rt_dims(rt, &nx, &nu, &ny);
    assert_int_equal(nx, NX);
    assert_int_equal(nu, NU);
    assert_int_equal(ny, NE);
    double x[NX] = {0}, ymax = 0.0, dmax = 0.0;
    for (int k = 0; k < 400; k++) {
        double u[NU], uc[NE], y[NE];
        for (int j = 0; j < NU; j++)
            u[j] = input(k, j);
        gfst_rt_step(rt, u, u + NM, u + 2 * NM, uc);
        for (int i = 0; i < NE; i++) {
            y[i] = 0.0;
            for (int j = 0; j < NX; j++)
                y[i] += C[i + NE * j] * x[j];
            for (int j = 0; j < NU; j++)
                y[i] += D[i + NE * j] * u[j];
            ymax = fmax(ymax, fabs(y[i]));
            dmax = fmax(dmax, fabs(y[i] - uc[i]));
        }
        double complex m[NX], xn[NX];
        for (int p = 0; p < NX; p++) {
            double complex sx = 0.0, sb = 0.0;
            for (int j = 0; j < NX; j++) {
                double bu = 0.0;
                for (int v = 0; v < NU; v++)
                    bu += B[j + NX * v] * u[v];
                sx += Wi[p + NX * j] * x[j];
                sb += Wi[p + NX * j] * bu;
            }
            double complex e = cexp(L[p] * T);
            m[p] = e * sx + (e - 1.0) / L[p] * sb;
        }
        for (int i = 0; i < NX; i++) {
            xn[i] = 0.0;
            for (int p = 0; p < NX; p++)
                xn[i] += W[i + NX * p] * m[p];
            x[i] = creal(xn[i]);
        }
    }
    assert_true(ymax > 1.0);
    assert_true(dmax <= 1e-9 * ymax);
    gfst_rt_free(rt);
}

/* With the compute delay the output is the undelayed one a sample later (0 first). */
static void test_rt_delay(void **state)
{
    (void)state;
    gfst_rt_aero a = aero_of();
    gfst_rt_ctrl c = ctrl_of();
    gfst_rt *r0, *r1;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(0), &r0, NULL), GFST_OK);
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(1), &r1, NULL), GFST_OK);
    int nx1;
    gfst_rt_dims(r1, &nx1, NULL, NULL);
    assert_int_equal(nx1, NX + NE);
    double prev[NE] = {0.0, 0.0};
    for (int pass = 0; pass < 2; pass++) {
        for (int k = 0; k < 200; k++) {
            double u[NU], y0[NE], y1[NE];
            for (int j = 0; j < NU; j++)
                u[j] = input(k, j);
            gfst_rt_step(r0, u, u + NM, u + 2 * NM, y0);
            gfst_rt_step(r1, u, u + NM, u + 2 * NM, y1);
            for (int i = 0; i < NE; i++) {
                assert_close(y1[i], prev[i], 1e-12 * (1.0 + fabs(prev[i])));
                prev[i] = y0[i];
            }
        }
        /* a reset starts both from rest again */
        gfst_rt_reset(r0);
        gfst_rt_reset(r1);
        prev[0] = prev[1] = 0.0;
    }
    /* the realisation: Cd picks the held output, Dd = 0 */
    double Cd[NE * (NX + NE)], Dd[NE * NU];
    gfst_rt_matrices(r1, NULL, NULL, Cd, Dd);
    for (int i = 0; i < NE * NU; i++)
        assert_true(Dd[i] == 0.0);
    assert_true(Cd[0 + NE * NX] == 1.0 && Cd[1 + NE * (NX + 1)] == 1.0);
    gfst_rt_free(r0);
    gfst_rt_free(r1);
}

/* No controller states and no lags: u_c = Dc qinf [A0 z + ...] exactly. */
static void test_rt_static(void **state)
{
    (void)state;
    gfst_rt_aero a = {NE, NM, 0, A0r, A1r, A2r, NULL, NULL, NULL, Vr, br, rhor};
    double Dc[NE * NE] = {2.0, 0.0, 0.0, 0.5};
    gfst_rt_ctrl c = {0, NULL, NULL, NULL, Dc};
    gfst_rt *rt;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(0), &rt, NULL), GFST_OK);
    double z[NM] = {1e-3, -2e-3, 5e-4}, zd[NM] = {0.1, 0.0, -0.2}, zdd[NM] = {3.0, 1.0, 0.0}, uc[NE];
    gfst_rt_step(rt, z, zd, zdd, uc);
    double q = 0.5 * rhor * Vr * Vr, bv = br / Vr;
    for (int i = 0; i < NE; i++) {
        double f = 0.0;
        for (int j = 0; j < NM; j++)
            f += q * (A0r[i + NE * j] * z[j] + bv * A1r[i + NE * j] * zd[j] + bv * bv * A2r[i + NE * j] * zdd[j]);
        assert_close(uc[i], Dc[i + NE * i] * f, 1e-12 * fabs(f));
    }
    gfst_rt_free(rt);
}

static void test_rt_bad(void **state)
{
    (void)state;
    gfst_rt_aero a = aero_of();
    gfst_rt_ctrl c = ctrl_of();
    gfst_rt *rt = (gfst_rt *)&a;
    gfst_err e;
    a.V = 0.0;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(0), &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "V");
    assert_null(rt);
    a = aero_of();
    assert_int_equal(gfst_rt_create(&a, &c, -1.0, dl(0), &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "fs");
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(2), &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "compute_delay");
    gfst_rt_opts o;
    gfst_rt_opts_default(&o);
    o.sensor_bandwidth = fsr / 2.0;   /* at fs/2: refused */
    assert_int_equal(gfst_rt_create(&a, &c, fsr, &o, &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "sensor_bandwidth");
    gfst_rt_opts_default(&o);
    o.sensors = GFST_RT_SENSORS_DISPLACEMENT;
    o.compute_delay = 0;   /* sensing needs the compute delay */
    assert_int_equal(gfst_rt_create(&a, &c, fsr, &o, &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "compute_delay");
    gfst_rt_opts_default(&o);
    o.compensate = 1;
    o.tau = -1e-3;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, &o, &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "tau");
    gfst_rt_opts_default(&o);
    o.sensor_order = 9;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, &o, &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "sensor_order");
    const double Rbad[NS] = {-0.2, 0.1};
    a.Rd = Rbad;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(0), &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "rfa.R");
    a = aero_of();
    double Acn[NC * NC];
    memcpy(Acn, Acr, sizeof Acn);
    Acn[4] = NAN;
    c.Ac = Acn;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(0), &rt, &e), GFST_ENONFINITE);
    assert_string_equal(e.arg, "ctrl.A");
    c = ctrl_of();
    c.Dc = NULL;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(0), &rt, &e), GFST_EARG);
    assert_string_equal(e.arg, "ctrl");
    assert_int_equal(gfst_rt_create(NULL, &c, fsr, dl(0), &rt, &e), GFST_EARG);
}

/* gfst_rt_create_ss of a gfst_rt_create object's own matrices steps the same outputs
 * from the same inputs (gfst_rt_step_measured on [z; zdot; zddot]) */
static void test_rt_create_ss(void **state)
{
    (void)state;
    gfst_rt_aero a = aero_of();
    gfst_rt_ctrl c = ctrl_of();
    gfst_rt *r1, *r2;
    assert_int_equal(gfst_rt_create(&a, &c, fsr, dl(1), &r1, NULL), GFST_OK);
    int nx, nu, ny;
    gfst_rt_dims(r1, &nx, &nu, &ny);
    double *A = malloc(sizeof(double) * (size_t)(nx * nx + nx * nu + ny * nx + ny * nu));
    double *B = A + nx * nx, *C = B + nx * nu, *D = C + ny * nx;
    gfst_rt_matrices(r1, A, B, C, D);
    assert_int_equal(gfst_rt_create_ss(nx, nu, ny, A, B, C, D, &r2, NULL), GFST_OK);
    for (int k = 0; k < 50; k++) {
        double u[3 * NM], y1[NE], y2[NE];
        for (int j = 0; j < 3 * NM; j++)
            u[j] = sin(0.3 * k + j);
        gfst_rt_step(r1, u, u + NM, u + 2 * NM, y1);
        gfst_rt_step_measured(r2, u, y2);
        for (int i = 0; i < NE; i++)
            assert_close(y2[i], y1[i], 1e-13 * (1.0 + fabs(y1[i])));
    }
    gfst_rt_free(r2);
    gfst_err e;
    A[0] = NAN;
    assert_int_equal(gfst_rt_create_ss(nx, nu, ny, A, B, C, D, &r2, &e), GFST_ENONFINITE);
    assert_string_equal(e.arg, "A");
    assert_int_equal(gfst_rt_create_ss(nx, 0, ny, A, B, C, D, &r2, &e), GFST_ESIZE);
    free(A);
    gfst_rt_free(r1);
}

/* the simulated plant backend: x[k+1] = a x + b u (u held from the last write),
 * y = c x + d u; against the recursion in closed form */
static void test_rt_backend_sim(void **state)
{
    (void)state;
    const double a = 0.9, b = 0.5, c = 2.0, d = 0.25, x0 = 1.0;
    gfst_rt_backend be;
    assert_int_equal(gfst_rt_backend_sim(1, 1, 1, &a, &b, &c, &d, &x0, &be, NULL), GFST_OK);
    double x = x0, uprev = 0.0;
    for (int k = 0; k < 20; k++) {
        double u = 0.1 * k, y;
        if (k > 0)
            x = a * x + b * uprev;
        assert_int_equal(be.write_shakers(be.ctx, &u), 0);
        assert_int_equal(be.read_sensors(be.ctx, &y), 0);
        assert_close(y, c * x + d * u, 1e-14);
        double xs;
        gfst_rt_backend_sim_state(&be, &xs);
        assert_close(xs, x, 1e-14);
        uprev = u;
    }
    be.close(be.ctx);
    gfst_err e;
    assert_int_equal(gfst_rt_backend_sim(1, 1, 1, NULL, &b, &c, &d, &x0, &be, &e), GFST_EARG);
    const double bad = INFINITY;
    assert_int_equal(gfst_rt_backend_sim(1, 1, 1, &a, &b, &c, &d, &bad, &be, &e), GFST_ENONFINITE);
    assert_string_equal(e.arg, "x0");
}

/* The C design of the estimators, closed forms: displacement sensors compensated by a
 * given delay tau = T predict a quartic z(t) exactly, so with f_e = qinf z (A0 = I) or
 * qinf (b/V) zdot (A1 = I) and the compute delay, u_c[k] = qinf z(t_k) or
 * qinf (b/V) zdot(t_k); uncompensated (centred differences, a delay of T) a quadratic
 * z gives u_c[k] = qinf (b/V) zdot(t_k - 2 T).  Inputs: the measured z alone. */
static double zq(double t, int m)
{
    const double p[5] = {0.3, -2.0, 1.5, 4.0, -3.0};   /* sum p_j (t/0.01)^j */
    double v = 0.0;
    for (int j = m; j < 5; j++) {
        double f = 1.0;
        for (int q = j - m + 1; q <= j; q++)
            f *= q;
        v += p[j] * f * pow(t / 0.01, j - m) / pow(0.01, m);
    }
    return v;
}

static double zquad(double t, int m)
{
    return m == 0 ? 0.2 - 3.0 * t + 40.0 * t * t : m == 1 ? -3.0 + 80.0 * t : 80.0;
}

static void test_rt_sensing_closed_form(void **state)
{
    (void)state;
    const double I1 = 1.0, Z1 = 0.0, V = 50.0, b = 0.4, rho = 1.2, fs = 1000.0, T = 1.0 / fs;
    double qinf = 0.5 * rho * V * V;
    for (int which = 0; which < 3; which++) {
        gfst_rt_aero a = {1, 1, 0, which == 0 ? &I1 : &Z1, which > 0 ? &I1 : &Z1, &Z1, NULL, NULL, NULL, V, b, rho};
        gfst_rt_ctrl c = {0, NULL, NULL, NULL, &I1};
        gfst_rt_opts o;
        gfst_rt_opts_default(&o);
        o.sensors = GFST_RT_SENSORS_DISPLACEMENT;
        o.measured_inputs = 1;
        o.compensate = which < 2;
        o.tau = T;
        gfst_rt *rt;
        assert_int_equal(gfst_rt_create(&a, &c, fs, &o, &rt, NULL), GFST_OK);
        int nx, nu, ny;
        gfst_rt_dims(rt, &nx, &nu, &ny);
        assert_int_equal(nu, 1);
        assert_int_equal(nx, which < 2 ? 4 + 1 : 2 + 1);   /* FIR states, the held output */
        for (int k = 0; k < 30; k++) {
            double t = k * T, z = which < 2 ? zq(t, 0) : zquad(t, 0), uc;
            gfst_rt_step_measured(rt, &z, &uc);
            double ref = which == 0 ? qinf * zq(t, 0) : which == 1 ? qinf * (b / V) * zq(t, 1)
                                                                   : qinf * (b / V) * zquad(t - 2 * T, 1);
            if (k >= 6)
                assert_close(uc, ref, 1e-9 * fabs(qinf * zq(0.03, which)));
        }
        gfst_rt_free(rt);
    }
}

/* Sensor noise on the simulated plant: a plant of y = 0 reads the noise alone; its mean
 * and standard deviation over 40000 reads within 4 standard errors; the same seed gives
 * the same sequence, sigma 0 none. */
static void test_rt_backend_noise(void **state)
{
    (void)state;
    const double a = 0.5, b = 1.0, d[2] = {0.0, 0.0}, sig[2] = {0.3, 0.0}, u = 1.0;
    gfst_rt_backend be, be2;
    assert_int_equal(gfst_rt_backend_sim(1, 1, 2, &a, &b, d, d, NULL, &be, NULL), GFST_OK);
    assert_int_equal(gfst_rt_backend_sim(1, 1, 2, &a, &b, d, d, NULL, &be2, NULL), GFST_OK);
    assert_int_equal(gfst_rt_backend_sim_noise(&be, sig, 7, NULL), GFST_OK);
    assert_int_equal(gfst_rt_backend_sim_noise(&be2, sig, 7, NULL), GFST_OK);
    enum { N = 40000 };
    double s1 = 0.0, s2 = 0.0, y[2], y2[2];
    for (int k = 0; k < N; k++) {
        be.write_shakers(be.ctx, &u);
        be.read_sensors(be.ctx, y);
        be2.write_shakers(be2.ctx, &u);
        be2.read_sensors(be2.ctx, y2);
        assert_true(y[0] == y2[0] && y[1] == 0.0);
        s1 += y[0];
        s2 += y[0] * y[0];
    }
    double mean = s1 / N, sd = sqrt(s2 / N - mean * mean);
    assert_true(fabs(mean) < 4.0 * 0.3 / sqrt((double)N));
    assert_true(fabs(sd / 0.3 - 1.0) < 4.0 / sqrt(2.0 * N));
    gfst_err e;
    const double bad[2] = {-1.0, 0.0};
    assert_int_equal(gfst_rt_backend_sim_noise(&be, bad, 7, &e), GFST_EARG);
    assert_string_equal(e.arg, "sigma");
    be.close(be.ctx);
    be2.close(be2.ctx);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_expm_analytic),
        cmocka_unit_test(test_lsim_zoh),
        cmocka_unit_test(test_rt_exact_zoh),
        cmocka_unit_test(test_rt_delay),
        cmocka_unit_test(test_rt_static),
        cmocka_unit_test(test_rt_bad),
        cmocka_unit_test(test_rt_create_ss),
        cmocka_unit_test(test_rt_backend_sim),
        cmocka_unit_test(test_rt_sensing_closed_form),
        cmocka_unit_test(test_rt_backend_noise),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
