/* UFF datasets: memory management shared by the reader and the writer. */
#include "gfst/uff.h"

#include <stddef.h>
#include <stdlib.h>
#include <string.h>

/* ---- the record tables (dataset descriptions of the I-DEAS universal file format) ---- */

#define F_INT(st, m, d) {#m, GFST_UFF_FIELD_INT, offsetof(st, m), 0, d, NULL}
#define F_REAL(st, m, d) {#m, GFST_UFF_FIELD_REAL, offsetof(st, m), 0, d, NULL}
#define F_TEXT(st, m, d) {#m, GFST_UFF_FIELD_TEXT, offsetof(st, m), 0, 0.0, d}
#define F_DERIVED(st, name, kind, m) {name, kind, offsetof(st, m), 1, 0.0, NULL}
#define F_IDS(st)                                                                          \
    {"id1", GFST_UFF_FIELD_TEXT, offsetof(st, id[0]), 0, 0.0, "NONE"},                     \
    {"id2", GFST_UFF_FIELD_TEXT, offsetof(st, id[1]), 0, 0.0, "NONE"},                     \
    {"id3", GFST_UFF_FIELD_TEXT, offsetof(st, id[2]), 0, 0.0, "NONE"},                     \
    {"id4", GFST_UFF_FIELD_TEXT, offsetof(st, id[3]), 0, 0.0, "NONE"},                     \
    {"id5", GFST_UFF_FIELD_TEXT, offsetof(st, id[4]), 0, 0.0, "NONE"}
/* records 8-11: one axis (abscissa, ordinate, ordinate denominator, z) */
#define F_AXIS(a, pre)                                                                                      \
    {pre "_spec_data_type", GFST_UFF_FIELD_INT, offsetof(gfst_uff_fn, axis[a].spec_data_type), 0, 0, NULL}, \
    {pre "_len_unit_exp", GFST_UFF_FIELD_INT, offsetof(gfst_uff_fn, axis[a].len_unit_exp), 0, 0, NULL},     \
    {pre "_force_unit_exp", GFST_UFF_FIELD_INT, offsetof(gfst_uff_fn, axis[a].force_unit_exp), 0, 0, NULL}, \
    {pre "_temp_unit_exp", GFST_UFF_FIELD_INT, offsetof(gfst_uff_fn, axis[a].temp_unit_exp), 0, 0, NULL},   \
    {pre "_axis_lab", GFST_UFF_FIELD_TEXT, offsetof(gfst_uff_fn, axis[a].label), 0, 0, "NONE"},             \
    {pre "_axis_units_lab", GFST_UFF_FIELD_TEXT, offsetof(gfst_uff_fn, axis[a].units_label), 0, 0, "NONE"}

/* Dataset 58: the format (binary, byte order), records 1-5 (ids), 6 (function and DOFs),
 * 7 (data form, abscissa), 8-11 (axes). */
static const gfst_uff_field fields58[] = {
    F_DERIVED(gfst_uff_fn, "binary", GFST_UFF_FIELD_INT, binary),
    F_DERIVED(gfst_uff_fn, "byte_order", GFST_UFF_FIELD_INT, byte_order),
    F_IDS(gfst_uff_fn),
    F_INT(gfst_uff_fn, func_type, 0),
    F_INT(gfst_uff_fn, func_id, 0),
    F_INT(gfst_uff_fn, ver_num, 0),
    F_INT(gfst_uff_fn, load_case_id, 0),
    F_TEXT(gfst_uff_fn, rsp_ent_name, "NONE"),
    F_INT(gfst_uff_fn, rsp_node, 0),
    F_INT(gfst_uff_fn, rsp_dir, 0),
    F_TEXT(gfst_uff_fn, ref_ent_name, "NONE"),
    F_INT(gfst_uff_fn, ref_node, 0),
    F_INT(gfst_uff_fn, ref_dir, 0),
    F_DERIVED(gfst_uff_fn, "ord_data_type", GFST_UFF_FIELD_INT, ord_data_type),
    F_DERIVED(gfst_uff_fn, "num_pts", GFST_UFF_FIELD_SIZE, num_pts),
    F_DERIVED(gfst_uff_fn, "abscissa_spacing", GFST_UFF_FIELD_INT, abscissa_spacing),
    F_DERIVED(gfst_uff_fn, "abscissa_min", GFST_UFF_FIELD_REAL, abscissa_min),
    F_DERIVED(gfst_uff_fn, "abscissa_inc", GFST_UFF_FIELD_REAL, abscissa_inc),
    F_REAL(gfst_uff_fn, z_axis_value, 0.0),
    F_AXIS(0, "abscissa"),
    F_AXIS(1, "ordinate"),
    F_AXIS(2, "orddenom"),
    F_AXIS(3, "z_axis"),
};

/* Dataset 55: records 1-5 (ids), 6 (model, analysis, data characteristic, data type,
 * values per node). */
static const gfst_uff_field fields55[] = {
    F_IDS(gfst_uff_modal),
    F_INT(gfst_uff_modal, model_type, 1),
    F_INT(gfst_uff_modal, analysis_type, 2),
    F_DERIVED(gfst_uff_modal, "data_ch", GFST_UFF_FIELD_INT, data_ch),
    F_INT(gfst_uff_modal, spec_data_type, 8),
    F_DERIVED(gfst_uff_modal, "data_type", GFST_UFF_FIELD_INT, data_type),
    F_DERIVED(gfst_uff_modal, "n_data_per_node", GFST_UFF_FIELD_INT, ndv),
};

