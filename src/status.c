#include "gfst/status.h"
#include "nonnull_internal.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const char *const status_text[GFST_NSTATUS] = {
    [GFST_OK] = "success",
    [GFST_EARG] = "bad argument value",
    [GFST_ESIZE] = "dimensions do not agree",
    [GFST_ENONFINITE] = "NaN or Inf in the data",
    [GFST_ENOTSYM] = "matrix is not symmetric",
    [GFST_ENOTPD] = "matrix is not positive definite",
    [GFST_ESINGULAR] = "matrix is singular",
    [GFST_ENOMEM] = "out of memory",
    [GFST_ELAPACK] = "LAPACK failure",
    [GFST_ENOCONV] = "iteration did not converge",
    [GFST_EIO] = "file input/output failed",
    [GFST_EPARSE] = "malformed input",
    [GFST_ELOOP] = "algebraic loop",
    [GFST_ENOTFOUND] = "not found",
    [GFST_ESTATE] = "call out of order",
    [GFST_EUNSUP] = "unsupported case",
};

static const char *const status_id[GFST_NSTATUS] = {
    [GFST_OK] = "gfst:ok",
    [GFST_EARG] = "gfst:badValue",
    [GFST_ESIZE] = "gfst:badSize",
    [GFST_ENONFINITE] = "gfst:notFinite",
    [GFST_ENOTSYM] = "gfst:notSymmetric",
    [GFST_ENOTPD] = "gfst:notPositiveDefinite",
    [GFST_ESINGULAR] = "gfst:singular",
    [GFST_ENOMEM] = "gfst:outOfMemory",
    [GFST_ELAPACK] = "gfst:lapack",
    [GFST_ENOCONV] = "gfst:noConvergence",
    [GFST_EIO] = "gfst:io",
    [GFST_EPARSE] = "gfst:parse",
    [GFST_ELOOP] = "gfst:algebraicLoop",
    [GFST_ENOTFOUND] = "gfst:notFound",
    [GFST_ESTATE] = "gfst:badState",
    [GFST_EUNSUP] = "gfst:unsupported",
};

const char *gfst_strerror(int code)
{
    if (code < 0 || code >= GFST_NSTATUS)
        return "unknown gfst status";
    return status_text[code];
}

const char *gfst_error_id(int code)
{
    if (code < 0 || code >= GFST_NSTATUS)
        return "gfst:unknown";
    return status_id[code];
}

gfst_status gfst_fail(gfst_err *e, int code, const char *arg, const char *fmt, ...)
{
    if (!e)
        return code;
    e->code = code;
    snprintf(e->arg, sizeof e->arg, "%s", arg ? arg : "");
    if (fmt) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(e->msg, sizeof e->msg, fmt, ap);
        va_end(ap);
    } else {
        snprintf(e->msg, sizeof e->msg, "%s", gfst_strerror(code));
    }
    return code;
}

void gfst_err_clear(gfst_err *e)
{
    if (!e)
        return;
    e->code = GFST_OK;
    e->arg[0] = '\0';
    e->msg[0] = '\0';
}

gfst_status gfst_nonnull_check(gfst_err *err, const char *fn, const char *names, const void *const *p, int n)
{
    for (int i = 0; i < n; i++) {
        if (p[i])
            continue;
        /* the i-th name of "A, B, C" */
        const char *s = names;
        for (int j = 0; j < i && s; j++) {
            s = strchr(s, ',');
            s = s ? s + 1 : NULL;
        }
        while (s && *s == ' ')
            s++;
        int len = s ? (int)strcspn(s, ", ") : 0;
        char arg[48];
        snprintf(arg, sizeof arg, "%.*s", len, s ? s : "");
        return gfst_fail(err, GFST_EARG, arg, "%s: %s must not be NULL (a pointer to its data is needed)", fn, arg);
    }
    return GFST_OK;
}
