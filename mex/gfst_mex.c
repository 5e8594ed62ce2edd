#include "gfst_mex.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* Raise error(id, msg) through the interpreter's own error(): unlike mexErrMsgIdAndTxt,
 * Octave then does not prefix the message with the MEX file's name, so users see
 * "gfst_sscs: ..." and not "gfst_sscs_mex: gfst_sscs: ...".  Both MATLAB and Octave
 * free the MEX function's temporary arrays when the error unwinds. */
static void raise_id(const char *id, const char *msg)
{
    const char *fields[2] = {"message", "identifier"};
    mxArray *s = mxCreateStructMatrix(1, 1, 2, fields);
    mxSetField(s, 0, "message", mxCreateString(msg));
    mxSetField(s, 0, "identifier", mxCreateString(id));
    mexCallMATLAB(0, NULL, 1, &s, "error");
    mexErrMsgIdAndTxt(id, "%s", msg); /* not reached */
}

void gfst_mex_raise(const char *fn, const gfst_err *e)
{
    const char *msg = (e && e->msg[0]) ? e->msg : gfst_strerror(e ? e->code : GFST_EARG);
    char buf[512];
    snprintf(buf, sizeof buf, "%s: %s", fn, msg);
    raise_id(gfst_error_id(e ? e->code : GFST_EARG), buf);
}

