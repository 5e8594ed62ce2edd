/* The engine's internals (layer 3 of blocks/, see block_kit.h), shared by
 * engine.c, algebraic.c, assemble.c, fuse.c and linearize.c; not a public
 * header, and never included by a block type.  The engine names no type. */
#ifndef GFST_BLOCKS_ENGINE_INTERNAL_H
#define GFST_BLOCKS_ENGINE_INTERNAL_H

#include "block_kit.h"
#include "gfst/blocks.h"

#define GFST_PORTSPEC_MAX (2 * GFST_NAME_MAX + 8)
/* Solver work vectors of nx each: DP45 needs x0 and seven stages. */
#define GFST_NWORK 8

/* A block with the engine's bookkeeping; the engine allocates every block as
 * one of these, so a gfst_block * converts back (REC). */
typedef struct gfst_block_rec {
    gfst_block b;
    int x_off, nd_off, u_off, y_off, nu_tot, ny_tot;
    int *src_blk, *src_port;     /* per input: the driving block and port */
} gfst_block_rec;

static inline gfst_block_rec *REC(const gfst_block *b)
{
    return (gfst_block_rec *)(void *)b;
}

typedef struct gfst_link {
    char from[GFST_PORTSPEC_MAX], to[GFST_PORTSPEC_MAX];
} gfst_link;

/* An algebraic loop (a strongly connected set of blocks through feedthrough
 * ports), solved at every output evaluation (blocks/algebraic.c): its blocks
 * run in an order where some inputs ("torn", values T) are read from a buffer;
 * the pass is affine in T, so one small linear solve makes it consistent. */
typedef struct gfst_alg_group {
    int nblk, first;   /* its blocks, in pass order: order[first .. first + nblk - 1] */
    int ns;            /* the outputs of its blocks ... */
    int *sig;          /* ns: ... at these offsets of d->sig */
    int nt;            /* torn signals ... */
    int *tsig;         /* nt: ... at these offsets of d->sig */
    double *sin;       /* nt: T, the torn values the blocks read */
    double *Kinv;      /* nt x nt: (I - D_T)^-1 */
    double *G;         /* ns x nt: d(outputs)/dT through the pass */
    /* a loop through a block not declared linear: Newton's method on T instead
     * (no G, Kinv), with I - dT_out/dT by forward differences of passes */
    int newton;
    double *K;         /* nt x nt, factorised in place */
    int *piv;          /* nt */
    double *Tout, *res;   /* nt each */
} gfst_alg_group;

struct gfst_diagram {
    int nblk, cap;
    gfst_block **blk;
    int nlink;
    gfst_link *links;
    int ntypes;
    const gfst_block_type **types;
    /* compiled */
    int started;
    int *order;
    double *sig, *x, *xd, *ws;
    int nsig, nx, nd, nu;
    double dt, h;
    long k, nsteps;
    gfst_sim_opts opts;
    gfst_sim_stats stats;
    int algebraic;            /* GFST_ALGEBRAIC_ERROR or _SOLVE */
    int ngrp;
    gfst_alg_group *grp;
    int *grp_of;              /* per block: its group, or -1 */
    double *ws_alg;           /* work vector of the largest group */
    int alg_fail;             /* 1 + the group whose Newton iteration failed, 0 */
    double alg_fail_t, alg_fail_res;
    int fused;                /* stages by one state space (gfst_sim_opts.fuse) */
    int fuse_nsrc, fuse_nw;
    int *fuse_src;            /* the source blocks, in execution order */
    int *fuse_w;              /* signals w that the lti blocks read from sources */
    double *fuse_M;           /* dense [A B] (nx x (nx + nw)), then z = [x; w]; or only z */
    int *fuse_rowptr, *fuse_col;   /* sparse [A B] in compressed rows (NULL: dense) */
    double *fuse_val;
    long fuse_cost[2];        /* the cost model's stage: block by block, fused */
};

/* A logger is any type that keeps records (gfst_block_type.records). */
static inline int gfst_is_logger(const gfst_block *b)
{
    return b->type->records != NULL;
}

/* Order blocks with algebraic loops as groups (Tarjan's strongly connected
 * components over feedthrough inputs); d->order, d->grp, d->grp_of. */
gfst_status gfst_alg_order(gfst_diagram *d, gfst_err *err);
/* Tear each group, order its pass, and set up its linear system (Jacobians of
 * its blocks, I - D_T inverted); torn inputs redirected to the buffer. */
gfst_status gfst_alg_setup(gfst_diagram *d, gfst_err *err);
void gfst_alg_solve(gfst_diagram *d, gfst_alg_group *g, double t);
/* GFST_ENOCONV naming the loop's blocks when a Newton iteration failed since the
 * last check (d->alg_fail), else GFST_OK. */
gfst_status gfst_alg_check(gfst_diagram *d, gfst_err *err);
void gfst_alg_free(gfst_diagram *d);

/* A signal of d->sig: offset and width. */
typedef struct gfst_point {
    int off, w;
} gfst_point;

/* The block's Jacobian by central differences of outputs and derivatives at
 * its current x and u (blocks/assemble.c); A, B, C, D as gfst_block_type.jacobian. */
gfst_status gfst_numeric_jacobian(gfst_block *b, double t, double *A, double *B, double *C,
                                  double *D, gfst_err *err);
/* The blocks' Jacobians stacked and closed over the wiring (blocks/assemble.c). */
gfst_status gfst_lin_assemble(gfst_diagram *d, double t, const unsigned char *use, int np_in,
                              const gfst_point *pin, double **A, double **B, double **Z,
                              gfst_err *err);

/* Fused stages (blocks/fuse.c): set up at start when the diagram allows it. */
gfst_status gfst_fuse_setup(gfst_diagram *d, gfst_err *err);
void gfst_fuse_stage(gfst_diagram *d, double t, int eval_src, double *dx);
void gfst_fuse_free(gfst_diagram *d);

gfst_status gfst_diagram_compile(gfst_diagram *d, double dt, long nsteps, int linearizing, gfst_err *err);
gfst_status gfst_diagram_init_states(gfst_diagram *d, gfst_err *err);
void gfst_eval_outputs(gfst_diagram *d, double t);
gfst_status gfst_resolve_port(const gfst_diagram *d, const char *spec, int want_out, int *bi, int *pi,
                              gfst_err *err);

#endif
