/* Block-diagram engine: analytic responses, solver orders, multi-rate, delays,
 * noise, linearisation and the diagnostics for bad diagrams. */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"
#include "blocks_fixture.h"

#define OK(call) assert_int_equal((call), GFST_OK)

static void setp(gfst_diagram *d, const char *b, const char *p, int r, int c, const double *v)
{
    gfst_err e;
    int rc = gfst_diagram_set_param(d, b, p, r, c, v, &e);
    if (rc)
        print_error("%s\n", e.msg);
    assert_int_equal(rc, GFST_OK);
}

static void scal(gfst_diagram *d, const char *b, const char *p, double v)
{
    setp(d, b, p, 1, 1, &v);
}

static void con(gfst_diagram *d, const char *a, const char *b)
{
    OK(gfst_diagram_connect(d, a, b, NULL));
}

static void add(gfst_diagram *d, const char *name, const char *type)
{
    gfst_err e;
    int rc = gfst_diagram_add_block(d, name, type, &e);
    if (rc)
        print_error("%s\n", e.msg);
    assert_int_equal(rc, GFST_OK);
}

static const double *logged(gfst_diagram *d, const char *name, long *n, int *w)
{
    const double *v;
    int dec;
    OK(gfst_diagram_log(d, name, n, w, &dec, &v, NULL));
    return v;
}

static gfst_status run(gfst_diagram *d, double tf, double dt, int solver, gfst_err *e)
{
    gfst_sim_opts o;
    gfst_sim_opts_default(&o);
    o.solver = solver;
    o.rtol = 1e-9;
    o.atol = 1e-12;
    int rc = gfst_diagram_simulate(d, tf, dt, &o, e);
    if (rc && e)
        print_error("%s\n", e->msg);
    return rc;
}

/* x' = -a x + a u, unit step: y = 1 - exp(-a t). */
static void test_first_order_step(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    const double a = 3.0, A = -a, B = a, C = 1.0;
    add(d, "u", "step");
    add(d, "g", "state_space");
    add(d, "log", "logger");
    setp(d, "g", "A", 1, 1, &A);
    setp(d, "g", "B", 1, 1, &B);
    setp(d, "g", "C", 1, 1, &C);
    con(d, "u", "g.u");
    con(d, "g.y", "log");
    gfst_err e;
    OK(run(d, 2.0, 1e-3, GFST_SOLVER_RK4, &e));
    long n;
    int w;
    const double *y = logged(d, "log", &n, &w);
    assert_int_equal(n, 2001);
    assert_int_equal(w, 1);
    double emax = 0.0;
    for (long k = 0; k < n; k++)
        emax = fmax(emax, fabs(y[k] - (1.0 - exp(-a * k * 1e-3))));
    assert_true(emax < 1e-10);
    gfst_diagram_free(d);
}

/* Harmonic oscillator x'' = -w^2 x (x0 = 1): x = cos(w t).  RK4 error / 16 per halving. */
static double oscillator_error(double dt, int solver, double rtol, long *steps)
{
    gfst_diagram *d = gfst_diagram_new();
    const double w = 2.0 * M_PI;
    double A[4] = {0.0, -w * w, 1.0, 0.0}, C[2] = {1.0, 0.0}, x0[2] = {1.0, 0.0};
    add(d, "osc", "state_space");
    add(d, "log", "logger");
    setp(d, "osc", "A", 2, 2, A);
    setp(d, "osc", "C", 1, 2, C);
    setp(d, "osc", "x0", 2, 1, x0);
    con(d, "osc", "log");
    gfst_sim_opts o;
    gfst_sim_opts_default(&o);
    o.solver = solver;
    o.rtol = rtol;
    o.atol = rtol * 1e-3;
    OK(gfst_diagram_simulate(d, 2.0, dt, &o, NULL));
    long n;
    int wd;
    const double *y = logged(d, "log", &n, &wd);
    double emax = 0.0;
    for (long k = 0; k < n; k++)
        emax = fmax(emax, fabs(y[k] - cos(w * k * dt)));
    gfst_sim_stats s;
    gfst_diagram_stats(d, &s);
    if (steps)
        *steps = s.steps;
    gfst_diagram_free(d);
    return emax;
}

static void test_rk4_order(void **state)
{
    (void)state;
    double e1 = oscillator_error(0.02, GFST_SOLVER_RK4, 0, NULL);
    double e2 = oscillator_error(0.01, GFST_SOLVER_RK4, 0, NULL);
    double e3 = oscillator_error(0.005, GFST_SOLVER_RK4, 0, NULL);
    assert_true(e1 / e2 > 14.0 && e1 / e2 < 18.0);
    assert_true(e2 / e3 > 14.5 && e2 / e3 < 17.5);
}

static void test_dp45_tolerance(void **state)
{
    (void)state;
    long s1, s2;
    double e1 = oscillator_error(0.25, GFST_SOLVER_DP45, 1e-5, &s1);
    double e2 = oscillator_error(0.25, GFST_SOLVER_DP45, 1e-9, &s2);
    /* global error stays within a small multiple of the tolerance over one period */
    assert_true(e1 < 1e-4);
    assert_true(e2 < 1e-8);
    assert_true(e2 < e1);
    assert_true(s2 > s1);
}

