/* A bump allocator for one call's workspace: every array of a workspace is laid out by one
 * function that is run twice, first to measure (base NULL) and then to place, so that each
 * array's size and place is written once.
 *
 *   static void layout(ws *w, gfst_bump *b) { w->x = gfst_bump_take(b, n, sizeof *w->x); ... }
 *   gfst_bump b = {0};   layout(&w, &b);                  measure: b.used bytes
 *   if (gfst_bump_open(&b)) fail;   layout(&w, &b);         place
 *   ...   gfst_bump_close(&b);
 *
 * Blocks are aligned to 64 bytes (a cache line; also enough for any SIMD type). A size that
 * overflows size_t saturates b->used at SIZE_MAX, so gfst_bump_open refuses it. */
#ifndef GFST_BUMP_INTERNAL_H
#define GFST_BUMP_INTERNAL_H

#include <stdint.h>
#include <stdlib.h>

enum { GFST_BUMP_ALIGN = 64 };

typedef struct gfst_bump {
    unsigned char *base; /* NULL while measuring */
    size_t cap;          /* bytes at base */
    size_t used;         /* bytes taken so far (the size needed, after a measuring pass) */
} gfst_bump;

/* n elements of elsize bytes; NULL while measuring (or for n == 0 the block's address). */
static inline void *gfst_bump_take(gfst_bump *b, size_t n, size_t elsize)
{
    if (b->used > SIZE_MAX - (GFST_BUMP_ALIGN - 1)) {
        b->used = SIZE_MAX;
        return NULL;
    }
    size_t off = (b->used + (GFST_BUMP_ALIGN - 1)) & ~(size_t)(GFST_BUMP_ALIGN - 1);
    if (elsize != 0 && n > (SIZE_MAX - off) / elsize) {
        b->used = SIZE_MAX;
        return NULL;
    }
    b->used = off + n * elsize;
    if (b->base == NULL || b->used > b->cap)
        return NULL;
    return b->base + off;
}

/* After the measuring pass: allocate b->used bytes and rewind for the placing pass.
 * Returns 0, or -1 when the size overflowed or malloc failed (b is then empty). */
static inline int gfst_bump_open(gfst_bump *b)
{
    size_t need = b->used;
    b->base = NULL;
    b->cap = 0;
    b->used = 0;
    if (need == SIZE_MAX)
        return -1;
    if (need == 0)
        return 0;
    void *p = NULL;
    if (posix_memalign(&p, GFST_BUMP_ALIGN, need) != 0)
        return -1;
    b->base = p;
    b->cap = need;
    return 0;
}

static inline void gfst_bump_close(gfst_bump *b)
{
    free(b->base);
    b->base = NULL;
    b->cap = 0;
    b->used = 0;
}

#endif
