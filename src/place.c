/* Placement of measurement and excitation points: objective and genetic algorithm. */
#include "gfst/place.h"
#include "rng_internal.h"
#include "spline_internal.h"

#include <cblas.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "nonnull_internal.h"

int gfst_place_npoly(int spline)
{
    return spline == GFST_PLACE_BEAM ? 2 : 3;
}

static int all_finite(size_t n, const double *x)
{
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x[i]))
            return 0;
    return 1;
}

/* Candidates: a valid spline kind, distinct points (collinear for the beam spline). */
static gfst_status check_cand(int spline, int ncand, const double *xy, gfst_spline_frame *f, gfst_err *err)
{
    if (spline != GFST_PLACE_IPS && spline != GFST_PLACE_BEAM)
        return gfst_fail(err, GFST_EARG, "spline", "spline must be GFST_PLACE_IPS or GFST_PLACE_BEAM");
    if (ncand < 1 || !xy)
        return gfst_fail(err, GFST_ESIZE, "cand", "there must be at least one candidate point");
    return gfst_spline_points(spline, ncand, xy, xy + ncand, "cand", f, err);
}

gfst_status gfst_place_basis(int spline, int ncand, const double *xy, int na, const double *xy_aero,
                             double *Bz, double *Bx, gfst_err *err)
{
    GFST_NONNULL(err, xy, Bz);
    gfst_spline_frame f;
    int rc = check_cand(spline, ncand, xy, &f, err);
    if (rc)
        return rc;
    if (na < 1 || !xy_aero || !Bz)
        return gfst_fail(err, GFST_ESIZE, "xy_aero", "there must be at least one aero point");
    if (!all_finite(2 * (size_t)na, xy_aero))
        return gfst_fail(err, GFST_ENONFINITE, "xy_aero", "xy_aero has a NaN or Inf coordinate");
    gfst_spline_rows(&f, ncand, xy, xy + ncand, na, xy_aero, xy_aero + na, Bz, Bx, na);
    return GFST_OK;
}

/* G = B'B (full, m x m), R = B' phi (m x nmodes), nrm_i = ||phi_i||^2. */
static gfst_status gram(int na, int m, const double *B, int nmodes, const double *phi, double *G, double *R,
                        double *nrm, const char *arg, gfst_err *err)
{
    cblas_dsyrk(CblasColMajor, CblasUpper, CblasTrans, m, na, 1.0, B, na, 0.0, G, m);
    for (int j = 0; j < m; j++)
        for (int i = j + 1; i < m; i++)
            G[i + (size_t)m * j] = G[j + (size_t)m * i];
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, m, nmodes, na, 1.0, B, na, phi, na, 0.0, R, m);
    for (int i = 0; i < nmodes; i++) {
        nrm[i] = cblas_ddot(na, phi + (size_t)na * i, 1, phi + (size_t)na * i, 1);
        if (!(nrm[i] > 0.0))
            return gfst_fail(err, GFST_EARG, arg, "mode %d vanishes in %s: its term of the objective is undefined",
                             i + 1, arg);
    }
    return GFST_OK;
}