/* Second-order system driven by a sine: compare with the steady state plus
 * transient from the analytic solution via the closed-form response. */
static void test_second_order_sine(void **state)
{
    (void)state;
    const double wn = 10.0, z = 0.1, f = 1.0, w = 2.0 * M_PI * f;
    gfst_diagram *d = gfst_diagram_new();
    double num[1] = {wn * wn}, den[3] = {1.0, 2.0 * z * wn, wn * wn};
    add(d, "src", "sine");
    add(d, "tf", "transfer_function");
    add(d, "log", "logger");
    scal(d, "src", "frequency", f);
    setp(d, "tf", "num", 1, 1, num);
    setp(d, "tf", "den", 1, 3, den);
    con(d, "src", "tf");
    con(d, "tf", "log");
    OK(run(d, 20.0, 1e-3, GFST_SOLVER_RK4, NULL));
    long n;
    int wd;
    const double *y = logged(d, "log", &n, &wd);
    /* after 20 s (transient e^{-z wn t} = e^{-20}) only the steady state remains */
    double complex H = wn * wn / (wn * wn - w * w + 2.0 * I * z * wn * w);
    for (long k = n - 1000; k < n; k++) {
        double t = k * 1e-3;
        assert_close(y[k], cabs(H) * sin(w * t + carg(H)), 1e-8);
    }
    gfst_diagram_free(d);
}

/* Closed loop: plant 1/(s+1), controller gain 4 in negative feedback, reference 1:
 * y' = -5 y + 4, y = 0.8 (1 - exp(-5 t)); and its linearisation. */
static void build_loop(gfst_diagram *d, double k)
{
    double A = -1.0, B = 1.0, C = 1.0;
    add(d, "r", "step");
    add(d, "e", "sum");
    add(d, "k", "gain");
    add(d, "p", "state_space");
    add(d, "log", "logger");
    OK(gfst_diagram_set_param_str(d, "e", "signs", "+-", NULL));
    scal(d, "k", "K", k);
    setp(d, "p", "A", 1, 1, &A);
    setp(d, "p", "B", 1, 1, &B);
    setp(d, "p", "C", 1, 1, &C);
    con(d, "r", "e.1");
    con(d, "p.y", "e.in2");
    con(d, "e", "k");
    con(d, "k", "p");
    con(d, "p", "log");
}

static void test_closed_loop_and_param_change(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    build_loop(d, 4.0);
    OK(run(d, 1.0, 1e-3, GFST_SOLVER_RK4, NULL));
    long n;
    int w;
    const double *y = logged(d, "log", &n, &w);
    for (long k = 0; k < n; k += 50)
        assert_close(y[k], 0.8 * (1.0 - exp(-5.0 * k * 1e-3)), 1e-10);
    gfst_lin lin;
    OK(gfst_diagram_linearise(d, 0, NULL, 0, NULL, &lin, NULL));
    assert_int_equal(lin.nx, 1);
    assert_int_equal(lin.nu, 1);
    assert_close(lin.A[0], -5.0, 1e-14);
    assert_close(lin.B[0], 4.0, 1e-14);
    assert_close(lin.C[0], 1.0, 1e-14);
    assert_close(lin.D[0], 0.0, 1e-14);
    gfst_diagram_lin_free(&lin);
    /* a new gain between runs, no rebuilding: y' = -(1+K) y + K */
    scal(d, "k", "K", 9.0);
    OK(run(d, 1.0, 1e-3, GFST_SOLVER_RK4, NULL));
    y = logged(d, "log", &n, &w);
    for (long k = 0; k < n; k += 50)
        assert_close(y[k], 0.9 * (1.0 - exp(-10.0 * k * 1e-3)), 1e-9);
    gfst_diagram_free(d);
}

/* Linearisation of a MIMO loop equals the hand-assembled closed loop:
 * plant (Ap, Bp, Cp), controller (Ak, Bk, Ck, Dk), u = -y_k, y_k from y_p:
 * A = [Ap - Bp Dk Cp, -Bp Ck; Bk Cp, Ak]. */