/* Dataset 164: units (SI by default). */
static const gfst_uff_field fields164[] = {
    F_INT(gfst_uff_units, units_code, 1),
    F_TEXT(gfst_uff_units, units_description, "SI"),
    F_INT(gfst_uff_units, temp_mode, 2),
    F_REAL(gfst_uff_units, length, 1.0),
    F_REAL(gfst_uff_units, force, 1.0),
    F_REAL(gfst_uff_units, temp, 1.0),
    F_REAL(gfst_uff_units, temp_offset, 273.15),
};

#define NELEM(a) ((int)(sizeof(a) / sizeof((a)[0])))

const gfst_uff_field *gfst_uff_fields(int type, int *n)
{
    const gfst_uff_field *t = NULL;
    int len = 0;
    switch (type) {
    case 58: t = fields58; len = NELEM(fields58); break;
    case 55: t = fields55; len = NELEM(fields55); break;
    case 164: t = fields164; len = NELEM(fields164); break;
    default: break;
    }
    if (n)
        *n = len;
    return t;
}

void *gfst_uff_field_ptr(void *p, const gfst_uff_field *f)
{
    return (char *)p + f->offset;
}

/* Dataset 55, records 7 and 8 of normal (2) and complex (3) modes. */
static const gfst_uff_modal_value normal_modes[] = {
    {"load_case", 7, 0, 0}, {"mode_n", 7, 1, 0},
    {"freq", 8, 0, 0}, {"modal_m", 8, 1, 0}, {"modal_damp_vis", 8, 2, 0}, {"modal_damp_his", 8, 3, 0},
};
static const gfst_uff_modal_value complex_modes[] = {
    {"load_case", 7, 0, 0}, {"mode_n", 7, 1, 0},
    {"eig", 8, 0, 1}, {"modal_a", 8, 2, 1}, {"modal_b", 8, 4, 1},
};

const gfst_uff_modal_value *gfst_uff_modal_values(int analysis_type, int *n)
{
    const gfst_uff_modal_value *t = analysis_type == 2 ? normal_modes : analysis_type == 3 ? complex_modes : NULL;
    if (n)
        *n = analysis_type == 2 ? NELEM(normal_modes) : analysis_type == 3 ? NELEM(complex_modes) : 0;
    return t;
}

int gfst_uff_values_per_point(int ord_data_type)
{
    switch (ord_data_type) {
    case 2:
    case 4:
        return 1;
    case 5:
    case 6:
        return 2;
    default:
        return 0;
    }
}

static void free_dataset(gfst_uff_dataset *d)
{
    if (d->fn) {
        free(d->fn->x);
        free(d->fn->data);
        free(d->fn);
    }
    if (d->modal) {
        free(d->modal->ints);
        free(d->modal->reals);
        free(d->modal->node);
        free(d->modal->values);
        free(d->modal);
    }
    if (d->nodes) {
        free(d->nodes->label);
        free(d->nodes->def_cs);
        free(d->nodes->disp_cs);
        free(d->nodes->color);
        free(d->nodes->xyz);
        free(d->nodes);
    }
    free(d->units);
    if (d->raw) {
        for (size_t i = 0; i < d->raw->nlines; i++)
            free(d->raw->lines[i]);
        free(d->raw->lines);
        free(d->raw);
    }
    memset(d, 0, sizeof *d);
}

void gfst_uff_free(gfst_uff_file *f)
{
    if (!f)
        return;
    for (size_t i = 0; i < f->n; i++)
        free_dataset(&f->ds[i]);
    free(f->ds);
    f->ds = NULL;
    f->n = 0;
}

gfst_uff_dataset *gfst_uff_append(gfst_uff_file *f, int type)
{
    /* grow by one; the number of datasets in a file is small */
    gfst_uff_dataset *ds = realloc(f->ds, (f->n + 1) * sizeof *ds);
    if (!ds)
        return NULL;
    f->ds = ds;
    gfst_uff_dataset *d = &ds[f->n];
    memset(d, 0, sizeof *d);
    d->type = type;
    int ok = 1;
    switch (type) {
    case 58:
        ok = (d->fn = calloc(1, sizeof *d->fn)) != NULL;
        break;
    case 55:
        ok = (d->modal = calloc(1, sizeof *d->modal)) != NULL;
        break;
    case 15:
    case 2411:
        ok = (d->nodes = calloc(1, sizeof *d->nodes)) != NULL;
        break;
    case 164:
        ok = (d->units = calloc(1, sizeof *d->units)) != NULL;
        break;
    default:
        ok = (d->raw = calloc(1, sizeof *d->raw)) != NULL;
        break;
    }
    if (!ok)
        return NULL;
    f->n++;
    return d;
}

int gfst_uff_modal_record_len(int analysis_type, int record)
{
    int n, len = 0;
    const gfst_uff_modal_value *t = gfst_uff_modal_values(analysis_type, &n);
    for (int i = 0; i < n; i++)
        if (t[i].record == record && t[i].index + 1 + t[i].complex_value > len)
            len = t[i].index + 1 + t[i].complex_value;
    return len;
}
