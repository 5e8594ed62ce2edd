/* [ds, warnings] = gfst_uff_read_mex(file, strict): datasets of a universal file as a
 * 1 x n cell array of structs (field names documented in octave/gfst_uff_read.m). */
#include <stdio.h>
#include <string.h>

#include "gfst_mex.h"
#include "gfst/uff.h"

/* Fields collected first, then one struct made (no mxAddField). */
enum { MAXF = 64 };
typedef struct fields {
    int n;
    char name[MAXF][64];
    mxArray *val[MAXF];
} fields;

static void put(fields *f, const char *name, mxArray *v)
{
    if (f->n >= MAXF)
        mexErrMsgIdAndTxt("gfst:internal", "gfst_uff_read: too many fields");
    snprintf(f->name[f->n], sizeof f->name[0], "%s", name);
    f->val[f->n++] = v;
}

static void set_num(fields *f, const char *name, double v)
{
    put(f, name, mxCreateDoubleScalar(v));
}

static void set_str(fields *f, const char *name, const char *v)
{
    put(f, name, mxCreateString(v));
}

static mxArray *make(fields *f)
{
    const char *names[MAXF];
    for (int i = 0; i < f->n; i++)
        names[i] = f->name[i];
    mxArray *s = mxCreateStructMatrix(1, 1, f->n, names);
    for (int i = 0; i < f->n; i++)
        mxSetFieldByNumber(s, 0, i, f->val[i]);
    return s;
}

/* Column of n doubles; complex when cplx (v holds re, im pairs). */
static mxArray *column(const double *v, size_t n, int cplx)
{
    if (cplx) {
        /* gfst_mex_new_complex3 works around Octave 7.3's short complex buffers */
        double complex *z;
        mxArray *a = gfst_mex_new_complex3(n, 1, 1, &z);
        if (n)
            memcpy(z, v, 2 * n * sizeof(double));
        return a;
    }
    mxArray *a = mxCreateDoubleMatrix(n, 1, mxREAL);
    if (n)
        memcpy(mxGetDoubles(a), v, n * sizeof(double));
    return a;
}

static mxArray *int_column(const int *v, size_t n)
{
    mxArray *a = mxCreateDoubleMatrix(n, 1, mxREAL);
    double *d = mxGetDoubles(a);
    for (size_t i = 0; i < n; i++)
        d[i] = v[i];
    return a;
}

/* The scalar fields of the record table of a dataset type (gfst_uff_fields), from p. */
static void set_table(fields *s, int type, const void *p)
{
    int n;
    const gfst_uff_field *t = gfst_uff_fields(type, &n);
    for (int i = 0; i < n; i++) {
        const void *v = gfst_uff_field_ptr((void *)p, &t[i]);
        switch (t[i].kind) {
        case GFST_UFF_FIELD_INT: set_num(s, t[i].name, *(const int *)v); break;
        case GFST_UFF_FIELD_REAL: set_num(s, t[i].name, *(const double *)v); break;
        case GFST_UFF_FIELD_SIZE: set_num(s, t[i].name, (double)*(const size_t *)v); break;
        default: set_str(s, t[i].name, (const char *)v); break;
        }
    }
}

static mxArray *fn_struct(const gfst_uff_fn *f)
{
    fields s0, *s = &s0;
    s->n = 0;
    set_num(s, "type", 58);
    set_table(s, 58, f);
    put(s, "x", column(f->x, f->num_pts, 0));
    put(s, "data", column(f->data, f->num_pts, f->ord_data_type >= 5));
    return make(s);
}

