/* Unit tests: universal file reader and writer (datasets 58/58b, 55, 15, 2411, 164).
 * Real files in tests/data/uff (from pyuff's data folder, see its README); expected
 * numbers are read by eye from the files' text. */
#include "testutil.h"

#include <dirent.h>
#include <stddef.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"
#include "gfst/uff.h"

#define DATA "tests/data/uff/"

static gfst_uff_file read_ok(const char *path, unsigned flags)
{
    gfst_uff_file f;
    gfst_err e;
    gfst_err_clear(&e);
    int st = gfst_uff_read(path, flags, &f, &e);
    if (st != GFST_OK)
        print_error("%s: %s\n", path, e.msg);
    assert_int_equal(st, GFST_OK);
    return f;
}

static gfst_status parse_str(const char *s, unsigned flags, gfst_uff_file *f, gfst_err *e)
{
    gfst_err_clear(e);
    return gfst_uff_parse(s, strlen(s), "mem.uff", flags, f, e);
}

/* Bitwise equality of doubles (NaN equal to NaN). */
static int same_reals(size_t n, const double *a, const double *b)
{
    for (size_t i = 0; i < n; i++)
        if (memcmp(&a[i], &b[i], sizeof(double)) != 0 && !(a[i] == b[i]))
            return 0;
    return 1;
}

/* Compare two files dataset by dataset; print the first difference. */
static int same_file(const gfst_uff_file *a, const gfst_uff_file *b, int ignore_binary)
{
#define DIFF(cond, what)                                                            \
    do {                                                                            \
        if (cond) {                                                                 \
            print_error("dataset %zu: %s differs\n", i + 1, what);                 \
            return 0;                                                               \
        }                                                                           \
    } while (0)
    if (a->n != b->n) {
        print_error("%zu datasets, %zu expected\n", b->n, a->n);
        return 0;
    }
    for (size_t i = 0; i < a->n; i++) {
        const gfst_uff_dataset *p = &a->ds[i], *q = &b->ds[i];
        DIFF(p->type != q->type, "type");
        if (p->fn) {
            const gfst_uff_fn *f = p->fn, *g = q->fn;
            for (int k = 0; k < 5; k++)
                DIFF(strcmp(f->id[k], g->id[k]), "id");
            if (!ignore_binary)
                DIFF(f->binary != g->binary || f->byte_order != g->byte_order, "binary");
            DIFF(f->func_type != g->func_type || f->func_id != g->func_id || f->ver_num != g->ver_num ||
                     f->load_case_id != g->load_case_id, "record 6 numbers");
            DIFF(strcmp(f->rsp_ent_name, g->rsp_ent_name) || strcmp(f->ref_ent_name, g->ref_ent_name),
                 "entity names");
            DIFF(f->rsp_node != g->rsp_node || f->rsp_dir != g->rsp_dir || f->ref_node != g->ref_node ||
                     f->ref_dir != g->ref_dir, "DOF");
            DIFF(f->ord_data_type != g->ord_data_type || f->num_pts != g->num_pts ||
                     f->abscissa_spacing != g->abscissa_spacing, "record 7 integers");
            DIFF(!same_reals(1, &f->abscissa_min, &g->abscissa_min) ||
                     !same_reals(1, &f->abscissa_inc, &g->abscissa_inc) ||
                     !same_reals(1, &f->z_axis_value, &g->z_axis_value), "record 7 reals");
            for (int k = 0; k < 4; k++) {
                const gfst_uff_axis *x = &f->axis[k], *y = &g->axis[k];
                DIFF(x->spec_data_type != y->spec_data_type || x->len_unit_exp != y->len_unit_exp ||
                         x->force_unit_exp != y->force_unit_exp || x->temp_unit_exp != y->temp_unit_exp,
                     "axis numbers");
                DIFF(strcmp(x->label, y->label) || strcmp(x->units_label, y->units_label), "axis labels");
            }
            size_t nd = f->num_pts * (size_t)gfst_uff_values_per_point(f->ord_data_type);
            DIFF(!same_reals(f->num_pts, f->x, g->x), "x");
            DIFF(!same_reals(nd, f->data, g->data), "data");
        }
        if (p->modal) {
            const gfst_uff_modal *m = p->modal, *n = q->modal;
            for (int k = 0; k < 5; k++)
                DIFF(strcmp(m->id[k], n->id[k]), "id");
            DIFF(m->model_type != n->model_type || m->analysis_type != n->analysis_type ||
                     m->data_ch != n->data_ch || m->spec_data_type != n->spec_data_type ||
                     m->data_type != n->data_type || m->ndv != n->ndv, "record 6");
            DIFF(m->nint != n->nint || m->nrl != n->nrl || m->nnodes != n->nnodes, "counts");
            DIFF(memcmp(m->ints, n->ints, (size_t)m->nint * sizeof(int)), "ints");
            DIFF(!same_reals((size_t)m->nrl, m->reals, n->reals), "reals");
            DIFF(memcmp(m->node, n->node, m->nnodes * sizeof(int)), "nodes");
            size_t per = (size_t)m->ndv * (m->data_type == 5 ? 2 : 1);
            DIFF(!same_reals(m->nnodes * per, m->values, n->values), "values");
        }
        if (p->nodes) {
            const gfst_uff_nodes *m = p->nodes, *n = q->nodes;
            DIFF(m->n != n->n, "node count");
            DIFF(memcmp(m->label, n->label, m->n * sizeof(int)) ||
                     memcmp(m->def_cs, n->def_cs, m->n * sizeof(int)) ||
                     memcmp(m->disp_cs, n->disp_cs, m->n * sizeof(int)) ||
                     memcmp(m->color, n->color, m->n * sizeof(int)), "node integers");
            DIFF(!same_reals(3 * m->n, m->xyz, n->xyz), "coordinates");
        }
        if (p->units) {
            const gfst_uff_units *u = p->units, *v = q->units;
            DIFF(u->units_code != v->units_code || u->temp_mode != v->temp_mode ||
                     strcmp(u->units_description, v->units_description), "units header");
            double x[4] = {u->length, u->force, u->temp, u->temp_offset};
            double y[4] = {v->length, v->force, v->temp, v->temp_offset};
            DIFF(!same_reals(4, x, y), "unit factors");
        }
        if (p->raw) {
            DIFF(p->raw->nlines != q->raw->nlines, "raw line count");
            for (size_t k = 0; k < p->raw->nlines; k++)
                DIFF(strcmp(p->raw->lines[k], q->raw->lines[k]), "raw line");
        }
    }
    return 1;
#undef DIFF
}