gfst_status gfst_place_factor(int spline, int ncand, const double *xy, int ncp, const double *xy_cp,
                              int nlp, const double *xy_lp, int nmodes, const double *phi_cp,
                              const double *phi_cpx, const double *phi_lp, double *Gz, double *Gx,
                              double *Ge, double *Rz, double *Rx, double *Re, double *nz, double *nx,
                              double *ne, gfst_err *err)
{
    GFST_NONNULL(err, xy, Gz, Gx, Ge, Rz, Rx, Re, nz, nx, ne);
    gfst_spline_frame f;
    int rc = check_cand(spline, ncand, xy, &f, err);
    if (rc)
        return rc;
    if (ncp < 1 || nlp < 1 || !xy_cp || !xy_lp)
        return gfst_fail(err, GFST_ESIZE, "xy_cp", "there must be at least one control and one load point");
    if (nmodes < 1 || !phi_cp || !phi_cpx || !phi_lp)
        return gfst_fail(err, GFST_ESIZE, "nmodes", "there must be at least one mode");
    if (!all_finite(2 * (size_t)ncp, xy_cp))
        return gfst_fail(err, GFST_ENONFINITE, "xy_cp", "xy_cp has a NaN or Inf coordinate");
    if (!all_finite(2 * (size_t)nlp, xy_lp))
        return gfst_fail(err, GFST_ENONFINITE, "xy_lp", "xy_lp has a NaN or Inf coordinate");
    if (!all_finite((size_t)ncp * nmodes, phi_cp))
        return gfst_fail(err, GFST_ENONFINITE, "phi_cp", "phi_cp has a NaN or Inf value");
    if (!all_finite((size_t)ncp * nmodes, phi_cpx))
        return gfst_fail(err, GFST_ENONFINITE, "phi_cpx", "phi_cpx has a NaN or Inf value");
    if (!all_finite((size_t)nlp * nmodes, phi_lp))
        return gfst_fail(err, GFST_ENONFINITE, "phi_lp", "phi_lp has a NaN or Inf value");
    const int m = f.npoly + ncand, na = ncp > nlp ? ncp : nlp;
    double *Bz = malloc((size_t)na * m * sizeof *Bz);
    double *Bx = malloc((size_t)ncp * m * sizeof *Bx);
    if (!Bz || !Bx) {
        free(Bz);
        free(Bx);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    gfst_spline_rows(&f, ncand, xy, xy + ncand, ncp, xy_cp, xy_cp + ncp, Bz, Bx, ncp);
    rc = gram(ncp, m, Bz, nmodes, phi_cp, Gz, Rz, nz, "phi_cp", err);
    if (!rc)
        rc = gram(ncp, m, Bx, nmodes, phi_cpx, Gx, Rx, nx, "phi_cpx", err);
    if (!rc) {
        gfst_spline_rows(&f, ncand, xy, xy + ncand, nlp, xy_lp, xy_lp + nlp, Bz, NULL, nlp);
        rc = gram(nlp, m, Bz, nmodes, phi_lp, Ge, Re, ne, "phi_lp", err);
    }
    free(Bz);
    free(Bx);
    return rc;
}

/* ---- evaluation ---------------------------------------------------------------------- */

static gfst_status check_data(const gfst_place_data *d, gfst_err *err)
{
    if (!d)
        return gfst_fail(err, GFST_EARG, "data", "data must not be NULL");
    if (d->spline != GFST_PLACE_IPS && d->spline != GFST_PLACE_BEAM)
        return gfst_fail(err, GFST_EARG, "spline", "spline must be GFST_PLACE_IPS or GFST_PLACE_BEAM");
    if (d->ncand < 1 || d->nmodes < 1 || !d->xy || !d->phi)
        return gfst_fail(err, GFST_ESIZE, "cand", "there must be candidates and modes");
    if (d->objective == GFST_PLACE_MODES) {
        if (!d->Gz || !d->Gx || !d->Ge || !d->Rz || !d->Rx || !d->Re || !d->nz || !d->nx || !d->ne)
            return gfst_fail(err, GFST_EARG, "data", "the factored data (gfst_place_factor) are missing");
        if (!(d->w_s >= 0.0) || !isfinite(d->w_s))
            return gfst_fail(err, GFST_EARG, "w_s", "w_s must be finite and not negative");
    } else if (d->objective == GFST_PLACE_GAF) {
        if (d->nk < 1 || !d->Qc || !d->Qhh)
            return gfst_fail(err, GFST_EARG, "data", "the GAF objective needs Qc, Qhh and nk >= 1");
    } else if (d->objective == GFST_PLACE_USER) {
        if (!d->user)
            return gfst_fail(err, GFST_EARG, "user", "the user objective needs its function");
    } else {
        return gfst_fail(err, GFST_EARG, "objective", "objective must be GFST_PLACE_MODES, GFST_PLACE_GAF or GFST_PLACE_USER");
    }
    return GFST_OK;
}

/* Workspace of one evaluation, for sets of up to nmax points. */
typedef struct work {
    const gfst_place_data *d;
    gfst_spline_frame f;              /* the candidates' frame */
    int np, mmax;
    double *xs, *ys, *C, *Ym, *Ye;
    lapack_int *ipiv;                 /* 2 mmax: pivots, and the condition estimate's iwork */
    double *lwork;                    /* 4 mmax */
    int *gm, *ge;                     /* the subsets' columns in the factored data */
    double complex *T, *Qk;
    int user_rc;                      /* the first non-zero return of d->user */
} work;

static void work_free(work *w)
{
    free(w->xs);
    free(w->ys);
    free(w->C);
    free(w->Ym);
    free(w->Ye);
    free(w->ipiv);
    free(w->lwork);
    free(w->gm);
    free(w->ge);
    free(w->T);
    free(w->Qk);
    memset(w, 0, sizeof *w);
}

static gfst_status work_new(const gfst_place_data *d, int nmax, work *w, gfst_err *err)
{
    memset(w, 0, sizeof *w);
    w->d = d;
    gfst_spline_frame_of(d->spline, d->ncand, d->xy, d->xy + d->ncand, &w->f);
    w->np = w->f.npoly;
    int m = w->mmax = w->np + nmax;
    w->xs = malloc((size_t)nmax * sizeof *w->xs);
    w->ys = malloc((size_t)nmax * sizeof *w->ys);
    w->C = malloc((size_t)m * m * sizeof *w->C);
    w->Ym = malloc((size_t)m * d->nmodes * sizeof *w->Ym);
    w->Ye = malloc((size_t)m * d->nmodes * sizeof *w->Ye);
    w->ipiv = malloc(2 * (size_t)m * sizeof *w->ipiv);
    w->lwork = malloc(4 * (size_t)m * sizeof *w->lwork);
    w->gm = malloc((size_t)m * sizeof *w->gm);
    w->ge = malloc((size_t)m * sizeof *w->ge);
    w->T = malloc((size_t)m * d->nmodes * sizeof *w->T);
    w->Qk = malloc((size_t)d->nmodes * d->nmodes * sizeof *w->Qk);
    if (!w->xs || !w->ys || !w->C || !w->Ym || !w->Ye || !w->ipiv || !w->lwork || !w->gm || !w->ge || !w->T || !w->Qk) {
        work_free(w);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    }
    return GFST_OK;
}

/* Spline coefficients Y = C_S^-1 [0; phi_S] (m x nmodes) of a set and its columns g in the
 * factored data; returns 0, or 1 if the spline of the set is undetermined. */
static int solve_set(work *w, int n, const int *idx, double *Y, int *g)
{
    const gfst_place_data *d = w->d;
    const int np = w->np, m = np + n, nc = d->ncand;
    for (int q = 0; q < n; q++) {
        w->xs[q] = d->xy[idx[q]];
        w->ys[q] = d->xy[nc + idx[q]];
    }
    gfst_spline_frame fs;
    if (gfst_spline_points(d->spline, n, w->xs, w->ys, "set", &fs, NULL) != GFST_OK)
        return 1;   /* collinear (plate spline) or coincident points */
    gfst_spline_system(&w->f, n, w->xs, w->ys, w->C, m);
    if (gfst_spline_lu(m, w->C, w->ipiv, w->lwork, w->ipiv + m, "set", NULL) != GFST_OK)
        return 1;
    for (int i = 0; i < d->nmodes; i++) {
        double *y = Y + (size_t)m * i;
        for (int q = 0; q < np; q++)
            y[q] = 0.0;
        for (int q = 0; q < n; q++)
            y[np + q] = d->phi[idx[q] + (size_t)nc * i];
    }
    LAPACKE_dgetrs_work(LAPACK_COL_MAJOR, 'N', m, d->nmodes, w->C, m, w->ipiv, Y, m);
    for (int q = 0; q < np; q++)
        g[q] = q;
    for (int q = 0; q < n; q++)
        g[np + q] = np + idx[q];
    return 0;
}

/* ||B_S y - phi||^2 / ||phi||^2 = (y' G_S y - 2 y' R_S) / ||phi||^2 + 1, summed over the modes. */
static double misfit(const gfst_place_data *d, int m, const int *g, const double *Y, const double *G,
                     const double *R, const double *nrm)
{
    const size_t M = (size_t)gfst_place_npoly(d->spline) + d->ncand;
    double J = 0.0;
    for (int i = 0; i < d->nmodes; i++) {
        const double *y = Y + (size_t)m * i;
        double t = 0.0, r = 0.0;
        for (int q = 0; q < m; q++) {
            const double *Gq = G + (size_t)g[q];
            double h = 0.0;
            for (int p = 0; p < m; p++)
                h += Gq[M * g[p]] * y[p];
            t += y[q] * h;
            r += y[q] * R[g[q] + M * i];
        }
        J += (t - 2.0 * r) / nrm[i] + 1.0;
    }
    return J;
}

/* Condensed generalised force Y_e' Qc(S_e, S_m) Y_m at frequency j into Qk (nmodes^2). */
static void condensed(work *w, int mm, int me, int j, double complex *Qk)
{
    const gfst_place_data *d = w->d;
    const int nm = d->nmodes;
    const size_t M = (size_t)w->np + d->ncand;
    const double complex *Q = d->Qc + M * M * j;
    for (int i = 0; i < nm; i++)
        for (int a = 0; a < me; a++) {
            double complex s = 0.0;
            for (int b = 0; b < mm; b++)
                s += Q[w->ge[a] + M * w->gm[b]] * w->Ym[b + (size_t)mm * i];
            w->T[a + (size_t)me * i] = s;
        }
    for (int i = 0; i < nm; i++)
        for (int r = 0; r < nm; r++) {
            double complex s = 0.0;
            for (int a = 0; a < me; a++)
                s += w->Ye[a + (size_t)me * r] * w->T[a + (size_t)me * i];
            Qk[r + (size_t)nm * i] = s;
        }
}

/* Relative Frobenius error of the condensed force against Qhh over the nk frequencies. */
static double gaf_error(work *w, int mm, int me)
{
    const gfst_place_data *d = w->d;
    const size_t nn = (size_t)d->nmodes * d->nmodes;
    double e2 = 0.0, r2 = 0.0;
    for (int j = 0; j < d->nk; j++) {
        condensed(w, mm, me, j, w->Qk);
        const double complex *Qh = d->Qhh + nn * j;
        for (size_t i = 0; i < nn; i++) {
            double complex e = w->Qk[i] - Qh[i];
            e2 += creal(e) * creal(e) + cimag(e) * cimag(e);
            r2 += creal(Qh[i]) * creal(Qh[i]) + cimag(Qh[i]) * cimag(Qh[i]);
        }
    }
    return r2 > 0.0 ? sqrt(e2 / r2) : INFINITY;
}

static double evaluate(work *w, int nmeas, const int *meas, int nexc, const int *exc)
{
    const gfst_place_data *d = w->d;
    if (d->objective == GFST_PLACE_USER) {
        double J = INFINITY;
        if (!w->user_rc)
            w->user_rc = d->user(d->user_ctx, nmeas, meas, nexc, exc, &J);
        return w->user_rc || isnan(J) ? INFINITY : J;
    }
    if (solve_set(w, nmeas, meas, w->Ym, w->gm) || solve_set(w, nexc, exc, w->Ye, w->ge))
        return INFINITY;
    int mm = w->np + nmeas, me = w->np + nexc;
    if (d->objective == GFST_PLACE_GAF)
        return gaf_error(w, mm, me);
    double J = misfit(d, mm, w->gm, w->Ym, d->Gz, d->Rz, d->nz);
    if (d->w_s > 0.0)
        J += d->w_s * misfit(d, mm, w->gm, w->Ym, d->Gx, d->Rx, d->nx);
    return J + misfit(d, me, w->ge, w->Ye, d->Ge, d->Re, d->ne);
}

static gfst_status check_set(const gfst_place_data *d, int n, const int *idx, const char *arg, gfst_err *err)
{
    int np = d->objective == GFST_PLACE_USER ? 1 : gfst_place_npoly(d->spline);
    if (n < np)
        return gfst_fail(err, GFST_ESIZE, arg, "%s must hold at least %d points for the %s spline (it has %d)",
                         arg, np, d->spline == GFST_PLACE_BEAM ? "beam" : "plate", n);
    if (n > d->ncand)
        return gfst_fail(err, GFST_ESIZE, arg, "%s has more points (%d) than there are candidates (%d)",
                         arg, n, d->ncand);
    for (int q = 0; q < n; q++) {
        if (idx[q] < 0 || idx[q] >= d->ncand)
            return gfst_fail(err, GFST_EARG, arg, "%s(%d) is not a candidate index", arg, q + 1);
        for (int p = 0; p < q; p++)
            if (idx[p] == idx[q])
                return gfst_fail(err, GFST_EARG, arg, "%s holds candidate %d twice", arg, idx[q] + 1);
    }
    return GFST_OK;
}

gfst_status gfst_place_objective(const gfst_place_data *d, int nsub, int nmeas, const int *imeas,
                                 int nexc, const int *iexc, double *J, gfst_err *err)
{
    GFST_NONNULL(err, d);
    int rc;
    if ((rc = check_data(d, err)))
        return rc;
    if (nsub < 1 || !imeas || !iexc || !J)
        return gfst_fail(err, GFST_ESIZE, "nsub", "there must be at least one subset");
    int *m = malloc(((size_t)nmeas + nexc + 2) * sizeof *m), *e = m + nmeas + 1;
    work w;
    if (!m)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    if ((rc = work_new(d, nmeas > nexc ? nmeas : nexc, &w, err))) {
        free(m);
        return rc;
    }
    for (int s = 0; s < nsub && !rc; s++) {
        for (int q = 0; q < nmeas; q++)
            m[q] = imeas[s + (size_t)nsub * q];
        for (int q = 0; q < nexc; q++)
            e[q] = iexc[s + (size_t)nsub * q];
        if (!(rc = check_set(d, nmeas, m, "imeas", err)) && !(rc = check_set(d, nexc, e, "iexc", err)))
            J[s] = evaluate(&w, nmeas, m, nexc, e);
    }
    if (!rc && w.user_rc)
        rc = gfst_fail(err, GFST_ESTATE, "user", "the objective function failed");
    work_free(&w);
    free(m);
    return rc;
}

gfst_status gfst_place_condensed(const gfst_place_data *d, int nmeas, const int *imeas, int nexc,
                                 const int *iexc, double complex *Q, gfst_err *err)
{
    GFST_NONNULL(err, d, imeas, iexc, Q);
    int rc;
    if ((rc = check_data(d, err)) || (rc = check_set(d, nmeas, imeas, "imeas", err)) ||
        (rc = check_set(d, nexc, iexc, "iexc", err)))
        return rc;
    if (d->objective != GFST_PLACE_GAF)
        return gfst_fail(err, GFST_EARG, "objective", "the condensed force needs the data of the GAF objective");
    work w;
    if ((rc = work_new(d, nmeas > nexc ? nmeas : nexc, &w, err)))
        return rc;
    if (solve_set(&w, nmeas, imeas, w.Ym, w.gm) || solve_set(&w, nexc, iexc, w.Ye, w.ge)) {
        rc = gfst_fail(err, GFST_ESINGULAR, "imeas",
                       "the spline of imeas or iexc is undetermined (collinear points for the plate spline)");
    } else {
        for (int j = 0; j < d->nk; j++)
            condensed(&w, w.np + nmeas, w.np + nexc, j, Q + (size_t)d->nmodes * d->nmodes * j);
    }
    work_free(&w);
    return rc;
}

/* ---- genetic algorithm --------------------------------------------------------------- */

/* The library's stream (rng_internal.h). */
typedef struct rng {
    uint64_t s[4];
} rng;

static double rng_unif(rng *r)
{
    return (double)(gfst_rng_next(r->s) >> 11) * 0x1.0p-53;
}

/* Integer in [0, n), n >= 1 (multiply-shift; bias below 2^-32 n). */
static int rng_int(rng *r, int n)
{
    return (int)(((gfst_rng_next(r->s) >> 32) * (uint64_t)n) >> 32);
}

static void shuffle(rng *r, int *a, int n)
{
    for (int i = n - 1; i > 0; i--) {
        int j = rng_int(r, i + 1), t = a[i];
        a[i] = a[j];
        a[j] = t;
    }
}

static void sort_int(int *a, int n)
{
    for (int i = 1; i < n; i++) {
        int v = a[i], j = i - 1;
        for (; j >= 0 && a[j] > v; j--)
            a[j + 1] = a[j];
        a[j + 1] = v;
    }
}

#define GA_KNN 8

/* One of the two point sets (measurement, excitation) of a genome. */
typedef struct part {
    int n, npool, nfixed;
    int *pool;                      /* allowed, not fixed candidates */
    const int *fixed;
    unsigned char *allow, *isfixed; /* ncand flags */
    double dmin;
} part;

typedef struct ga {
    const gfst_place_data *d;
    part p[2];
    int ng;                         /* genes: meas then exc */
    int *knn;                       /* ncand x GA_KNN nearest candidates */
    double pm;
    rng r;
    work w;
    /* memo of evaluated genomes: open addressing */
    size_t cap, count;
    int *keys;
    double *vals;
    unsigned char *used;
    long nevals;
    double best;
    int *bestg;
    int *tmp;                       /* 3 (ng + 1) scratch */
    int *trial;                     /* ng: a trial genome of the local search */
} ga;

static int dist_ok(const ga *s, const part *pt, int c, const int *set, int n, int skip)
{
    if (pt->dmin <= 0.0)
        return 1;
    const double *xy = s->d->xy;
    const int nc = s->d->ncand;
    for (int q = 0; q < n; q++)
        if (q != skip && hypot(xy[c] - xy[set[q]], xy[nc + c] - xy[nc + set[q]]) < pt->dmin)
            return 0;
    return 1;
}

static int member(int c, const int *set, int n, int skip)
{
    for (int q = 0; q < n; q++)
        if (q != skip && set[q] == c)
            return 1;
    return 0;
}

/* Fill out[0..n) with the fixed points, then candidates from inherit (in order), then random
 * ones, keeping the points distinct and dmin apart; 0 on success. */
static int build_part(ga *s, const part *pt, const int *inherit, int ninh, int *out)
{
    int cnt = 0;
    for (int q = 0; q < pt->nfixed; q++)
        out[cnt++] = pt->fixed[q];
    for (int q = 0; q < ninh && cnt < pt->n; q++) {
        int c = inherit[q];
        if (!pt->isfixed[c] && !member(c, out, cnt, -1) && dist_ok(s, pt, c, out, cnt, -1))
            out[cnt++] = c;
    }
    for (long t = 0, tmax = 64L * pt->n + 4L * pt->npool; cnt < pt->n && t < tmax && pt->npool > 0; t++) {
        int c = pt->pool[rng_int(&s->r, pt->npool)];
        if (!member(c, out, cnt, -1) && dist_ok(s, pt, c, out, cnt, -1))
            out[cnt++] = c;
    }
    if (cnt < pt->n)
        return -1;
    sort_int(out, pt->n);
    return 0;
}

/* Child part from parents a, b: their common points, then the others in random order. */
static void cross_part(ga *s, const part *pt, const int *a, const int *b, int *out)
{
    int *inh = s->tmp, ni = 0, nu = 0, *uni = s->tmp + pt->n;
    for (int q = 0; q < pt->n; q++) {
        if (member(a[q], b, pt->n, -1))
            inh[ni++] = a[q];
        else
            uni[nu++] = a[q];
        if (!member(b[q], a, pt->n, -1))
            uni[nu++] = b[q];
    }
    shuffle(&s->r, inh, ni);
    shuffle(&s->r, uni, nu);
    memmove(inh + ni, uni, (size_t)nu * sizeof *inh);
    if (build_part(s, pt, inh, ni + nu, out))
        memcpy(out, a, (size_t)pt->n * sizeof *out);   /* the constraints refused the mix */
}

/* Move point q of a set to one of its nearest candidates or anywhere allowed; 1 if moved. */
static int move_point(ga *s, const part *pt, int *set, int q)
{
    for (int t = 0; t < 20; t++) {
        int c = rng_unif(&s->r) < 0.5 ? s->knn[(size_t)GA_KNN * set[q] + rng_int(&s->r, GA_KNN)]
                                      : pt->pool[rng_int(&s->r, pt->npool)];
        if (c >= 0 && pt->allow[c] && !pt->isfixed[c] && !member(c, set, pt->n, -1) &&
            dist_ok(s, pt, c, set, pt->n, q)) {
            set[q] = c;
            return 1;
        }
    }
    return 0;
}

/* Move each free point with probability pm. */
static void mutate_part(ga *s, const part *pt, int *set)
{
    for (int q = 0; q < pt->n; q++)
        if (!pt->isfixed[set[q]] && pt->npool > 0 && rng_unif(&s->r) < s->pm)
            move_point(s, pt, set, q);
    sort_int(set, pt->n);
}

/* Move one free point of the genome, chosen at random. */
static void mutate_one(ga *s, int *g)
{
    int q = rng_int(&s->r, s->ng), k = q >= s->p[0].n;
    const part *pt = &s->p[k];
    int *set = g + (k ? s->p[0].n : 0);
    q -= k ? s->p[0].n : 0;
    if (!pt->isfixed[set[q]] && pt->npool > 0 && move_point(s, pt, set, q))
        sort_int(set, pt->n);
}

static uint64_t hash_genome(const int *g, int n)
{
    uint64_t h = 0x84222325cbf29ce4ULL;
    for (int i = 0; i < n; i++) {
        h ^= (uint64_t)(uint32_t)g[i];
        h *= 0x100000001b3ULL;
        h ^= h >> 29;
    }
    return h;
}

/* Memo slot of a genome: its entry, or the empty slot where it would go. */
static size_t memo_slot(const ga *s, const int *g)
{
    size_t mask = s->cap - 1, i = (size_t)hash_genome(g, s->ng) & mask;
    while (s->used[i] && memcmp(s->keys + (size_t)s->ng * i, g, (size_t)s->ng * sizeof *g))
        i = (i + 1) & mask;
    return i;
}

/* J of a genome, from the memo or by an evaluation (counted and remembered). */
static double fitness(ga *s, const int *g)
{
    size_t i = memo_slot(s, g);
    if (s->used[i])
        return s->vals[i];
    double J = evaluate(&s->w, s->p[0].n, g, s->p[1].n, g + s->p[0].n);
    s->nevals++;
    if (J < s->best) {
        s->best = J;
        memcpy(s->bestg, g, (size_t)s->ng * sizeof *g);
    }
    if (10 * (s->count + 1) <= 7 * s->cap) {
        s->used[i] = 1;
        s->vals[i] = J;
        memcpy(s->keys + (size_t)s->ng * i, g, (size_t)s->ng * sizeof *g);
        s->count++;
    }
    return J;
}

/* First-improvement local search from genome g (J its objective): single points moved to
 * one of their nearest candidates while J falls; returns the final J. */
static double polish(ga *s, int *g, double J)
{
    int *t = s->trial;
    for (int pass = 0; pass < 100; pass++) {
        int improved = 0;
        for (int k = 0; k < 2; k++) {
            const part *pt = &s->p[k];
            int off = k ? s->p[0].n : 0;
            for (int q = 0; q < pt->n; q++) {
                int cur = g[off + q];
                if (pt->isfixed[cur])
                    continue;
                for (int j = 0; j < GA_KNN; j++) {
                    int c = s->knn[(size_t)GA_KNN * cur + j];
                    if (c < 0 || !pt->allow[c] || pt->isfixed[c] || member(c, g + off, pt->n, -1) ||
                        !dist_ok(s, pt, c, g + off, pt->n, q))
                        continue;
                    memcpy(t, g, (size_t)s->ng * sizeof *t);
                    t[off + q] = c;
                    sort_int(t + off, pt->n);
                    double Jt = fitness(s, t);
                    if (Jt < J) {
                        memcpy(g, t, (size_t)s->ng * sizeof *g);
                        J = Jt;
                        improved = 1;
                        break;
                    }
                }
            }
        }
        if (!improved)
            break;
    }
    return J;
}

static int tournament(ga *s, const double *J, int P, int t)
{
    int w = rng_int(&s->r, P);
    for (int i = 1; i < t; i++) {
        int c = rng_int(&s->r, P);
        if (J[c] < J[w])
            w = c;
    }
    return w;
}

typedef struct rank {
    double J;
    int i;
} rank;

static int rank_cmp(const void *a, const void *b)
{
    const rank *x = a, *y = b;
    if (x->J < y->J)
        return -1;
    if (x->J > y->J)
        return 1;
    return (x->i > y->i) - (x->i < y->i);
}

static void ga_free(ga *s)
{
    for (int k = 0; k < 2; k++) {
        free(s->p[k].pool);
        free(s->p[k].allow);
        free(s->p[k].isfixed);
    }
    free(s->knn);
    free(s->keys);
    free(s->vals);
    free(s->used);
    free(s->bestg);
    free(s->tmp);
    free(s->trial);
    work_free(&s->w);
}

/* Pool, flags and checks of one part. */
static gfst_status part_setup(const gfst_place_data *d, part *pt, int n, const unsigned char *allow, int nfixed,
                              const int *fixed, double dmin, const char *name, const char *fname, const char *dname,
                              gfst_err *err)
{
    const int nc = d->ncand;
    pt->n = n;
    pt->dmin = dmin;
    pt->nfixed = nfixed;
    pt->fixed = fixed;
    if (!(dmin >= 0.0) || !isfinite(dmin))
        return gfst_fail(err, GFST_EARG, dname, "%s must be finite and not negative", dname);
    if (nfixed < 0 || nfixed > n || (nfixed > 0 && !fixed))
        return gfst_fail(err, GFST_ESIZE, fname, "%s may hold at most %s (%d) points", fname, name, n);
    for (int q = 0; q < nfixed; q++) {
        if (fixed[q] < 0 || fixed[q] >= nc)
            return gfst_fail(err, GFST_EARG, fname, "%s(%d) is not a candidate index", fname, q + 1);
        if (allow && !allow[fixed[q]])
            return gfst_fail(err, GFST_EARG, fname, "%s(%d) (candidate %d) is excluded", fname, q + 1,
                             fixed[q] + 1);
        for (int p = 0; p < q; p++) {
            if (fixed[p] == fixed[q])
                return gfst_fail(err, GFST_EARG, fname, "%s holds candidate %d twice", fname, fixed[q] + 1);
            if (hypot(d->xy[fixed[p]] - d->xy[fixed[q]], d->xy[nc + fixed[p]] - d->xy[nc + fixed[q]]) < dmin)
                return gfst_fail(err, GFST_EARG, dname, "the fixed points %d and %d are closer than %s",
                                 fixed[p] + 1, fixed[q] + 1, dname);
        }
    }
    pt->pool = malloc((size_t)nc * sizeof *pt->pool);
    pt->allow = malloc((size_t)nc);
    pt->isfixed = calloc((size_t)nc, 1);
    if (!pt->pool || !pt->allow || !pt->isfixed)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    for (int q = 0; q < nfixed; q++)
        pt->isfixed[fixed[q]] = 1;
    pt->npool = 0;
    for (int c = 0; c < nc; c++) {
        pt->allow[c] = allow ? (allow[c] != 0) : 1;
        if (pt->allow[c] && !pt->isfixed[c])
            pt->pool[pt->npool++] = c;
    }
    if (pt->npool + nfixed < n)
        return gfst_fail(err, GFST_ESIZE, name, "%s asks for more points (%d) than there are allowed candidates (%d)",
                         name, n, pt->npool + nfixed);
    return GFST_OK;
}

/* The GA_KNN nearest other candidates of each (-1 where there are fewer). */
static void nearest(const gfst_place_data *d, int *knn)
{
    const int nc = d->ncand;
    const double *xy = d->xy;
    for (int c = 0; c < nc; c++) {
        double dist[GA_KNN];
        int *k = knn + (size_t)GA_KNN * c, cnt = 0;
        for (int o = 0; o < nc; o++) {
            if (o == c)
                continue;
            double r = hypot(xy[o] - xy[c], xy[nc + o] - xy[nc + c]);
            if (cnt < GA_KNN || r < dist[cnt - 1]) {
                int q = cnt < GA_KNN ? cnt++ : GA_KNN - 1;
                for (; q > 0 && dist[q - 1] > r; q--) {
                    dist[q] = dist[q - 1];
                    k[q] = k[q - 1];
                }
                dist[q] = r;
                k[q] = o;
            }
        }
        for (int q = cnt; q < GA_KNN; q++)
            k[q] = -1;
    }
}

void gfst_place_ga_opts_default(gfst_place_ga_opts *o)
{
    if (!o)
        return;
    memset(o, 0, sizeof *o);
    o->population = 50;
    o->generations = 100;
    o->tournament = 3;
    o->elite = 2;
    o->stall = 0;
    o->local = 10;
    o->crossover = 0.9;
    o->mutation = -1.0;
    o->seed = 1;
}

static gfst_status check_opts(const gfst_place_ga_opts *o, gfst_err *err)
{
    if (!o)
        return gfst_fail(err, GFST_EARG, "opts", "opts must not be NULL");
    if (o->population < 4 || o->population > 100000)
        return gfst_fail(err, GFST_EARG, "population", "population must be an integer from 4 to 100000");
    if (o->generations < 0 || o->generations > 1000000)
        return gfst_fail(err, GFST_EARG, "generations", "generations must be an integer from 0 to 1e6");
    if (o->tournament < 1 || o->tournament > o->population)
        return gfst_fail(err, GFST_EARG, "tournament", "tournament must be from 1 to the population");
    if (o->elite < 0 || o->elite >= o->population)
        return gfst_fail(err, GFST_EARG, "elite", "elite must be from 0 to population - 1");
    if (o->stall < 0)
        return gfst_fail(err, GFST_EARG, "stall", "stall must not be negative");
    if (o->local < 0)
        return gfst_fail(err, GFST_EARG, "local", "local must not be negative");
    if (!(o->crossover >= 0.0 && o->crossover <= 1.0))
        return gfst_fail(err, GFST_EARG, "crossover", "crossover must lie in [0, 1]");
    if (!(o->mutation <= 1.0) || isnan(o->mutation))
        return gfst_fail(err, GFST_EARG, "mutation", "mutation must be at most 1 (negative: the default)");
    return GFST_OK;
}

/* The generations: individuals pop (P x ng, row-wise) with their J, the next ones nxt, NJ. */
typedef struct ga_pop {
    int *pop, *nxt;
    double *PJ, *NJ;
    rank *rk;
} ga_pop;

/* The memo table (sized for the evaluations expected, at most 2^20 slots), the neighbour
 * lists, the best and scratch subsets, and the generations. */
static gfst_status ga_alloc(ga *s, int P, int G, ga_pop *gp, gfst_err *err)
{
    const int ng = s->ng;
    size_t want = 2 * (size_t)P * ((size_t)G + 1), cap = 1024;
    while (cap < want && cap < ((size_t)1 << 20))
        cap <<= 1;
    s->cap = cap;
    s->keys = malloc(cap * ng * sizeof *s->keys);
    s->vals = malloc(cap * sizeof *s->vals);
    s->used = calloc(cap, 1);
    s->knn = malloc((size_t)GA_KNN * s->d->ncand * sizeof *s->knn);
    s->bestg = malloc((size_t)ng * sizeof *s->bestg);
    s->tmp = malloc(3 * (size_t)(ng + 1) * sizeof *s->tmp);
    s->trial = malloc((size_t)ng * sizeof *s->trial);
    gp->pop = malloc((size_t)P * ng * sizeof *gp->pop);
    gp->nxt = malloc((size_t)P * ng * sizeof *gp->nxt);
    gp->PJ = malloc((size_t)P * sizeof *gp->PJ);
    gp->NJ = malloc((size_t)P * sizeof *gp->NJ);
    gp->rk = malloc((size_t)P * sizeof *gp->rk);
    if (!s->keys || !s->vals || !s->used || !s->knn || !s->bestg || !s->tmp || !s->trial || !gp->pop || !gp->nxt ||
        !gp->PJ || !gp->NJ || !gp->rk)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    return GFST_OK;
}

static void ga_pop_free(ga_pop *gp)
{
    free(gp->pop);
    free(gp->nxt);
    free(gp->PJ);
    free(gp->NJ);
    free(gp->rk);
}

/* P random feasible individuals and their J. */
static gfst_status ga_initial(ga *s, int P, ga_pop *gp, gfst_err *err)
{
    const int ng = s->ng, nmeas = s->p[0].n;
    for (int i = 0; i < P; i++)
        for (int k = 0; k < 2; k++) {
            int *g = gp->pop + (size_t)ng * i + (k ? nmeas : 0), ok = 0;
            for (int t = 0; t < 200 && !ok; t++)
                ok = build_part(s, &s->p[k], NULL, 0, g) == 0;
            if (!ok)
                return gfst_fail(err, GFST_EARG, k ? "dmin_exc" : "dmin_meas",
                                 "no set of %d %s points %s apart was found among the allowed candidates",
                                 s->p[k].n, k ? "excitation" : "measurement", k ? "dmin_exc" : "dmin_meas");
        }
    for (int i = 0; i < P; i++)
        gp->PJ[i] = fitness(s, gp->pop + (size_t)ng * i);
    return GFST_OK;
}

/* Row gen of history ((G + 1) x 2): the best and the mean finite J of the population. */
static void ga_record(double *history, int gen, int G, const double *PJ, int P)
{
    double b = INFINITY, sum = 0.0;
    int nf = 0;
    for (int i = 0; i < P; i++)
        if (isfinite(PJ[i])) {
            b = fmin(b, PJ[i]);
            sum += PJ[i];
            nf++;
        }
    history[gen] = nf ? b : INFINITY;
    history[(size_t)G + 1 + gen] = nf ? sum / nf : NAN;
}

/* The next generation in gp->nxt, gp->NJ: the elite copied, the others bred by
 * tournament, crossover and mutation, and (memetic step) the best refined by the local
 * search every o->local generations. */
static void ga_breed(ga *s, const gfst_place_ga_opts *o, int gen, ga_pop *gp)
{
    const int P = o->population, ng = s->ng, nmeas = s->p[0].n;
    for (int i = 0; i < P; i++) {
        gp->rk[i].J = gp->PJ[i];
        gp->rk[i].i = i;
    }
    qsort(gp->rk, (size_t)P, sizeof *gp->rk, rank_cmp);
    for (int i = 0; i < o->elite; i++) {
        memcpy(gp->nxt + (size_t)ng * i, gp->pop + (size_t)ng * gp->rk[i].i, (size_t)ng * sizeof *gp->pop);
        gp->NJ[i] = gp->rk[i].J;
    }
    for (int i = o->elite; i < P; i++) {
        int a = tournament(s, gp->PJ, P, o->tournament), *c = gp->nxt + (size_t)ng * i;
        const int *ga_ = gp->pop + (size_t)ng * a;
        if (rng_unif(&s->r) < o->crossover) {
            const int *gb = gp->pop + (size_t)ng * tournament(s, gp->PJ, P, o->tournament);
            cross_part(s, &s->p[0], ga_, gb, c);
            cross_part(s, &s->p[1], ga_ + nmeas, gb + nmeas, c + nmeas);
        } else {
            memcpy(c, ga_, (size_t)ng * sizeof *c);
        }
        mutate_part(s, &s->p[0], c);
        mutate_part(s, &s->p[1], c + nmeas);
        /* a child met before is moved a little: the budget goes to new subsets */
        for (int t = 0; t < 4 && s->used[memo_slot(s, c)]; t++)
            mutate_one(s, c);
        gp->NJ[i] = fitness(s, c);
    }
    if (o->local > 0 && o->elite > 0 && (gen + 1) % o->local == 0 && isfinite(gp->NJ[0]))
        gp->NJ[0] = polish(s, gp->nxt, gp->NJ[0]);
}

gfst_status gfst_place_ga(const gfst_place_data *d, int nmeas, int nexc, const gfst_place_ga_opts *o,
                          int *meas, int *exc, double *J, double *history, int *ngen, long *nevals,
                          gfst_err *err)
{
    GFST_NONNULL(err, d, o, meas, exc, J);
    int rc, np;
    if ((rc = check_data(d, err)) || (rc = check_opts(o, err)))
        return rc;
    np = d->objective == GFST_PLACE_USER ? 1 : gfst_place_npoly(d->spline);
    if (nmeas < np || nexc < np)
        return gfst_fail(err, GFST_ESIZE, nmeas < np ? "nmeas" : "nexc",
                         "%s must be at least %d for the %s spline", nmeas < np ? "nmeas" : "nexc", np,
                         d->spline == GFST_PLACE_BEAM ? "beam" : "plate");
    ga s;
    memset(&s, 0, sizeof s);
    s.d = d;
    s.ng = nmeas + nexc;
    s.best = INFINITY;
    const int P = o->population, G = o->generations, ng = s.ng;
    ga_pop gp = {0};
    if ((rc = part_setup(d, &s.p[0], nmeas, o->allow_meas, o->nfixed_meas, o->fixed_meas, o->dmin_meas,
                         "nmeas", "fixed_meas", "dmin_meas", err)) ||
        (rc = part_setup(d, &s.p[1], nexc, o->allow_exc, o->nfixed_exc, o->fixed_exc, o->dmin_exc, "nexc",
                         "fixed_exc", "dmin_exc", err)) ||
        (rc = work_new(d, nmeas > nexc ? nmeas : nexc, &s.w, err)))
        goto done;
    s.pm = o->mutation < 0.0 ? 1.0 / ng : o->mutation;
    gfst_rng_seed(s.r.s, o->seed);
    if ((rc = ga_alloc(&s, P, G, &gp, err)) != GFST_OK)
        goto done;
    nearest(d, s.knn);
    if ((rc = ga_initial(&s, P, &gp, err)) != GFST_OK)
        goto done;
    int gen = 0, since = 0;
    double last = s.best;
    for (;; gen++) {
        if (history)
            ga_record(history, gen, G, gp.PJ, P);
        if (o->progress)
            o->progress(o->progress_ctx, gen, G);
        if (gen == G || (o->stall > 0 && since >= o->stall))
            break;
        ga_breed(&s, o, gen, &gp);
        int *t = gp.pop;
        gp.pop = gp.nxt;
        gp.nxt = t;
        double *tj = gp.PJ;
        gp.PJ = gp.NJ;
        gp.NJ = tj;
        since = s.best < last ? 0 : since + 1;
        last = s.best;
    }
    if (history)
        for (int g = gen + 1; g <= G; g++)
            history[g] = history[(size_t)G + 1 + g] = NAN;
    if (o->local > 0 && isfinite(s.best)) {
        memcpy(s.tmp, s.bestg, (size_t)ng * sizeof *s.tmp);
        polish(&s, s.tmp, s.best);   /* fitness() keeps the best ever in s.bestg */
    }
    if (s.w.user_rc) {
        rc = gfst_fail(err, GFST_ESTATE, "user", "the objective function failed");
        goto done;
    }
    if (!isfinite(s.best)) {
        rc = gfst_fail(err, GFST_ENOCONV, "cand",
                       "every subset the genetic algorithm met has an undetermined spline (J = Inf)");
        goto done;
    }
    memcpy(meas, s.bestg, (size_t)nmeas * sizeof *meas);
    memcpy(exc, s.bestg + nmeas, (size_t)nexc * sizeof *exc);
    *J = s.best;
    if (ngen)
        *ngen = gen;
    if (nevals)
        *nevals = s.nevals;
done:
    ga_pop_free(&gp);
    ga_free(&s);
    return rc;
}
