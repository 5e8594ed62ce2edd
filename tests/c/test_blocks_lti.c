/* Linearity is declared once (gfst_block_type.lti) and trusted by the fused
 * stages and the algebraic-loop solver: every registered .lti type's Jacobian,
 * taken at one state and input, must equal the numeric Jacobian of the engine
 * (blocks/assemble.c, central differences) at another.  A nonlinear type fails
 * this check (the product is the witness), so a wrong flag fails here. */
#include "testutil.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "engine_internal.h"   /* gfst_numeric_jacobian */
#include "gfst/gfst.h"
#include "blocks_fixture.h"

#define OK(call) assert_int_equal((call), GFST_OK)

static void setv(gfst_diagram *d, const char *p, int r, int c, const double *v)
{
    gfst_err e;
    int rc = gfst_diagram_set_param(d, "b", p, r, c, v, &e);
    if (rc)
        print_error("%s\n", e.msg);
    assert_int_equal(rc, GFST_OK);
}

static void scal(gfst_diagram *d, const char *p, double v)
{
    setv(d, p, 1, 1, &v);
}

/* ---- parameters of block "b" per type, and its input widths */
static void p_gain(gfst_diagram *d)
{
    double K[6] = {1, -2, 0.5, 3, 0, 0.25};
    setv(d, "K", 2, 3, K);
}
static void p_sum(gfst_diagram *d)
{
    OK(gfst_diagram_set_param_str(d, "b", "signs", "+-+", NULL));
}
static void p_mux(gfst_diagram *d)
{
    scal(d, "inputs", 2);
}
static void p_demux(gfst_diagram *d)
{
    double w[2] = {1, 2};
    setv(d, "widths", 1, 2, w);
}
static void p_state_space(gfst_diagram *d)
{
    double A[4] = {0, -4, 1, -0.4}, B[4] = {0, 1, 0.5, 0}, C[2] = {1, 0.3}, D[2] = {0.2, 0};
    setv(d, "A", 2, 2, A);
    setv(d, "B", 2, 2, B);
    setv(d, "C", 1, 2, C);
    setv(d, "D", 1, 2, D);
}
static void p_transfer_function(gfst_diagram *d)
{
    double num[3] = {0.5, 1, 2}, den[3] = {1, 3, 2};
    setv(d, "num", 1, 3, num);
    setv(d, "den", 1, 3, den);
}
static void p_sscs(gfst_diagram *d)
{
    fixture_sscs(d, "b");
}
static void p_rfa_aero(gfst_diagram *d)
{
    fixture_rfa_aero(d, "b");
}
static void p_product(gfst_diagram *d)
{
    (void)d;
}

typedef struct lti_case {
    const char *type;
    void (*params)(gfst_diagram *d);
    int nin, width[3];
} lti_case;

static const lti_case cases[] = {
    {"gain", p_gain, 1, {3}},
    {"sum", p_sum, 3, {2, 2, 2}},
    {"mux", p_mux, 2, {1, 2}},
    {"demux", p_demux, 1, {3}},
    {"state_space", p_state_space, 1, {2}},
    {"transfer_function", p_transfer_function, 1, {1}},
    {"sscs", p_sscs, 1, {1}},
    {"rfa_aero", p_rfa_aero, 3, {1, 1, 1}},
    {"product", p_product, 2, {2, 2}},   /* not .lti: the witness that the check can fail */
};

static const lti_case *case_of(const char *type)
{
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++)
        if (strcmp(cases[i].type, type) == 0)
            return &cases[i];
    return NULL;
}

/* Block "b" of the case, each input driven by its own constant; the diagram is
 * started, so the block is configured, wired and sized. */