/* Format f, parse it back and compare. */
static void round_trip(const gfst_uff_file *f, unsigned wflags)
{
    char *buf;
    size_t len;
    gfst_err e;
    gfst_err_clear(&e);
    int st = gfst_uff_format(f, wflags, &buf, &len, &e);
    if (st)
        print_error("format: %s\n", e.msg);
    assert_int_equal(st, GFST_OK);
    gfst_uff_file g;
    st = gfst_uff_parse(buf, len, "roundtrip.uff", GFST_UFF_STRICT, &g, &e);
    if (st)
        print_error("reparse: %s\n", e.msg);
    assert_int_equal(st, GFST_OK);
    assert_true(same_file(f, &g, 0));
    for (size_t i = 0; i < g.n; i++)
        assert_string_equal(g.ds[i].warning, "");
    gfst_uff_free(&g);
    free(buf);
}

static const char *const real_files[] = {
    "dataset55_record10.uff", "dataset55_translation.uff", "dataset55_translation_rotation.uff",
    "dataset58_ascii_time.uff", "dataset58_milestone_in_header.uff", "dataset58_non_ascii_header.uff",
    "dataset58_psd_complex_uneven.uff", "dataset58_short_last_line.uff", "dataset58b_binary_double.uff",
    "dataset58b_binary_single.uff", "testlab_151_164_18_15_82.uff",
};

/* Every real file reads, and read -> write -> read is exact, ASCII and binary. */
static void test_real_round_trips(void **state)
{
    (void)state;
    for (size_t k = 0; k < sizeof real_files / sizeof *real_files; k++) {
        char path[256];
        snprintf(path, sizeof path, DATA "%s", real_files[k]);
        gfst_uff_file f = read_ok(path, 0);
        assert_true(f.n > 0);
        round_trip(&f, 0);
        /* the same functions as 58b in both byte orders */
        for (int order = 1; order <= 2; order++) {
            for (size_t i = 0; i < f.n; i++)
                if (f.ds[i].fn) {
                    f.ds[i].fn->binary = 1;
                    f.ds[i].fn->byte_order = order;
                }
            round_trip(&f, 0);
        }
        gfst_uff_free(&f);
    }
}

static void test_ascii_time(void **state)
{
    (void)state;
    gfst_uff_file f = read_ok(DATA "dataset58_ascii_time.uff", 0);
    assert_int_equal(f.n, 1);
    const gfst_uff_fn *g = f.ds[0].fn;
    assert_int_equal(f.ds[0].type, 58);
    assert_string_equal(g->id[0], "Mic 01.0Scalar");
    assert_string_equal(g->id[2], "18-Apr-16 13:49:58");
    assert_int_equal(g->func_type, 1);
    assert_string_equal(g->rsp_ent_name, "Mic 01");
    assert_int_equal(g->rsp_dir, 1);
    assert_string_equal(g->ref_ent_name, "NONE");
    assert_int_equal(g->ord_data_type, 2);
    assert_int_equal(g->num_pts, 79292);
    assert_int_equal(g->abscissa_spacing, 1);
    assert_true(g->abscissa_inc == 1.52588E-05);
    assert_int_equal(g->axis[0].spec_data_type, 17);
    assert_string_equal(g->axis[0].label, "time");
    assert_string_equal(g->axis[0].units_label, "s");
    assert_int_equal(g->axis[1].spec_data_type, 21);
    assert_string_equal(g->axis[1].label, "Pressure");
    assert_string_equal(g->axis[1].units_label, "Pa");
    /* single precision: values are the floats nearest the text */
    assert_true(g->data[0] == (double)-1.47553E-02f);
    assert_true(g->data[6] == (double)-1.44522E-02f);
    assert_true(g->data[79291] == (double)-4.31469E-03f);
    assert_true(g->x[79291] == 79291 * 1.52588E-05);
    assert_string_equal(f.ds[0].warning, "");

    /* the 58b twin holds the same record at full single precision */
    gfst_uff_file b = read_ok(DATA "dataset58b_binary_single.uff", 0);
    const gfst_uff_fn *h = b.ds[0].fn;
    assert_int_equal(h->binary, 1);
    assert_int_equal(h->byte_order, 1);
    assert_int_equal(h->num_pts, 79292);
    assert_true(same_file(&f, &b, 1) == 0);   /* values differ in the 6th digit */
    double worst = 0.0;
    for (size_t i = 0; i < h->num_pts; i++)
        worst = fmax(worst, fabs(h->data[i] - g->data[i]) / fmax(fabs(h->data[i]), 1e-4));
    /* E13.5 keeps 6 significant digits: relative rounding at most 5e-6 */
    assert_true(worst < 5.1e-6);
    assert_true(worst > 0.0);
    assert_true(same_reals(h->num_pts, h->x, g->x));
    gfst_uff_free(&b);

    /* the standard Fortran formats reproduce a 6-digit file exactly */
    round_trip(&f, GFST_UFF_STANDARD_FORMAT);
    gfst_uff_free(&f);
}

