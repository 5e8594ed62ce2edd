/* Block-diagram engine: blocks with typed ports, ordered by direct feedthrough,
 * integrated with fixed-step RK4 or adaptive Dormand-Prince 5(4), multi-rate
 * discrete blocks, logging, and linearisation to A, B, C, D.
 *
 * Lifecycle: gfst_diagram_new, add blocks and parameters, connect, then
 * gfst_diagram_simulate (or gfst_diagram_start + gfst_diagram_step for a
 * real-time loop), read loggers, gfst_diagram_free.  All memory is sized in
 * gfst_diagram_start; a step allocates nothing.  Parameters may be changed
 * between runs (gfst_diagram_set_param); the next start re-derives the blocks.
 *
 * Execution order comes from the direct-feedthrough flag of each input port:
 * an input without feedthrough (a state-space block with D = 0, a delay)
 * does not constrain the order, so feedback through states is fine, while a
 * cycle through feedthrough ports is an algebraic loop, reported as
 * "'a.y' -> 'b.u', 'b.y' -> 'a.in2'".
 *
 * A new block type (aerodynamics, controller, shaker-structure, ...) is a
 * gfst_block_type table registered with gfst_diagram_add_type.  If it is a
 * state space underneath, its configure computes A, B, C, D from the
 * parameters (e.g. the velocity V) and calls gfst_block_ss_set, and its table
 * uses gfst_block_ss_init/outputs/derivatives/terminate/jacobian
 * (tests/c/test_blocks.c, test_user_state_space_type, is a worked example). */
#ifndef GFST_BLOCKS_H
#define GFST_BLOCKS_H

#include <stddef.h>

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define GFST_NAME_MAX 32

typedef struct gfst_block gfst_block;
typedef struct gfst_diagram gfst_diagram;

/* A named parameter: a real matrix (column-major) or a string. */
typedef struct gfst_param {
    char name[GFST_NAME_MAX];
    int rows, cols;
    double *val;   /* rows*cols values, NULL when empty or a string */
    char *str;     /* non-NULL for a string parameter */
} gfst_param;

/* A port: its name and width (GFST_INHERIT until resolved from a connection). */
#define GFST_INHERIT (-1)
typedef struct gfst_port {
    char name[GFST_NAME_MAX];
    int width;
} gfst_port;

/* A block type: a table of functions (Scicos computational-function flags).
 * configure: read parameters, declare ports (gfst_block_ports), sample time;
 *            may set nx/nd when known.  Called at every start.
 * propagate: optional; fill inherited output widths from known input widths
 *            (default: inherited outputs take the width of input 1).
 * setup:     widths are known: set nx, nd, feedthrough, allocate b->data.
 * init:      initial states at the start of a run (no allocation).
 * outputs:   y from x, xd and (for feedthrough inputs) u at time t.
 *            Discrete blocks (period > 0) are called only at their sample hits.
 * derivatives: dx (nx) of the continuous states.
 * update:    discrete update at a sample hit, or at every major step for
 *            blocks with every_step set (memory blocks, loggers).
 * terminate: release what b->data points to; the engine then frees b->data
 *            (called before every re-configure and by gfst_diagram_free).
 * jacobian:  optional A (nx x nx), B (nx x nu), C (ny x nx), D (ny x nu) at
 *            the current point, nu/ny the summed input/output widths
 *            (gfst_block_widths), arrays
 *            zeroed by the caller.  Without it the engine differentiates
 *            outputs/derivatives numerically.
 * lti:       1 when the block is linear and time-invariant (its jacobian is
 *            exact everywhere and never changes during a run): such blocks may
 *            be stepped together as one state space (gfst_sim_opts.fuse), and
 *            only such blocks may be in a solved algebraic loop.  Declared
 *            once here; tests/c/test_blocks_lti.c checks every built-in type
 *            with it against numeric differences at another point.
 * records:   optional, for a logger: the records of the current run, n samples
 *            of width w, sample k at data[k*w .. k*w+w-1], taken every
 *            decimation base steps; returns 1, or 0 before a run.  A type with
 *            it is a logger (gfst_diagram_log, the default outputs of
 *            gfst_diagram_linearise). */