static void test_linearize_mimo_loop(void **state)
{
    (void)state;
    double Ap[4] = {0.0, -4.0, 1.0, -0.4}, Bp[4] = {0.0, 1.0, 0.0, 0.5}, Cp[4] = {1.0, 0.0, 0.3, 1.0};
    double Ak[1] = {-2.0}, Bk[2] = {1.0, -1.0}, Ck[2] = {0.7, 0.2}, Dk[4] = {0.5, 0.1, -0.2, 0.3};
    gfst_diagram *d = gfst_diagram_new();
    add(d, "ref", "constant");
    add(d, "e", "sum");
    add(d, "ctl", "state_space");
    add(d, "plant", "state_space");
    add(d, "log", "logger");
    double zero2[2] = {0.0, 0.0};
    setp(d, "ref", "value", 2, 1, zero2);
    OK(gfst_diagram_set_param_str(d, "e", "signs", "+-", NULL));
    setp(d, "plant", "A", 2, 2, Ap);
    setp(d, "plant", "B", 2, 2, Bp);
    setp(d, "plant", "C", 2, 2, Cp);
    setp(d, "ctl", "A", 1, 1, Ak);
    setp(d, "ctl", "B", 1, 2, Bk);
    setp(d, "ctl", "C", 2, 1, Ck);
    setp(d, "ctl", "D", 2, 2, Dk);
    con(d, "ref", "e.1");
    con(d, "plant", "e.2");
    con(d, "e", "ctl");
    con(d, "ctl", "plant");
    con(d, "plant", "log");
    gfst_lin lin;
    gfst_err e;
    OK(gfst_diagram_linearise(d, 0, NULL, 0, NULL, &lin, &e));
    assert_int_equal(lin.nx, 3);
    /* hand assembly: plant states first (block order ctl, plant -> ctl state first) */
    int ip = lin.state_block[0] == 3 ? 0 : 1, ik = 1 - ip;
    (void)ik;
    /* Closed loop: u = Ck xk + Dk (r - Cp xp), xk' = Ak xk + Bk (r - Cp xp) */
    double BD[4], BC[2], BkCp[2];
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
            double s = 0.0;
            for (int m = 0; m < 2; m++)
                for (int q = 0; q < 2; q++)
                    s += Bp[i + 2 * m] * Dk[m + 2 * q] * Cp[q + 2 * j];
            BD[i + 2 * j] = s;
        }
    for (int i = 0; i < 2; i++) {
        BC[i] = Bp[i] * Ck[0] + Bp[i + 2] * Ck[1];
        BkCp[i] = Bk[0] * Cp[0 + 2 * i] + Bk[1] * Cp[1 + 2 * i];
    }
    int po = ip == 0 ? 0 : 1, ko = ip == 0 ? 2 : 0;
    for (int i = 0; i < 2; i++) {
        for (int j = 0; j < 2; j++)
            assert_close(lin.A[(po + i) + 3 * (po + j)], Ap[i + 2 * j] - BD[i + 2 * j], 1e-13);
        assert_close(lin.A[(po + i) + 3 * ko], BC[i], 1e-13);
        assert_close(lin.A[ko + 3 * (po + i)], -BkCp[i], 1e-13);
    }
    assert_close(lin.A[ko + 3 * ko], Ak[0], 1e-13);
    gfst_diagram_lin_free(&lin);
    gfst_diagram_free(d);
}

/* Discrete transfer function equals the filter() recurrence; ZOH holds at its rate. */
static void test_discrete_and_multirate(void **state)
{
    (void)state;
    const double b[3] = {0.2, 0.3, -0.1}, a[3] = {1.0, -0.5, 0.25}, dt = 0.01;
    gfst_diagram *d = gfst_diagram_new();
    add(d, "src", "sine");
    add(d, "f", "discrete_transfer_function");
    add(d, "h", "zero_order_hold");
    add(d, "lf", "logger");
    add(d, "lh", "logger");
    add(d, "ls", "logger");
    scal(d, "src", "frequency", 3.0);
    setp(d, "f", "num", 1, 3, b);
    setp(d, "f", "den", 1, 3, a);
    scal(d, "f", "sample_time", 2 * dt);
    scal(d, "h", "sample_time", 5 * dt);
    con(d, "src", "f");
    con(d, "src", "h");
    con(d, "f", "lf");
    con(d, "h", "lh");
    con(d, "src", "ls");
    OK(run(d, 1.0, dt, GFST_SOLVER_RK4, NULL));
    long n;
    int w;
    const double *yf = logged(d, "lf", &n, &w), *yh = logged(d, "lh", &n, &w), *u = logged(d, "ls", &n, &w);
    /* filter() on the samples at the block's rate */
    double x[50] = {0}, y[50] = {0};
    for (int m = 0; m < 50; m++) {
        x[m] = u[2 * m];
        y[m] = b[0] * x[m] + (m >= 1 ? b[1] * x[m - 1] - a[1] * y[m - 1] : 0.0) +
               (m >= 2 ? b[2] * x[m - 2] - a[2] * y[m - 2] : 0.0);
        assert_close(yf[2 * m], y[m], 1e-14);
        assert_close(yf[2 * m + 1], y[m], 1e-14);   /* held between samples */
    }
    for (long k = 0; k < n; k++)
        assert_close(yh[k], u[5 * (k / 5)], 0.0);
    gfst_diagram_free(d);
}