static void test_binary_double(void **state)
{
    (void)state;
    gfst_uff_file f = read_ok(DATA "dataset58b_binary_double.uff", 0);
    assert_int_equal(f.n, 1);
    const gfst_uff_fn *g = f.ds[0].fn;
    assert_int_equal(g->ord_data_type, 4);
    assert_int_equal(g->num_pts, 250);
    assert_string_equal(g->rsp_ent_name, " sine 5 Hz");
    assert_int_equal(g->rsp_node, 1);
    assert_string_equal(g->axis[1].label, "acc (g)");
    assert_true(g->abscissa_inc == 1.0e-2);
    /* the record is a unit 5 Hz sine sampled at 100 Hz (stored from single precision) */
    double worst = 0.0;
    for (size_t i = 0; i < g->num_pts; i++)
        worst = fmax(worst, fabs(g->data[i] - sin(2.0 * M_PI * 5.0 * g->x[i])));
    assert_true(worst < 1e-5);   /* the sine was evaluated in single precision */
    gfst_uff_free(&f);
}

static void test_psd_uneven_complex(void **state)
{
    (void)state;
    gfst_uff_file f = read_ok(DATA "dataset58_psd_complex_uneven.uff", 0);
    const gfst_uff_fn *g = f.ds[0].fn;
    assert_int_equal(g->func_type, 9);
    assert_int_equal(g->ord_data_type, 5);
    assert_int_equal(g->abscissa_spacing, 0);
    assert_int_equal(g->num_pts, 3201);
    assert_string_equal(g->rsp_ent_name, "Pilot 1");
    assert_string_equal(g->id[0], "Power Spectral Density (PSD)");
    for (size_t i = 0; i < g->num_pts; i++)
        assert_true(g->x[i] == (double)i);   /* 0, 1, ..., 3200 Hz */
    assert_true(g->data[2] == (double)1.255863E-06f && g->data[3] == 0.0);
    assert_true(g->data[8] == (double)4.730446E-05f);
    gfst_uff_free(&f);
}

static void test_non_ascii_and_short(void **state)
{
    (void)state;
    gfst_uff_file f = read_ok(DATA "dataset58_non_ascii_header.uff", 0);
    const gfst_uff_fn *g = f.ds[0].fn;
    assert_int_equal(g->ord_data_type, 5);
    assert_int_equal(g->num_pts, 6);
    assert_string_equal(g->id[4], "H1 : #  2 / #  1");
    assert_string_equal(g->axis[1].label, "Frequency Function");
    assert_string_equal(g->axis[1].units_label, "(1/N)*(m/s\xb2)");   /* Latin-1 superscript 2 */
    assert_true(g->data[0] == (double)4.07994e-01f && g->data[1] == 0.0);
    assert_true(g->data[2] == (double)-5.99924e-02f && g->data[3] == (double)-5.53260e-02f);
    assert_true(g->data[11] == (double)2.93363e+00f);
    assert_true(g->x[5] == 5 * 1.95313e-01);
    gfst_uff_free(&f);

    f = read_ok(DATA "dataset58_short_last_line.uff", 0);
    g = f.ds[0].fn;
    assert_int_equal(g->num_pts, 13);
    assert_string_equal(g->id[0], "1x : m/s\xc2\xb2");   /* UTF-8 superscript 2 */
    assert_string_equal(g->axis[1].units_label, "m/s\xc2\xb2");
    assert_true(g->data[12] == (double)-5.84096E+00f);
    assert_string_equal(f.ds[0].warning, "");
    gfst_uff_free(&f);
}

static void test_milestone_truncated_export(void **state)
{
    (void)state;
    /* the header announces 2,508,876 points, the file holds 42 before its -1 */
    gfst_uff_file f = read_ok(DATA "dataset58_milestone_in_header.uff", 0);
    const gfst_uff_fn *g = f.ds[0].fn;
    assert_int_equal(g->num_pts, 42);
    assert_int_equal(g->ref_node, -1);
    assert_string_equal(g->rsp_ent_name, "PWL Mic");
    assert_true(strstr(f.ds[0].warning, "2508876") != NULL);
    assert_true(g->data[41] == (double)5.39653E-03f);
    assert_true(g->abscissa_min == 1.11858E-05);
    gfst_uff_free(&f);
    gfst_err e;
    assert_int_equal(gfst_uff_read(DATA "dataset58_milestone_in_header.uff", GFST_UFF_STRICT, &f, &e),
                     GFST_EPARSE);
    assert_true(strstr(e.msg, "dataset58_milestone_in_header.uff:21:") != NULL);
    assert_int_equal(f.n, 0);
}

static void test_dataset55(void **state)
{
    (void)state;
    gfst_uff_file f = read_ok(DATA "dataset55_translation.uff", 0);
    assert_int_equal(f.n, 3);
    double freq[3] = {10.0, 12.0, 13.0};
    for (int k = 0; k < 3; k++) {
        const gfst_uff_modal *m = f.ds[k].modal;
        assert_int_equal(m->analysis_type, 2);
        assert_int_equal(m->data_type, 2);
        assert_int_equal(m->ndv, 3);
        assert_int_equal(m->nint, 2);
        assert_int_equal(m->ints[1], k + 1);   /* mode number */
        assert_int_equal(m->nrl, 4);
        assert_true(m->reals[0] == freq[k]);
        assert_int_equal(m->nnodes, 4);
        assert_int_equal(m->node[3], 4);
    }
    assert_true(f.ds[0].modal->values[0] == -1.46518);
    assert_true(f.ds[1].modal->values[3 * 3 + 2] == 1.98289);
    gfst_uff_free(&f);

    f = read_ok(DATA "dataset55_translation_rotation.uff", 0);
    const gfst_uff_modal *m = f.ds[0].modal;
    assert_int_equal(m->ndv, 6);
    assert_int_equal(m->data_ch, 3);
    assert_true(m->reals[0] == 97.013);
    assert_true(m->values[6 * 15] == -1.0);   /* node 16, x */
    assert_int_equal(m->node[m->nnodes - 1], (int)m->nnodes);
    gfst_uff_free(&f);

    f = read_ok(DATA "dataset55_record10.uff", 0);
    m = f.ds[0].modal;
    assert_int_equal(m->analysis_type, 3);
    assert_int_equal(m->data_type, 5);
    assert_int_equal(m->nrl, 6);
    /* glued columns "4.111111E+03-3.111111E+03" */
    assert_true(m->reals[2] == 4.111111E+03 && m->reals[3] == -3.111111E+03);
    assert_int_equal(m->nnodes, 2);
    assert_int_equal(m->node[0], 111111);
    assert_int_equal(m->node[1], 60101);
    assert_true(m->values[2] == 1.111111E-01 && m->values[3] == 9.111111E-02);
    assert_true(m->values[6 + 5] == -1.111111E-02);
    assert_string_equal(m->id[0], "TESTTEST:Cfg=0:C1:trans:111121");
    gfst_uff_free(&f);
}

