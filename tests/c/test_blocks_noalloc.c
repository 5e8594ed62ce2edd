/* A simulation step allocates nothing: malloc and friends are counted while a
 * diagram with every block type is stepped with RK4 and DP45.  The counting
 * wrappers forward to glibc; they are left out under AddressSanitizer, which
 * owns malloc there (the test then only checks the stepping API). */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"
#include "blocks_fixture.h"

static long n_alloc;
static int counting;

#if !defined(__SANITIZE_ADDRESS__) && defined(__GLIBC__)
#define COUNTING 1
extern void *__libc_malloc(size_t);
extern void *__libc_calloc(size_t, size_t);
extern void *__libc_realloc(void *, size_t);
void *malloc(size_t n)
{
    n_alloc += counting;
    return __libc_malloc(n);
}
void *calloc(size_t m, size_t n)
{
    n_alloc += counting;
    return __libc_calloc(m, n);
}
void *realloc(void *p, size_t n)
{
    n_alloc += counting;
    return __libc_realloc(p, n);
}
#endif

#define OK(call) assert_int_equal((call), GFST_OK)

static void setv(gfst_diagram *d, const char *b, const char *p, int r, int c, const double *v)
{
    OK(gfst_diagram_set_param(d, b, p, r, c, v, NULL));
}

static void scal(gfst_diagram *d, const char *b, const char *p, double v)
{
    setv(d, b, p, 1, 1, &v);
}

/* n steps of a started diagram, which succeed and allocate nothing. */
static void steps_allocate_nothing(gfst_diagram *d, int n)
{
    gfst_err e;
    gfst_err_clear(&e);
    n_alloc = 0;
    counting = 1;
    int rc = GFST_OK;
    for (int k = 0; k < n && rc == GFST_OK; k++)
        rc = gfst_diagram_step(d, &e);
    counting = 0;
    if (rc)
        print_error("%s\n", e.msg);
    OK(rc);
    assert_int_equal(n_alloc, 0);
}

/* A 2-mode structure with one shaker and one measurement point, and a
 * one-lag RFA on it (1 x 1): the blocks 'sc' (sscs) and 'ae' (rfa_aero). */
static void gfst_pair(gfst_diagram *d)
{
    OK(gfst_diagram_add_block(d, "sc", "sscs", NULL));
    OK(gfst_diagram_add_block(d, "ae", "rfa_aero", NULL));
    fixture_sscs(d, "sc");
    fixture_rfa_aero(d, "ae");
    OK(gfst_diagram_connect(d, "sc.z_m", "ae.z_m", NULL));
    OK(gfst_diagram_connect(d, "sc.zdot_m", "ae.zdot_m", NULL));
    OK(gfst_diagram_connect(d, "sc.zddot_m", "ae.zddot_m", NULL));
}