static void test_transport_delay(void **state)
{
    (void)state;
    const double dt = 1e-3, T = 0.037;
    gfst_diagram *d = gfst_diagram_new();
    add(d, "src", "chirp");
    add(d, "del", "transport_delay");
    add(d, "lin", "logger");
    add(d, "lout", "logger");
    scal(d, "src", "f1", 20.0);
    scal(d, "del", "delay", T);
    con(d, "src", "del");
    con(d, "src", "lin");
    con(d, "del", "lout");
    OK(run(d, 1.0, dt, GFST_SOLVER_RK4, NULL));
    long n;
    int w;
    const double *u = logged(d, "lin", &n, &w), *y = logged(d, "lout", &n, &w);
    long lag = lround(T / dt);
    for (long k = 0; k < n; k++)
        assert_close(y[k], k >= lag ? u[k - lag] : 0.0, 1e-15);
    /* half a step more: linear interpolation between the two samples */
    scal(d, "del", "delay", T + 0.5 * dt);
    OK(run(d, 1.0, dt, GFST_SOLVER_RK4, NULL));
    u = logged(d, "lin", &n, &w);
    y = logged(d, "lout", &n, &w);
    for (long k = lag + 1; k < n; k++)
        assert_close(y[k], 0.5 * (u[k - lag] + u[k - lag - 1]), 1e-12);
    gfst_diagram_free(d);
    /* shorter than a step: refused */
    d = gfst_diagram_new();
    add(d, "src", "sine");
    add(d, "del", "transport_delay");
    scal(d, "del", "delay", 1e-4);
    con(d, "src", "del");
    gfst_err e;
    assert_int_equal(run(d, 0.1, dt, GFST_SOLVER_RK4, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "del"));
    gfst_diagram_free(d);
}

static void noise_run(double seed, double *mean, double *var, double *buf, long *nout)
{
    gfst_diagram *d = gfst_diagram_new();
    add(d, "n", "white_noise");
    add(d, "log", "logger");
    scal(d, "n", "variance", 4.0);
    scal(d, "n", "seed", seed);
    con(d, "n", "log");
    OK(run(d, 20.0, 1e-3, GFST_SOLVER_RK4, NULL));
    long n;
    int w;
    const double *y = logged(d, "log", &n, &w);
    double s = 0.0, s2 = 0.0;
    for (long k = 0; k < n; k++)
        s += y[k];
    *mean = s / n;
    for (long k = 0; k < n; k++)
        s2 += (y[k] - *mean) * (y[k] - *mean);
    *var = s2 / (n - 1);
    memcpy(buf, y, (size_t)n * sizeof *y);
    *nout = n;
    gfst_diagram_free(d);
}

static void test_white_noise(void **state)
{
    (void)state;
    long n;
    double m1, v1, m2, v2, m3, v3;
    double *a = malloc(20001 * sizeof *a), *b = malloc(20001 * sizeof *b), *c = malloc(20001 * sizeof *c);
    noise_run(7, &m1, &v1, a, &n);
    noise_run(7, &m2, &v2, b, &n);
    noise_run(8, &m3, &v3, c, &n);
    /* variance 4 within 5 standard errors (se of s^2 = var sqrt(2/n) = 0.04) */
    assert_true(fabs(v1 - 4.0) < 0.2);
    assert_true(fabs(m1) < 5.0 * 2.0 / sqrt((double)n));
    assert_true(memcmp(a, b, (size_t)n * sizeof *a) == 0);
    assert_true(memcmp(a, c, (size_t)n * sizeof *a) != 0);
    /* white: lag-1 and lag-10 correlation within 5/sqrt(n) */
    for (int lag = 1; lag <= 10; lag += 9) {
        double r = 0.0;
        for (long k = lag; k < n; k++)
            r += (a[k] - m1) * (a[k - lag] - m1);
        r /= (n - lag) * v1;
        assert_true(fabs(r) < 5.0 / sqrt((double)n));
    }
    free(a);
    free(b);
    free(c);
}

static void expect_error(gfst_diagram *d, int code, const char *const *words)
{
    gfst_err e;
    gfst_err_clear(&e);
    int rc = gfst_diagram_simulate(d, 0.1, 0.01, NULL, &e);
    if (rc != code)
        print_error("got %d: %s\n", rc, e.msg);
    assert_int_equal(rc, code);
    for (; *words; words++) {
        if (!strstr(e.msg, *words))
            print_error("'%s' not in '%s'\n", *words, e.msg);
        assert_non_null(strstr(e.msg, *words));
    }
    gfst_diagram_free(d);
}

static void test_algebraic_loop(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    add(d, "r", "constant");
    add(d, "s", "sum");
    add(d, "g1", "gain");
    add(d, "g2", "gain");
    scal(d, "g1", "K", 2.0);
    scal(d, "g2", "K", 0.5);
    con(d, "r", "s.1");
    con(d, "s", "g1");
    con(d, "g1", "g2");
    con(d, "g2", "s.2");
    const char *const w[] = {"algebraic loop", "'g1.y' -> 'g2.u'", "'s.y' -> 'g1.u'", "'g2.y' -> 's.in2'", NULL};
    expect_error(d, GFST_ELOOP, w);
    /* the same loop through a state space without D is fine */
    d = gfst_diagram_new();
    double A = -1, B = 1, C = 1;
    add(d, "r", "constant");
    add(d, "s", "sum");
    add(d, "p", "state_space");
    setp(d, "p", "A", 1, 1, &A);
    setp(d, "p", "B", 1, 1, &B);
    setp(d, "p", "C", 1, 1, &C);
    con(d, "r", "s.1");
    con(d, "s", "p");
    con(d, "p", "s.2");
    OK(gfst_diagram_simulate(d, 0.1, 0.01, NULL, NULL));
    gfst_diagram_free(d);
}

