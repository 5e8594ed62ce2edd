/* Placement of the measurement and excitation points of a GFST by a genetic algorithm
 * (paper section 4.2): the points are chosen among ncand candidates so that the mode
 * shapes splined from them onto the aerodynamic boxes match the structure's own.
 *
 * Objective of a subset (meas, exc), J = sum over the kept modes i of
 *   ||G_m phi_i(meas) - phi_i(cp)||^2 / ||phi_i(cp)||^2
 *   + w_s ||G_m' phi_i(meas) - phi_i'(cp)||^2 / ||phi_i'(cp)||^2
 *   + ||G_e phi_i(exc) - phi_i(lp)||^2 / ||phi_i(lp)||^2,
 * cp the boxes' control points, lp their load points, ' the streamwise slope, G the plate
 * or beam spline (gfst/spline.h) from the chosen points; or (GFST_PLACE_GAF) the relative
 * Frobenius error over nk reduced frequencies of the condensed generalised force
 * Phi_e' Q_em Phi_m (paper Eq. 31) against the modal one.
 *
 * Everything that does not depend on the subset is factored once, in the frame of all
 * candidates (the splines do not depend on the frame): with B the spline's rows at the
 * aero points, m = npoly + ncand columns (the polynomial terms, 3 for the plate spline and
 * 2 for the beam, then one per candidate), a subset's spline is G = B_S C_S^-1 [0; I], so
 * ||B_S y - phi||^2 = y' (B'B)_S y - 2 y' (B' phi)_S + ||phi||^2 with y = C_S^-1 [0; phi_S]:
 * an evaluation costs O(m_S^2 nmodes), independent of the number of boxes.
 * Indices are 0-based here (the Octave functions take 1-based ones). */
#ifndef GFST_PLACE_H
#define GFST_PLACE_H

#include <stdint.h>

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

enum { GFST_PLACE_IPS = 0, GFST_PLACE_BEAM = 1 };      /* spline */
enum { GFST_PLACE_MODES = 0, GFST_PLACE_GAF = 1, GFST_PLACE_USER = 2 };     /* objective */

/* A caller's objective (GFST_PLACE_USER): *J of the subset (0-based indices); a non-zero
 * return stops the evaluation (the objective functions then return GFST_ESTATE). */
typedef int (*gfst_place_user_fn)(void *ctx, int nmeas, const int *meas, int nexc, const int *exc,
                                  double *J);

/* Number of polynomial columns of a spline (3 plate, 2 beam); m = npoly + ncand. */
int gfst_place_npoly(int spline);

/* The objective's data (all arrays column-major, owned by the caller). */
typedef struct gfst_place_data {
    int ncand, nmodes;
    int spline;                 /* GFST_PLACE_IPS or GFST_PLACE_BEAM */
    const double *xy;           /* ncand x 2: the candidate points (x, y) */
    const double *phi;          /* ncand x nmodes: the mode shapes at the candidates */
    int objective;              /* GFST_PLACE_MODES, GFST_PLACE_GAF or GFST_PLACE_USER */
    /* GFST_PLACE_MODES, from gfst_place_factor: */
    double w_s;                 /* weight of the slope term (>= 0) */
    const double *Gz, *Gx, *Ge; /* m x m: B'B of the control points (values, slopes), load points */
    const double *Rz, *Rx, *Re; /* m x nmodes: B' phi there */
    const double *nz, *nx, *ne; /* nmodes: ||phi_i||^2 there */
    /* GFST_PLACE_GAF: */
    int nk;
    const gfst_complex *Qc;   /* m x m x nk: B_lp' diag(area) A_j (B_x + i k_j/b B_z) */
    const gfst_complex *Qhh;  /* nmodes x nmodes x nk: the modal GAF (the reference) */
    /* GFST_PLACE_USER: the caller evaluates J (any set of at least 1 point; spline unused) */
    gfst_place_user_fn user;
    void *user_ctx;
} gfst_place_data;

/* Rows of the spline of all candidates at na aero points (na x m each): values Bz and
 * streamwise slopes Bx (may be NULL), in the candidates' frame.  For GFST_PLACE_GAF,
 * Qc(:,:,j) is the condensed force of Eq. 31 with these rows in place of the splines. */