/* Every block type in one diagram. */
static gfst_diagram *everything(void)
{
    gfst_diagram *d = gfst_diagram_new();
    const char *blocks[][2] = {
        {"c", "constant"}, {"st", "step"}, {"si", "sine"}, {"ch", "chirp"}, {"wn", "white_noise"},
        {"s", "sum"}, {"g", "gain"}, {"pr", "product"}, {"mx", "mux"}, {"dm", "demux"},
        {"sat", "saturation"}, {"ss", "state_space"}, {"tf", "transfer_function"},
        {"dss", "discrete_state_space"}, {"dtf", "discrete_transfer_function"},
        {"zoh", "zero_order_hold"}, {"del", "transport_delay"}, {"log", "logger"},
    };
    for (size_t i = 0; i < sizeof blocks / sizeof blocks[0]; i++)
        OK(gfst_diagram_add_block(d, blocks[i][0], blocks[i][1], NULL));
    double A[4] = {0, -4, 1, -0.4}, B[2] = {0, 1}, C[2] = {1, 0}, w[2] = {1, 1};
    double num[2] = {1, 2}, den[3] = {1, 3, 2}, dn[2] = {0.5, 0.5}, dd[2] = {1, -0.2};
    OK(gfst_diagram_set_param_str(d, "s", "signs", "+-+", NULL));
    scal(d, "g", "K", 2.0);
    scal(d, "c", "value", 1.5);
    setv(d, "ss", "A", 2, 2, A);
    setv(d, "ss", "B", 2, 1, B);
    setv(d, "ss", "C", 1, 2, C);
    setv(d, "tf", "num", 1, 2, num);
    setv(d, "tf", "den", 1, 3, den);
    scal(d, "dss", "A", 0.5);
    scal(d, "dss", "B", 1.0);
    scal(d, "dss", "C", 1.0);
    scal(d, "dss", "sample_time", 0.003);
    setv(d, "dtf", "num", 1, 2, dn);
    setv(d, "dtf", "den", 1, 2, dd);
    scal(d, "zoh", "sample_time", 0.005);
    scal(d, "del", "delay", 0.0125);
    setv(d, "dm", "widths", 1, 2, w);
    scal(d, "wn", "sample_time", 0.002);
    const char *links[][2] = {
        {"st", "s.1"}, {"si", "s.2"}, {"ss", "s.3"}, {"s", "g"}, {"g", "sat"}, {"sat", "ss"},
        {"ch", "pr.1"}, {"c", "pr.2"}, {"pr", "mx.1"}, {"wn", "mx.2"}, {"mx", "dm"},
        {"dm.1", "tf"}, {"dm.2", "dss"}, {"tf", "dtf"}, {"dtf", "zoh"}, {"zoh", "del"},
        {"del", "log"},
    };
    for (size_t i = 0; i < sizeof links / sizeof links[0]; i++)
        OK(gfst_diagram_connect(d, links[i][0], links[i][1], NULL));
    gfst_pair(d);
    OK(gfst_diagram_connect(d, "c", "sc", NULL));
    OK(gfst_diagram_add_block(d, "log2", "logger", NULL));
    OK(gfst_diagram_connect(d, "ae", "log2", NULL));
    return d;
}

/* The diagram holds every registered type (blocks/registry.c), so a new type
 * cannot skip this test. */
static void test_every_type_is_stepped(void **state)
{
    (void)state;
    gfst_diagram *d = everything();
    int ntypes = 0;
    const gfst_block_type *t;
    for (; (t = gfst_block_type_at(ntypes, NULL)); ntypes++) {
        int found = 0;
        for (int i = 0; i < gfst_diagram_nblocks(d); i++)
            found |= gfst_diagram_block(d, i)->type == t;
        if (!found)
            fail_msg("block type '%s' is registered but not in this test's diagram", t->name);
    }
    assert_true(ntypes >= 18);
    gfst_diagram_free(d);
}

static void test_step_allocates_nothing(void **state)
{
    (void)state;
    for (int solver = 0; solver < 2; solver++) {
        gfst_diagram *d = everything();
        gfst_sim_opts o;
        gfst_sim_opts_default(&o);
        o.solver = solver;
        gfst_err e;
        assert_int_equal(gfst_diagram_step(d, &e), GFST_ESTATE);   /* not started */
        OK(gfst_diagram_start(d, 1e-3, 500, &o, &e));
        steps_allocate_nothing(d, 500);
        assert_close(gfst_diagram_time(d), 0.5, 1e-12);
        /* stepping by hand equals one simulate call */
        long n;
        int w, dec;
        const double *y;
        OK(gfst_diagram_log(d, "log", &n, &w, &dec, &y, NULL));
        assert_int_equal(n, 501);
        double *copy = malloc((size_t)n * sizeof *copy);
        memcpy(copy, y, (size_t)n * sizeof *copy);
        OK(gfst_diagram_simulate(d, 0.5, 1e-3, &o, NULL));
        OK(gfst_diagram_log(d, "log", &n, &w, &dec, &y, NULL));
        assert_true(memcmp(copy, y, (size_t)n * sizeof *y) == 0);
        double s = 0.0;
        for (long k = 0; k < n; k++)
            s += fabs(y[k]);
        assert_true(s > 0.0);   /* the chain carried a signal to the logger */
        free(copy);
        gfst_diagram_free(d);
    }
#ifdef COUNTING
    /* the wrappers are live: a start does allocate */
    gfst_diagram *d = everything();
    n_alloc = 0;
    counting = 1;
    OK(gfst_diagram_start(d, 1e-3, 10, NULL, NULL));
    counting = 0;
    assert_true(n_alloc > 0);
    gfst_diagram_free(d);
#endif
}