typedef struct gfst_block_type {
    const char *name;
    const char *const *params;   /* NULL-terminated accepted parameter names */
    gfst_status (*configure)(gfst_block *b, gfst_err *err);
    void (*propagate)(gfst_block *b);
    gfst_status (*setup)(gfst_block *b, gfst_err *err);
    gfst_status (*init)(gfst_block *b, gfst_err *err);
    void (*outputs)(gfst_block *b, double t);
    void (*derivatives)(gfst_block *b, double t, double *dx);
    void (*update)(gfst_block *b, double t);
    void (*terminate)(gfst_block *b);
    gfst_status (*jacobian)(gfst_block *b, double *A, double *B, double *C, double *D, gfst_err *err);
    unsigned char lti;
    int (*records)(const gfst_block *b, long *n, int *w, int *decimation, const double **data);
} gfst_block_type;

/* A block instance.  Types read and write the public fields below. */
struct gfst_block {
    const gfst_block_type *type;
    char name[GFST_NAME_MAX];
    int nparam;
    gfst_param *param;
    int nin, nout;
    gfst_port *in, *out;
    unsigned char *feedthrough;  /* per input: 1 if it feeds an output directly */
    const double **u;            /* u[i]: signal driving input i */
    double **y;                  /* y[j]: output j */
    int nx;                      /* continuous states */
    double *x;
    int nd;                      /* discrete states */
    double *xd;
    double sample_time;          /* seconds, 0 = continuous */
    int period;                  /* sample time in base steps (0 = continuous) */
    int hit;                     /* 1 at a major step that is a sample hit */
    int major;                   /* 1 while outputs are computed at a major step */
    int every_step;              /* update() at every major step */
    double t0, dt;               /* start time and base step of the run */
    long nsteps;                 /* base steps in the run (loggers size from it) */
    long k;                      /* index of the current major step */
    int linearizing;             /* 1 when set up for linearisation only */
    void *data;                  /* owned by the type */
};

/* Parameter access for block types. */
const gfst_param *gfst_block_param(const gfst_block *b, const char *name);
/* Numeric parameter: values and size, or def/NULL when absent; a string parameter fails. */
gfst_status gfst_block_param_num(const gfst_block *b, const char *name, int *rows, int *cols,
                                 const double **val, gfst_err *err);
/* Scalar parameter with a default. */
gfst_status gfst_block_param_scalar(const gfst_block *b, const char *name, double def, double *v,
                                    gfst_err *err);
/* Summed widths of the inputs and of the outputs (known from setup on). */
void gfst_block_widths(const gfst_block *b, int *nu, int *ny);
/* Declare nin inputs and nout outputs (names in1.., out1.., widths inherited). */
gfst_status gfst_block_ports(gfst_block *b, int nin, int nout, gfst_err *err);
/* Error naming the block (and optional parameter). */
gfst_status gfst_block_fail(const gfst_block *b, gfst_err *err, int code, const char *param,
                            const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 5, 6)))
#endif
    ;

/* ---- State-space core, shared by every block that is x' = A x + B u,
 * y = C x + D u underneath (state space, transfer functions, and the aerodynamic,
 * controller and shaker-structure blocks of later modules).  A type whose
 * matrices depend on parameters (e.g. velocity V) computes them in configure and
 * calls gfst_block_ss_set; its table then uses the gfst_block_ss_* functions. */
/* Sets the ports (input "u" of width nu, output "y" of width ny), nx (or nd
 * when discrete) and the feedthrough (D != 0).  Matrices are copied; an entry
 * of at most 1e-14 times the largest of its row of [A B; C D] is rounding of a
 * zero and is taken as 0 (for the feedthrough, the sparsity and the products). The state
 * and input arrays are cached at init, so types must not move b->u during a run. */
gfst_status gfst_block_ss_set(gfst_block *b, int nx, int nu, int ny, const double *A,
                              const double *B, const double *C, const double *D,
                              const double *x0, int discrete, gfst_err *err);
