/* gfst_uff_write_mex(file, datasets, standard): write a 1 x n cell array of dataset
 * structs (as gfst_uff_read returns them) to a universal file.  Conversion errors free
 * everything before raising. */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gfst_mex.h"
#include "gfst/uff.h"

typedef struct conv {
    size_t k;           /* dataset index (1-based) */
    const char *id;
    char msg[480];
} conv;

static int cfail(conv *c, const char *id, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

static int cfail(conv *c, const char *id, const char *fmt, ...)
{
    char what[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    c->id = id;
    snprintf(c->msg, sizeof c->msg, "datasets{%zu}.%s", c->k, what);
    return 1;
}

/* A real scalar field (NaN and Inf allowed); def when absent unless required. */
static int get_num(conv *c, const mxArray *s, const char *name, int required, double def, double *out)
{
    const mxArray *a = mxGetField(s, 0, name);
    if (!a) {
        if (required)
            return cfail(c, "gfst:badValue", "%s must be given", name);
        *out = def;
        return 0;
    }
    if (!mxIsDouble(a) || mxIsComplex(a) || mxIsSparse(a) || mxGetNumberOfElements(a) != 1)
        return cfail(c, "gfst:badType", "%s must be a real scalar", name);
    *out = mxGetDoubles(a)[0];
    if (!isfinite(*out))   /* header numbers: a file cannot carry NaN or Inf for them */
        return cfail(c, "gfst:notFinite", "%s must be finite", name);
    return 0;
}

static int get_int(conv *c, const mxArray *s, const char *name, int required, int def, int *out)
{
    double v;
    if (get_num(c, s, name, required, def, &v))
        return 1;
    if (!(v == floor(v)) || v < -2147483647.0 || v > 2147483647.0)
        return cfail(c, "gfst:badValue", "%s must be an integer", name);
    *out = (int)v;
    return 0;
}

/* A char row vector of at most cap - 1 bytes. */
static int get_str(conv *c, const mxArray *s, const char *name, const char *def, char *dst, size_t cap)
{
    const mxArray *a = mxGetField(s, 0, name);
    if (!a) {
        snprintf(dst, cap, "%s", def);
        return 0;
    }
    if (!mxIsChar(a) || (mxGetM(a) > 1 && mxGetNumberOfElements(a) > 0))
        return cfail(c, "gfst:badType", "%s must be a string", name);
    size_t n = mxGetNumberOfElements(a);
    if (n >= cap)
        return cfail(c, "gfst:badValue", "%s must have at most %zu characters", name, cap - 1);
    char *t = mxArrayToString(a);
    if (!t)
        return cfail(c, "gfst:badValue", "%s cannot be converted to text", name);
    if (strlen(t) != n) {
        mxFree(t);
        return cfail(c, "gfst:badValue", "%s must not contain a NUL character", name);
    }
    snprintf(dst, cap, "%s", t);
    mxFree(t);
    return 0;
}

/* A double vector field: its element count, and 1 if complex. */
static int get_vec(conv *c, const mxArray *s, const char *name, int required, const mxArray **out)
{
    const mxArray *a = mxGetField(s, 0, name);
    *out = a;
    if (!a) {
        if (required)
            return cfail(c, "gfst:badValue", "%s must be given", name);
        return 0;
    }
    if (!mxIsDouble(a) || mxIsSparse(a))
        return cfail(c, "gfst:badType", "%s must be a full double array", name);
    if (mxGetNumberOfElements(a) > 0 && mxGetM(a) != 1 && mxGetN(a) != 1)
        return cfail(c, "gfst:badSize", "%s must be a vector", name);
    return 0;
}

/* Copy a vector into re (and im if non-NULL; zero for real input). */
static void copy_vec(const mxArray *a, double *re, double *im, size_t stride)
{
    size_t n = mxGetNumberOfElements(a);
    if (mxIsComplex(a)) {
        const mxComplexDouble *z = mxGetComplexDoubles(a);
        for (size_t i = 0; i < n; i++) {
            re[i * stride] = z[i].real;
            if (im)
                im[i * stride] = z[i].imag;
        }
    } else {
        const double *d = mxGetDoubles(a);
        for (size_t i = 0; i < n; i++) {
            re[i * stride] = d[i];
            if (im)
                im[i * stride] = 0.0;
        }
    }
}

static int any_imag(const mxArray *a)
{
    if (!mxIsComplex(a))
        return 0;
    const mxComplexDouble *z = mxGetComplexDoubles(a);
    for (size_t i = 0; i < mxGetNumberOfElements(a); i++)
        if (z[i].imag != 0.0)
            return 1;
    return 0;
}

/* The fields of the record table of a dataset type (gfst_uff_fields) into p, each from its
 * struct field or its default; derived ones (their defaults depend on the data) are left
 * to the caller. */
static int get_table(conv *c, const mxArray *s, int type, void *p)
{
    int n;
    const gfst_uff_field *t = gfst_uff_fields(type, &n);
    for (int i = 0; i < n; i++) {
        if (t[i].derived)
            continue;
        void *v = gfst_uff_field_ptr(p, &t[i]);
        int bad = t[i].kind == GFST_UFF_FIELD_INT ? get_int(c, s, t[i].name, 0, (int)t[i].dflt, v)
                  : t[i].kind == GFST_UFF_FIELD_REAL ? get_num(c, s, t[i].name, 0, t[i].dflt, v)
                  : get_str(c, s, t[i].name, t[i].dflt_text, v, GFST_UFF_TEXT);
        if (bad)
            return 1;
    }
    return 0;
}

static int conv58(conv *c, const mxArray *s, gfst_uff_fn *f)
{
    double v;
    if (get_int(c, s, "binary", 0, 0, &f->binary) ||
        get_int(c, s, "byte_order", 0, f->binary ? 1 : 0, &f->byte_order) || get_table(c, s, 58, f))
        return 1;
    f->binary = f->binary != 0;
    const mxArray *data, *x;
    if (get_vec(c, s, "data", 1, &data) || get_vec(c, s, "x", 0, &x))
        return 1;
    size_t n = mxGetNumberOfElements(data);
    if (get_int(c, s, "ord_data_type", 0, mxIsComplex(data) ? 6 : 4, &f->ord_data_type))
        return 1;
    int vpp = gfst_uff_values_per_point(f->ord_data_type);
    if (!vpp)
        return cfail(c, "gfst:badValue", "ord_data_type must be 2, 4, 5 or 6");
    if (vpp == 1 && any_imag(data))
        return cfail(c, "gfst:badValue", "data must be real for ord_data_type %d", f->ord_data_type);
    if (get_num(c, s, "num_pts", 0, (double)n, &v))
        return 1;
    if (v != (double)n)
        return cfail(c, "gfst:badSize", "num_pts (%g) must equal the number of data values (%zu)", v, n);
    f->num_pts = n;
    int have_inc = mxGetField(s, 0, "abscissa_inc") != NULL;
    if (get_int(c, s, "abscissa_spacing", 0, (x && !have_inc) ? 0 : 1, &f->abscissa_spacing))
        return 1;
    if (f->abscissa_spacing != 0 && f->abscissa_spacing != 1)
        return cfail(c, "gfst:badValue", "abscissa_spacing must be 0 (uneven) or 1 (even)");
    if (!f->abscissa_spacing) {
        if (!x)
            return cfail(c, "gfst:badValue", "x must be given for uneven abscissa");
        if (mxIsComplex(x) || mxGetNumberOfElements(x) != n)
            return cfail(c, "gfst:badSize", "x must be real with one value per data value (%zu)", n);
    }
    if (f->abscissa_spacing && !have_inc && !(x && n >= 2))
        return cfail(c, "gfst:badValue", "abscissa_inc must be given for even abscissa");
    double x0 = 0.0, dx = 0.0;
    if (x && n >= 1 && !mxIsComplex(x) && mxGetNumberOfElements(x) == n) {
        x0 = mxGetDoubles(x)[0];
        if (n >= 2)
            dx = (mxGetDoubles(x)[n - 1] - x0) / (double)(n - 1);
    }
    if (get_num(c, s, "abscissa_min", 0, x0, &f->abscissa_min) ||
        get_num(c, s, "abscissa_inc", 0, dx, &f->abscissa_inc))
        return 1;
    int cplx = vpp == 2;
    f->data = malloc((n ? n : 1) * (size_t)vpp * sizeof(double));
    f->x = malloc((n ? n : 1) * sizeof(double));
    if (!f->data || !f->x)
        return cfail(c, "gfst:outOfMemory", "data: out of memory");
    copy_vec(data, f->data, cplx ? f->data + 1 : NULL, (size_t)vpp);
    if (f->abscissa_spacing)
        for (size_t i = 0; i < n; i++)
            f->x[i] = f->abscissa_min + (double)i * f->abscissa_inc;
    else
        copy_vec(x, f->x, NULL, 1);
    return 0;
}

static int conv55(conv *c, const mxArray *s, gfst_uff_modal *m)
{
    const mxArray *values = mxGetField(s, 0, "values"), *nodes, *iv, *rv;
    if (!values)
        return cfail(c, "gfst:badValue", "values must be given");
    if (!mxIsDouble(values) || mxIsSparse(values) || mxGetNumberOfDimensions(values) > 2)
        return cfail(c, "gfst:badType", "values must be a full double matrix (nodes x values per node)");
    if (get_vec(c, s, "node_nums", 1, &nodes) || get_vec(c, s, "int_values", 0, &iv) ||
        get_vec(c, s, "real_values", 0, &rv))
        return 1;
    size_t nn = mxGetM(values), nd = mxGetN(values);
    if (mxGetNumberOfElements(nodes) != nn || mxIsComplex(nodes))
        return cfail(c, "gfst:badSize", "node_nums must be real with one number per row of values (%zu)", nn);
    int ndv_def = (int)(nd > 0 ? nd : 1);
    if (get_table(c, s, 55, m) || get_int(c, s, "data_ch", 0, nd == 6 ? 3 : 2, &m->data_ch) ||
        get_int(c, s, "data_type", 0, mxIsComplex(values) ? 5 : 2, &m->data_type) ||
        get_int(c, s, "n_data_per_node", 0, ndv_def, &m->ndv))
        return 1;
    if (m->data_type != 2 && m->data_type != 5)
        return cfail(c, "gfst:badValue", "data_type must be 2 (real) or 5 (complex)");
    if (m->data_type == 2 && any_imag(values))
        return cfail(c, "gfst:badValue", "values must be real for data_type 2");
    if (m->ndv < 1 || (size_t)m->ndv != nd)
        return cfail(c, "gfst:badSize", "values must have n_data_per_node (%d) columns", m->ndv);
    /* record 7-8 values: generic ones, then the named ones on top */
    int at = m->analysis_type;
    size_t ni = iv ? mxGetNumberOfElements(iv) : 0, nr = rv ? mxGetNumberOfElements(rv) : 0;
    if ((iv && mxIsComplex(iv)) || (rv && mxIsComplex(rv)))
        return cfail(c, "gfst:badType", "int_values and real_values must be real");
    size_t len7 = (size_t)gfst_uff_modal_record_len(at, 7), len8 = (size_t)gfst_uff_modal_record_len(at, 8);
    if (ni < len7)
        ni = len7;
    if (nr < len8)
        nr = len8;
    if (ni > 100000 || nr > 100000)
        return cfail(c, "gfst:badSize", "int_values and real_values are too long");
    m->nint = (int)ni;
    m->nrl = (int)nr;
    m->ints = calloc(ni + 1, sizeof *m->ints);
    m->reals = calloc(nr + 1, sizeof *m->reals);
    if (!m->ints || !m->reals)
        return cfail(c, "gfst:outOfMemory", "out of memory");
    for (size_t k = 0; iv && k < mxGetNumberOfElements(iv); k++) {
        double d = mxGetDoubles(iv)[k];
        if (!(d == floor(d)) || fabs(d) > 2147483647.0)
            return cfail(c, "gfst:badValue", "int_values must be integers");
        m->ints[k] = (int)d;
    }
    if (rv && nr)
        memcpy(m->reals, mxGetDoubles(rv), mxGetNumberOfElements(rv) * sizeof(double));
    int nv;
    const gfst_uff_modal_value *t = gfst_uff_modal_values(at, &nv);
    for (int k = 0; k < nv; k++) {
        const mxArray *a = mxGetField(s, 0, t[k].name);
        if (t[k].record == 7) {
            if (get_int(c, s, t[k].name, 0, m->ints[t[k].index], &m->ints[t[k].index]))
                return 1;
        } else if (!t[k].complex_value) {
            if (get_num(c, s, t[k].name, 0, m->reals[t[k].index], &m->reals[t[k].index]))
                return 1;
        } else if (a) {
            if (!mxIsDouble(a) || mxGetNumberOfElements(a) != 1)
                return cfail(c, "gfst:badType", "%s must be a scalar", t[k].name);
            copy_vec(a, &m->reals[t[k].index], &m->reals[t[k].index + 1], 1);
        }
    }
    size_t per = nd * (m->data_type == 5 ? 2 : 1);
    m->nnodes = nn;
    m->node = malloc((nn ? nn : 1) * sizeof *m->node);
    m->values = malloc((nn ? nn * per : 1) * sizeof *m->values);
    if (!m->node || !m->values)
        return cfail(c, "gfst:outOfMemory", "out of memory");
    const double *nd_d = mxGetDoubles(nodes);
    for (size_t i = 0; i < nn; i++) {
        if (!(nd_d[i] == floor(nd_d[i])) || fabs(nd_d[i]) > 2147483647.0)
            return cfail(c, "gfst:badValue", "node_nums must be integers");
        m->node[i] = (int)nd_d[i];
    }
    /* values is nn x nd column-major; C holds node by node */
    int cplx = m->data_type == 5;
    for (size_t j = 0; j < nd; j++)
        for (size_t i = 0; i < nn; i++) {
            size_t src = i + nn * j, dst = (i * nd + j) * (cplx ? 2 : 1);
            if (mxIsComplex(values)) {
                const mxComplexDouble *z = mxGetComplexDoubles(values);
                m->values[dst] = z[src].real;
                if (cplx)
                    m->values[dst + 1] = z[src].imag;
            } else {
                m->values[dst] = mxGetDoubles(values)[src];
                if (cplx)
                    m->values[dst + 1] = 0.0;
            }
        }
    return 0;
}

static int conv_nodes(conv *c, const mxArray *s, gfst_uff_nodes *nd)
{
    const char *inames[4] = {"node_nums", "def_cs", "disp_cs", "color"};
    const char *xnames[3] = {"x", "y", "z"};
    const mxArray *a[4], *xa[3];
    for (int k = 0; k < 4; k++)
        if (get_vec(c, s, inames[k], k == 0, &a[k]))
            return 1;
    for (int k = 0; k < 3; k++)
        if (get_vec(c, s, xnames[k], 1, &xa[k]))
            return 1;
    size_t n = mxGetNumberOfElements(a[0]);
    for (int k = 0; k < 4; k++)
        if (a[k] && (mxIsComplex(a[k]) || (mxGetNumberOfElements(a[k]) != n && mxGetNumberOfElements(a[k]) != 1)))
            return cfail(c, "gfst:badSize", "%s must be real with one value per node (%zu) or a scalar", inames[k], n);
    for (int k = 0; k < 3; k++)
        if (mxIsComplex(xa[k]) || mxGetNumberOfElements(xa[k]) != n)
            return cfail(c, "gfst:badSize", "%s must be real with one value per node (%zu)", xnames[k], n);
    int **dst[4] = {&nd->label, &nd->def_cs, &nd->disp_cs, &nd->color};
    for (int k = 0; k < 4; k++)
        if (!(*dst[k] = malloc((n ? n : 1) * sizeof(int))))
            return cfail(c, "gfst:outOfMemory", "out of memory");
    if (!(nd->xyz = malloc((n ? 3 * n : 1) * sizeof(double))))
        return cfail(c, "gfst:outOfMemory", "out of memory");
    nd->n = n;
    for (int k = 0; k < 4; k++)
        for (size_t i = 0; i < n; i++) {
            double d = a[k] ? mxGetDoubles(a[k])[mxGetNumberOfElements(a[k]) == 1 ? 0 : i] : 0.0;
            if (!(d == floor(d)) || fabs(d) > 2147483647.0)
                return cfail(c, "gfst:badValue", "%s must be integers", inames[k]);
            (*dst[k])[i] = (int)d;
        }
    for (int k = 0; k < 3; k++)
        for (size_t i = 0; i < n; i++)
            nd->xyz[3 * i + k] = mxGetDoubles(xa[k])[i];
    return 0;
}

static int conv164(conv *c, const mxArray *s, gfst_uff_units *u)
{
    return get_table(c, s, 164, u);
}

static int conv_raw(conv *c, const mxArray *s, gfst_uff_raw *r)
{
    const mxArray *a = mxGetField(s, 0, "lines");
    if (!a || !mxIsCell(a))
        return cfail(c, "gfst:badType", "lines must be a cell array of strings");
    size_t n = mxGetNumberOfElements(a);
    r->lines = calloc(n ? n : 1, sizeof *r->lines);
    if (!r->lines)
        return cfail(c, "gfst:outOfMemory", "out of memory");
    for (size_t i = 0; i < n; i++) {
        const mxArray *e = mxGetCell(a, i);
        char *t = NULL;
        if (e && mxIsChar(e) && mxGetM(e) <= 1)
            t = mxGetNumberOfElements(e) ? mxArrayToString(e) : NULL;
        else
            return cfail(c, "gfst:badType", "lines{%zu} must be a string", i + 1);
        if (t && strlen(t) != mxGetNumberOfElements(e)) {
            mxFree(t);
            return cfail(c, "gfst:badValue", "lines{%zu} must not contain a NUL character", i + 1);
        }
        const char *src = t ? t : "";
        r->lines[i] = malloc(strlen(src) + 1);
        if (!r->lines[i]) {
            if (t)
                mxFree(t);
            return cfail(c, "gfst:outOfMemory", "out of memory");
        }
        strcpy(r->lines[i], src);
        r->nlines = i + 1;
        if (t)
            mxFree(t);
    }
    return 0;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_uff_write";
    (void)plhs;
    gfst_mex_nargs(fn, nrhs, 3, 3, nlhs, 0);
    char path[4096];
    gfst_mex_string(fn, prhs[0], "file", path, sizeof path);
    if (!mxIsCell(prhs[1]))
        gfst_mex_error(fn, "gfst:badType", "datasets must be a cell array of structs");
    int standard = gfst_mex_scalar(fn, prhs[2], "standard") != 0;
    gfst_uff_file f = {0, NULL};
    conv c = {0, NULL, ""};
    int bad = 0;
    size_t n = mxGetNumberOfElements(prhs[1]);
    for (size_t i = 0; i < n && !bad; i++) {
        c.k = i + 1;
        const mxArray *s = mxGetCell(prhs[1], i);
        if (!s || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1) {
            snprintf(c.msg, sizeof c.msg, "datasets{%zu} must be a scalar struct", i + 1);
            c.id = "gfst:badType";
            bad = 1;
            break;
        }
        int type;
        if ((bad = get_int(&c, s, "type", 1, 0, &type)))
            break;
        if (type < 1) {
            bad = cfail(&c, "gfst:badValue", "type must be a positive dataset number");
            break;
        }
        gfst_uff_dataset *d = gfst_uff_append(&f, type);
        if (!d) {
            bad = cfail(&c, "gfst:outOfMemory", "out of memory");
            break;
        }
        if (d->fn)
            bad = conv58(&c, s, d->fn);
        else if (d->modal)
            bad = conv55(&c, s, d->modal);
        else if (d->nodes)
            bad = conv_nodes(&c, s, d->nodes);
        else if (d->units)
            bad = conv164(&c, s, d->units);
        else
            bad = conv_raw(&c, s, d->raw);
    }
    if (bad) {
        gfst_uff_free(&f);
        gfst_mex_error(fn, c.id ? c.id : "gfst:badValue", "%s", c.msg);
    }
    gfst_err err;
    gfst_err_clear(&err);
    int st = gfst_uff_write(path, &f, standard ? GFST_UFF_STANDARD_FORMAT : 0, &err);
    gfst_uff_free(&f);
    if (st != GFST_OK)
        gfst_mex_raise(fn, &err);
}