/* y = c - y y through a product: a root (sqrt(1 + 4 c) - 1) / 2 for c = 1 (0.618...,
 * the golden ratio's conjugate), none for c = -1 (GFST_ENOCONV naming the blocks);
 * and y = sat(1 + y / 2) = 1 through a saturation. */
static gfst_diagram *quadratic_loop(double c)
{
    gfst_diagram *d = gfst_diagram_new();
    add(d, "one", "constant");
    add(d, "s", "sum");
    add(d, "yy", "product");
    add(d, "y", "logger");
    scal(d, "one", "value", c);
    OK(gfst_diagram_set_param_str(d, "s", "signs", "+-", NULL));
    con(d, "one", "s.1");
    con(d, "yy", "s.2");
    con(d, "s", "yy.1");
    con(d, "s", "yy.2");
    con(d, "s", "y");
    OK(gfst_diagram_set_algebraic(d, GFST_ALGEBRAIC_SOLVE, NULL));
    return d;
}

static void nonlinear_loops(void)
{
    gfst_diagram *d = quadratic_loop(1.0);
    for (int solver = 0; solver < 2; solver++) {
        OK(run(d, 0.1, 0.01, solver, NULL));
        long n;
        int w;
        const double *y = logged(d, "y", &n, &w);
        assert_int_equal(n, 11);
        for (long k = 0; k < n; k++)
            assert_close(y[k], (sqrt(5.0) - 1.0) / 2.0, 1e-12);
        gfst_sim_stats st;
        gfst_diagram_stats(d, &st);
        assert_true(st.newton_max >= 3 && st.newton_max <= 8);   /* quadratic from 0 */
        assert_true(st.newton_iterations >= st.newton_max);
    }
    /* linearised about the root: y = 1 - y y + w gives dy/dw = 1 / (1 + 2 y) */
    gfst_lin lin;
    const char *in[] = {"one.y"}, *out[] = {"s.y"};
    OK(gfst_diagram_linearise(d, 1, in, 1, out, &lin, NULL));
    assert_close(lin.D[0], 1.0 / sqrt(5.0), 1e-9);
    gfst_diagram_lin_free(&lin);
    gfst_diagram_free(d);
    const char *const w[] = {"algebraic loop through blocks", "'yy'", "'s'", "did not converge", NULL};
    expect_error(quadratic_loop(-1.0), GFST_ENOCONV, w);
    d = gfst_diagram_new();
    add(d, "r", "constant");
    add(d, "s", "sum");
    add(d, "lim", "saturation");
    add(d, "g", "gain");
    add(d, "y", "logger");
    scal(d, "g", "K", 0.5);
    con(d, "r", "s.1");
    con(d, "s", "lim");
    con(d, "lim", "g");
    con(d, "g", "s.2");
    con(d, "lim", "y");
    OK(gfst_diagram_set_algebraic(d, GFST_ALGEBRAIC_SOLVE, NULL));
    OK(run(d, 0.05, 0.01, GFST_SOLVER_RK4, NULL));
    long n;
    int wd;
    const double *y = logged(d, "y", &n, &wd);
    assert_close(y[n - 1], 1.0, 1e-12);
    gfst_diagram_free(d);
}

/* u = k y + r around x' = a x + b u, y = c x + d u, solved as an algebraic loop:
 * y = (c x + d r) / (1 - d k), x' = a_cl x + b r / (1 - d k), a_cl = a + b k c / (1 - d k). */
static void test_algebraic_loop_solved(void **state)
{
    (void)state;
    double a = -2.0, b = 1.5, c = 0.8, dd = 1.2, k = -0.7, r = 2.0;
    gfst_diagram *d = gfst_diagram_new();
    add(d, "r", "constant");
    add(d, "s", "sum");
    add(d, "p", "state_space");
    add(d, "g", "gain");
    add(d, "y", "logger");
    scal(d, "r", "value", r);
    scal(d, "p", "A", a);
    scal(d, "p", "B", b);
    scal(d, "p", "C", c);
    scal(d, "p", "D", dd);
    scal(d, "g", "K", k);
    con(d, "r", "s.1");
    con(d, "g", "s.2");
    con(d, "s", "p");
    con(d, "p", "g");
    con(d, "p", "y");
    gfst_err e;
    assert_int_equal(gfst_diagram_simulate(d, 1.0, 1e-3, NULL, &e), GFST_ELOOP);
    assert_int_equal(gfst_diagram_set_algebraic(d, 7, &e), GFST_EARG);
    OK(gfst_diagram_set_algebraic(d, GFST_ALGEBRAIC_SOLVE, NULL));
    for (int solver = 0; solver < 2; solver++) {
        OK(run(d, 1.0, 1e-3, solver, &e));
        long n;
        int w;
        const double *y = logged(d, "y", &n, &w);
        assert_int_equal(n, 1001);
        double q = 1.0 - dd * k, acl = a + b * k * c / q;
        for (long j = 0; j < n; j += 50) {
            double t = 1e-3 * (double)j;
            double x = b * r / q / acl * (exp(acl * t) - 1.0);
            assert_close(y[j], (c * x + dd * r) / q, 1e-9);
        }
    }
    /* linearised with the loop solved: the closed-loop pole a_cl */
    gfst_lin lin;
    const char *in[] = {"r.y"}, *out[] = {"p.y"};
    OK(gfst_diagram_linearise(d, 1, in, 1, out, &lin, NULL));
    double q = 1.0 - dd * k;
    assert_int_equal(lin.nx, 1);
    assert_close(lin.A[0], a + b * k * c / q, 1e-12);
    assert_close(lin.B[0], b / q, 1e-12);
    assert_close(lin.D[0], dd / q, 1e-12);
    gfst_diagram_lin_free(&lin);
    gfst_diagram_free(d);

    /* loops through nonlinear blocks: Newton's method, never the affine pass of
     * one point's Jacobian (which logged 0, 1, 0, 1, ... for y = 1 - y y) */
    nonlinear_loops();
    /* a loop without a unique solution: y = y + r */
    d = gfst_diagram_new();
    add(d, "r", "constant");
    add(d, "s", "sum");
    con(d, "r", "s.1");
    con(d, "s", "s.2");
    OK(gfst_diagram_set_algebraic(d, GFST_ALGEBRAIC_SOLVE, NULL));
    const char *const w2[] = {"no unique solution", "'s'", NULL};
    expect_error(d, GFST_ESINGULAR, w2);
}