gfst_status gfst_block_ss_init(gfst_block *b, gfst_err *err);
void gfst_block_ss_outputs(gfst_block *b, double t);
void gfst_block_ss_derivatives(gfst_block *b, double t, double *dx);
void gfst_block_ss_update(gfst_block *b, double t);
void gfst_block_ss_terminate(gfst_block *b);
gfst_status gfst_block_ss_jacobian(gfst_block *b, double *A, double *B, double *C, double *D,
                                   gfst_err *err);

/* Realise a SISO rational function in observable canonical form.  num, den:
 * descending powers of s (a filter()-style discrete pair padded on the right to
 * one length is the same array in powers of z).  Leading zeros are dropped; the
 * order n (<= max(nnum, nden) - 1) is returned in *order, and A (n x n), B (n x 1),
 * C (1 x n), D (1 x 1) are written with leading dimension n. */
gfst_status gfst_block_tf_realise(int nnum, const double *num, int nden, const double *den, int *order,
                            double *A, double *B, double *C, double *D, gfst_err *err);

/* The built-in block types, looked up by name (NULL if unknown). */
const gfst_block_type *gfst_block_type_find(const char *name);
/* The i-th built-in type (0-based; NULL past the last) and its line of help. */
const gfst_block_type *gfst_block_type_at(int i, const char **help);

/* ---- Diagram */
gfst_diagram *gfst_diagram_new(void);
void gfst_diagram_free(gfst_diagram *d);

/* Register a block type for this diagram (the pointer must outlive it). */
gfst_status gfst_diagram_add_type(gfst_diagram *d, const gfst_block_type *type, gfst_err *err);

/* Add a block; names are identifiers, unique in the diagram. */
gfst_status gfst_diagram_add_block(gfst_diagram *d, const char *name, const char *type, gfst_err *err);

/* Set (or replace) a parameter; allowed between runs. */
gfst_status gfst_diagram_set_param(gfst_diagram *d, const char *block, const char *param, int rows,
                                   int cols, const double *val, gfst_err *err);
gfst_status gfst_diagram_set_param_str(gfst_diagram *d, const char *block, const char *param,
                                       const char *str, gfst_err *err);

/* Check a block's parameters alone (its configure step, no connections needed). */
gfst_status gfst_diagram_check_block(gfst_diagram *d, const char *block, gfst_err *err);

/* Connect "blk.port" to "blk.port"; a port by name or 1-based number, "blk" = port 1. */
gfst_status gfst_diagram_connect(gfst_diagram *d, const char *from, const char *to, gfst_err *err);

/* Algebraic loops (cycles through feedthrough ports): an error naming the loop
 * (the default), or solved at every output evaluation: exactly when every block
 * in the loop is declared linear (.lti): one linear system I - D, factorised at
 * start; otherwise by Newton's method on the torn signals (I - dT_out/dT by
 * differences, to 1e-12 relative, at most 50 iterations, warm-started from the
 * last solution; gfst_sim_stats.newton_*), a run stopping with GFST_ENOCONV
 * naming the loop's blocks where it does not converge.  Discrete blocks cannot
 * be in a solved loop.  No allocation in a step either way. */
enum { GFST_ALGEBRAIC_ERROR = 0, GFST_ALGEBRAIC_SOLVE = 1 };
gfst_status gfst_diagram_set_algebraic(gfst_diagram *d, int mode, gfst_err *err);

enum { GFST_SOLVER_RK4 = 0, GFST_SOLVER_DP45 = 1 };