static void test_testlab(void **state)
{
    (void)state;
    gfst_uff_file f = read_ok(DATA "testlab_151_164_18_15_82.uff", 0);
    int types[] = {151, 164, 18, 15, 82, 82, 82};
    assert_int_equal(f.n, 7);
    for (int k = 0; k < 7; k++)
        assert_int_equal(f.ds[k].type, types[k]);
    const gfst_uff_units *u = f.ds[1].units;
    assert_int_equal(u->units_code, 9);
    assert_string_equal(u->units_description, "USER_DEFINED");
    assert_true(u->length == 1.0 && u->force == 1.0 && u->temp == 1.0);
    assert_true(u->temp_offset == -2.73149999999999960E+02);   /* a D exponent */
    const gfst_uff_nodes *n = f.ds[3].nodes;
    assert_int_equal(n->n, 36);
    assert_int_equal(n->label[0], 1);
    assert_int_equal(n->color[0], 8);
    assert_true(n->xyz[0] == -2.4 && n->xyz[1] == -0.95 && n->xyz[2] == 0.0);
    assert_int_equal(n->label[35], 36);
    assert_string_equal(f.ds[0].raw->lines[0], "AME_Test");
    assert_int_equal(f.ds[4].raw->nlines, 4);
    assert_string_equal(f.ds[4].raw->lines[1], "Massif");
    gfst_uff_free(&f);
}

/* Every variant of dataset 58 written and read back: data types 2, 4, 5, 6, even and
 * uneven abscissa, ASCII and 58b in both byte orders; exact in the default format,
 * within the Fortran formats' digits in the standard one. */
static void test_all_variants(void **state)
{
    (void)state;
    enum { N = 37 };
    static const int types[4] = {2, 4, 5, 6};
    for (int t = 0; t < 4; t++)
        for (int even = 0; even <= 1; even++)
            for (int mode = 0; mode < 3; mode++) {
                gfst_uff_file f = {0, NULL};
                gfst_uff_dataset *d = gfst_uff_append(&f, 58);
                assert_non_null(d);
                gfst_uff_fn *g = d->fn;
                int cplx = types[t] >= 5, single = types[t] == 2 || types[t] == 5;
                g->ord_data_type = types[t];
                g->num_pts = N;
                g->abscissa_spacing = even;
                g->abscissa_min = 0.1;
                g->abscissa_inc = 1.0 / 3.0;
                g->binary = mode > 0;
                g->byte_order = mode;
                g->rsp_node = 101;
                g->rsp_dir = -3;
                g->x = malloc(N * sizeof(double));
                g->data = malloc(2 * N * sizeof(double));
                for (int i = 0; i < N; i++) {
                    g->x[i] = even ? 0.1 + (double)i * (1.0 / 3.0) : exp(0.1 * i);
                    for (int c = 0; c < (cplx ? 2 : 1); c++) {
                        /* values over many decades, negative too, not short decimals */
                        double v = sin(1.7 * i + c) * pow(10.0, (i % 9) - 4);
                        g->data[(cplx ? 2 : 1) * i + c] = single ? (double)(float)v : v;
                    }
                    if (single && !even)
                        g->x[i] = (double)(float)g->x[i];
                }
                round_trip(&f, 0);
                if (mode == 0) {
                    char *buf;
                    size_t len;
                    gfst_err e;
                    assert_int_equal(gfst_uff_format(&f, GFST_UFF_STANDARD_FORMAT, &buf, &len, &e), GFST_OK);
                    gfst_uff_file h;
                    assert_int_equal(gfst_uff_parse(buf, len, "std.uff", GFST_UFF_STRICT, &h, &e), GFST_OK);
                    const gfst_uff_fn *q = h.ds[0].fn;
                    assert_int_equal(q->num_pts, N);
                    /* E13.5 keeps 6 significant digits, E20.12 13 */
                    double rel = single ? 5.1e-6 : 5.1e-13;
                    for (int i = 0; i < N * (cplx ? 2 : 1); i++)
                        assert_true(fabs(q->data[i] - g->data[i]) <= rel * fabs(g->data[i]) + 1e-300);
                    for (int i = 0; i < N; i++)
                        assert_true(fabs(q->x[i] - g->x[i]) <= 5.1e-6 * fabs(g->x[i]));
                    gfst_uff_free(&h);
                    free(buf);
                }
                gfst_uff_free(&f);
            }
}

/* A small dataset 58 used by the synthetic cases. */
static const char small58[] =
    "    -1\n"
    "    58\n"
    "id1\nid2\nid3\nid4\nid5\n"
    "    1         0    0         0 resp             7   3 ref               9  -2\n"
    "         4         3         1  0.00000E+00  5.00000E-01  0.00000E+00\n"
    "        17    0    0    0 Time                 s                   \n"
    "        12    0    0    0 Acc                  g                   \n"
    "         0    0    0    0 NONE                 NONE                \n"
    "         0    0    0    0 NONE                 NONE                \n"
    "  1.0D+00-2.5d-01\n"
    "  3.0E+00\n"
    "    -1\n";

