/* Entry checks of the public API's required pointers: GFST_NONNULL(err, A, B, ...)
 * returns GFST_EARG naming the first NULL one ("gfst_ctrl_tf_eval: H must not be NULL").
 * A pointer to an empty array may be NULL (the MEX gateways pass NULL for empty matrices):
 * GFST_NONNULL_IF(n > 0, err, ...) for those. */
#ifndef GFST_NONNULL_INTERNAL_H
#define GFST_NONNULL_INTERNAL_H

#include "gfst/status.h"

/* names: the arguments' names as written, comma-separated; p: their n values. */
gfst_status gfst_nonnull_check(gfst_err *err, const char *fn, const char *names, const void *const *p, int n);

#define GFST_NONNULL(err, ...)                                                                        \
    do {                                                                                              \
        const void *const gfst_ptrs_[] = {__VA_ARGS__};                                               \
        gfst_status gfst_rc_ = gfst_nonnull_check((err), __func__, #__VA_ARGS__, gfst_ptrs_,          \
                                                  (int)(sizeof gfst_ptrs_ / sizeof gfst_ptrs_[0]));   \
        if (gfst_rc_)                                                                                 \
            return gfst_rc_;                                                                          \
    } while (0)

/* The same when cond holds (the arrays are not empty: an empty array may be NULL). */
#define GFST_NONNULL_IF(cond, err, ...)                                                               \
    do {                                                                                              \
        if (cond)                                                                                     \
            GFST_NONNULL(err, __VA_ARGS__);                                                           \
    } while (0)

#endif