/* A zero of exact arithmetic given as rounding (1e-17 against O(1) entries of its
 * row) is a zero: the same feedthrough, the same sparsity, the same records. */
static double *perturbed_run(double eps, int which, long *n, gfst_sim_stats *st)
{
    gfst_diagram *d = gfst_diagram_new();
    /* r -> s -> p (D = eps: feedthrough only when it is not rounding) -> g -> s */
    add(d, "r", "step");
    add(d, "s", "sum");
    add(d, "p", "state_space");
    add(d, "g", "gain");
    add(d, "y", "logger");
    double A[9] = {-1, 1, 0, 0, -2, 1, 0, 0, -3}, B[3] = {1, 0, 0}, C[3] = {0, 0, 1};
    double D = which == 0 ? eps : 0.0;
    if (which == 1)
        A[6] = eps;   /* a structural zero of the chain */
    setp(d, "p", "A", 3, 3, A);
    setp(d, "p", "B", 3, 1, B);
    setp(d, "p", "C", 1, 3, C);
    scal(d, "p", "D", D);
    scal(d, "g", "K", 0.5);
    OK(gfst_diagram_set_param_str(d, "s", "signs", "+-", NULL));
    con(d, "r", "s.1");
    con(d, "g", "s.2");
    con(d, "s", "p");
    con(d, "p", "g");
    con(d, "p", "y");
    /* the GFST pair: A2 = eps gives zddot_m no feedthrough */
    add(d, "sc", "sscs");
    add(d, "ae", "rfa_aero");
    add(d, "fs", "sum");
    add(d, "z", "logger");
    fixture_sscs(d, "sc");
    fixture_rfa_aero(d, "ae");
    scal(d, "ae", "A2", which == 2 ? eps : 0.0);
    con(d, "sc.z_m", "ae.z_m");
    con(d, "sc.zdot_m", "ae.zdot_m");
    con(d, "sc.zddot_m", "ae.zddot_m");
    con(d, "ae", "fs.1");
    con(d, "r", "fs.2");
    con(d, "fs", "sc");
    con(d, "sc.z_m", "z");
    /* the GFST pair's loop through z_m is solved; a D of rounding must add no other */
    OK(gfst_diagram_set_algebraic(d, GFST_ALGEBRAIC_SOLVE, NULL));
    gfst_err e;
    gfst_err_clear(&e);
    int rc = run(d, 0.5, 1e-3, GFST_SOLVER_RK4, &e);
    assert_int_equal(rc, GFST_OK);
    gfst_diagram_stats(d, st);
    int w, wz;
    long nz;
    const double *y = logged(d, "y", n, &w), *z = logged(d, "z", &nz, &wz);
    assert_int_equal(nz, *n);
    double *rec = malloc(2 * (size_t)*n * sizeof *rec);
    assert_non_null(rec);
    memcpy(rec, y, (size_t)*n * sizeof *rec);
    memcpy(rec + *n, z, (size_t)*n * sizeof *rec);
    gfst_diagram_free(d);
    return rec;
}

static void test_rounding_is_zero(void **state)
{
    (void)state;
    long n0, n1;
    gfst_sim_stats s0, s1;
    double *r0 = perturbed_run(0.0, 0, &n0, &s0);
    for (int which = 0; which < 3; which++) {
        double *r1 = perturbed_run(1e-17, which, &n1, &s1);
        assert_int_equal(n1, n0);
        assert_true(memcmp(r0, r1, 2 * (size_t)n0 * sizeof *r0) == 0);   /* bitwise */
        assert_int_equal(s1.cost_blocks, s0.cost_blocks);   /* the same nonzeros */
        assert_int_equal(s1.cost_fused, s0.cost_fused);
        assert_int_equal(s1.fused, s0.fused);
        free(r1);
    }
    double ymax = 0.0;
    for (long k = 0; k < 2 * n0; k++)
        ymax = fmax(ymax, fabs(r0[k]));
    assert_true(ymax > 1e-6);
    free(r0);
    /* a small coefficient that is not rounding stays: D = 1e-12 closes the loop */
    gfst_diagram *d = gfst_diagram_new();
    add(d, "r", "constant");
    add(d, "s", "sum");
    add(d, "p", "state_space");
    add(d, "g", "gain");
    scal(d, "p", "A", -1.0);
    scal(d, "p", "B", 1.0);
    scal(d, "p", "C", 1.0);
    scal(d, "p", "D", 1e-12);
    scal(d, "g", "K", 0.5);
    con(d, "r", "s.1");
    con(d, "g", "s.2");
    con(d, "s", "p");
    con(d, "p", "g");
    const char *const w[] = {"algebraic loop", NULL};
    expect_error(d, GFST_ELOOP, w);
}

