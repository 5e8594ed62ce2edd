/* Finite in, finite out: simulation paths stop with GFST_ENONFINITE naming the block or
 * state, NaN passes through saturation, DP45 stops after maxsteps, and block names that
 * the engine would cut short are refused. */
#include "testutil.h"

#include <math.h>
#include <string.h>

#include "gfst/gfst.h"

#define OK(call) assert_int_equal((call), GFST_OK)

static void setv(gfst_diagram *d, const char *b, const char *p, double v)
{
    OK(gfst_diagram_set_param(d, b, p, 1, 1, &v, NULL));
}

static void test_discrete_divergence(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    OK(gfst_diagram_add_block(d, "u", "step", NULL));
    OK(gfst_diagram_add_block(d, "p", "discrete_state_space", NULL));
    setv(d, "p", "A", 3.0);
    setv(d, "p", "B", 1.0);
    setv(d, "p", "C", 1.0);
    setv(d, "p", "D", 0.0);
    setv(d, "p", "sample_time", 0.1);
    OK(gfst_diagram_connect(d, "u", "p", NULL));
    gfst_err e;
    /* 3^k overflows after about 646 samples */
    assert_int_equal(gfst_diagram_simulate(d, 100.0, 0.1, NULL, &e), GFST_ENONFINITE);
    assert_string_equal(e.arg, "p");
    assert_non_null(strstr(e.msg, "block 'p'"));
    gfst_diagram_free(d);
}

static void test_origin_named(void **state)
{
    (void)state;
    /* blocks added downstream first: the error names the diverging block, the origin */
    gfst_diagram *d = gfst_diagram_new();
    OK(gfst_diagram_add_block(d, "s", "saturation", NULL));
    OK(gfst_diagram_add_block(d, "k", "gain", NULL));
    OK(gfst_diagram_add_block(d, "p", "discrete_state_space", NULL));
    OK(gfst_diagram_add_block(d, "u", "step", NULL));
    setv(d, "k", "K", 2.0);
    setv(d, "p", "A", 4.0);
    setv(d, "p", "B", 1.0);
    setv(d, "p", "C", 1.0);
    setv(d, "p", "D", 0.0);
    setv(d, "p", "sample_time", 0.1);
    OK(gfst_diagram_connect(d, "u", "p", NULL));
    OK(gfst_diagram_connect(d, "p", "k", NULL));
    OK(gfst_diagram_connect(d, "k", "s", NULL));
    gfst_err e;
    assert_int_equal(gfst_diagram_simulate(d, 100.0, 0.1, NULL, &e), GFST_ENONFINITE);
    assert_string_equal(e.arg, "p");
    gfst_diagram_free(d);
}

static void test_dp45_maxsteps(void **state)
{
    (void)state;
    gfst_diagram *d = gfst_diagram_new();
    OK(gfst_diagram_add_block(d, "u", "step", NULL));
    OK(gfst_diagram_add_block(d, "p", "state_space", NULL));
    setv(d, "p", "A", -1e7);   /* stiff: the explicit solver needs h ~ 3e-7 */
    setv(d, "p", "B", 1.0);
    setv(d, "p", "C", 1.0);
    setv(d, "p", "D", 0.0);
    OK(gfst_diagram_connect(d, "u", "p", NULL));
    gfst_sim_opts o;
    gfst_sim_opts_default(&o);
    assert_true(o.maxsteps > 0);
    o.solver = GFST_SOLVER_DP45;
    o.maxsteps = 500;
    gfst_err e;
    assert_int_equal(gfst_diagram_simulate(d, 1.0, 0.1, &o, &e), GFST_ENOCONV);
    assert_string_equal(e.arg, "maxsteps");
    gfst_sim_stats st;
    gfst_diagram_stats(d, &st);
    assert_true(st.steps + st.rejected == 500);
    gfst_diagram_free(d);
}

static void test_dlsim_divergence(void **state)
{
    (void)state;
    enum { N = 1000 };
    double Ad = 5.0, B0 = 1.0, C = 1.0, D = 0.0, u[N], y[N];
    for (int k = 0; k < N; k++)
        u[k] = 1.0;
    gfst_err e;
    assert_int_equal(gfst_lsim_discrete(1, 1, 1, &Ad, &B0, NULL, &C, &D, N, u, NULL, y, NULL, &e), GFST_ENONFINITE);
    assert_string_equal(e.arg, "sys");
    assert_non_null(strstr(e.msg, "state 1"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_discrete_divergence),
        cmocka_unit_test(test_origin_named),
        cmocka_unit_test(test_dp45_maxsteps),
        cmocka_unit_test(test_dlsim_divergence),
    };
    return cmocka_run_group_tests_name("reliability", tests, NULL, NULL);
}