/* The real-time force step (rt.h) allocates nothing either; its create does. */
static void test_rt_step_allocates_nothing(void **state)
{
    (void)state;
    enum { ne = 2, nm = 3, ns = 2, nc = 2 };
    double A0[ne * nm] = {1, 0.5, -1, 2, 0.3, 0.1}, A1[ne * nm] = {0.1, 0, 0, 0.2, 0.1, 0};
    double A2[ne * nm] = {0}, D[ne * ns] = {1, 0.5, -0.5, 1}, E[ns * nm] = {0.2, 0.1, 0, 0.3, -0.1, 0.2};
    double Rd[ns] = {-0.3, -1.0}, Ac[nc * nc] = {-50, 0, 0, -80}, Bc[nc * ne] = {1, 0, 0, 1};
    double Cc[ne * nc] = {30, 0, 0, 60}, Dc[ne * ne] = {0.1, 0, 0, 0.1};
    gfst_rt_aero a = {ne, nm, ns, A0, A1, A2, D, E, Rd, 50.0, 0.5, 1.2};
    gfst_rt_ctrl c = {nc, Ac, Bc, Cc, Dc};
    for (int delay = 0; delay < 2; delay++) {
        gfst_rt *rt;
        n_alloc = 0;
        counting = 1;
        gfst_rt_opts o;
        gfst_rt_opts_default(&o);
        o.compute_delay = delay;
        OK(gfst_rt_create(&a, &c, 5000.0, &o, &rt, NULL));
        counting = 0;
#ifdef COUNTING
        assert_true(n_alloc > 0);
#endif
        double z[nm] = {1e-3, 0, -1e-3}, zd[nm] = {0.1, 0.2, 0}, zdd[nm] = {1, 0, 2}, uc[ne], s = 0.0;
        n_alloc = 0;
        counting = 1;
        for (int k = 0; k < 1000; k++) {
            gfst_rt_step(rt, z, zd, zdd, uc);
            s += fabs(uc[0]);
        }
        counting = 0;
        assert_int_equal(n_alloc, 0);
        assert_true(s > 0.0);
        gfst_rt_free(rt);
    }
}

/* GFST_FUSE_AUTO on twelve unit lags in series after a step: the fused [A B] is
 * bidiagonal (24 nonzeros at 5/4 each + 16 per call, against 52 dense and against
 * 12 blocks of 2 + 16), so the cost model fuses and keeps it in compressed rows;
 * the steps allocate nothing and the
 * records equal the blocks' to rounding.  A fuse value outside the enum is refused. */