/* gfst_sim_opts.progress: at most ~100 calls, done increasing, done == total at the end. */
typedef struct progress_log {
    int calls, last, total, increasing;
} progress_log;

static void record_progress(void *ctx, int done, int total)
{
    progress_log *p = ctx;
    if (p->calls > 0 && (done <= p->last || total != p->total))
        p->increasing = 0;
    p->calls++;
    p->last = done;
    p->total = total;
}

static void test_simulate_progress(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    add(d, "u", "step");
    add(d, "lag", "transfer_function");
    add(d, "y", "logger");
    double num = 1.0, den[2] = {0.5, 1.0};
    setp(d, "lag", "num", 1, 1, &num);
    setp(d, "lag", "den", 1, 2, den);
    con(d, "u", "lag");
    con(d, "lag", "y");
    const long steps[] = {1234, 50, 100000};
    for (int c = 0; c < 3; c++) {
        progress_log p = {0, -1, -1, 1};
        gfst_sim_opts o;
        gfst_sim_opts_default(&o);
        assert_null(o.progress);
        o.progress = record_progress;
        o.progress_ctx = &p;
        OK(gfst_diagram_simulate(d, 1e-4 * (double)steps[c], 1e-4, &o, NULL));
        assert_true(p.increasing);
        assert_int_equal(p.total, steps[c]);
        assert_int_equal(p.last, steps[c]);
        assert_true(p.calls <= 101);
        if (steps[c] <= 100)
            assert_int_equal(p.calls, steps[c]);   /* one a step */
        else
            assert_true(p.calls >= 90);   /* chunks of ceil(n / 100) steps */
        long n;
        int w;
        const double *y = logged(d, "y", &n, &w);
        assert_close(y[n - 1], 1.0 - exp(-1e-4 * (double)steps[c] / 0.5), 1e-9);
    }
    gfst_diagram_free(d);
}

static void test_bad_diagrams(void **state)
{
    (void)state;
    gfst_err e;
    gfst_diagram *d = gfst_diagram_new();
    assert_int_equal(gfst_diagram_add_block(d, "x", "flux_capacitor", &e), GFST_ENOTFOUND);
    assert_non_null(strstr(e.msg, "unknown block type 'flux_capacitor'"));
    add(d, "g", "gain");
    assert_int_equal(gfst_diagram_add_block(d, "g", "sum", &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "duplicate block name 'g'"));
    double v = 1.0;
    assert_int_equal(gfst_diagram_set_param(d, "g", "gain", 1, 1, &v, &e), GFST_ENOTFOUND);
    assert_non_null(strstr(e.msg, "unknown parameter 'gain'"));
    assert_int_equal(gfst_diagram_add_block(d, "a.b", "sum", &e), GFST_EARG);
    gfst_diagram_free(d);

    /* width mismatch */
    d = gfst_diagram_new();
    double K[6] = {1, 2, 3, 4, 5, 6}, c2[2] = {1, 2};
    add(d, "c", "constant");
    add(d, "g", "gain");
    setp(d, "c", "value", 2, 1, c2);
    setp(d, "g", "K", 2, 3, K);
    con(d, "c", "g");
    const char *const w1[] = {"width mismatch", "'c.y' has width 2", "'g.u'", "width 3", NULL};
    expect_error(d, GFST_ESIZE, w1);

    /* unconnected input */
    d = gfst_diagram_new();
    add(d, "c", "constant");
    add(d, "s", "sum");
    con(d, "c", "s.1");
    const char *const w2[] = {"'s.in2'", "not connected", NULL};
    expect_error(d, GFST_EARG, w2);

    /* two sources on one input */
    d = gfst_diagram_new();
    add(d, "c1", "constant");
    add(d, "c2", "constant");
    add(d, "g", "gain");
    scal(d, "g", "K", 1.0);
    con(d, "c1", "g");
    con(d, "c2", "g.u");
    const char *const w3[] = {"'g.u' has two sources", "'c1.y'", "'c2.y'", NULL};
    expect_error(d, GFST_EARG, w3);

    /* bad port and bad parameter value */
    d = gfst_diagram_new();
    add(d, "c", "constant");
    add(d, "g", "gain");
    scal(d, "g", "K", 1.0);
    con(d, "c", "g.7");
    const char *const w4[] = {"block 'g'", "no input port '7'", NULL};
    expect_error(d, GFST_ENOTFOUND, w4);
    d = gfst_diagram_new();
    add(d, "p", "state_space");
    setp(d, "p", "A", 2, 3, K);
    const char *const w5[] = {"block 'p' (state_space)", "A must be square", NULL};
    expect_error(d, GFST_ESIZE, w5);
}

