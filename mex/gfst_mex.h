/* Shared argument checks and conversions for the gfst MEX gateways.
 * Only the MEX API common to Octave and MATLAB (R2018a interleaved complex).
 * Every check raises an error "gfst:..." naming the function and argument. */
#ifndef GFST_MEX_H
#define GFST_MEX_H

#include <complex.h>
#include <stddef.h>

#include "mex.h"
#include "gfst/status.h"

/* Any size. */
#define GFST_ANY ((size_t)-1)

/* Raise the error recorded in e, as id gfst_error_id(e->code). */
void gfst_mex_raise(const char *fn, const gfst_err *e);

/* Raise an error with the given id and printf-like message prefixed by fn. */
void gfst_mex_error(const char *fn, const char *id, const char *fmt, ...);

/* Check the number of inputs and outputs. */
void gfst_mex_nargs(const char *fn, int nrhs, int nmin, int nmax, int nlhs, int nlhs_max);

/* A real, full, double, finite matrix of rows x cols (GFST_ANY for either).
 * Returns its data (column-major); NULL for an empty matrix. */
const double *gfst_mex_real(const char *fn, const mxArray *a, const char *name,
                            size_t rows, size_t cols);

/* As gfst_mex_real, but NaN and Inf are allowed. */
const double *gfst_mex_real_any(const char *fn, const mxArray *a, const char *name,
                                size_t rows, size_t cols);

/* A real finite scalar. */
double gfst_mex_scalar(const char *fn, const mxArray *a, const char *name);

/* A double matrix, real or complex, copied into a new mxMalloc'ed complex buffer. */
double complex *gfst_mex_complex_copy(const char *fn, const mxArray *a, const char *name,
                                      size_t rows, size_t cols);

/* A field of a struct (scalar struct), raising if missing. */
const mxArray *gfst_mex_field(const char *fn, const mxArray *s, const char *sname,
                              const char *field);

/* The field, or NULL if the struct has no such field. */
const mxArray *gfst_mex_field_opt(const mxArray *s, const char *field);

/* Options passed as a struct read by field name (the gateways' convention: never by
 * position). s may be [] or a 1 x 1 struct; a missing field gives dflt.
 *   gfst_mex_opts_known: raise gfst:badValue on a field not in the NULL-terminated names
 *   gfst_mex_opt_real:   a real finite scalar
 *   gfst_mex_opt_int:    an integer in [lo, hi]
 *   gfst_mex_opt_bool:   a logical or real 0/1 scalar
 * Each error names the function and the option. */
void gfst_mex_opts_known(const char *fn, const mxArray *s, const char *const *names);
double gfst_mex_opt_real(const char *fn, const mxArray *s, const char *field, double dflt);
long gfst_mex_opt_int(const char *fn, const mxArray *s, const char *field, long dflt, long lo,
                      long hi);
int gfst_mex_opt_bool(const char *fn, const mxArray *s, const char *field, int dflt);

/* A string argument (a row of characters, no NUL, fewer than n) into buf (size n),
 * raising gfst:badType / gfst:badValue naming it otherwise. */
void gfst_mex_string(const char *fn, const mxArray *a, const char *name, char *buf, size_t n);

/* The same without raising (for callers that free before raising): GFST_MEX_STR_OK,
 * or why it is refused. */
enum { GFST_MEX_STR_OK = 0, GFST_MEX_STR_TYPE, GFST_MEX_STR_LONG, GFST_MEX_STR_NUL };
int gfst_mex_string_get(const mxArray *a, char *buf, size_t n);

/* A string of any length in mxMalloc'ed memory (freed with the call), refused as above. */
char *gfst_mex_string_dup(const char *fn, const mxArray *a, const char *name);

/* New real matrix / complex array (zero-filled), and a pointer to its data.
 * Always create complex outputs with these: Octave 7.3's mxCreate*(..., mxCOMPLEX)
 * under -R2018a allocates half the memory an interleaved complex array needs. */
mxArray *gfst_mex_new_real(size_t rows, size_t cols, double **data);
mxArray *gfst_mex_new_complex(size_t ndims, const size_t *dims, double complex **data);
mxArray *gfst_mex_new_complex3(size_t d1, size_t d2, size_t d3, double complex **data);

/* mxMalloc that raises gfst:outOfMemory instead of returning NULL. */
void *gfst_mex_alloc(const char *fn, size_t bytes);

/* Hand the n outputs out[] (NULL allowed) to plhs, which holds max(nlhs, 1) slots, and free
 * the rest. */
void gfst_mex_outputs(int nlhs, mxArray *plhs[], mxArray **out, int n);

/* A gfst_progress_fn for the C library: feval(ctx, done), ctx a function handle; an error
 * in it is trapped and dropped (it must not jump out of the C call). */
void gfst_mex_progress(void *ctx, int done, int total);

/* An option holding a function handle (for gfst_mex_progress), NULL when missing or [];
 * raises gfst:badType naming the option otherwise. */
const mxArray *gfst_mex_opt_handle(const char *fn, const mxArray *s, const char *field);

#endif
