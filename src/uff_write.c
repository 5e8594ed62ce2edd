/* UFF writer: datasets 58/58b, 55, 15, 2411, 164 and raw datasets.
 *
 * By default numbers get enough digits to read back exactly (single precision:
 * 9 significant digits, double: 17), in fields wider than the dataset descriptions';
 * GFST_UFF_STANDARD_FORMAT keeps the descriptions' Fortran formats instead. */
#include "gfst/uff.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "nonnull_internal.h"

typedef struct obuf {
    char *s;
    size_t n, cap;
    int nomem;
} obuf;

static int ob_reserve(obuf *b, size_t extra)
{
    if (b->nomem)
        return 0;
    if (b->n + extra + 1 <= b->cap)
        return 1;
    size_t cap = b->cap ? b->cap : 4096;
    while (cap < b->n + extra + 1)
        cap *= 2;
    char *s = realloc(b->s, cap);
    if (!s) {
        b->nomem = 1;
        return 0;
    }
    b->s = s;
    b->cap = cap;
    return 1;
}

static void ob_put(obuf *b, const char *s, size_t n)
{
    if (!ob_reserve(b, n))
        return;
    memcpy(b->s + b->n, s, n);
    b->n += n;
    b->s[b->n] = '\0';
}

static void ob_printf(obuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void ob_printf(obuf *b, const char *fmt, ...)
{
    char tmp[512];
    va_list ap;
    va_start(ap, fmt);
    int k = vsnprintf(tmp, sizeof tmp, fmt, ap);
    va_end(ap);
    if (k < 0)
        return;
    if ((size_t)k < sizeof tmp) {
        ob_put(b, tmp, (size_t)k);
        return;
    }
    if (!ob_reserve(b, (size_t)k))
        return;
    va_start(ap, fmt);
    vsnprintf(b->s + b->n, (size_t)k + 1, fmt, ap);
    va_end(ap);
    b->n += (size_t)k;
}

/* 1 if s is valid UTF-8.  The reader counts columns in characters on a line that is
 * valid UTF-8 and in bytes otherwise, so the writer pads the same way per line. */
static int valid_utf8(const char *s)
{
    size_t n = strlen(s), i = 0;
    while (i < n) {
        unsigned char c = (unsigned char)s[i];
        size_t k = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : 9;
        if (k == 9 || (k > 0 && i + k >= n))
            return 0;
        for (size_t j = 1; j <= k; j++)
            if ((((unsigned char)s[i + j]) >> 6) != 2)
                return 0;
        i += k + 1;
    }
    return 1;
}

/* Characters in s: UTF-8 sequences count once when utf8, else bytes. */
static size_t text_chars(const char *s, int utf8)
{
    size_t n = 0;
    for (const char *p = s; *p; p++)
        if (!utf8 || (((unsigned char)*p) >> 6) != 2)
            n++;
    return n;
}

typedef struct wctx {
    obuf *b;
    gfst_err *err;
    size_t index;       /* dataset number (1-based) for messages */
    int type;
} wctx;

static int bad(wctx *w, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static int bad(wctx *w, const char *fmt, ...)
{
    char what[240];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    return gfst_fail(w->err, GFST_EARG, "datasets", "dataset %zu (type %d): %s", w->index, w->type, what);
}

/* Check a text field: at most width characters, no line breaks. */
static int check_text(wctx *w, const char *s, size_t width, int utf8, const char *what)
{
    if (strchr(s, '\n') || strchr(s, '\r'))
        return bad(w, "%s must not contain a line break", what);
    if (text_chars(s, utf8) > width)
        return bad(w, "%s must have at most %zu characters", what, width);
    return GFST_OK;
}

/* An integer must leave a blank in its field of width columns (the reader splits
 * numbers at blanks). */
static int check_int(wctx *w, long long v, int width, const char *what)
{
    char tmp[32];
    int k = snprintf(tmp, sizeof tmp, "%lld", v);
    if (k >= width)
        return bad(w, "%s (%lld) must fit in %d columns", what, v, width - 1);
    return GFST_OK;
}

/* s padded with blanks to width characters. */
static void put_field(obuf *b, const char *s, size_t width, int utf8)
{
    size_t c = text_chars(s, utf8);
    ob_put(b, s, strlen(s));
    for (; c < width; c++)
        ob_put(b, " ", 1);
}

/* A real in field width w with p decimals; 'D' exponents when fortran_d. */
static void put_real(obuf *b, double v, int w, int p, int fortran_d)
{
    char tmp[64];
    int k = snprintf(tmp, sizeof tmp, "%*.*E", w, p, v);
    if (k < 0)
        return;
    if ((size_t)k >= sizeof tmp)
        k = (int)sizeof tmp - 1;
    if (fortran_d)
        for (int i = 0; i < k; i++)
            if (tmp[i] == 'E')
                tmp[i] = 'D';
    /* a value that fills its field (three-digit exponent) still gets a blank before it */
    if (tmp[0] != ' ')
        ob_put(b, " ", 1);
    ob_put(b, tmp, (size_t)k);
}

static double to_single(double v)
{
    if (v > FLT_MAX)
        return HUGE_VAL;
    if (v < -FLT_MAX)
        return -HUGE_VAL;
    return (double)(float)v;
}

static int write_ids(wctx *w, const char id[5][GFST_UFF_TEXT])
{
    int st;
    for (int k = 0; k < 5; k++) {
        char what[16];   /* room for any int: -Wformat-truncation at -O1 */
        snprintf(what, sizeof what, "id%d", k + 1);
        if ((st = check_text(w, id[k], 80, valid_utf8(id[k]), what)))
            return st;
    }
    for (int k = 0; k < 5; k++) {
        ob_put(w->b, id[k], strlen(id[k]));
        ob_put(w->b, "\n", 1);
    }
    return GFST_OK;
}

static int host_order(void)
{
    const uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b ? 1 : 2;
}

static void put_binary(obuf *b, double v, int single, int swap)
{
    unsigned char raw[8], out[8];
    int size = single ? 4 : 8;
    if (single) {
        float f = (float)to_single(v);
        memcpy(raw, &f, 4);
    } else {
        memcpy(raw, &v, 8);
    }
    for (int i = 0; i < size; i++)
        out[i] = swap ? raw[size - 1 - i] : raw[i];
    ob_put(b, (const char *)out, (size_t)size);
}

static int write58(wctx *w, const gfst_uff_fn *f, unsigned flags)
{
    int st, std = (flags & GFST_UFF_STANDARD_FORMAT) != 0;
    int vpp0 = gfst_uff_values_per_point(f->ord_data_type);
    if (!vpp0)
        return bad(w, "ord_data_type must be 2, 4, 5 or 6");
    if (f->abscissa_spacing != 0 && f->abscissa_spacing != 1)
        return bad(w, "abscissa_spacing must be 0 (uneven) or 1 (even)");
    if (f->binary && f->byte_order != 1 && f->byte_order != 2)
        return bad(w, "byte_order must be 1 (little endian) or 2 (big endian)");
    if (f->num_pts > 0 && (!f->data || (!f->abscissa_spacing && !f->x)))
        return bad(w, "data (and x when uneven) must be given");
    if (f->num_pts > 999999999ULL)
        return bad(w, "num_pts is too large");
    /* the header's reals describe the abscissa: a reader could not use NaN or Inf */
    if (!isfinite(f->abscissa_min) || !isfinite(f->abscissa_inc) || !isfinite(f->z_axis_value))
        return gfst_fail(w->err, GFST_ENONFINITE, "datasets", "dataset %zu (type 58): abscissa_min, "
                         "abscissa_inc and z_axis_value must be finite", w->index);
    int utf8_6 = valid_utf8(f->rsp_ent_name) && valid_utf8(f->ref_ent_name), utf8_ax[4];
    if ((st = check_text(w, f->rsp_ent_name, 10, utf8_6, "rsp_ent_name")) ||
        (st = check_text(w, f->ref_ent_name, 10, utf8_6, "ref_ent_name")))
        return st;
    if ((st = check_int(w, f->func_type, 5, "func_type")) || (st = check_int(w, f->func_id, 10, "func_id")) ||
        (st = check_int(w, f->ver_num, 5, "ver_num")) ||
        (st = check_int(w, f->load_case_id, 10, "load_case_id")) ||
        (st = check_int(w, f->rsp_node, 10, "rsp_node")) || (st = check_int(w, f->rsp_dir, 4, "rsp_dir")) ||
        (st = check_int(w, f->ref_node, 10, "ref_node")) || (st = check_int(w, f->ref_dir, 4, "ref_dir")) ||
        (st = check_int(w, (long long)f->num_pts, 10, "num_pts")))
        return st;
    static const char *const axname[4] = {"abscissa", "ordinate", "orddenom", "z_axis"};
    for (int a = 0; a < 4; a++) {
        const gfst_uff_axis *x = &f->axis[a];
        char what[40];
        utf8_ax[a] = valid_utf8(x->label) && valid_utf8(x->units_label);
        snprintf(what, sizeof what, "%s_axis_lab", axname[a]);
        if ((st = check_text(w, x->label, 20, utf8_ax[a], what)))
            return st;
        snprintf(what, sizeof what, "%s_axis_units_lab", axname[a]);
        if ((st = check_text(w, x->units_label, 20, utf8_ax[a], what)))
            return st;
        snprintf(what, sizeof what, "%s_spec_data_type", axname[a]);
        if ((st = check_int(w, x->spec_data_type, 10, what)))
            return st;
        snprintf(what, sizeof what, "%s unit exponents", axname[a]);
        if ((st = check_int(w, x->len_unit_exp, 5, what)) || (st = check_int(w, x->force_unit_exp, 5, what)) ||
            (st = check_int(w, x->temp_unit_exp, 5, what)))
            return st;
    }
    int single = f->ord_data_type == 2 || f->ord_data_type == 5;
    int cplx = f->ord_data_type >= 5;
    size_t vpp = (size_t)vpp0 + (f->abscissa_spacing ? 0 : 1);
    size_t nval = f->num_pts * vpp;
    int size = single ? 4 : 8;
    obuf *b = w->b;

    ob_printf(b, "%6d\n", -1);
    if (f->binary)
        ob_printf(b, "%6d%c%6d%6d%12d%12zu%6d%6d%12d%12d\n", 58, 'b', f->byte_order, 2, 11,
                  nval * (size_t)size, 0, 0, 0, 0);
    else
        ob_printf(b, "%6d\n", 58);
    if ((st = write_ids(w, f->id)))
        return st;
    /* record 6: Format(2(I5,I10),2(1X,10A1,I10,I4)) */
    ob_printf(b, "%5d%10d%5d%10d ", f->func_type, f->func_id, f->ver_num, f->load_case_id);
    put_field(b, f->rsp_ent_name, 10, utf8_6);
    ob_printf(b, "%10d%4d ", f->rsp_node, f->rsp_dir);
    put_field(b, f->ref_ent_name, 10, utf8_6);
    ob_printf(b, "%10d%4d\n", f->ref_node, f->ref_dir);
    /* record 7: Format(3I10,3E13.5) */
    ob_printf(b, "%10d%10zu%10d", f->ord_data_type, f->num_pts, f->abscissa_spacing);
    double r7[3] = {f->abscissa_min, f->abscissa_inc, f->z_axis_value};
    for (int k = 0; k < 3; k++)
        put_real(b, r7[k], std ? 13 : 25, std ? 5 : 16, 0);
    ob_put(b, "\n", 1);
    /* records 8-11: Format(I10,3I5,2(1X,20A1)) */
    for (int a = 0; a < 4; a++) {
        const gfst_uff_axis *x = &f->axis[a];
        ob_printf(b, "%10d%5d%5d%5d ", x->spec_data_type, x->len_unit_exp, x->force_unit_exp,
                  x->temp_unit_exp);
        put_field(b, x->label, 20, utf8_ax[a]);
        ob_put(b, " ", 1);
        put_field(b, x->units_label, 20, utf8_ax[a]);
        ob_put(b, "\n", 1);
    }
    /* record 12 */
    int swap = f->binary && f->byte_order != host_order();
    size_t per_line;
    if (std)
        per_line = single ? 6 : (vpp == 3 ? 3 : 4);
    else
        per_line = single ? (vpp == 1 ? 5 : vpp == 2 ? 4 : 3) : (vpp == 2 ? 2 : 3);
    size_t col = 0;
    for (size_t i = 0; i < f->num_pts; i++) {
        for (size_t c = 0; c < vpp; c++) {
            int is_x = !f->abscissa_spacing && c == 0;
            size_t dc = c - (f->abscissa_spacing ? 0 : 1);
            double v = is_x ? f->x[i] : f->data[(cplx ? 2 : 1) * i + dc];
            if (single)
                v = to_single(v);
            if (f->binary) {
                put_binary(b, v, single, swap);
                continue;
            }
            if (std)
                put_real(b, v, (single || is_x) ? 13 : 20, (single || is_x) ? 5 : 12, 0);
            else
                put_real(b, v, single ? 16 : 25, single ? 8 : 16, 0);
            if (++col == per_line) {
                ob_put(b, "\n", 1);
                col = 0;
            }
        }
    }
    if (!f->binary && col)
        ob_put(b, "\n", 1);
    ob_printf(b, "%6d\n", -1);
    return GFST_OK;
}

static int write55(wctx *w, const gfst_uff_modal *m, unsigned flags)
{
    int st, std = (flags & GFST_UFF_STANDARD_FORMAT) != 0;
    if (m->data_type != 2 && m->data_type != 5)
        return bad(w, "data_type must be 2 (real) or 5 (complex)");
    if (m->ndv < 1)
        return bad(w, "the number of values per node must be positive");
    if (m->nint < 0 || m->nrl < 0 || (m->nint && !m->ints) || (m->nrl && !m->reals))
        return bad(w, "record 7 counts and values do not agree");
    if (m->nnodes && (!m->node || !m->values))
        return bad(w, "node numbers and values must be given");
    int r6[6] = {m->model_type, m->analysis_type, m->data_ch, m->spec_data_type, m->data_type, m->ndv};
    for (int k = 0; k < 6; k++)
        if ((st = check_int(w, r6[k], 10, "a record 6 value")))
            return st;
    if ((st = check_int(w, m->nint, 10, "nint")) || (st = check_int(w, m->nrl, 10, "nrl")))
        return st;
    for (int k = 0; k < m->nint; k++)
        if ((st = check_int(w, m->ints[k], 10, "a record 7 value")))
            return st;
    for (size_t i = 0; i < m->nnodes; i++)
        if ((st = check_int(w, m->node[i], 10, "a node number")))
            return st;
    obuf *b = w->b;
    ob_printf(b, "%6d\n%6d\n", -1, 55);
    if ((st = write_ids(w, m->id)))
        return st;
    ob_printf(b, "%10d%10d%10d%10d%10d%10d\n", m->model_type, m->analysis_type, m->data_ch,
              m->spec_data_type, m->data_type, m->ndv);
    /* record 7: Format(8I10) */
    int col = 0;
    for (int k = 0; k < 2 + m->nint; k++) {
        ob_printf(b, "%10d", k == 0 ? m->nint : k == 1 ? m->nrl : m->ints[k - 2]);
        if (++col == 8) {
            ob_put(b, "\n", 1);
            col = 0;
        }
    }
    if (col)
        ob_put(b, "\n", 1);
    int width = std ? 13 : 25, prec = std ? 5 : 16, per_line = std ? 6 : 3;
    /* record 8 */
    col = 0;
    for (int k = 0; k < m->nrl; k++) {
        put_real(b, m->reals[k], width, prec, 0);
        if (++col == per_line) {
            ob_put(b, "\n", 1);
            col = 0;
        }
    }
    if (col || m->nrl == 0)
        ob_put(b, "\n", 1);
    /* records 9-10 */
    size_t per = (size_t)m->ndv * (m->data_type == 5 ? 2 : 1);
    for (size_t i = 0; i < m->nnodes; i++) {
        ob_printf(b, "%10d\n", m->node[i]);
        col = 0;
        for (size_t k = 0; k < per; k++) {
            put_real(b, m->values[i * per + k], width, prec, 0);
            if (++col == per_line) {
                ob_put(b, "\n", 1);
                col = 0;
            }
        }
        if (col)
            ob_put(b, "\n", 1);
    }
    ob_printf(b, "%6d\n", -1);
    return GFST_OK;
}

static int write_nodes(wctx *w, int type, const gfst_uff_nodes *nd, unsigned flags)
{
    int std = (flags & GFST_UFF_STANDARD_FORMAT) != 0;
    if (nd->n && (!nd->label || !nd->def_cs || !nd->disp_cs || !nd->color || !nd->xyz))
        return bad(w, "node labels, coordinate systems, colours and coordinates must be given");
    for (size_t i = 0; i < nd->n; i++) {
        int st;
        if ((st = check_int(w, nd->label[i], 10, "a node label")) ||
            (st = check_int(w, nd->def_cs[i], 10, "a coordinate system")) ||
            (st = check_int(w, nd->disp_cs[i], 10, "a coordinate system")) ||
            (st = check_int(w, nd->color[i], 10, "a colour")))
            return st;
    }
    obuf *b = w->b;
    ob_printf(b, "%6d\n%6d\n", -1, type);
    for (size_t i = 0; i < nd->n; i++) {
        ob_printf(b, "%10d%10d%10d%10d", nd->label[i], nd->def_cs[i], nd->disp_cs[i], nd->color[i]);
        if (type == 2411)
            ob_put(b, "\n", 1);
        for (int k = 0; k < 3; k++) {
            double v = nd->xyz[3 * i + k];
            if (type == 15)
                put_real(b, v, std ? 13 : 25, std ? 5 : 16, 0);
            else
                put_real(b, v, 25, 16, std);   /* 1P3D25.16 */
        }
        ob_put(b, "\n", 1);
    }
    ob_printf(b, "%6d\n", -1);
    return GFST_OK;
}

static int write164(wctx *w, const gfst_uff_units *u, unsigned flags)
{
    int st, std = (flags & GFST_UFF_STANDARD_FORMAT) != 0;
    int utf8 = valid_utf8(u->units_description);
    if ((st = check_text(w, u->units_description, 20, utf8, "units_description")) ||
        (st = check_int(w, u->units_code, 10, "units_code")) || (st = check_int(w, u->temp_mode, 10, "temp_mode")))
        return st;
    obuf *b = w->b;
    ob_printf(b, "%6d\n%6d\n%10d", -1, 164, u->units_code);
    put_field(b, u->units_description, 20, utf8);
    ob_printf(b, "%10d\n", u->temp_mode);
    /* Format(3D25.17) and (1D25.17); 17 significant digits are exact */
    double v[4] = {u->length, u->force, u->temp, u->temp_offset};
    for (int k = 0; k < 4; k++) {
        put_real(b, v[k], 25, std ? 17 : 16, std);
        if (k == 2 || k == 3)
            ob_put(b, "\n", 1);
    }
    ob_printf(b, "%6d\n", -1);
    return GFST_OK;
}

static int write_raw(wctx *w, int type, const gfst_uff_raw *r)
{
    if (type < 1 || type > 999999999)
        return bad(w, "the dataset number must be positive");
    if (r->nlines && !r->lines)
        return bad(w, "raw lines must be given");
    for (size_t i = 0; i < r->nlines; i++) {
        const char *s = r->lines[i];
        if (!s)
            return bad(w, "raw line %zu is missing", i + 1);
        if (strchr(s, '\n') || strchr(s, '\r'))
            return bad(w, "raw line %zu must not contain a line break", i + 1);
        size_t a = strspn(s, " \t"), n = strlen(s);
        while (n > a && (s[n - 1] == ' ' || s[n - 1] == '\t'))
            n--;
        if (n - a == 2 && s[a] == '-' && s[a + 1] == '1')
            return bad(w, "raw line %zu is a -1 delimiter", i + 1);
    }
    obuf *b = w->b;
    ob_printf(b, "%6d\n%6d\n", -1, type);
    for (size_t i = 0; i < r->nlines; i++) {
        ob_put(b, r->lines[i], strlen(r->lines[i]));
        ob_put(b, "\n", 1);
    }
    ob_printf(b, "%6d\n", -1);
    return GFST_OK;
}

gfst_status gfst_uff_format(const gfst_uff_file *f, unsigned flags, char **buf, size_t *len, gfst_err *err)
{
    if (!buf || !len)
        return gfst_fail(err, GFST_EARG, "buf", "buf and len must not be NULL");
    *buf = NULL;
    *len = 0;
    if (!f || (f->n && !f->ds))
        return gfst_fail(err, GFST_EARG, "datasets", "datasets must not be NULL");
    obuf b = {NULL, 0, 0, 0};
    int st = GFST_OK;
    ob_reserve(&b, 0);
    for (size_t i = 0; i < f->n && st == GFST_OK && !b.nomem; i++) {
        const gfst_uff_dataset *d = &f->ds[i];
        wctx w = {&b, err, i + 1, d->type};
        if (d->type == 58 && d->fn)
            st = write58(&w, d->fn, flags);
        else if (d->type == 55 && d->modal)
            st = write55(&w, d->modal, flags);
        else if ((d->type == 15 || d->type == 2411) && d->nodes)
            st = write_nodes(&w, d->type, d->nodes, flags);
        else if (d->type == 164 && d->units)
            st = write164(&w, d->units, flags);
        else if (d->raw && d->type != 58 && d->type != 55 && d->type != 15 && d->type != 2411 &&
                 d->type != 164)
            st = write_raw(&w, d->type, d->raw);
        else
            st = bad(&w, "has no content for its type");
    }
    if (st == GFST_OK && b.nomem)
        st = gfst_fail(err, GFST_ENOMEM, "datasets", "out of memory formatting the universal file");
    if (st != GFST_OK) {
        free(b.s);
        return st;
    }
    *buf = b.s;
    *len = b.n;
    return GFST_OK;
}

gfst_status gfst_uff_write(const char *path, const gfst_uff_file *f, unsigned flags, gfst_err *err)
{
    GFST_NONNULL(err, f);
    if (!path)
        return gfst_fail(err, GFST_EARG, "path", "path must not be NULL");
    char *buf;
    size_t len;
    int st = gfst_uff_format(f, flags, &buf, &len, err);
    if (st)
        return st;
    FILE *fp = fopen(path, "wb");
    if (!fp) {
        st = gfst_fail(err, GFST_EIO, "file", "cannot open '%s' for writing: %s", path, strerror(errno));
        free(buf);
        return st;
    }
    size_t put = fwrite(buf, 1, len, fp);
    int closed = fclose(fp);
    free(buf);
    if (put != len || closed != 0)
        return gfst_fail(err, GFST_EIO, "file", "error writing '%s'", path);
    return GFST_OK;
}