static void test_synthetic_tolerance(void **state)
{
    (void)state;
    gfst_uff_file f;
    gfst_err e;
    assert_int_equal(parse_str(small58, 0, &f, &e), GFST_OK);
    const gfst_uff_fn *g = f.ds[0].fn;
    assert_int_equal(g->rsp_node, 7);
    assert_int_equal(g->rsp_dir, 3);
    assert_int_equal(g->ref_node, 9);
    assert_int_equal(g->ref_dir, -2);
    assert_true(g->data[0] == 1.0 && g->data[1] == -0.25 && g->data[2] == 3.0);
    assert_true(g->x[2] == 1.0);
    gfst_uff_free(&f);

    /* record 6 with shifted columns and CR LF line ends */
    char *s = malloc(2 * sizeof small58);
    size_t k = 0;
    const char *r6 = "    1         0    0         0 resp             7   3 ref               9  -2\n";
    const char *r6s = " 1 0 0 0 my resp 7 3 ref pt 9 -2\n";
    for (const char *p = small58; *p; p++) {
        if (p == strstr(small58, r6)) {
            for (const char *q = r6s; *q; q++)
                s[k++] = *q == '\n' ? '\r' : *q, *q == '\n' ? (void)(s[k++] = '\n') : (void)0;
            p += strlen(r6) - 1;
            continue;
        }
        if (*p == '\n')
            s[k++] = '\r';
        s[k++] = *p;
    }
    s[k] = '\0';
    assert_int_equal(parse_str(s, 0, &f, &e), GFST_OK);
    g = f.ds[0].fn;
    assert_string_equal(g->rsp_ent_name, "my resp");
    assert_string_equal(g->ref_ent_name, "ref pt");
    assert_int_equal(g->rsp_node, 7);
    assert_int_equal(g->ref_dir, -2);
    assert_true(g->data[2] == 3.0);
    gfst_uff_free(&f);
    free(s);

    /* blank lines and an empty "-1 -1" pair between datasets; a final -1 without newline */
    const char *two = "\n    -1\n    -1\n    -1\n   164\n         1SI mks                    2\n"
                      "  1.0 1.0 1.0\n 273.15\n    -1\n\n    -1\n  2411\n"
                      "         5         0         0        11\n"
                      "   1.0000000000000000D+00   2.5000000000000000D-01  -3.0000000000000000D+00\n    -1";
    assert_int_equal(parse_str(two, GFST_UFF_STRICT, &f, &e), GFST_OK);
    assert_int_equal(f.n, 2);
    assert_int_equal(f.ds[0].units->units_code, 1);
    assert_string_equal(f.ds[0].units->units_description, "SI mks");
    assert_int_equal(f.ds[0].units->temp_mode, 2);
    assert_true(f.ds[0].units->temp_offset == 273.15);
    assert_int_equal(f.ds[1].type, 2411);
    assert_int_equal(f.ds[1].nodes->n, 1);
    assert_int_equal(f.ds[1].nodes->label[0], 5);
    assert_int_equal(f.ds[1].nodes->color[0], 11);
    assert_true(f.ds[1].nodes->xyz[1] == 0.25 && f.ds[1].nodes->xyz[2] == -3.0);
    round_trip(&f, 0);
    round_trip(&f, GFST_UFF_STANDARD_FORMAT);
    gfst_uff_free(&f);

    /* Inf and NaN glued to the next value (a three-digit exponent fills its field);
     * found by the fuzzer */
    const char *inf55 = "    -1\n    55\na\nb\nc\nd\ne\n 1 2 2 8 2 1\n 2 4 1 1\n"
                        "         -INF-1.11111E+105          NAN+2.5E+00\n 7\n 1.0\n    -1\n";
    assert_int_equal(parse_str(inf55, 0, &f, &e), GFST_OK);
    const double *rv = f.ds[0].modal->reals;
    assert_true(isinf(rv[0]) && rv[0] < 0 && rv[1] == -1.11111E+105 && isnan(rv[2]) && rv[3] == 2.5);
    round_trip(&f, 0);
    round_trip(&f, GFST_UFF_STANDARD_FORMAT);
    gfst_uff_free(&f);

    /* empty input: no datasets */
    assert_int_equal(parse_str("", 0, &f, &e), GFST_OK);
    assert_int_equal(f.n, 0);
}

/* Binary 58b built by hand: big endian doubles, a stray CR LF before the -1, and data
 * bytes that look like a delimiter line. */
