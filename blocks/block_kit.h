/* The block kit: what every block type is written with (not a public header).
 *
 * blocks/ has three layers; a file includes and calls only its own layer and
 * those below it, and scripts/include_graph.sh (make check-layers, run by
 * make check) fails on an edge upwards or on any cycle:
 *   1. kit     block_kit.h, block_kit.c: parameters, ports, errors, products
 *              (gfst_block_param*, gfst_block_ports, gfst_block_fail,
 *              gfst_matvec) and the configure helpers below.  Includes only
 *              the gfst/ headers and src/ helpers.
 *   2. types   lib_*.c (the built-in block types, each a gfst_block_type
 *              table) and registry.c (the one list of them, with their help,
 *              and the only file that names them).  Include block_kit.h, never
 *              engine_internal.h: a type sees a gfst_block, not the engine.
 *   3. engine  engine_internal.h, engine.c (build, compile, run), algebraic.c
 *              (algebraic loops), assemble.c (Jacobians closed over the
 *              wiring), fuse.c (fused stages), linearize.c.  Name no type:
 *              types come from the registry (gfst_block_type_find) or the
 *              diagram's own list, a logger is any type with a records hook.
 * A new block type is its table in a lib_*.c, its lines in registry.c (the
 * declaration and the entry with its help) and its tests. */
#ifndef GFST_BLOCKS_BLOCK_KIT_H
#define GFST_BLOCKS_BLOCK_KIT_H

#include <stddef.h>

#include "gfst/blocks.h"

/* y = A x (+ y when add), A r x c column-major (leading dimension lda): loops
 * over four columns at a time (AVX2 clone where the CPU has it), at every size:
 * it runs inside simulation steps, where a (threaded) BLAS call must not. */
void gfst_matvec(int r, int c, const double *restrict A, int lda, const double *restrict x, int add,
                 double *restrict y);

/* b->data = a zeroed struct of size bytes (NULL and GFST_ENOMEM naming the block). */
void *gfst_kit_data(gfst_block *b, size_t size, gfst_err *err);

/* Name a port and set its width (GFST_INHERIT: from the connection). */
void gfst_kit_port(gfst_port *p, const char *name, int width);

/* One input "u" and one output "y" of inherited width; feedthrough as given. */
gfst_status gfst_kit_siso(gfst_block *b, int feedthrough, gfst_err *err);

/* A numeric parameter that must be given, of rows x cols (-1: any size). */
gfst_status gfst_kit_need(gfst_block *b, const char *name, int rows, int cols, const double **v,
                          int *r, int *c, gfst_err *err);
/* A numeric parameter that must be given, a vector of n entries (any orientation). */
gfst_status gfst_kit_need_vec(gfst_block *b, const char *name, int n, const double **v,
                              gfst_err *err);

/* Release the port arrays of b (gfst_block_ports allocates them). */
void gfst_kit_free_ports(gfst_block *b);

/* D = I (nu = ny), A, B, C untouched: muxes, demuxes, the hold (continuous view). */
gfst_status gfst_kit_identity_jacobian(gfst_block *b, double *A, double *B, double *C, double *D,
                                       gfst_err *err);

/* A coefficient that is zero in exact arithmetic but comes out of a computation
 * (a D = C B - ..., a closed loop) as rounding: entries of [A B] (rows rows, the
 * columns of A then those of B) with |v| <= GFST_KIT_ZERO_REL times the largest
 * |v| of their row are set to exactly 0, before feedthrough, sparsity and loops
 * are decided on them.  A row's term that small is below the rounding of the
 * row's product (eps ~ 2.2e-16 times its ~50 terms); relative to the row, not to
 * the whole matrix, because rows (states, outputs) have their own units.
 * B may be NULL (cb = 0).  Returns the number of entries set to 0. */
#define GFST_KIT_ZERO_REL 1e-14
long gfst_kit_drop_rounding(int rows, int ca, double *A, int lda, int cb, double *B, int ldb);

#endif