static void test_fuse_auto_sparse(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    OK(gfst_diagram_add_block(d, "u", "step", NULL));
    double num = 1.0, den[2] = {1.0, 1.0};
    char prev[16] = "u";
    for (int i = 1; i <= 12; i++) {
        char nm[16];
        snprintf(nm, sizeof nm, "lag%d", i);
        OK(gfst_diagram_add_block(d, nm, "transfer_function", NULL));
        setv(d, nm, "num", 1, 1, &num);
        setv(d, nm, "den", 1, 2, den);
        OK(gfst_diagram_connect(d, prev, nm, NULL));
        snprintf(prev, sizeof prev, "%s", nm);
    }
    OK(gfst_diagram_add_block(d, "log", "logger", NULL));
    OK(gfst_diagram_connect(d, prev, "log", NULL));
    double *rec[2] = {NULL, NULL};
    long nrec = 0;
    for (int pass = 0; pass < 2; pass++) {
        gfst_sim_opts o;
        gfst_sim_opts_default(&o);
        assert_int_equal(o.fuse, GFST_FUSE_AUTO);
        if (pass == 1)
            o.fuse = GFST_FUSE_OFF;
        OK(gfst_diagram_start(d, 1e-2, 200, &o, NULL));
        gfst_sim_stats st;
        gfst_diagram_stats(d, &st);
        assert_int_equal(st.fused, pass == 0);
        if (pass == 0) {
            assert_int_equal(st.cost_fused, 30 + 16);   /* 5/4 (A bidiagonal 23, B one entry) */
            assert_int_equal(st.cost_blocks, 12 * (2 + 16));   /* [a b; c d]: min(3, ceil(4/3)) */
        }
        steps_allocate_nothing(d, 200);
        int w, dec;
        const double *y;
        OK(gfst_diagram_log(d, "log", &nrec, &w, &dec, &y, NULL));
        rec[pass] = malloc((size_t)nrec * sizeof *y);
        assert_non_null(rec[pass]);
        memcpy(rec[pass], y, (size_t)nrec * sizeof *y);
    }
    /* y(2) = 1 - exp(-2) sum_{k<12} 2^k / k! (Erlang), to RK4's accuracy at h = 0.01 */
    double sum = 0.0, term = 1.0;
    for (int k = 0; k < 12; k++) {
        sum += term;
        term *= 2.0 / (k + 1);
    }
    assert_true(fabs(rec[0][nrec - 1] - (1.0 - exp(-2.0) * sum)) < 1e-9);
    for (long k = 0; k < nrec; k++)
        assert_true(fabs(rec[0][k] - rec[1][k]) <= 1e-14);
    free(rec[0]);
    free(rec[1]);
    gfst_sim_opts o;
    gfst_sim_opts_default(&o);
    o.fuse = 7;
    gfst_err e;
    gfst_err_clear(&e);
    assert_int_equal(gfst_diagram_start(d, 1e-2, 10, &o, &e), GFST_EARG);
    assert_string_equal(e.arg, "fuse");
    gfst_diagram_free(d);
}

/* A solved algebraic loop (sum -> state space with D -> gain -> sum) steps
 * without allocating: the LU of I - D is made at start. */
static void test_solved_loop_allocates_nothing(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    const char *blocks[][2] = {{"r", "sine"}, {"s", "sum"}, {"p", "state_space"}, {"g", "gain"},
                               {"log", "logger"}};
    for (size_t i = 0; i < sizeof blocks / sizeof blocks[0]; i++)
        OK(gfst_diagram_add_block(d, blocks[i][0], blocks[i][1], NULL));
    double A[4] = {0, -4, 1, -0.4}, B[2] = {0, 1}, C[2] = {1, 0};
    setv(d, "p", "A", 2, 2, A);
    setv(d, "p", "B", 2, 1, B);
    setv(d, "p", "C", 1, 2, C);
    scal(d, "p", "D", 0.5);
    scal(d, "g", "K", -0.8);
    const char *links[][2] = {{"r", "s.1"}, {"g", "s.2"}, {"s", "p"}, {"p", "g"}, {"p", "log"}};
    for (size_t i = 0; i < sizeof links / sizeof links[0]; i++)
        OK(gfst_diagram_connect(d, links[i][0], links[i][1], NULL));
    /* and the GFST loop: u_c = f_e + noise, through sscs and rfa_aero (algebraic) */
    gfst_pair(d);
    OK(gfst_diagram_add_block(d, "fs", "sum", NULL));
    OK(gfst_diagram_add_block(d, "wn", "white_noise", NULL));
    OK(gfst_diagram_add_block(d, "zl", "logger", NULL));
    const char *gl[][2] = {{"ae", "fs.1"}, {"wn", "fs.2"}, {"fs", "sc"}, {"sc.z_m", "zl"}};
    for (size_t i = 0; i < sizeof gl / sizeof gl[0]; i++)
        OK(gfst_diagram_connect(d, gl[i][0], gl[i][1], NULL));
    OK(gfst_diagram_set_algebraic(d, GFST_ALGEBRAIC_SOLVE, NULL));
    /* block by block, then fused (sources + one state space): the same records */
    double *rec[2][2] = {{NULL, NULL}, {NULL, NULL}};
    long nrec = 0;
    for (int fuse = 0; fuse < 2; fuse++)
        for (int solver = 0; solver < 2; solver++) {
            gfst_sim_opts o;
            gfst_sim_opts_default(&o);
            o.solver = solver;
            o.fuse = fuse;
            OK(gfst_diagram_start(d, 1e-3, 300, &o, NULL));
            gfst_sim_stats st;
            gfst_diagram_stats(d, &st);
            assert_int_equal(st.fused, fuse);
            steps_allocate_nothing(d, 300);
            int w, dec;
            const double *y;
            OK(gfst_diagram_log(d, "zl", &nrec, &w, &dec, &y, NULL));
            assert_int_equal(nrec, 301);
            rec[fuse][solver] = malloc((size_t)nrec * w * sizeof *y);
            assert_non_null(rec[fuse][solver]);
            memcpy(rec[fuse][solver], y, (size_t)nrec * w * sizeof *y);
        }
    for (int solver = 0; solver < 2; solver++) {
        double dmax = 0.0, ymax = 0.0;
        for (long k = 0; k < nrec; k++) {
            dmax = fmax(dmax, fabs(rec[1][solver][k] - rec[0][solver][k]));
            ymax = fmax(ymax, fabs(rec[0][solver][k]));
        }
        assert_true(ymax > 0.0);
        assert_true(dmax <= (solver == 0 ? 1e-12 : 1e-9) * ymax);
        free(rec[0][solver]);
        free(rec[1][solver]);
    }
    gfst_diagram_free(d);
}