static void test_binary_hand_made(void **state)
{
    (void)state;
    const char *head =
        "    -1\n"
        "    58b     2     2          11          24     0     0           0           0\n"
        "NONE\nNONE\nNONE\nNONE\nNONE\n"
        "    1         0    0         0 NONE               1   1 NONE               0   0\n"
        "         4         3         1  0.00000E+00  1.00000E+00  0.00000E+00\n"
        "        17    0    0    0 Time                 s                   \n"
        "         0    0    0    0 NONE                 NONE                \n"
        "         0    0    0    0 NONE                 NONE                \n"
        "         0    0    0    0 NONE                 NONE                \n";
    /* 3 doubles; the third's bytes are "    -1\n\n" read as a big-endian double */
    double v[3] = {1.5, -2.0, 0.0};
    unsigned char delim[8] = {' ', ' ', ' ', ' ', '-', '1', '\n', '\n'};
    char buf[2048];
    size_t n = strlen(head);
    memcpy(buf, head, n);
    const unsigned short one = 1;
    unsigned char lo;
    memcpy(&lo, &one, 1);
    for (int i = 0; i < 2; i++) {
        unsigned char b[8];
        memcpy(b, &v[i], 8);
        for (int j = 0; j < 8; j++)
            buf[n++] = (char)(lo ? b[7 - j] : b[j]);
    }
    memcpy(buf + n, delim, 8);
    n += 8;
    memcpy(buf + n, "\r\n    -1\r\n", 10);
    n += 10;
    gfst_uff_file f;
    gfst_err e;
    gfst_err_clear(&e);
    assert_int_equal(gfst_uff_parse(buf, n, "hand.uff", 0, &f, &e), GFST_OK);
    const gfst_uff_fn *g = f.ds[0].fn;
    assert_int_equal(g->byte_order, 2);
    double third;
    unsigned char rev[8];
    for (int j = 0; j < 8; j++)
        rev[j] = lo ? delim[7 - j] : delim[j];
    memcpy(&third, rev, 8);
    assert_true(g->data[0] == 1.5 && g->data[1] == -2.0 && same_reals(1, &g->data[2], &third));
    round_trip(&f, 0);
    gfst_uff_free(&f);

    /* byte count larger than the file: a clear error, nothing allocated for it */
    char big[2048];
    size_t off = (size_t)(strstr(head, "          24") - head);
    memcpy(big, buf, n);
    memcpy(big + off, "  9999999999", 12);
    assert_int_equal(gfst_uff_parse(big, n, "big.uff", 0, &f, &e), GFST_EPARSE);
    assert_non_null(strstr(e.msg, "big.uff:13:"));
    assert_non_null(strstr(e.msg, "bytes"));

    /* num_pts larger than the byte count */
    memcpy(big, buf, n);
    off = (size_t)(strstr(head, "         3         1") - head);
    memcpy(big + off, "2000000000", 10);
    assert_int_equal(gfst_uff_parse(big, n, "big.uff", 0, &f, &e), GFST_EPARSE);
    assert_non_null(strstr(e.msg, "points"));

    /* unsupported float format */
    memcpy(big, buf, n);
    off = (size_t)(strstr(head, "     2     2") - head);
    memcpy(big + off, "     2     3", 12);
    assert_int_equal(gfst_uff_parse(big, n, "vax.uff", 0, &f, &e), GFST_EUNSUP);
}

/* Unknown binary datasets are skipped by their byte count. */
static void test_unknown_binary_skipped(void **state)
{
    (void)state;
    const char s[] = "    -1\n  2414b     1     2           1          17     0     0           0           0\n"
                     "header\n\n    -1\n    -1\n12"
                     "    -1\n"
                     "    -1\n   151\nname\n    -1\n";
    gfst_uff_file f;
    gfst_err e;
    gfst_err_clear(&e);
    assert_int_equal(gfst_uff_parse(s, sizeof s - 1, "skip.uff", 0, &f, &e), GFST_OK);
    assert_int_equal(f.n, 1);
    assert_int_equal(f.ds[0].type, 151);
    assert_string_equal(f.ds[0].raw->lines[0], "name");
    gfst_uff_free(&f);
}

/* Malformed input: clear errors with the line number. */
static void test_errors(void **state)
{
    (void)state;
    gfst_uff_file f;
    gfst_err e;
    struct {
        const char *text, *expect;
    } cases[] = {
        {"hello\n", "mem.uff:1: expected -1"},
        {"    -1\n", "mem.uff:1: file ends after a -1"},
        {"    -1\n  58x\n", "mem.uff:2: '58x' is not a dataset number"},
        {"    -1\n    58\nid\n", "mem.uff:3: dataset 58 (line 1): file ends in the ID lines"},
        {"    -1\n    55\na\nb\nc\nd\ne\n 1 2 2 8 3 3\n", "data type 3 is not 2"},
        {"    -1\n    55\na\nb\nc\nd\ne\n 1 2 2 8 2 3\n 2 4 1 1\n 1.0 2.0 3.0\n    -1\n", "-1 after 3 of 4"},
        {"    -1\n    55\na\nb\nc\nd\ne\n 1 2 2 8 2 3\n 2 4 1 1\n 1 2 3 4\n 1\n 1.0 x\n", "'x' is not a number"},
        {"    -1\n    15\n 1 0 0 8 1.0 2.0\n    -1\n", "mem.uff:3: dataset 15 (line 1): node 1: expected 3"},
        {"    -1\n   164\n         1SI\n 1.0\n", "file ends after 1 of 4"},
        {"    -1\n   151\nabc\n", "mem.uff:3: dataset 151 (line 1): file ends before the closing -1"},
    };
    for (size_t k = 0; k < sizeof cases / sizeof *cases; k++) {
        int st = parse_str(cases[k].text, 0, &f, &e);
        if (st == GFST_OK || !strstr(e.msg, cases[k].expect))
            print_error("case %zu: status %d, message '%s'\n", k, st, e.msg);
        assert_int_equal(st, GFST_EPARSE);
        assert_non_null(strstr(e.msg, cases[k].expect));
        assert_int_equal(f.n, 0);
    }

    /* dataset 58: too many values, garbage, missing closing -1, bad header numbers */
    const char *tail = strstr(small58, "  1.0D+00");
    char s[2048];
    snprintf(s, sizeof s, "%.*s  1.0 2.0 3.0 4.0\n    -1\n", (int)(tail - small58), small58);
    assert_int_equal(parse_str(s, 0, &f, &e), GFST_EPARSE);
    assert_non_null(strstr(e.msg, "mem.uff:14: dataset 58 (line 1): data: more values"));
    snprintf(s, sizeof s, "%.*s  1.0 2.0\n  ab\n    -1\n", (int)(tail - small58), small58);
    assert_int_equal(parse_str(s, 0, &f, &e), GFST_EPARSE);
    assert_non_null(strstr(e.msg, "mem.uff:15:"));
    assert_non_null(strstr(e.msg, "'ab' is not a number"));
    snprintf(s, sizeof s, "%.*s  1.0 2.0 3.0\n", (int)(tail - small58), small58);
    assert_int_equal(parse_str(s, 0, &f, &e), GFST_EPARSE);
    assert_non_null(strstr(e.msg, "before the closing -1"));
    snprintf(s, sizeof s, "%s", small58);
    memcpy(strstr(s, "         4         3"), "         3         3", 20);
    assert_int_equal(parse_str(s, 0, &f, &e), GFST_EPARSE);
    assert_non_null(strstr(e.msg, "mem.uff:9:"));
    assert_non_null(strstr(e.msg, "ordinate data type 3"));
    /* a huge count with ASCII data: read what is there (no allocation from the count) */
    snprintf(s, sizeof s, "%s", small58);
    memcpy(strstr(s, "         4         3"), "         4 999999999", 20);
    assert_int_equal(parse_str(s, 0, &f, &e), GFST_OK);
    assert_int_equal(f.ds[0].fn->num_pts, 3);
    assert_non_null(strstr(f.ds[0].warning, "999999999"));
    gfst_uff_free(&f);
    assert_int_equal(parse_str(s, GFST_UFF_STRICT, &f, &e), GFST_EPARSE);
    /* a point cut in half is an error even when tolerant */
    snprintf(s, sizeof s, "%s", small58);
    memcpy(strstr(s, "         4         3         1"), "         4         5         0", 30);
    assert_int_equal(parse_str(s, 0, &f, &e), GFST_EPARSE);
    assert_non_null(strstr(e.msg, "-1 after 3 of 10"));

    /* a file that does not exist */
    assert_int_equal(gfst_uff_read(DATA "no_such_file.uff", 0, &f, &e), GFST_EIO);
    assert_non_null(strstr(e.msg, "no_such_file.uff"));
}