/* Sampled-data loop: plant 1/(s+1) fed through a zero-order hold (Ts = 5 dt)
 * with gain K on r - y: at the samples, x[m+1] = e^-Ts x[m] + (1 - e^-Ts) K (r - x[m]),
 * exactly; both solvers must reproduce it. */
static void test_sampled_data_loop(void **state)
{
    (void)state;
    const double dt = 1e-2, Ts = 5 * dt, K = 3.0, r = 1.0;
    for (int solver = 0; solver < 2; solver++) {
        gfst_diagram *d = gfst_diagram_new();
        double A = -1.0, B = 1.0, C = 1.0;
        add(d, "r", "step");
        add(d, "e", "sum");
        add(d, "k", "gain");
        add(d, "hold", "zero_order_hold");
        add(d, "p", "state_space");
        add(d, "log", "logger");
        OK(gfst_diagram_set_param_str(d, "e", "signs", "+-", NULL));
        scal(d, "k", "K", K);
        scal(d, "hold", "sample_time", Ts);
        setp(d, "p", "A", 1, 1, &A);
        setp(d, "p", "B", 1, 1, &B);
        setp(d, "p", "C", 1, 1, &C);
        con(d, "r", "e.1");
        con(d, "p", "e.2");
        con(d, "e", "k");
        con(d, "k", "hold");
        con(d, "hold", "p");
        con(d, "p", "log");
        OK(run(d, 2.0, dt, solver, NULL));
        long n;
        int w;
        const double *y = logged(d, "log", &n, &w);
        double x = 0.0, a = exp(-Ts);
        for (long m = 0; 5 * m < n; m++) {
            assert_close(y[5 * m], x, solver == GFST_SOLVER_RK4 ? 1e-9 : 1e-7);
            x = a * x + (1.0 - a) * K * (r - x);
        }
        gfst_diagram_free(d);
    }
}

/* A user block type that is a state space underneath, with matrices from a
 * parameter V (as the aerodynamic RFA block will be): x'' = -(k0 - V) x - c x'. */
static gfst_status vss_configure(gfst_block *b, gfst_err *err)
{
    double V;
    int rc = gfst_block_param_scalar(b, "V", 0.0, &V, err);
    if (rc)
        return rc;
    double A[4] = {0.0, -(4.0 - V), 1.0, -1.0}, B[2] = {0.0, 1.0}, C[2] = {1.0, 0.0};
    return gfst_block_ss_set(b, 2, 1, 1, A, B, C, NULL, NULL, 0, err);
}
static const char *const vss_params[] = {"V", NULL};
static const gfst_block_type vss_type = {
    .name = "v_oscillator", .params = vss_params, .configure = vss_configure,
    .init = gfst_block_ss_init, .outputs = gfst_block_ss_outputs,
    .derivatives = gfst_block_ss_derivatives, .terminate = gfst_block_ss_terminate,
    .jacobian = gfst_block_ss_jacobian,
};

static void test_user_state_space_type(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    OK(gfst_diagram_add_type(d, &vss_type, NULL));
    add(d, "u", "step");
    add(d, "osc", "v_oscillator");
    add(d, "log", "logger");
    con(d, "u", "osc");
    con(d, "osc", "log");
    for (int i = 0; i < 3; i++) {
        double V = 1.5 * i;
        scal(d, "osc", "V", V);
        OK(run(d, 60.0, 1e-2, GFST_SOLVER_RK4, NULL));
        long n;
        int w;
        const double *y = logged(d, "log", &n, &w);
        /* static deflection 1 / (k0 - V) once the transient has decayed */
        assert_close(y[n - 1], 1.0 / (4.0 - V), 1e-4);
        gfst_lin lin;
        OK(gfst_diagram_linearise(d, 0, NULL, 0, NULL, &lin, NULL));
        assert_close(lin.A[1], -(4.0 - V), 1e-14);
        gfst_diagram_lin_free(&lin);
    }
    gfst_diagram_free(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_first_order_step),
        cmocka_unit_test(test_rk4_order),
        cmocka_unit_test(test_dp45_tolerance),
        cmocka_unit_test(test_second_order_sine),
        cmocka_unit_test(test_closed_loop_and_param_change),
        cmocka_unit_test(test_linearize_mimo_loop),
        cmocka_unit_test(test_discrete_and_multirate),
        cmocka_unit_test(test_transport_delay),
        cmocka_unit_test(test_white_noise),
        cmocka_unit_test(test_algebraic_loop),
        cmocka_unit_test(test_algebraic_loop_solved),
        cmocka_unit_test(test_rounding_is_zero),
        cmocka_unit_test(test_simulate_progress),
        cmocka_unit_test(test_bad_diagrams),
        cmocka_unit_test(test_user_state_space_type),
        cmocka_unit_test(test_sampled_data_loop),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