typedef struct gfst_sim_opts {
    int solver;
    double rtol, atol;   /* DP45 tolerances */
    double hmin;         /* DP45 smallest step (fails below it) */
    double t0;
    long maxsteps;       /* DP45 steps (accepted + rejected) per run; <= 0: 1e6 */
    /* When every block is a source (no states, inputs only from sources), a
     * logger, or linear time-invariant (lti), the solver's stages can evaluate
     * the sources and one closed-loop x' = A x + B w, assembled at start from the
     * blocks' Jacobians (algebraic loops solved); outputs and logging at the
     * major steps stay block by block.  The same solution to rounding.
     * GFST_FUSE_AUTO (default): fuse when the cost model says it pays (the
     * products per stage of the fused [A B], stored sparse or dense, against
     * those of the blocks and their algebraic loops; blocks/fuse.c);
     * GFST_FUSE_ON: whenever the diagram allows it; GFST_FUSE_OFF: never. */
    int fuse;
    /* gfst_diagram_simulate only (NULL: none): progress(progress_ctx, done, total)
     * in base steps, at most 101 times a run, between steps (never inside one),
     * done increasing and done == total at the end. */
    gfst_progress_fn progress;
    void *progress_ctx;
} gfst_sim_opts;

enum { GFST_FUSE_OFF = 0, GFST_FUSE_ON = 1, GFST_FUSE_AUTO = 2 };

void gfst_sim_opts_default(gfst_sim_opts *o);

/* Compile (ports, widths, order, loops) and size all memory for a run of
 * nsteps base steps of dt; set initial states and compute the outputs at t0. */
gfst_status gfst_diagram_start(gfst_diagram *d, double dt, long nsteps, const gfst_sim_opts *opts,
                               gfst_err *err);
/* One base step: integrate to t + dt, then outputs, logging and discrete
 * updates at the new time.  Allocates nothing. */
gfst_status gfst_diagram_step(gfst_diagram *d, gfst_err *err);
/* start + nsteps = round((tfinal - t0) / dt) steps, reporting opts->progress. */
gfst_status gfst_diagram_simulate(gfst_diagram *d, double tfinal, double dt, const gfst_sim_opts *opts,
                                  gfst_err *err);

/* Current time and step count of the run. */
double gfst_diagram_time(const gfst_diagram *d);

typedef struct gfst_sim_stats {
    long steps, rejected, rhs_evals;
    int fused;   /* 1 when the run's stages were fused (gfst_sim_opts.fuse) */
    /* the cost model's estimates of one stage, in multiply-adds (0 when the
     * diagram cannot be fused or fuse is GFST_FUSE_OFF) */
    long cost_blocks, cost_fused;
    /* algebraic loops through nonlinear blocks (Newton's method): the
     * iterations of the run, and the most that one solve took */
    long newton_iterations;
    int newton_max;
} gfst_sim_stats;
void gfst_diagram_stats(const gfst_diagram *d, gfst_sim_stats *s);

/* Number of blocks and the i-th block (0-based), for enumerating loggers. */
int gfst_diagram_nblocks(const gfst_diagram *d);
const gfst_block *gfst_diagram_block(const gfst_diagram *d, int i);
/* Records of a logger: n samples of width w, sample k at data[k*w .. k*w+w-1],
 * taken at t0 + k*decimation*dt. */
gfst_status gfst_diagram_log(const gfst_diagram *d, const char *logger, long *n, int *w,
                             int *decimation, const double **data, gfst_err *err);

/* The current value of an output signal "blk.port" (width *w). */
gfst_status gfst_diagram_signal(const gfst_diagram *d, const char *port, int *w, const double **val,
                                gfst_err *err);

/* Linearisation at the initial state and current parameters.
 * Inputs are additive perturbations of output signals, outputs are output
 * signals ("blk.port"; an input port names the signal driving it).
 * nin == 0: every source block's outputs (blocks without inputs or states);
 * nout == 0: every signal that drives a logger.  The blocks are re-derived
 * for it, so the logs of an earlier run are released: read them first. */
typedef struct gfst_lin {
    int nx, nu, ny;
    double *A, *B, *C, *D;   /* column-major, owned (gfst_diagram_lin_free) */
    int *state_block;        /* nx: block index of each state */
} gfst_lin;

gfst_status gfst_diagram_linearise(gfst_diagram *d, int nin, const char *const *inputs, int nout,
                                   const char *const *outputs, gfst_lin *lin, gfst_err *err);
void gfst_diagram_lin_free(gfst_lin *lin);

#ifdef __cplusplus
}
#endif
#endif