/* Every prefix of a real file parses or fails cleanly (run under ASan in check-asan). */
static void test_truncations(void **state)
{
    (void)state;
    const char *files[] = {DATA "dataset58b_binary_double.uff", DATA "dataset55_record10.uff",
                           DATA "dataset58_non_ascii_header.uff", DATA "testlab_151_164_18_15_82.uff"};
    for (size_t k = 0; k < 4; k++) {
        FILE *fp = fopen(files[k], "rb");
        assert_non_null(fp);
        char *buf = malloc(20000);
        size_t n = fread(buf, 1, 20000, fp);
        fclose(fp);
        size_t step = n > 3000 ? 7 : 1;
        for (size_t len = 0; len < n; len += step) {
            /* an exact-size copy so that ASan sees any over-read */
            char *cut = malloc(len ? len : 1);
            memcpy(cut, buf, len);
            gfst_uff_file f;
            gfst_err e;
            gfst_err_clear(&e);
            int st = gfst_uff_parse(cut, len, "cut.uff", 0, &f, &e);
            if (st != GFST_OK) {
                assert_int_equal(st, GFST_EPARSE);
                assert_non_null(strstr(e.msg, "cut.uff:"));
            }
            gfst_uff_free(&f);
            free(cut);
        }
        free(buf);
    }
}

static void test_writer_checks(void **state)
{
    (void)state;
    gfst_uff_file f = {0, NULL};
    gfst_uff_dataset *d = gfst_uff_append(&f, 58);
    assert_non_null(d);
    double data[4] = {1, 2, 3, 4};
    d->fn->ord_data_type = 6;
    d->fn->num_pts = 2;
    d->fn->abscissa_spacing = 1;
    d->fn->abscissa_inc = 0.1;
    d->fn->data = data;
    snprintf(d->fn->axis[1].label, GFST_UFF_TEXT, "%s", "a label of more than twenty characters");
    char *buf;
    size_t len;
    gfst_err e;
    assert_int_equal(gfst_uff_format(&f, 0, &buf, &len, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "ordinate_axis_lab must have at most 20 characters"));
    snprintf(d->fn->axis[1].label, GFST_UFF_TEXT, "%s", "m/s\xc2\xb2 twenty chars!!!");   /* 20 characters */
    assert_int_equal(gfst_uff_format(&f, 0, &buf, &len, &e), GFST_OK);
    gfst_uff_file g;
    assert_int_equal(gfst_uff_parse(buf, len, "w.uff", GFST_UFF_STRICT, &g, &e), GFST_OK);
    assert_string_equal(g.ds[0].fn->axis[1].label, "m/s\xc2\xb2 twenty chars!!!");
    assert_true(g.ds[0].fn->data[3] == 4.0);
    gfst_uff_free(&g);
    free(buf);
    d->fn->abscissa_inc = INFINITY;   /* a header real no reader could use */
    assert_int_equal(gfst_uff_format(&f, 0, &buf, &len, &e), GFST_ENONFINITE);
    assert_non_null(strstr(e.msg, "abscissa_inc"));
    d->fn->abscissa_inc = 0.1;
    d->fn->z_axis_value = NAN;
    assert_int_equal(gfst_uff_format(&f, 0, &buf, &len, &e), GFST_ENONFINITE);
    d->fn->z_axis_value = 0.0;
    d->fn->ord_data_type = 3;
    assert_int_equal(gfst_uff_format(&f, 0, &buf, &len, &e), GFST_EARG);
    d->fn->ord_data_type = 6;
    d->fn->binary = 1;
    d->fn->byte_order = 0;
    assert_int_equal(gfst_uff_format(&f, 0, &buf, &len, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "byte_order"));
    d->fn->data = NULL;   /* not owned */
    gfst_uff_dataset *r = gfst_uff_append(&f, 151);
    assert_non_null(r);
    d = &f.ds[0];
    d->fn->byte_order = 1;
    r->raw->lines = malloc(sizeof(char *));
    r->raw->lines[0] = strdup("  -1 ");
    r->raw->nlines = 1;
    d->fn->data = data;
    assert_int_equal(gfst_uff_format(&f, 0, &buf, &len, &e), GFST_EARG);
    assert_non_null(strstr(e.msg, "dataset 2 (type 151): raw line 1 is a -1 delimiter"));
    d->fn->data = NULL;
    gfst_uff_free(&f);
}

/* Replay every corpus and fuzzer-found input: each must parse or fail with a message,
 * and what parses must write and read back. */
