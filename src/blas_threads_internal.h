/* OpenBLAS's worker threads do not pay for small matrices, and once woken they
 * spin for ~0.1 s, charged to whatever runs next: code that makes many small
 * BLAS/LAPACK calls runs them on one thread and restores the caller's count.
 * Weak symbols: with another BLAS the functions are absent and nothing changes. */
#ifndef GFST_BLAS_THREADS_INTERNAL_H
#define GFST_BLAS_THREADS_INTERNAL_H

int openblas_get_num_threads(void);
void openblas_set_num_threads(int num_threads);
#pragma weak openblas_get_num_threads
#pragma weak openblas_set_num_threads

/* One BLAS thread from here on; returns the count to give gfst_blas_threads_restore. */
static inline int gfst_blas_threads_one(void)
{
    int n = openblas_get_num_threads && openblas_set_num_threads ? openblas_get_num_threads() : 1;
    if (n > 1)
        openblas_set_num_threads(1);
    return n;
}

static inline void gfst_blas_threads_restore(int n)
{
    if (n > 1)
        openblas_set_num_threads(n);
}

#endif