void gfst_mex_error(const char *fn, const char *id, const char *fmt, ...)
{
    char body[448], buf[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(body, sizeof body, fmt, ap);
    va_end(ap);
    snprintf(buf, sizeof buf, "%s: %s", fn, body);
    raise_id(id, buf);
}

void gfst_mex_nargs(const char *fn, int nrhs, int nmin, int nmax, int nlhs, int nlhs_max)
{
    if (nrhs < nmin || nrhs > nmax)
        gfst_mex_error(fn, "gfst:badArgCount", "takes %d to %d inputs, got %d", nmin, nmax, nrhs);
    if (nlhs > nlhs_max)
        gfst_mex_error(fn, "gfst:badArgCount", "gives at most %d outputs", nlhs_max);
}

static const double *real_matrix(const char *fn, const mxArray *a, const char *name,
                                 size_t rows, size_t cols, int finite)
{
    if (!a || !mxIsDouble(a) || mxIsComplex(a) || mxIsSparse(a))
        gfst_mex_error(fn, "gfst:badType", "%s must be a real full double matrix", name);
    if (mxGetNumberOfDimensions(a) > 2)
        gfst_mex_error(fn, "gfst:badSize", "%s must be a 2-D matrix", name);
    size_t m = mxGetM(a), n = mxGetN(a);
    if ((rows != GFST_ANY && m != rows) || (cols != GFST_ANY && n != cols)) {
        char want[64];
        if (rows != GFST_ANY && cols != GFST_ANY)
            snprintf(want, sizeof want, "%zu x %zu", rows, cols);
        else if (rows != GFST_ANY)
            snprintf(want, sizeof want, "%zu rows", rows);
        else
            snprintf(want, sizeof want, "%zu columns", cols);
        gfst_mex_error(fn, "gfst:badSize", "%s must have %s (it is %zu x %zu)", name, want, m, n);
    }
    const double *x = mxGetDoubles(a);
    if (finite)
        for (size_t i = 0; i < m * n; i++)
            if (!isfinite(x[i]))
                gfst_mex_error(fn, "gfst:notFinite", "%s has a NaN or Inf value (element %zu)",
                               name, i + 1);
    return (m != 0 && n != 0) ? x : NULL;
}

const double *gfst_mex_real(const char *fn, const mxArray *a, const char *name,
                            size_t rows, size_t cols)
{
    return real_matrix(fn, a, name, rows, cols, 1);
}

const double *gfst_mex_real_any(const char *fn, const mxArray *a, const char *name,
                                size_t rows, size_t cols)
{
    return real_matrix(fn, a, name, rows, cols, 0);
}

double gfst_mex_scalar(const char *fn, const mxArray *a, const char *name)
{
    const double *x = real_matrix(fn, a, name, 1, 1, 1);
    return x[0];
}

double complex *gfst_mex_complex_copy(const char *fn, const mxArray *a, const char *name,
                                      size_t rows, size_t cols)
{
    if (!a || !mxIsDouble(a) || mxIsSparse(a))
        gfst_mex_error(fn, "gfst:badType", "%s must be a full double array", name);
    size_t m = mxGetM(a), n = mxGetNumberOfElements(a) / (m ? m : 1);
    if ((rows != GFST_ANY && m != rows) || (cols != GFST_ANY && n != cols))
        gfst_mex_error(fn, "gfst:badSize", "%s has the wrong size (%zu x %zu)", name, m, n);
    size_t N = mxGetNumberOfElements(a);
    double complex *z = gfst_mex_alloc(fn, (N + 1) * sizeof *z);
    if (mxIsComplex(a)) {
        const mxComplexDouble *c = mxGetComplexDoubles(a);
        for (size_t i = 0; i < N; i++)
            z[i] = c[i].real + I * c[i].imag;
    } else {
        const double *r = mxGetDoubles(a);
        for (size_t i = 0; i < N; i++)
            z[i] = r[i];
    }
    for (size_t i = 0; i < N; i++)
        if (!isfinite(creal(z[i])) || !isfinite(cimag(z[i])))
            gfst_mex_error(fn, "gfst:notFinite", "%s has a NaN or Inf value (element %zu)",
                           name, i + 1);
    return z;
}

const mxArray *gfst_mex_field(const char *fn, const mxArray *s, const char *sname,
                              const char *field)
{
    if (!s || !mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
        gfst_mex_error(fn, "gfst:badType", "%s must be a scalar struct", sname);
    const mxArray *f = mxGetField(s, 0, field);
    if (!f)
        gfst_mex_error(fn, "gfst:badValue", "%s has no field '%s'", sname, field);
    return f;
}

const mxArray *gfst_mex_field_opt(const mxArray *s, const char *field)
{
    if (!s || !mxIsStruct(s) || mxGetNumberOfElements(s) < 1)
        return NULL;
    return mxGetField(s, 0, field);
}

static const mxArray *opts_field(const char *fn, const mxArray *s, const char *field)
{
    if (!s || mxIsEmpty(s))
        return NULL;
    if (!mxIsStruct(s) || mxGetNumberOfElements(s) != 1)
        gfst_mex_error(fn, "gfst:badType", "the options must be a 1 x 1 struct");
    return mxGetField(s, 0, field);
}

void gfst_mex_opts_known(const char *fn, const mxArray *s, const char *const *names)
{
    if (!s || mxIsEmpty(s))
        return;
    (void)opts_field(fn, s, "");
    int nf = mxGetNumberOfFields(s);
    for (int i = 0; i < nf; i++) {
        const char *f = mxGetFieldNameByNumber(s, i);
        int found = 0;
        for (const char *const *n = names; *n && !found; n++)
            found = strcmp(*n, f) == 0;
        if (!found)
            gfst_mex_error(fn, "gfst:badValue", "unknown option '%s'", f);
    }
}

double gfst_mex_opt_real(const char *fn, const mxArray *s, const char *field, double dflt)
{
    const mxArray *a = opts_field(fn, s, field);
    if (!a)
        return dflt;
    if (!mxIsDouble(a) || mxIsComplex(a) || mxIsSparse(a) || mxGetNumberOfElements(a) != 1 ||
        !isfinite(mxGetScalar(a)))
        gfst_mex_error(fn, "gfst:badType", "option '%s' must be a real finite scalar", field);
    return mxGetScalar(a);
}

long gfst_mex_opt_int(const char *fn, const mxArray *s, const char *field, long dflt, long lo,
                      long hi)
{
    const mxArray *a = opts_field(fn, s, field);
    if (!a)
        return dflt;
    double v = gfst_mex_opt_real(fn, s, field, 0.0);
    if (v != floor(v) || v < (double)lo || v > (double)hi)
        gfst_mex_error(fn, "gfst:badValue", "option '%s' must be an integer in [%ld, %ld]", field,
                       lo, hi);
    return (long)v;
}

int gfst_mex_opt_bool(const char *fn, const mxArray *s, const char *field, int dflt)
{
    const mxArray *a = opts_field(fn, s, field);
    if (!a)
        return dflt;
    if (mxIsLogical(a) && mxGetNumberOfElements(a) == 1)
        return mxIsLogicalScalarTrue(a) ? 1 : 0;
    double v = gfst_mex_opt_real(fn, s, field, 0.0);
    if (v != 0.0 && v != 1.0)
        gfst_mex_error(fn, "gfst:badValue", "option '%s' must be true or false", field);
    return v != 0.0;
}

int gfst_mex_string_get(const mxArray *a, char *buf, size_t n)
{
    if (!a || !mxIsChar(a) || mxGetNumberOfDimensions(a) != 2 || (mxGetM(a) > 1) ||
        (mxGetM(a) == 0 && mxGetN(a) != 0))
        return GFST_MEX_STR_TYPE;
    size_t len = mxGetNumberOfElements(a);
    if (len >= n || mxGetString(a, buf, n) != 0)
        return GFST_MEX_STR_LONG;
    /* mxGetString stops at an embedded NUL: the C side would see a shorter name */
    if (strlen(buf) != len)
        return GFST_MEX_STR_NUL;
    return GFST_MEX_STR_OK;
}

void gfst_mex_string(const char *fn, const mxArray *a, const char *name, char *buf, size_t n)
{
    switch (gfst_mex_string_get(a, buf, n)) {
    case GFST_MEX_STR_OK:
        return;
    case GFST_MEX_STR_NUL:
        gfst_mex_error(fn, "gfst:badValue", "%s must not contain a NUL character", name);
        break;
    case GFST_MEX_STR_LONG:
        gfst_mex_error(fn, "gfst:badValue", "%s must be a string of fewer than %zu characters", name, n);
        break;
    default:
        gfst_mex_error(fn, "gfst:badType", "%s must be a string (a row of characters)", name);
    }
}

char *gfst_mex_string_dup(const char *fn, const mxArray *a, const char *name)
{
    if (!a || !mxIsChar(a) || mxGetNumberOfDimensions(a) != 2 || mxGetM(a) > 1)
        gfst_mex_error(fn, "gfst:badType", "%s must be a string (a row of characters)", name);
    size_t len = mxGetNumberOfElements(a);
    char *s = gfst_mex_alloc(fn, len + 1);
    if (mxGetString(a, s, len + 1) != 0 || strlen(s) != len)
        gfst_mex_error(fn, "gfst:badValue", "%s must not contain a NUL character", name);
    return s;
}

mxArray *gfst_mex_new_real(size_t rows, size_t cols, double **data)
{
    mxArray *a = mxCreateDoubleMatrix(rows, cols, mxREAL);
    if (data)
        *data = mxGetDoubles(a);
    return a;
}

mxArray *gfst_mex_new_complex(size_t nd, const size_t *dims, double complex **data)
{
    mwSize d[8];
    size_t N = 1;
    if (nd > 8)
        gfst_mex_error("gfst", "gfst:badSize", "at most 8 dimensions");
    for (size_t i = 0; i < nd; i++) {
        d[i] = (mwSize)dims[i];
        N *= dims[i];
    }
    mxArray *a = mxCreateNumericArray((mwSize)nd, d, mxDOUBLE_CLASS, mxCOMPLEX);
    /* Octave 7.3's interleaved mxCreate*(..., mxCOMPLEX) allocates room for N doubles,
     * not N complex values: give the array a buffer of the right size (the documented
     * mxFree + mxSetComplexDoubles pattern, valid in MATLAB too). */
    mxComplexDouble *buf = mxCalloc(N ? N : 1, sizeof *buf);
    mxFree(mxGetComplexDoubles(a));
    mxSetComplexDoubles(a, buf);
    if (data)
        *data = (double complex *)buf;
    return a;
}

mxArray *gfst_mex_new_complex3(size_t d1, size_t d2, size_t d3, double complex **data)
{
    size_t dims[3] = {d1, d2, d3};
    return gfst_mex_new_complex(3, dims, data);
}

void *gfst_mex_alloc(const char *fn, size_t bytes)
{
    void *p = mxMalloc(bytes ? bytes : 1);
    if (!p)
        gfst_mex_error(fn, "gfst:outOfMemory", "cannot allocate %zu bytes", bytes);
    return p;
}

void gfst_mex_outputs(int nlhs, mxArray *plhs[], mxArray **out, int n)
{
    int nout = nlhs > 0 ? nlhs : 1;
    for (int i = 0; i < n; i++) {
        if (i < nout)
            plhs[i] = out[i];
        else if (out[i])
            mxDestroyArray(out[i]);
    }
}

void gfst_mex_progress(void *ctx, int done, int total)
{
    (void)total;
    mxArray *in[2] = {(mxArray *)ctx, mxCreateDoubleScalar(done)};
    /* trapped: an error in the progress display must not jump out of the C call, which
     * would leak its workspace; the display is cosmetic, so the error is dropped */
    mxArray *err = mexCallMATLABWithTrap(0, NULL, 2, in, "feval");
    if (err)
        mxDestroyArray(err);
    mxDestroyArray(in[1]);
}

const mxArray *gfst_mex_opt_handle(const char *fn, const mxArray *s, const char *field)
{
    const mxArray *a = opts_field(fn, s, field);
    if (!a || mxIsEmpty(a))
        return NULL;
    if (!mxIsClass(a, "function_handle"))
        gfst_mex_error(fn, "gfst:badType", "option '%s' must be a function handle or []", field);
    return a;
}