static int replay_dir(const char *dirname)
{
    DIR *dir = opendir(dirname);
    assert_non_null(dir);
    struct dirent *ent;
    int count = 0;
    while ((ent = readdir(dir))) {
        if (ent->d_name[0] == '.')
            continue;
        char path[512];
        snprintf(path, sizeof path, "%s/%s", dirname, ent->d_name);
        gfst_uff_file f;
        gfst_err e;
        gfst_err_clear(&e);
        int st = gfst_uff_read(path, 0, &f, &e);
        if (st != GFST_OK) {
            assert_true(st == GFST_EPARSE || st == GFST_EUNSUP);
            assert_true(strlen(e.msg) > 0);
        } else {
            for (unsigned wf = 0; wf < 2; wf++) {
                char *buf;
                size_t len;
                if (gfst_uff_format(&f, wf, &buf, &len, &e) == GFST_OK) {
                    gfst_uff_file g;
                    st = gfst_uff_parse(buf, len, "re.uff", 0, &g, &e);
                    if (st)
                        print_error("%s: %s\n", path, e.msg);
                    assert_int_equal(st, GFST_OK);
                    assert_int_equal(g.n, f.n);
                    gfst_uff_free(&g);
                    free(buf);
                }
            }
        }
        gfst_uff_free(&f);
        count++;
    }
    closedir(dir);
    return count;
}

static void test_fuzz_corpus(void **state)
{
    (void)state;
    assert_true(replay_dir("tests/fuzz/corpus") > 0);
    assert_true(replay_dir("tests/fuzz/regress") > 0);
}

/* The record tables: every field of 58, 55 and 164 once, inside its struct; a units
 * dataset set from the table's defaults survives a write and a read field by field, and
 * the named values of dataset 55 lie in the record lengths that hold them. */
static void test_record_tables(void **state)
{
    (void)state;
    const int types[3] = {58, 55, 164};
    const size_t sizes[3] = {sizeof(gfst_uff_fn), sizeof(gfst_uff_modal), sizeof(gfst_uff_units)};
    for (int t = 0; t < 3; t++) {
        int n;
        const gfst_uff_field *f = gfst_uff_fields(types[t], &n);
        assert_non_null(f);
        for (int i = 0; i < n; i++) {
            assert_true(f[i].offset < sizes[t]);
            for (int j = 0; j < i; j++)
                assert_true(strcmp(f[i].name, f[j].name) != 0 && f[i].offset != f[j].offset);
        }
    }
    int n;
    assert_null(gfst_uff_fields(15, &n));
    assert_int_equal(n, 0);
    assert_int_equal(gfst_uff_fields(58, &n)[23].offset, offsetof(gfst_uff_fn, axis[0].spec_data_type));
    assert_string_equal(gfst_uff_fields(58, &n)[n - 1].name, "z_axis_axis_units_lab");

    gfst_uff_file w = {0, NULL}, r;
    gfst_uff_dataset *d = gfst_uff_append(&w, 164);
    assert_non_null(d);
    const gfst_uff_field *f = gfst_uff_fields(164, &n);
    for (int i = 0; i < n; i++) {
        void *v = gfst_uff_field_ptr(d->units, &f[i]);
        if (f[i].kind == GFST_UFF_FIELD_INT)
            *(int *)v = (int)f[i].dflt + i;
        else if (f[i].kind == GFST_UFF_FIELD_REAL)
            *(double *)v = f[i].dflt * (1.0 + 0.125 * i);
        else
            snprintf(v, GFST_UFF_TEXT, "%s units", f[i].dflt_text);
    }
    char *buf;
    size_t len;
    gfst_err e;
    assert_int_equal(gfst_uff_format(&w, 0, &buf, &len, &e), GFST_OK);
    assert_int_equal(gfst_uff_parse(buf, len, "mem.uff", 0, &r, &e), GFST_OK);
    free(buf);
    assert_int_equal(r.n, 1);
    assert_non_null(r.ds[0].units);
    for (int i = 0; i < n; i++) {
        const void *a = gfst_uff_field_ptr(d->units, &f[i]), *b = gfst_uff_field_ptr(r.ds[0].units, &f[i]);
        if (f[i].kind == GFST_UFF_FIELD_INT)
            assert_int_equal(*(const int *)a, *(const int *)b);
        else if (f[i].kind == GFST_UFF_FIELD_REAL)
            assert_true(*(const double *)a == *(const double *)b);
        else
            assert_string_equal((const char *)a, (const char *)b);
    }
    gfst_uff_free(&w);
    gfst_uff_free(&r);

    for (int at = 2; at <= 3; at++) {
        const gfst_uff_modal_value *mv = gfst_uff_modal_values(at, &n);
        assert_int_equal(n, at == 2 ? 6 : 5);
        for (int i = 0; i < n; i++)
            assert_true(mv[i].index + mv[i].complex_value < gfst_uff_modal_record_len(at, mv[i].record));
    }
    assert_int_equal(gfst_uff_modal_record_len(3, 8), 6);
    assert_int_equal(gfst_uff_modal_record_len(2, 8), 4);
    assert_null(gfst_uff_modal_values(1, &n));
    assert_int_equal(gfst_uff_modal_record_len(1, 7), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_real_round_trips),
        cmocka_unit_test(test_ascii_time),
        cmocka_unit_test(test_binary_double),
        cmocka_unit_test(test_psd_uneven_complex),
        cmocka_unit_test(test_non_ascii_and_short),
        cmocka_unit_test(test_milestone_truncated_export),
        cmocka_unit_test(test_dataset55),
        cmocka_unit_test(test_testlab),
        cmocka_unit_test(test_all_variants),
        cmocka_unit_test(test_synthetic_tolerance),
        cmocka_unit_test(test_binary_hand_made),
        cmocka_unit_test(test_unknown_binary_skipped),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_truncations),
        cmocka_unit_test(test_writer_checks),
        cmocka_unit_test(test_fuzz_corpus),
        cmocka_unit_test(test_record_tables),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