static mxArray *modal_struct(const gfst_uff_modal *m)
{
    fields s0, *s = &s0;
    s->n = 0;
    set_num(s, "type", 55);
    set_table(s, 55, m);
    put(s, "int_values", int_column(m->ints, (size_t)m->nint));
    put(s, "real_values", column(m->reals, (size_t)m->nrl, 0));
    /* the named values of records 7 and 8 (normal and complex modes) */
    int nv, at = m->analysis_type;
    const gfst_uff_modal_value *t = gfst_uff_modal_values(at, &nv);
    int has7 = m->nint >= gfst_uff_modal_record_len(at, 7), has8 = m->nrl >= gfst_uff_modal_record_len(at, 8);
    for (int k = 0; k < nv; k++) {
        if (t[k].record == 7 && has7)
            set_num(s, t[k].name, m->ints[t[k].index]);
        else if (t[k].record == 8 && has8)
            put(s, t[k].name, column(m->reals + t[k].index, 1, t[k].complex_value));
    }
    put(s, "node_nums", int_column(m->node, m->nnodes));
    /* nnodes x ndv; the C array is node by node */
    int cplx = m->data_type == 5;
    size_t nd = (size_t)m->ndv, nn = m->nnodes;
    mxArray *v;
    if (cplx) {
        double complex *z;
        v = gfst_mex_new_complex3(nn, nd, 1, &z);
        for (size_t i = 0; i < nn; i++)
            for (size_t j = 0; j < nd; j++)
                z[i + nn * j] = m->values[2 * (i * nd + j)] + I * m->values[2 * (i * nd + j) + 1];
    } else {
        v = mxCreateDoubleMatrix(nn, nd, mxREAL);
        double *d = mxGetDoubles(v);
        for (size_t i = 0; i < nn; i++)
            for (size_t j = 0; j < nd; j++)
                d[i + nn * j] = m->values[i * nd + j];
    }
    put(s, "values", v);
    return make(s);
}

static mxArray *nodes_struct(int type, const gfst_uff_nodes *n)
{
    static const char *const xyz[3] = {"x", "y", "z"};
    fields s0, *s = &s0;
    s->n = 0;
    set_num(s, "type", type);
    put(s, "node_nums", int_column(n->label, n->n));
    put(s, "def_cs", int_column(n->def_cs, n->n));
    put(s, "disp_cs", int_column(n->disp_cs, n->n));
    put(s, "color", int_column(n->color, n->n));
    for (int k = 0; k < 3; k++) {
        mxArray *c = mxCreateDoubleMatrix(n->n, 1, mxREAL);
        double *d = mxGetDoubles(c);
        for (size_t i = 0; i < n->n; i++)
            d[i] = n->xyz[3 * i + k];
        put(s, xyz[k], c);
    }
    return make(s);
}

static mxArray *units_struct(const gfst_uff_units *u)
{
    fields s0, *s = &s0;
    s->n = 0;
    set_num(s, "type", 164);
    set_table(s, 164, u);
    return make(s);
}

static mxArray *raw_struct(int type, const gfst_uff_raw *r)
{
    fields s0, *s = &s0;
    s->n = 0;
    set_num(s, "type", type);
    mxArray *c = mxCreateCellMatrix(r->nlines, 1);
    for (size_t i = 0; i < r->nlines; i++)
        mxSetCell(c, i, mxCreateString(r->lines[i]));
    put(s, "lines", c);
    return make(s);
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_uff_read";
    gfst_mex_nargs(fn, nrhs, 2, 2, nlhs, 2);
    char path[4096];
    gfst_mex_string(fn, prhs[0], "file", path, sizeof path);
    int strict = gfst_mex_scalar(fn, prhs[1], "strict") != 0;
    gfst_uff_file f;
    gfst_err err;
    gfst_err_clear(&err);
    if (gfst_uff_read(path, strict ? GFST_UFF_STRICT : 0, &f, &err) != GFST_OK)
        gfst_mex_raise(fn, &err);
    mxArray *ds = mxCreateCellMatrix(1, f.n);
    size_t nwarn = 0;
    for (size_t i = 0; i < f.n; i++)
        if (f.ds[i].warning[0])
            nwarn++;
    mxArray *warn = mxCreateCellMatrix(nwarn, 1);
    nwarn = 0;
    for (size_t i = 0; i < f.n; i++) {
        const gfst_uff_dataset *d = &f.ds[i];
        mxArray *s;
        if (d->fn)
            s = fn_struct(d->fn);
        else if (d->modal)
            s = modal_struct(d->modal);
        else if (d->nodes)
            s = nodes_struct(d->type, d->nodes);
        else if (d->units)
            s = units_struct(d->units);
        else
            s = raw_struct(d->type, d->raw);
        mxSetCell(ds, i, s);
        if (d->warning[0])
            mxSetCell(warn, nwarn++, mxCreateString(d->warning));
    }
    gfst_uff_free(&f);
    plhs[0] = ds;
    if (nlhs > 1)
        plhs[1] = warn;
    else
        mxDestroyArray(warn);
}
