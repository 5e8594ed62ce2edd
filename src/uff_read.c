/* UFF reader: datasets 58/58b, 55, 15, 2411, 164; others kept raw or skipped.
 *
 * Formats follow the SDRC/Siemens universal file dataset descriptions.  Numbers are
 * read as whitespace-separated tokens (a sign glued to the previous number starts a
 * new one; Fortran D exponents are accepted), so columns need not sit at their
 * widths; only the text fields of record 6 and records 8-11 are taken by column,
 * counting UTF-8 characters.  Binary data is skipped by its byte count. */
#include "gfst/uff.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <limits.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct reader {
    const char *buf;
    size_t len, pos;
    long line;          /* number of the line last read (1-based) */
    const char *name;
    unsigned flags;
    int type;           /* dataset being read, for messages */
    long start;         /* its first line */
    gfst_err *err;
} reader;

/* A line without its terminator. */
typedef struct span {
    const char *s;
    size_t n;
} span;

static int fail(reader *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static int fail(reader *r, const char *fmt, ...)
{
    char what[240];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    if (r->type > 0)
        return gfst_fail(r->err, GFST_EPARSE, "file", "%s:%ld: dataset %d (line %ld): %s",
                         r->name, r->line, r->type, r->start, what);
    return gfst_fail(r->err, GFST_EPARSE, "file", "%s:%ld: %s", r->name, r->line, what);
}

static int fail_nomem(reader *r)
{
    return gfst_fail(r->err, GFST_ENOMEM, "file", "%s:%ld: out of memory", r->name, r->line);
}

/* Next line; 0 at the end of the buffer.  Lines end at LF, CR LF or CR. */
static int next_line(reader *r, span *l)
{
    if (r->pos >= r->len)
        return 0;
    const char *s = r->buf + r->pos;
    size_t left = r->len - r->pos, n = 0;
    while (n < left && s[n] != '\n' && s[n] != '\r')
        n++;
    size_t adv = n;
    if (adv < left) {
        if (s[adv] == '\r' && adv + 1 < left && s[adv + 1] == '\n')
            adv += 2;
        else
            adv += 1;
    }
    r->pos += adv;
    r->line++;
    l->s = s;
    l->n = n;
    return 1;
}

static int is_space(char c)
{
    return c == ' ' || c == '\t' || c == '\f' || c == '\v' || c == '\r' || c == '\n' || c == '\0';
}

static span trim(span l)
{
    while (l.n > 0 && is_space(l.s[0])) {
        l.s++;
        l.n--;
    }
    while (l.n > 0 && is_space(l.s[l.n - 1]))
        l.n--;
    return l;
}

static int is_blank(span l)
{
    return trim(l).n == 0;
}

static int is_delim(span l)
{
    span t = trim(l);
    return t.n == 2 && t.s[0] == '-' && t.s[1] == '1';
}

/* Copy text into dst (capacity GFST_UFF_TEXT), dropping trailing blanks. */
static void copy_text(char *dst, const char *s, size_t n)
{
    while (n > 0 && is_space(s[n - 1]))
        n--;
    if (n > GFST_UFF_TEXT - 1)
        n = GFST_UFF_TEXT - 1;
    for (size_t i = 0; i < n; i++)
        dst[i] = s[i] == '\0' ? ' ' : s[i];
    dst[n] = '\0';
}

/* ---- tokens ---- */

/* Next number token of l from *p: whitespace separated, or a sign glued to the end of
 * the previous number starts a new token.  Returns 0 when the line has no more tokens. */
static int next_token(span l, size_t *p, span *tok)
{
    size_t i = *p;
    while (i < l.n && is_space(l.s[i]))
        i++;
    if (i >= l.n)
        return 0;
    size_t j = i + 1;
    while (j < l.n && !is_space(l.s[j])) {
        char c = l.s[j], prev = l.s[j - 1];
        /* a sign after a digit, a point or the end of INF / NAN / INFINITY (never
         * after an exponent letter) starts the next number */
        if ((c == '-' || c == '+') && ((prev >= '0' && prev <= '9') || prev == '.' ||
                                       (prev && strchr("FfNnYy", prev))))
            break;
        j++;
    }
    tok->s = l.s + i;
    tok->n = j - i;
    *p = j;
    return 1;
}

/* Whitespace-only token (text fields). */
static int next_word(span l, size_t *p, span *tok)
{
    size_t i = *p;
    while (i < l.n && is_space(l.s[i]))
        i++;
    if (i >= l.n)
        return 0;
    size_t j = i;
    while (j < l.n && !is_space(l.s[j]))
        j++;
    tok->s = l.s + i;
    tok->n = j - i;
    *p = j;
    return 1;
}

static int parse_real(span t, double *v)
{
    char b[64];
    if (t.n == 0 || t.n >= sizeof b)
        return 0;
    for (size_t i = 0; i < t.n; i++) {
        char c = t.s[i];
        b[i] = (c == 'D' || c == 'd') ? 'E' : c;   /* Fortran double exponent */
    }
    b[t.n] = '\0';
    char *end;
    errno = 0;
    double x = strtod(b, &end);
    if (end != b + t.n)
        return 0;
    /* overflow gives +-HUGE_VAL, underflow a denormal or zero: both acceptable */
    *v = x;
    return 1;
}

static int parse_int(span t, long long lo, long long hi, long long *v)
{
    char b[32];
    if (t.n == 0 || t.n >= sizeof b)
        return 0;
    memcpy(b, t.s, t.n);
    b[t.n] = '\0';
    char *end;
    errno = 0;
    long long x = strtoll(b, &end, 10);
    if (end != b + t.n || errno == ERANGE || x < lo || x > hi)
        return 0;
    *v = x;
    return 1;
}

static int parse_i(span t, int *v)
{
    long long x;
    if (!parse_int(t, INT_MIN, INT_MAX, &x))
        return 0;
    *v = (int)x;
    return 1;
}

static int show_len(span t)
{
    return t.n > 30 ? 30 : (int)t.n;
}

/* Exactly n integers from one line (extra tokens are an error). */
static int line_ints(reader *r, span l, int n, int *v, const char *what)
{
    size_t p = 0;
    span t;
    for (int k = 0; k < n; k++) {
        if (!next_token(l, &p, &t))
            return fail(r, "%s: expected %d integers, found %d", what, n, k);
        if (!parse_i(t, &v[k]))
            return fail(r, "%s: '%.*s' is not an integer", what, show_len(t), t.s);
    }
    if (next_token(l, &p, &t))
        return fail(r, "%s: more than %d values", what, n);
    return GFST_OK;
}

/* Read integers across lines until n are collected. */
static int read_ints(reader *r, int n, int *v, const char *what)
{
    int k = 0;
    span l, t;
    while (k < n) {
        if (!next_line(r, &l))
            return fail(r, "%s: file ends after %d of %d integers", what, k, n);
        if (is_delim(l))
            return fail(r, "%s: -1 after %d of %d integers", what, k, n);
        size_t p = 0;
        while (next_token(l, &p, &t)) {
            if (k >= n)
                return fail(r, "%s: more than %d integers", what, n);
            if (!parse_i(t, &v[k]))
                return fail(r, "%s: '%.*s' is not an integer", what, show_len(t), t.s);
            k++;
        }
    }
    return GFST_OK;
}

/* Read reals across lines until n are collected (n small or bounded by the caller). */
static int read_reals(reader *r, size_t n, double *v, const char *what)
{
    size_t k = 0;
    span l, t;
    while (k < n) {
        if (!next_line(r, &l))
            return fail(r, "%s: file ends after %zu of %zu numbers", what, k, n);
        if (is_delim(l))
            return fail(r, "%s: -1 after %zu of %zu numbers", what, k, n);
        size_t p = 0;
        while (next_token(l, &p, &t)) {
            if (k >= n)
                return fail(r, "%s: more than %zu numbers", what, n);
            if (!parse_real(t, &v[k]))
                return fail(r, "%s: '%.*s' is not a number", what, show_len(t), t.s);
            k++;
        }
    }
    return GFST_OK;
}

static int need_line(reader *r, span *l, const char *what)
{
    if (!next_line(r, l))
        return fail(r, "file ends before %s", what);
    return GFST_OK;
}

/* Blank lines (a stray CR/LF), then the closing -1. */
static int expect_end(reader *r)
{
    span l;
    for (;;) {
        if (!next_line(r, &l))
            return fail(r, "file ends before the closing -1");
        if (is_delim(l))
            return GFST_OK;
        if (!is_blank(l))
            return fail(r, "expected the closing -1, found '%.*s'", show_len(trim(l)), trim(l).s);
    }
}

/* ---- columns by character (UTF-8 aware) ---- */

static int valid_utf8(span l)
{
    size_t i = 0;
    while (i < l.n) {
        unsigned char c = (unsigned char)l.s[i];
        size_t k = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : 9;
        if (k == 9 || (k > 0 && i + k >= l.n))
            return 0;
        for (size_t j = 1; j <= k; j++)
            if ((((unsigned char)l.s[i + j]) >> 6) != 2)
                return 0;
        i += k + 1;
    }
    return 1;
}

/* Byte offset of character c (clamped to the line length). */
static size_t char_at(span l, int utf8, size_t c)
{
    if (!utf8)
        return c < l.n ? c : l.n;
    size_t i = 0, k = 0;
    while (i < l.n && k < c) {
        i++;
        while (i < l.n && (((unsigned char)l.s[i]) >> 6) == 2)
            i++;
        k++;
    }
    return i;
}

/* Characters [c0, c0 + w) of l. */
static span column(span l, int utf8, size_t c0, size_t w)
{
    size_t a = char_at(l, utf8, c0), b = char_at(l, utf8, c0 + w);
    span s = {l.s + a, b - a};
    return s;
}

/* An integer column; blank is 0.  Returns 0 if not an integer. */
static int col_int(span l, int utf8, size_t c0, size_t w, int *v)
{
    span t = trim(column(l, utf8, c0, w));
    if (t.n == 0) {
        *v = 0;
        return 1;
    }
    return parse_i(t, v);
}

/* ---- dataset 58 ---- */

static int read_ids(reader *r, char id[5][GFST_UFF_TEXT])
{
    span l;
    for (int k = 0; k < 5; k++) {
        if (!next_line(r, &l))
            return fail(r, "file ends in the ID lines (record %d)", k + 1);
        copy_text(id[k], l.s, l.n);
    }
    return GFST_OK;
}

/* Record 6: Format(2(I5,I10),2(1X,10A1,I10,I4)). */
static int record6(reader *r, span l, gfst_uff_fn *f)
{
    int utf8 = valid_utf8(l);
    int v[8];
    if (col_int(l, utf8, 0, 5, &v[0]) && col_int(l, utf8, 5, 10, &v[1]) &&
        col_int(l, utf8, 15, 5, &v[2]) && col_int(l, utf8, 20, 10, &v[3]) &&
        col_int(l, utf8, 41, 10, &v[4]) && col_int(l, utf8, 51, 4, &v[5]) &&
        col_int(l, utf8, 66, 10, &v[6]) && col_int(l, utf8, 76, 4, &v[7]) &&
        trim(column(l, utf8, 80, (size_t)-1 / 2)).n == 0) {
        span a = column(l, utf8, 31, 10), b = column(l, utf8, 56, 10);
        copy_text(f->rsp_ent_name, a.s, a.n);
        copy_text(f->ref_ent_name, b.s, b.n);
    } else {
        /* Columns shifted: four integers, response name, node, direction, reference
         * name, node, direction (names are one or more words). */
        span w[40];
        int nw = 0;
        size_t p = 0;
        while (nw < 40 && next_word(l, &p, &w[nw]))
            nw++;
        int ok = nw >= 10;
        for (int k = 0; ok && k < 4; k++)
            ok = parse_i(w[k], &v[k]);
        ok = ok && parse_i(w[nw - 2], &v[6]) && parse_i(w[nw - 1], &v[7]);
        int j = -1;   /* first word of the reference name */
        for (int k = 7; ok && k <= nw - 3; k++) {
            int a, b, c;
            if (parse_i(w[k - 2], &a) && parse_i(w[k - 1], &b) && !parse_i(w[k], &c)) {
                j = k;
                break;
            }
        }
        if (!ok || j < 0)
            return fail(r, "record 6: cannot read the DOF identification '%.*s'",
                        show_len(trim(l)), trim(l).s);
        parse_i(w[j - 2], &v[4]);
        parse_i(w[j - 1], &v[5]);
        copy_text(f->rsp_ent_name, w[4].s, (size_t)(w[j - 3].s + w[j - 3].n - w[4].s));
        copy_text(f->ref_ent_name, w[j].s, (size_t)(w[nw - 3].s + w[nw - 3].n - w[j].s));
    }
    f->func_type = v[0];
    f->func_id = v[1];
    f->ver_num = v[2];
    f->load_case_id = v[3];
    f->rsp_node = v[4];
    f->rsp_dir = v[5];
    f->ref_node = v[6];
    f->ref_dir = v[7];
    return GFST_OK;
}

/* Records 8-11: Format(I10,3I5,2(1X,20A1)). */
static int axis_record(reader *r, span l, gfst_uff_axis *a, int rec)
{
    int v[4];
    size_t p = 0;
    span t;
    for (int k = 0; k < 4; k++) {
        if (!next_token(l, &p, &t) || !parse_i(t, &v[k]))
            return fail(r, "record %d: expected 4 integers then the axis labels", rec);
    }
    a->spec_data_type = v[0];
    a->len_unit_exp = v[1];
    a->force_unit_exp = v[2];
    a->temp_unit_exp = v[3];
    int utf8 = valid_utf8(l);
    /* character index just past the integers */
    size_t c = 0;
    for (size_t i = 0; i < p; i++)
        if (!utf8 || (((unsigned char)l.s[i]) >> 6) != 2)
            c++;
    if (c < 25)
        c = 25;
    span lab = column(l, utf8, c + 1, 20), uni = column(l, utf8, c + 22, 20);
    copy_text(a->label, lab.s, lab.n);
    copy_text(a->units_label, uni.s, uni.n);
    return GFST_OK;
}

/* Host byte order: 1 little endian, 2 big endian. */
static int host_order(void)
{
    const uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b ? 1 : 2;
}

static void decode(const unsigned char *src, int size, int swap, double *dst)
{
    unsigned char b[8];
    for (int i = 0; i < size; i++)
        b[i] = swap ? src[size - 1 - i] : src[i];
    if (size == 4) {
        float f;
        memcpy(&f, b, 4);
        *dst = f;
    } else {
        memcpy(dst, b, 8);
    }
}

/* Round to single precision (the ordinate data type says single). */
static double to_single(double v)
{
    if (v > FLT_MAX)
        return HUGE_VAL;
    if (v < -FLT_MAX)
        return -HUGE_VAL;
    return (double)(float)v;
}

/* Binary 58 header tokens after "58b": byte order, float format, ASCII lines, bytes. */
typedef struct bin_hdr {
    int byte_order, fp_format;
    long long n_ascii, n_bytes;
} bin_hdr;

static int binary_header(reader *r, span l, size_t p, bin_hdr *h)
{
    long long v[4];
    span t;
    for (int k = 0; k < 4; k++) {
        if (!next_token(l, &p, &t) || !parse_int(t, 0, LLONG_MAX, &v[k]))
            return fail(r, "binary header: expected byte order, format, line and byte counts");
    }
    if (v[0] > 2 || v[1] > 3)
        return fail(r, "binary header: byte order %lld or float format %lld is not valid", v[0], v[1]);
    h->byte_order = (int)v[0];
    h->fp_format = (int)v[1];
    h->n_ascii = v[2];
    h->n_bytes = v[3];
    return GFST_OK;
}

/* Growable array of doubles, bounded by the input size. */
typedef struct dvec {
    double *v;
    size_t n, cap;
} dvec;

static int dvec_push(dvec *d, double x)
{
    if (d->n == d->cap) {
        size_t cap = d->cap ? 2 * d->cap : 256;
        double *v = realloc(d->v, cap * sizeof *v);
        if (!v)
            return 0;
        d->v = v;
        d->cap = cap;
    }
    d->v[d->n++] = x;
    return 1;
}

/* Record 7, Format(3I10,3E13.5): ordinate data type, number of points, abscissa spacing,
 * minimum, increment, z axis value. */
static int record7(reader *r, gfst_uff_fn *f)
{
    span l;
    int st;
    if ((st = need_line(r, &l, "record 7")))
        return st;
    size_t p = 0;
    span t;
    long long iv[3];
    double rv[3] = {0, 0, 0};
    int k = 0;
    for (; k < 3; k++)
        if (!next_token(l, &p, &t) || !parse_int(t, LLONG_MIN, LLONG_MAX, &iv[k]))
            return fail(r, "record 7: expected data type, number of points and spacing");
    for (k = 0; k < 3 && next_token(l, &p, &t); k++)
        if (!parse_real(t, &rv[k]))
            return fail(r, "record 7: '%.*s' is not a number", show_len(t), t.s);
    if (k < 2)
        return fail(r, "record 7: abscissa minimum and increment missing");
    if (next_token(l, &p, &t))
        return fail(r, "record 7: more than 6 values");
    if (gfst_uff_values_per_point((int)iv[0] == iv[0] ? (int)iv[0] : 0) == 0)
        return fail(r, "record 7: ordinate data type %lld is not 2, 4, 5 or 6", iv[0]);
    if (iv[1] < 0)
        return fail(r, "record 7: number of points %lld is negative", iv[1]);
    if (iv[2] != 0 && iv[2] != 1)
        return fail(r, "record 7: abscissa spacing %lld is not 0 or 1", iv[2]);
    f->ord_data_type = (int)iv[0];
    f->abscissa_spacing = (int)iv[2];
    f->abscissa_min = rv[0];
    f->abscissa_inc = rv[1];
    f->z_axis_value = rv[2];
    /* I10 allows 10 digits; nothing is allocated from this count (binary data is
     * checked against its byte count, ASCII data grows with the values read) */
    if (iv[1] > 9999999999LL || (unsigned long long)iv[1] > SIZE_MAX / 32)
        return fail(r, "record 7: number of points %lld is too large", iv[1]);
    f->num_pts = (size_t)iv[1];
    return GFST_OK;
}

/* The values of a 58b: n_bytes of IEEE numbers of size bytes each, vpp per point, into
 * *vals (*nval of them). */
static int values58_binary(reader *r, gfst_uff_fn *f, const bin_hdr *bh, size_t size, size_t vpp, double **vals,
                           size_t *nval)
{
    f->binary = 1;
    f->byte_order = bh->byte_order;
    if (bh->byte_order != 1 && bh->byte_order != 2)
        return fail(r, "binary header: byte order %d is not 1 or 2", bh->byte_order);
    if (bh->fp_format != 2)
        return gfst_fail(r->err, GFST_EUNSUP, "file",
                         "%s:%ld: dataset 58b: floating-point format %d (only 2, IEEE 754, is supported)",
                         r->name, r->line, bh->fp_format);
    size_t left = r->len - r->pos;
    if ((unsigned long long)bh->n_bytes > left)
        return fail(r, "binary data: header gives %lld bytes, only %zu are left", bh->n_bytes, left);
    if (f->num_pts > (size_t)bh->n_bytes / (vpp * size))
        return fail(r, "binary data: %zu points of %zu bytes need more than the %lld bytes given",
                    f->num_pts, vpp * size, bh->n_bytes);
    *nval = f->num_pts * vpp;
    *vals = malloc((*nval ? *nval : 1) * sizeof **vals);
    if (!*vals)
        return fail_nomem(r);
    const unsigned char *src = (const unsigned char *)r->buf + r->pos;
    int swap = bh->byte_order != host_order();
    for (size_t i = 0; i < *nval; i++)
        decode(src + i * size, (int)size, swap, &(*vals)[i]);
    /* keep line numbers those of a text editor */
    for (size_t i = 0; i < (size_t)bh->n_bytes; i++)
        if (src[i] == '\n')
            r->line++;
    r->pos += (size_t)bh->n_bytes;
    int st = expect_end(r);
    if (st) {
        free(*vals);
        *vals = NULL;
    }
    return st;
}

/* The values of an ASCII 58: they stream across lines until num_pts points are read or the
 * -1 comes (a short record: an error when strict, else a warning in d and fewer points). */
static int values58_ascii(reader *r, gfst_uff_dataset *d, size_t vpp, double **vals, size_t *nval)
{
    gfst_uff_fn *f = d->fn;
    span l;
    int st;
    dvec dv = {NULL, 0, 0};
    size_t want = f->num_pts * vpp;
    int closed = 0;
    while (dv.n < want) {
        if (!next_line(r, &l)) {
            free(dv.v);
            return fail(r, "file ends after %zu of %zu data values", dv.n, want);
        }
        if (is_delim(l)) {
            closed = 1;
            break;
        }
        size_t p = 0;
        span t;
        while (next_token(l, &p, &t)) {
            double x;
            if (!parse_real(t, &x)) {
                free(dv.v);
                return fail(r, "data: '%.*s' is not a number", show_len(t), t.s);
            }
            if (dv.n >= want) {
                free(dv.v);
                return fail(r, "data: more values than the %zu points announced", f->num_pts);
            }
            if (!dvec_push(&dv, x)) {
                free(dv.v);
                return fail_nomem(r);
            }
        }
    }
    if (closed) {
        if ((r->flags & GFST_UFF_STRICT) || dv.n % vpp != 0) {
            free(dv.v);
            return fail(r, "data: -1 after %zu of %zu data values", dv.n, want);
        }
        snprintf(d->warning, sizeof d->warning,
                 "%s:%ld: dataset 58 (line %ld) has %zu points, not the %zu its header announces; kept %zu",
                 r->name, r->line, r->start, dv.n / vpp, f->num_pts, dv.n / vpp);
        f->num_pts = dv.n / vpp;
    }
    *nval = dv.n;
    *vals = dv.v ? dv.v : malloc(sizeof **vals);
    if (!*vals)
        return fail_nomem(r);
    if (!closed && (st = expect_end(r))) {
        free(*vals);
        *vals = NULL;
        return st;
    }
    return GFST_OK;
}

static int read58(reader *r, gfst_uff_dataset *d, int binary, const bin_hdr *bh)
{
    gfst_uff_fn *f = d->fn;
    int st;
    span l;
    if (binary && bh->n_ascii != 11)
        return fail(r, "binary header: %lld ASCII lines, 11 expected", bh->n_ascii);
    if ((st = read_ids(r, f->id)))
        return st;
    if ((st = need_line(r, &l, "record 6")) || (st = record6(r, l, f)) || (st = record7(r, f)))
        return st;
    for (int a = 0; a < 4; a++) {
        if ((st = need_line(r, &l, "records 8-11")) || (st = axis_record(r, l, &f->axis[a], 8 + a)))
            return st;
    }

    int single = f->ord_data_type == 2 || f->ord_data_type == 5;
    int cplx = f->ord_data_type >= 5;
    size_t vpp = (size_t)(cplx ? 2 : 1) + (f->abscissa_spacing ? 0 : 1);   /* values per point */
    size_t nval = 0;
    double *vals = NULL;
    st = binary ? values58_binary(r, f, bh, single ? 4 : 8, vpp, &vals, &nval)
                : values58_ascii(r, d, vpp, &vals, &nval);
    if (st)
        return st;

    /* split abscissa and ordinates */
    size_t n = f->num_pts, nd = cplx ? 2 * n : n;
    f->x = malloc((n ? n : 1) * sizeof *f->x);
    f->data = malloc((nd ? nd : 1) * sizeof *f->data);
    if (!f->x || !f->data) {
        free(vals);
        return fail_nomem(r);
    }
    for (size_t i = 0; i < n; i++) {
        const double *pt = vals + i * vpp;
        if (f->abscissa_spacing) {
            f->x[i] = f->abscissa_min + (double)i * f->abscissa_inc;
        } else {
            f->x[i] = single ? to_single(pt[0]) : pt[0];
            pt++;
        }
        for (int c = 0; c < (cplx ? 2 : 1); c++)
            f->data[(cplx ? 2 : 1) * i + c] = single ? to_single(pt[c]) : pt[c];
    }
    free(vals);
    return GFST_OK;
}

/* ---- dataset 55 ---- */

static int read55(reader *r, gfst_uff_dataset *d)
{
    gfst_uff_modal *m = d->modal;
    int st;
    span l;
    if ((st = read_ids(r, m->id)))
        return st;
    int v6[6];
    if ((st = need_line(r, &l, "record 6")) || (st = line_ints(r, l, 6, v6, "record 6")))
        return st;
    m->model_type = v6[0];
    m->analysis_type = v6[1];
    m->data_ch = v6[2];
    m->spec_data_type = v6[3];
    m->data_type = v6[4];
    m->ndv = v6[5];
    if (m->data_type != 2 && m->data_type != 5)
        return fail(r, "record 6: data type %d is not 2 (real) or 5 (complex)", m->data_type);
    size_t left = r->len - r->pos;
    if (m->ndv < 1 || (size_t)m->ndv > left / 2 + 1)
        return fail(r, "record 6: %d values per node is not possible here", m->ndv);

    /* record 7: NINT, NRL, then NINT integers (8 per line) */
    int v7[2];
    {
        if ((st = need_line(r, &l, "record 7")))
            return st;
        size_t p = 0;
        span t;
        for (int k = 0; k < 2; k++)
            if (!next_token(l, &p, &t) || !parse_i(t, &v7[k]))
                return fail(r, "record 7: expected the numbers of integer and real values");
        /* every value needs at least two bytes (a digit and a blank) */
        left = (r->len - r->pos + l.n) / 2 + 1;
        if (v7[0] < 0 || v7[1] < 0 || (size_t)v7[0] > left || (size_t)v7[1] > left)
            return fail(r, "record 7: %d integer and %d real values are not possible here", v7[0], v7[1]);
        m->nint = v7[0];
        m->nrl = v7[1];
        m->ints = malloc(((size_t)m->nint + 1) * sizeof *m->ints);
        m->reals = malloc(((size_t)m->nrl + 1) * sizeof *m->reals);
        if (!m->ints || !m->reals)
            return fail_nomem(r);
        int k = 0;
        while (k < m->nint && next_token(l, &p, &t)) {
            if (!parse_i(t, &m->ints[k]))
                return fail(r, "record 7: '%.*s' is not an integer", show_len(t), t.s);
            k++;
        }
        if (next_token(l, &p, &t))
            return fail(r, "record 7: more than %d integers", m->nint);
        if (k < m->nint && (st = read_ints(r, m->nint - k, m->ints + k, "record 7")))
            return st;
    }
    if ((st = read_reals(r, (size_t)m->nrl, m->reals, "record 8")))
        return st;

    /* records 9-10 per node, until the -1 */
    size_t per = (size_t)m->ndv * (m->data_type == 5 ? 2 : 1), cap = 0;
    for (;;) {
        if (!next_line(r, &l))
            return fail(r, "file ends before the closing -1");
        if (is_delim(l))
            break;
        if (is_blank(l))
            continue;
        int node;
        if ((st = line_ints(r, l, 1, &node, "record 9 (node number)")))
            return st;
        if (m->nnodes == cap) {
            /* every value needs at least two bytes: never allocate for more nodes
             * than the rest of the file can hold */
            left = r->len - r->pos;
            size_t fit = m->nnodes + left / (2 * per);
            size_t nc = cap ? 2 * cap : 16;
            if (nc > fit)
                nc = fit;
            if (nc <= m->nnodes)
                return fail(r, "node %d: %zu values cannot fit in the %zu bytes left", node, per, left);
            int *nn = realloc(m->node, nc * sizeof *nn);
            if (!nn)
                return fail_nomem(r);
            m->node = nn;
            double *nv = realloc(m->values, nc * per * sizeof *nv);
            if (!nv)
                return fail_nomem(r);
            m->values = nv;
            cap = nc;
        }
        m->node[m->nnodes] = node;
        if ((st = read_reals(r, per, m->values + m->nnodes * per, "record 10 (node values)")))
            return st;
        m->nnodes++;
    }
    return GFST_OK;
}

/* ---- datasets 15 and 2411 ---- */

static int nodes_grow(reader *r, gfst_uff_nodes *nd, size_t *cap)
{
    if (nd->n < *cap)
        return GFST_OK;
    size_t nc = *cap ? 2 * *cap : 64;
    int **iv[4] = {&nd->label, &nd->def_cs, &nd->disp_cs, &nd->color};
    for (int k = 0; k < 4; k++) {
        int *p = realloc(*iv[k], nc * sizeof *p);
        if (!p)
            return fail_nomem(r);
        *iv[k] = p;
    }
    double *x = realloc(nd->xyz, 3 * nc * sizeof *x);
    if (!x)
        return fail_nomem(r);
    nd->xyz = x;
    *cap = nc;
    return GFST_OK;
}

static int read_nodes(reader *r, gfst_uff_dataset *d)
{
    gfst_uff_nodes *nd = d->nodes;
    size_t cap = 0;
    span l;
    int st;
    for (;;) {
        if (!next_line(r, &l))
            return fail(r, "file ends before the closing -1");
        if (is_delim(l))
            return GFST_OK;
        if (is_blank(l))
            continue;
        if ((st = nodes_grow(r, nd, &cap)))
            return st;
        size_t i = nd->n, p = 0;
        int iv[4];
        span t;
        for (int k = 0; k < 4; k++)
            if (!next_token(l, &p, &t) || !parse_i(t, &iv[k]))
                return fail(r, "node record: expected 4 integers (label, coordinate systems, colour)");
        nd->label[i] = iv[0];
        nd->def_cs[i] = iv[1];
        nd->disp_cs[i] = iv[2];
        nd->color[i] = iv[3];
        if (d->type == 15) {
            /* Format(4I10,1P3E13.5): coordinates on the same line */
            for (int k = 0; k < 3; k++)
                if (!next_token(l, &p, &t) || !parse_real(t, &nd->xyz[3 * i + k]))
                    return fail(r, "node %d: expected 3 coordinates", iv[0]);
            if (next_token(l, &p, &t))
                return fail(r, "node %d: more than 7 values", iv[0]);
        } else {
            if (next_token(l, &p, &t))
                return fail(r, "node %d: more than 4 integers in record 1", iv[0]);
            if ((st = read_reals(r, 3, &nd->xyz[3 * i], "node coordinates")))
                return st;
        }
        nd->n++;
    }
}

/* ---- dataset 164 ---- */

static int read164(reader *r, gfst_uff_dataset *d)
{
    gfst_uff_units *u = d->units;
    span l;
    int st;
    /* record 1: Format(I10,20A1,I10) */
    if ((st = need_line(r, &l, "record 1")))
        return st;
    int utf8 = valid_utf8(l);
    span desc = column(l, utf8, 10, 20);
    if (!col_int(l, utf8, 0, 10, &u->units_code) || !col_int(l, utf8, 30, 10, &u->temp_mode) ||
        trim(column(l, utf8, 40, (size_t)-1 / 2)).n != 0) {
        /* shifted columns: code, one-word description, mode */
        size_t p = 0;
        span w[3];
        int nw = 0;
        while (nw < 3 && next_word(l, &p, &w[nw]))
            nw++;
        if (nw < 1 || !parse_i(w[0], &u->units_code) || (nw == 3 && !parse_i(w[2], &u->temp_mode)) ||
            next_word(l, &p, &w[0]))
            return fail(r, "record 1: expected units code, description and temperature mode");
        desc = nw > 1 ? w[1] : (span){l.s, 0};
        if (nw < 3)
            u->temp_mode = 0;
    }
    copy_text(u->units_description, desc.s, desc.n);
    double v[4];
    if ((st = read_reals(r, 4, v, "records 2-3 (unit factors)")))
        return st;
    u->length = v[0];
    u->force = v[1];
    u->temp = v[2];
    u->temp_offset = v[3];
    return expect_end(r);
}

/* ---- other datasets ---- */

static int read_raw(reader *r, gfst_uff_dataset *d)
{
    gfst_uff_raw *w = d->raw;
    size_t cap = 0;
    span l;
    for (;;) {
        if (!next_line(r, &l))
            return fail(r, "file ends before the closing -1");
        if (is_delim(l))
            return GFST_OK;
        if (w->nlines == cap) {
            size_t nc = cap ? 2 * cap : 32;
            char **p = realloc(w->lines, nc * sizeof *p);
            if (!p)
                return fail_nomem(r);
            w->lines = p;
            cap = nc;
        }
        char *s = malloc(l.n + 1);
        if (!s)
            return fail_nomem(r);
        for (size_t i = 0; i < l.n; i++)
            s[i] = l.s[i] == '\0' ? ' ' : l.s[i];
        s[l.n] = '\0';
        size_t n = l.n;
        while (n > 0 && is_space(s[n - 1]))
            s[--n] = '\0';
        w->lines[w->nlines++] = s;
    }
}

static int skip_binary(reader *r, const bin_hdr *h)
{
    span l;
    for (long long k = 0; k < h->n_ascii; k++)
        if (!next_line(r, &l))
            return fail(r, "file ends in the ASCII header of a binary dataset");
    size_t left = r->len - r->pos;
    if ((unsigned long long)h->n_bytes > left)
        return fail(r, "binary data: header gives %lld bytes, only %zu are left", h->n_bytes, left);
    for (size_t i = 0; i < (size_t)h->n_bytes; i++)
        if (r->buf[r->pos + i] == '\n')
            r->line++;
    r->pos += (size_t)h->n_bytes;
    return expect_end(r);
}

/* ---- file ---- */

gfst_status gfst_uff_parse(const char *buf, size_t len, const char *name, unsigned flags,
                           gfst_uff_file *out, gfst_err *err)
{
    if (!out)
        return gfst_fail(err, GFST_EARG, "out", "out must not be NULL");
    out->n = 0;
    out->ds = NULL;
    if (!buf && len > 0)
        return gfst_fail(err, GFST_EARG, "buf", "buf must not be NULL");
    reader r = {buf, len, 0, 0, name ? name : "(buffer)", flags, 0, 0, err};
    span l;
    int st = GFST_OK;
    int have_start = 0;
    while (st == GFST_OK) {
        if (!have_start) {
            if (!next_line(&r, &l))
                break;
            if (is_blank(l))
                continue;
            if (!is_delim(l)) {
                st = fail(&r, "expected -1 at the start of a dataset, found '%.*s'",
                          show_len(trim(l)), trim(l).s);
                break;
            }
        }
        have_start = 0;
        long start = r.line;
        if (!next_line(&r, &l)) {
            st = fail(&r, "file ends after a -1 (no dataset number)");
            break;
        }
        if (is_delim(l)) {
            /* an empty pair "-1 -1" or a stray delimiter: this one opens the next */
            have_start = 1;
            continue;
        }
        /* dataset number, "b" for binary */
        size_t p = 0;
        while (p < l.n && is_space(l.s[p]))
            p++;
        size_t q = p;
        while (q < l.n && l.s[q] >= '0' && l.s[q] <= '9' && q - p < 9)
            q++;
        int type = 0;
        for (size_t i = p; i < q; i++)
            type = 10 * type + (l.s[i] - '0');
        int binary = q < l.n && (l.s[q] == 'b' || l.s[q] == 'B');
        if (q == p || (q < l.n && !binary && !is_space(l.s[q]))) {
            st = fail(&r, "'%.*s' is not a dataset number", show_len(trim(l)), trim(l).s);
            break;
        }
        size_t rest = binary ? q + 1 : q;
        r.type = type;
        r.start = start;
        bin_hdr bh = {0, 0, 0, 0};
        if (binary && (st = binary_header(&r, l, rest, &bh)))
            break;
        if (binary && type != 58) {
            st = skip_binary(&r, &bh);
            r.type = 0;
            continue;
        }
        gfst_uff_dataset *d = gfst_uff_append(out, type);
        if (!d) {
            st = fail_nomem(&r);
            break;
        }
        d->line = start;
        switch (type) {
        case 58:
            st = read58(&r, d, binary, &bh);
            break;
        case 55:
            st = read55(&r, d);
            break;
        case 15:
        case 2411:
            st = read_nodes(&r, d);
            break;
        case 164:
            st = read164(&r, d);
            break;
        default:
            st = read_raw(&r, d);
            break;
        }
        r.type = 0;
    }
    if (st != GFST_OK)
        gfst_uff_free(out);
    return st;
}

gfst_status gfst_uff_read(const char *path, unsigned flags, gfst_uff_file *out, gfst_err *err)
{
    if (!out)
        return gfst_fail(err, GFST_EARG, "out", "out must not be NULL");
    out->n = 0;
    out->ds = NULL;
    if (!path)
        return gfst_fail(err, GFST_EARG, "path", "path must not be NULL");
    FILE *fp = fopen(path, "rb");
    if (!fp)
        return gfst_fail(err, GFST_EIO, "file", "cannot open '%s': %s", path, strerror(errno));
    char *buf = NULL;
    size_t n = 0, cap = 0;
    int st = GFST_OK;
    for (;;) {
        if (n == cap) {
            size_t nc = cap ? 2 * cap : 65536;
            char *b = realloc(buf, nc);
            if (!b) {
                st = gfst_fail(err, GFST_ENOMEM, "file", "out of memory reading '%s'", path);
                break;
            }
            buf = b;
            cap = nc;
        }
        size_t got = fread(buf + n, 1, cap - n, fp);
        n += got;
        if (got == 0) {
            if (ferror(fp))
                st = gfst_fail(err, GFST_EIO, "file", "error reading '%s'", path);
            break;
        }
    }
    fclose(fp);
    if (st == GFST_OK)
        st = gfst_uff_parse(buf, n, path, flags, out, err);
    free(buf);
    return st;
}