gfst_status gfst_place_basis(int spline, int ncand, const double *xy, int na, const double *xy_aero,
                             double *Bz, double *Bx, gfst_err *err);

/* The GFST_PLACE_MODES data from the mode shapes at ncp control points (phi_cp and its
 * streamwise slope phi_cpx, ncp x nmodes) and nlp load points (phi_lp): Gz, Gx, Ge
 * (m x m), Rz, Rx, Re (m x nmodes), nz, nx, ne (nmodes).  Candidates must be distinct (and
 * collinear for the beam spline); no mode may vanish at the aero points. */
gfst_status gfst_place_factor(int spline, int ncand, const double *xy, int ncp, const double *xy_cp,
                              int nlp, const double *xy_lp, int nmodes, const double *phi_cp,
                              const double *phi_cpx, const double *phi_lp, double *Gz, double *Gx,
                              double *Ge, double *Rz, double *Rx, double *Re, double *nz, double *nx,
                              double *ne, gfst_err *err);

/* J of nsub subsets: row s of imeas (nsub x nmeas, column-major) holds nmeas distinct
 * indices, row s of iexc (nsub x nexc) nexc distinct ones (the two sets may share
 * candidates).  A subset whose spline is undetermined (collinear points for the plate
 * spline, a singular system) has J = Inf; bad indices or counts are errors. */
gfst_status gfst_place_objective(const gfst_place_data *d, int nsub, int nmeas, const int *imeas,
                                 int nexc, const int *iexc, double *J, gfst_err *err);

/* GFST_PLACE_GAF data: the condensed generalised force Phi_e' Q_em(k_j) Phi_m of a subset
 * (Q: nmodes x nmodes x nk), the quantity its objective compares with Qhh.  An undetermined
 * spline is GFST_ESINGULAR. */
gfst_status gfst_place_condensed(const gfst_place_data *d, int nmeas, const int *imeas, int nexc,
                                 const int *iexc, gfst_complex *Q, gfst_err *err);

/* Genetic algorithm over index subsets. */
typedef struct gfst_place_ga_opts {
    int population;      /* individuals (>= 4) */
    int generations;     /* generations after the initial population */
    int tournament;      /* tournament size (>= 1) */
    int elite;           /* best individuals copied unchanged (0 .. population - 1) */
    int stall;           /* stop after this many generations without improvement (0: never) */
    int local;           /* every this many generations, and at the end, a local search from
                          * the best (points moved to their 8 nearest candidates while J
                          * falls); 0: none */
    double crossover;    /* probability that a child mixes two parents (else copies one) */
    double mutation;     /* probability per free gene of a move (< 0: 1 / (nmeas + nexc)) */
    uint64_t seed;       /* random stream (same seed, same result) */
    double dmin_meas, dmin_exc;          /* least distance between two points of a set */
    const unsigned char *allow_meas;     /* ncand flags (NULL: all allowed) */
    const unsigned char *allow_exc;
    int nfixed_meas, nfixed_exc;         /* candidates always in the set (counted in nmeas, nexc) */
    const int *fixed_meas, *fixed_exc;
    gfst_progress_fn progress;           /* called after each generation (done = 0..generations), */
    void *progress_ctx;                  /* or NULL */
} gfst_place_ga_opts;

/* Defaults: population 50, generations 100, tournament 3, elite 2, no stall stop, local
 * search every 10 generations, crossover 0.9, mutation 1/(nmeas + nexc), seed 1, no
 * constraints, no progress callback. */
void gfst_place_ga_opts_default(gfst_place_ga_opts *o);

/* Run the GA.  Outputs: the best subset meas (nmeas), exc (nexc), sorted, and its J
 * (finite; constraints hold); history ((generations + 1) x 2, may be NULL): best and mean
 * finite J of each generation, 0 the initial one; *ngen generations run (stall may stop
 * early; rows beyond are NaN); *nevals objective evaluations (distinct subsets: a subset
 * met again is not evaluated again).  No feasible subset found: GFST_EARG naming the
 * constraint; no finite J: GFST_ENOCONV. */
gfst_status gfst_place_ga(const gfst_place_data *d, int nmeas, int nexc, const gfst_place_ga_opts *o,
                          int *meas, int *exc, double *J, double *history, int *ngen, long *nevals,
                          gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