static gfst_diagram *one_block(const lti_case *c, gfst_block **b)
{
    gfst_diagram *d = gfst_diagram_new();
    OK(gfst_diagram_add_block(d, "b", c->type, NULL));
    c->params(d);
    for (int k = 0; k < c->nin; k++) {
        char src[16], to[16];
        double v[8] = {0};
        snprintf(src, sizeof src, "c%d", k + 1);
        snprintf(to, sizeof to, "b.%d", k + 1);
        OK(gfst_diagram_add_block(d, src, "constant", NULL));
        OK(gfst_diagram_set_param(d, src, "value", 1, c->width[k], v, NULL));
        OK(gfst_diagram_connect(d, src, to, NULL));
    }
    gfst_err e;
    int rc = gfst_diagram_start(d, 1e-3, 0, NULL, &e);
    if (rc)
        print_error("%s: %s\n", c->type, e.msg);
    OK(rc);
    *b = NULL;
    for (int i = 0; i < gfst_diagram_nblocks(d); i++)
        if (strcmp(gfst_diagram_block(d, i)->name, "b") == 0)
            *b = (gfst_block *)(uintptr_t)gfst_diagram_block(d, i);
    assert_non_null(*b);
    return d;
}

/* States and inputs at point p (0 or 1): two unrelated points. */
static void set_point(gfst_block *b, int p)
{
    for (int i = 0; i < b->nx; i++)
        b->x[i] = p == 0 ? 0.3 + 0.1 * i : -0.7 + 0.05 * i * i;
    for (int k = 0, j = 0; k < b->nin; k++)
        for (int q = 0; q < b->in[k].width; q++, j++)
            ((double *)(uintptr_t)b->u[k])[q] = p == 0 ? 1.0 + 0.5 * j : -2.0 + 0.3 * j * j;
}

/* max |J_type(point 0) - J_numeric(point 1)| relative to max |J_type| (0 when equal). */
static double lti_mismatch(const lti_case *c)
{
    gfst_block *b;
    gfst_diagram *d = one_block(c, &b);
    int nx = b->nx, nu, ny;
    gfst_block_widths(b, &nu, &ny);
    size_t n = (size_t)nx * nx + (size_t)nx * nu + (size_t)ny * nx + (size_t)ny * nu;
    double *J = calloc(2 * n + 1, sizeof *J), *N = J + n;
    assert_non_null(J);
    size_t oB = (size_t)nx * nx, oC = oB + (size_t)nx * nu, oD = oC + (size_t)ny * nx;
    set_point(b, 0);
    OK(b->type->jacobian(b, J, J + oB, J + oC, J + oD, NULL));
    set_point(b, 1);
    OK(gfst_numeric_jacobian(b, 0.0, N, N + oB, N + oC, N + oD, NULL));
    double dmax = 0.0, jmax = 0.0;
    for (size_t i = 0; i < n; i++) {
        dmax = fmax(dmax, fabs(J[i] - N[i]));
        jmax = fmax(jmax, fabs(J[i]));
    }
    assert_true(jmax > 0.0);   /* the Jacobian is not empty */
    free(J);
    gfst_diagram_free(d);
    return dmax / jmax;
}

static void test_every_lti_type(void **state)
{
    (void)state;
    int nlti = 0;
    const gfst_block_type *t;
    for (int i = 0; (t = gfst_block_type_at(i, NULL)); i++) {
        if (!t->lti)
            continue;
        nlti++;
        const lti_case *c = case_of(t->name);
        if (!c)
            fail_msg("block type '%s' is declared .lti but has no case in this test", t->name);
        assert_non_null(t->jacobian);
        double r = lti_mismatch(c);
        if (!(r <= 1e-7))
            fail_msg("block type '%s' is declared .lti but its Jacobian differs from the numeric one "
                     "at another point by %.3g (relative)", t->name, r);
    }
    assert_true(nlti >= 8);
}

/* The check tells a nonlinear type: the product's Jacobian at one point is not
 * the one at another. */
static void test_check_finds_nonlinear(void **state)
{
    (void)state;
    const gfst_block_type *t = gfst_block_type_find("product");
    assert_non_null(t);
    assert_false(t->lti);
    assert_true(lti_mismatch(case_of("product")) > 0.1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_lti_type),
        cmocka_unit_test(test_check_finds_nonlinear),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