/* A loop through a nonlinear block (y = r - y y, r a sine) is solved by Newton's
 * method at every evaluation without allocating: its differences, factorisation
 * and vectors are sized at start. */
static void test_newton_loop_allocates_nothing(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    const char *blocks[][2] = {{"r", "sine"}, {"s", "sum"}, {"yy", "product"}, {"y", "logger"}};
    for (size_t i = 0; i < sizeof blocks / sizeof blocks[0]; i++)
        OK(gfst_diagram_add_block(d, blocks[i][0], blocks[i][1], NULL));
    scal(d, "r", "bias", 2.0);   /* r = 2 + sin(2 pi t) > 0: a root y > 0 */
    OK(gfst_diagram_set_param_str(d, "s", "signs", "+-", NULL));
    const char *links[][2] = {{"r", "s.1"}, {"yy", "s.2"}, {"s", "yy.1"}, {"s", "yy.2"}, {"s", "y"}};
    for (size_t i = 0; i < sizeof links / sizeof links[0]; i++)
        OK(gfst_diagram_connect(d, links[i][0], links[i][1], NULL));
    OK(gfst_diagram_set_algebraic(d, GFST_ALGEBRAIC_SOLVE, NULL));
    OK(gfst_diagram_start(d, 1e-3, 200, NULL, NULL));
    steps_allocate_nothing(d, 200);
    long n;
    int w, dec;
    const double *y;
    OK(gfst_diagram_log(d, "y", &n, &w, &dec, &y, NULL));
    for (long k = 0; k < n; k += 20) {
        double r = 2.0 + sin(2.0 * M_PI * 1e-3 * (double)k);
        assert_true(fabs(y[k] - (sqrt(1.0 + 4.0 * r) - 1.0) / 2.0) < 1e-11);
    }
    gfst_sim_stats st;
    gfst_diagram_stats(d, &st);
    assert_true(st.newton_iterations > 200);   /* the input moves: iterations at every step */
    gfst_diagram_free(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_type_is_stepped),
        cmocka_unit_test(test_step_allocates_nothing),
        cmocka_unit_test(test_rt_step_allocates_nothing),
        cmocka_unit_test(test_fuse_auto_sparse),
        cmocka_unit_test(test_solved_loop_allocates_nothing),
        cmocka_unit_test(test_newton_loop_allocates_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
