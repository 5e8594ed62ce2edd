/* gfst status codes and the error record filled by library calls. */
#ifndef GFST_STATUS_H
#define GFST_STATUS_H

/* The complex type of the API: double complex in C; in C++, std::complex<double>, which
 * has the same layout (an array of two doubles, real then imaginary: C11 6.2.5p13,
 * C++11 [complex.numbers]p4), so the headers compile and link from C++. */
#ifdef __cplusplus
#include <complex>
typedef std::complex<double> gfst_complex;
#else
#include <complex.h>
typedef double _Complex gfst_complex;
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Every gfst function returns one of these (0 on success). */
typedef enum gfst_status {
    GFST_OK = 0,
    GFST_EARG,        /* an argument has a bad value (negative, out of range, ...) */
    GFST_ESIZE,       /* dimensions do not agree */
    GFST_ENONFINITE,  /* NaN or Inf in the data */
    GFST_ENOTSYM,     /* a matrix that must be symmetric is not */
    GFST_ENOTPD,      /* a matrix that must be positive definite is not */
    GFST_ESINGULAR,   /* a matrix to be solved with is singular */
    GFST_ENOMEM,      /* allocation failed */
    GFST_ELAPACK,     /* LAPACK reported a failure */
    GFST_ENOCONV,     /* an iteration did not converge */
    GFST_EIO,         /* a file could not be read or written */
    GFST_EPARSE,      /* a file or string is malformed */
    GFST_ELOOP,       /* an algebraic loop in a block diagram */
    GFST_ENOTFOUND,   /* a name or item does not exist */
    GFST_ESTATE,      /* a call made in the wrong order */
    GFST_EUNSUP,      /* a case the library does not handle */
    GFST_NSTATUS
} gfst_status;

/* Short text for a status code; never NULL. */
const char *gfst_strerror(int code);

/* Octave/MATLAB error identifier for a code, e.g. "gfst:badSize". */
const char *gfst_error_id(int code);

/* Detailed error: which argument and why.  Callers own it (no global state);
 * any function taking a gfst_err * accepts NULL. */
typedef struct gfst_err {
    gfst_status code;
    char arg[48];   /* the argument or item at fault ("M", "exc", "block 'ctl'") */
    char msg[320];  /* a full sentence for the user */
} gfst_err;

/* Record an error and return its code.  fmt is printf-like; it writes only into e. */
gfst_status gfst_fail(gfst_err *e, int code, const char *arg, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Clear an error record. */
void gfst_err_clear(gfst_err *e);

/* Progress of long work: called with its context after each unit (done of total). */
typedef void (*gfst_progress_fn)(void *ctx, int done, int total);

#ifdef __cplusplus
}
#endif
#endif
