/* Controller module: vector fitting of a known rational 2 x 2 system, its real state
 * space, the state-space inverse, the model-based inverse of the SSCS and bad input. */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"

enum { NO = 2, NI = 2, NP = 6, NF = 200 };

/* 6 poles: two real, two pairs; residues and D chosen by hand. */
typedef struct sysdata {
    double complex p[NP];
    double complex R[NO * NI * NP];
    double D[NO * NI];
    double f[NF];
    double complex H[NO * NI * NF];
} sysdata;

static void make_system(sysdata *d)
{
    const double complex p[NP] = {-15.0, -2.0 + I * 2 * M_PI * 7, -2.0 - I * 2 * M_PI * 7,
                                  -4.0 + I * 2 * M_PI * 19, -4.0 - I * 2 * M_PI * 19, -60.0};
    memcpy(d->p, p, sizeof p);
    const double complex r0[4] = {3.0, -1.0, 0.5, 2.0}, r1[4] = {10 + 4 * I, 1 - I, -3 + 2 * I, 8 + 6 * I},
                         r3[4] = {-6 + 9 * I, -1.0, 2 * I, 5 - 5 * I}, r5[4] = {4.0, -2.0, 1.0, 3.0};
    for (int e = 0; e < 4; e++) {
        d->R[e] = r0[e];
        d->R[e + 4] = r1[e];
        d->R[e + 8] = conj(r1[e]);
        d->R[e + 12] = r3[e];
        d->R[e + 16] = conj(r3[e]);
        d->R[e + 20] = r5[e];
    }
    const double D[4] = {1.2, -0.2, 0.3, 0.9};
    memcpy(d->D, D, sizeof D);
    for (int k = 0; k < NF; k++) {
        d->f[k] = 0.5 + 39.5 * k / (NF - 1.0);
        double complex s = I * 2 * M_PI * d->f[k];
        for (int e = 0; e < 4; e++) {
            double complex h = d->D[e];
            for (int n = 0; n < NP; n++)
                h += d->R[e + 4 * n] / (s - d->p[n]);
            d->H[e + 4 * k] = h;
        }
    }
}

static double pole_err(const double complex *a, const double complex *b, int n)
{
    double worst = 0.0;
    for (int i = 0; i < n; i++) {
        double best = INFINITY;
        for (int j = 0; j < n; j++)
            best = fmin(best, cabs(a[i] - b[j]) / cabs(b[j]));
        worst = fmax(worst, best);
    }
    return worst;
}

static void test_fit_exact(void **state)
{
    (void)state;
    sysdata *d = malloc(sizeof *d);
    make_system(d);
    double complex p[NP], R[4 * NP];
    double D[4];
    gfst_ctrl_tf_stats st;
    gfst_ctrl_tf_opts o;
    gfst_ctrl_tf_opts_default(&o);
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, NP, NULL, &o, p, R, D, &st, NULL),
                     GFST_OK);
    assert_true(pole_err(p, d->p, NP) < 1e-10);
    assert_true(st.rms < 1e-12 && st.converged);
    for (int e = 0; e < 4; e++)
        assert_close(D[e], d->D[e], 1e-10);
    /* the same with per-entry weights (the per-entry QR path) */
    double *W = malloc(sizeof(double) * 4 * NF);
    for (int i = 0; i < 4 * NF; i++)
        W[i] = 1.0 + (i % 4) + 0.01 * (i / 4);
    double complex p2[NP];
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, W, NP, NULL, &o, p2, R, D, &st, NULL),
                     GFST_OK);
    assert_true(pole_err(p2, d->p, NP) < 1e-10);
    free(W);
    free(d);
}

/* Order 4 for the 6-pole system: VF does not settle, so the rule "keep the poles of the
 * relocation with the smallest error" decides.  The poles after j relocations, p_j, are
 * chained one relocation per call (max_iter 1 from p_(j-1)); the error of each, e_j,
 * from a fit without relocation (max_iter 0: residues only).  A fit of k relocations
 * must return the best of p_1 .. p_k, with rms min(e_1 .. e_k). */
static void test_fit_best_iteration(void **state)
{
    (void)state;
    enum { NO4 = 4, KMAX = 6 };
    sysdata *d = malloc(sizeof *d);
    make_system(d);
    double complex pj[NO4], pk[NO4], R[4 * NO4];
    double D[4], emin = INFINITY;
    gfst_ctrl_tf_stats st;
    gfst_ctrl_tf_opts o;
    gfst_ctrl_tf_opts_default(&o);
    o.tol = 0.0;
    int changed = 0, worse = 0;
    for (int k = 1; k <= KMAX; k++) {
        o.max_iter = 1;
        assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, NO4, k > 1 ? pj : NULL, &o, pk, R,
                                     D, &st, NULL),
                         GFST_OK);
        memcpy(pj, pk, sizeof pj);
        o.max_iter = 0;
        assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, NO4, pj, &o, pk, R, D, &st, NULL),
                         GFST_OK);
        changed += k > 1 && st.rms < emin;
        worse += st.rms > emin * (1.0 + 1e-8);
        emin = fmin(emin, st.rms);
        o.max_iter = k;
        assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, NO4, NULL, &o, pk, R, D, &st, NULL),
                         GFST_OK);
        assert_int_equal(st.iterations, k);
        assert_close(st.rms, emin, 1e-9 * emin);
    }
    /* the case is not trivial: some later relocation improved on the first, and some
     * was worse than an earlier one (so the best is not simply the last) */
    assert_true(changed > 0 && worse > 0);
    free(d);
}

/* The sigma step's work is shared out over OpenMP threads (blocks of frequencies in fixed
 * slices, or the entries' QRs): the fit must be bitwise the same whatever their number.  Order 4 for the 6-pole system, 12 relocations: the poles wander,
 * so a difference in the last bit would grow into a visible one. */
static void test_fit_threads(void **state)
{
    (void)state;
    enum { NO4 = 4 };
    sysdata *d = malloc(sizeof *d);
    make_system(d);
    for (int k = 0; k < NO * NI * NF; k++)
        d->H[k] *= 1.0 + 0.01 * sin(0.7 * k); /* a perturbation no 4-pole fit matches */
    gfst_ctrl_tf_opts o;
    gfst_ctrl_tf_opts_default(&o);
    o.max_iter = 12;
    o.tol = 0.0;
    double complex p[4][NO4], R[4][4 * NO4];
    double D[4][4];
    gfst_ctrl_tf_stats st[4];
    const int nth[4] = {1, 2, 3, 0};
    for (int t = 0; t < 4; t++) {
        o.nthreads = nth[t];
        assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, NO4, NULL, &o, p[t], R[t], D[t],
                                     &st[t], NULL),
                         GFST_OK);
        assert_int_equal(st[t].iterations, 12);
        assert_int_equal(st[t].normal_steps, 12); /* the normal-equation route throughout */
        assert_memory_equal(p[t], p[0], sizeof p[0]);
        assert_memory_equal(R[t], R[0], sizeof R[0]);
        assert_memory_equal(D[t], D[0], sizeof D[0]);
        assert_memory_equal(&st[t].rms, &st[0].rms, sizeof st[0].rms);
    }
    /* the fit is a fit: error near the perturbation, not zero and not wild */
    assert_true(st[0].rms > 1e-4 && st[0].rms < 0.2);
    /* the same with weights per entry (a QR of each entry's whole matrix) */
    double *W = malloc(sizeof(double) * NO * NI * NF);
    for (int i = 0; i < NO * NI * NF; i++)
        W[i] = 1.0 / cabs(d->H[i]);
    for (int t = 0; t < 4; t++) {
        o.nthreads = nth[t];
        assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, W, NO4, NULL, &o, p[t], R[t], D[t],
                                     &st[t], NULL),
                         GFST_OK);
        assert_int_equal(st[t].normal_steps, 0);
        assert_memory_equal(p[t], p[0], sizeof p[0]);
        assert_memory_equal(R[t], R[0], sizeof R[0]);
        assert_memory_equal(D[t], D[0], sizeof D[0]);
    }
    assert_true(st[0].rms > 1e-4 && st[0].rms < 0.2);
    free(W);
    gfst_err err;
    o.nthreads = -1;
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, NO4, NULL, &o, p[0], R[0], D[0],
                                 NULL, &err),
                     GFST_EARG);
    assert_string_equal(err.arg, "nthreads");
    free(d);
}

/* The two routes of the sigma step (common weights): the refined normal equations and
 * the entries' QRs solve the same least squares, so the fits agree to rounding: a fit
 * that wanders (order 4, perturbed data), a strictly proper one, and an over-ordered fit
 * of exact data (8 poles for 6), where the normal equations are singular and the QRs
 * take over. */
static void test_fit_sigma_routes(void **state)
{
    (void)state;
    sysdata *d = malloc(sizeof *d), *dp = malloc(sizeof *dp);
    make_system(d);
    *dp = *d;
    for (int k = 0; k < NO * NI * NF; k++)
        dp->H[k] *= 1.0 + 0.01 * sin(0.7 * k);
    struct { const sysdata *d; int order, strict, iters, all_normal; } cs[3] = {
        {dp, 4, 0, 12, 1}, {dp, 5, 1, 12, 1}, {d, 8, 0, 6, 0}};
    for (int c = 0; c < 3; c++) {
        double complex p[2][8], R[2][4 * 8];
        double D[2][4];
        gfst_ctrl_tf_stats st[2];
        for (int r = 0; r < 2; r++) {
            gfst_ctrl_tf_opts o;
            gfst_ctrl_tf_opts_default(&o);
            o.max_iter = cs[c].iters;
            o.tol = 0.0;
            o.strict = cs[c].strict;
            o.sigma = r ? GFST_CTRL_SIGMA_QR : GFST_CTRL_SIGMA_AUTO;
            assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, cs[c].d->f, cs[c].d->H, NULL, cs[c].order,
                                         NULL, &o, p[r], R[r], D[r], &st[r], NULL),
                             GFST_OK);
        }
        assert_int_equal(st[1].normal_steps, 0);
        if (cs[c].all_normal)
            assert_int_equal(st[0].normal_steps, cs[c].iters);
        else
            assert_true(st[0].normal_steps < cs[c].iters);
        for (int n = 0; n < cs[c].order; n++)
            assert_true(cabs(p[0][n] - p[1][n]) <= 1e-9 * cabs(p[1][n]));
        assert_close(st[0].rms, st[1].rms, 1e-9 * st[1].rms + 1e-15);
    }
    free(d);
    free(dp);
}

/* The normal route's special branches, against the truth and the QR route: a pole
 * 0.002 from the axis (its Cauchy sums cancel, so cauchy_grams sums those entries
 * directly), and starting poles 1e-9 apart (the residue columns are nearly dependent:
 * CholeskyQR2 gives way to Householder).  A 1 x 1 system with exact samples. */
static void test_fit_normal_branches(void **state)
{
    (void)state;
    enum { N6 = 6 };
    const double complex r[N6] = {3.0, 10 + 4 * I, 10 - 4 * I, -6 + 9 * I, -6 - 9 * I, 4.0};
    double f[NF];
    double complex H[NF];
    for (int c = 0; c < 2; c++) {
        double sig = c == 0 ? 0.002 : 4.0;
        const double complex p[N6] = {-15.0, -2.0 + I * 2 * M_PI * 7, -2.0 - I * 2 * M_PI * 7,
                                      -sig + I * 2 * M_PI * 19, -sig - I * 2 * M_PI * 19, -60.0};
        for (int k = 0; k < NF; k++) {
            f[k] = 0.5 + 39.5 * k / (NF - 1.0);
            double complex s = I * 2 * M_PI * f[k];
            H[k] = 1.2;
            for (int n = 0; n < N6; n++)
                H[k] += r[n] / (s - p[n]);
        }
        const double complex p0[N6] = {-1.0, -2 + I * 2 * M_PI * 10, -2 - I * 2 * M_PI * 10,
                                       -2 + I * 2 * M_PI * 10 * (1 + 1e-9),
                                       -2 - I * 2 * M_PI * 10 * (1 + 1e-9), -30.0};
        double complex pp[2][N6], R[N6];
        double D;
        gfst_ctrl_tf_stats st[2];
        for (int q = 0; q < 2; q++) {
            gfst_ctrl_tf_opts o;
            gfst_ctrl_tf_opts_default(&o);
            o.sigma = q ? GFST_CTRL_SIGMA_QR : GFST_CTRL_SIGMA_NORMAL;
            assert_int_equal(gfst_ctrl_tf_fit(1, 1, NF, f, H, NULL, N6, c == 1 ? p0 : NULL, &o, pp[q], R,
                                         &D, &st[q], NULL),
                             GFST_OK);
            assert_true(pole_err(pp[q], p, N6) < 1e-10);
            assert_true(st[q].rms < 1e-12 && st[q].converged);
        }
        assert_true(st[0].normal_steps >= 1 && st[1].normal_steps == 0);
        assert_true(pole_err(pp[0], pp[1], N6) < 1e-10);
    }
}

static void test_state_space_and_inverse(void **state)
{
    (void)state;
    sysdata *d = malloc(sizeof *d);
    make_system(d);
    enum { NX = NP * NI };
    double A[NX * NX], B[NX * NI], C[NO * NX], Dm[4];
    double Ai[NX * NX], Bi[NX * NI], Ci[NO * NX], Di[4];
    assert_int_equal(gfst_ctrl_tf_ss(NI, NO, NP, d->p, d->R, d->D, A, B, C, Dm, NULL), GFST_OK);
    assert_int_equal(gfst_ctrl_ss_inverse(NX, NI, A, B, C, Dm, Ai, Bi, Ci, Di, NULL), GFST_OK);
    double fe[3] = {0.3, 7.1, 33.0};
    double complex G[4 * 3], Gs[4 * 3], Gi[4 * 3], s[3];
    for (int k = 0; k < 3; k++)
        s[k] = I * 2 * M_PI * fe[k];
    assert_int_equal(gfst_ctrl_tf_eval(NI, NO, NP, d->p, d->R, d->D, 3, fe, G, NULL), GFST_OK);
    assert_int_equal(gfst_la_ss_freqresp_direct(NX, NI, NO, A, B, C, Dm, 3, s, Gs, NULL), GFST_OK);
    assert_int_equal(gfst_la_ss_freqresp_direct(NX, NI, NO, Ai, Bi, Ci, Di, 3, s, Gi, NULL), GFST_OK);
    for (int k = 0; k < 3; k++) {
        const double complex *g = G + 4 * k, *gi = Gi + 4 * k;
        for (int e = 0; e < 4; e++)
            assert_cclose(Gs[e + 4 * k], g[e], 1e-10 * cabs(g[e]) + 1e-12);
        /* G Gi = I */
        for (int j = 0; j < 2; j++)
            for (int i = 0; i < 2; i++)
                assert_cclose(g[i] * gi[2 * j] + g[i + 2] * gi[1 + 2 * j], (double)(i == j), 1e-10);
    }
    /* a singular D has no proper inverse */
    double Dz[4] = {1.0, 2.0, 2.0, 4.0};
    gfst_err err;
    assert_int_equal(gfst_ctrl_ss_inverse(NX, NI, A, B, C, Dz, Ai, Bi, Ci, Di, &err), GFST_ESINGULAR);
    assert_string_equal(err.arg, "D");
    free(d);
}

static void test_model_inverse(void **state)
{
    (void)state;
    /* 2 modes, 2 shakers, one amplifier corner: G_u Gi = s / (s + wc) I */
    const double Mq[4] = {1.0, 0.0, 0.0, 1.0}, Kq[4] = {400.0, 0.0, 0.0, 2500.0},
                 Cq[4] = {0.4, 0.0, 0.0, 1.0}, Pe[4] = {0.8, -0.5, 0.6, 0.9};
    const double m[2] = {0.15, 0.24}, c[2] = {2.0, 3.0}, k[2] = {6340.0, 8440.0},
                 g[2] = {3.0, 5.0}, fa[2] = {0.5, 0.0};
    gfst_sscs sys = {.nm = 2, .n = 2, .Mq = Mq, .Cq = Cq, .Kq = Kq, .Phi_e = Pe,
                     .m = m, .c = c, .k = k, .gain = g, .fa_hz = fa};
    double fc = 0.05;
    int nx = gfst_sscs_inverse_nstates(&sys, fc);
    assert_int_equal(nx, 6);
    double A[36], B[12], C[12], D[4];
    assert_int_equal(gfst_sscs_inverse_state_space(&sys, fc, A, B, C, D, NULL), GFST_OK);
    double f[4] = {0.02, 0.5, 3.0, 40.0};
    double complex Gu[16], Gi[16], s[4];
    for (int j = 0; j < 4; j++)
        s[j] = I * 2 * M_PI * f[j];
    assert_int_equal(gfst_sscs_force_frf(&sys, 4, f, Gu, NULL), GFST_OK);
    assert_int_equal(gfst_la_ss_freqresp_direct(nx, 2, 2, A, B, C, D, 4, s, Gi, NULL), GFST_OK);
    for (int j = 0; j < 4; j++) {
        double complex hp = s[j] / (s[j] + 2 * M_PI * fc);
        const double complex *a = Gu + 4 * j, *b = Gi + 4 * j;
        for (int q = 0; q < 2; q++)
            for (int i = 0; i < 2; i++)
                assert_cclose(a[i] * b[2 * q] + a[i + 2] * b[1 + 2 * q], (i == q) ? hp : 0.0, 1e-9);
    }
    gfst_err err;
    assert_int_equal(gfst_sscs_inverse_state_space(&sys, 0.7, A, B, C, D, &err), GFST_EARG);
    assert_string_equal(err.arg, "corner");
}

static void test_bad_input(void **state)
{
    (void)state;
    sysdata *d = malloc(sizeof *d);
    make_system(d);
    double complex p[NP], R[4 * NP];
    double D[4];
    gfst_err err;
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, 0, NULL, NULL, p, R, D, NULL, &err),
                     GFST_EARG);
    assert_string_equal(err.arg, "order");
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, 5, d->f, d->H, NULL, NP, NULL, NULL, p, R, D, NULL, &err),
                     GFST_EARG);
    assert_string_equal(err.arg, "order");
    d->H[17] = NAN;
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, NP, NULL, NULL, p, R, D, NULL, &err),
                     GFST_ENONFINITE);
    assert_string_equal(err.arg, "H");
    make_system(d);
    d->f[3] = d->f[2];
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, NP, NULL, NULL, p, R, D, NULL, &err),
                     GFST_EARG);
    assert_string_equal(err.arg, "f");
    make_system(d);
    double complex bad[2] = {-1.0 + 2.0 * I, -1.0 + 2.0 * I};
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, 2, bad, NULL, p, R, D, NULL, &err),
                     GFST_EARG);
    assert_string_equal(err.arg, "poles");
    free(d);
}

/* A system with ny = 3 outputs and nu = 2 inputs (H is ny x nu x nf): an exact fit, its
 * evaluation and its state space agree with the data, entry by entry, so that a caller
 * that swaps nu and ny fails. */
static void test_fit_nonsquare(void **state)
{
    (void)state;
    enum { NY = 3, NU = 2, NE = NY * NU, N4 = 4, NX4 = N4 * NU };
    const double complex p[N4] = {-3.0 + I * 2 * M_PI * 6, -3.0 - I * 2 * M_PI * 6, -20.0, -45.0};
    double complex R[NE * N4];
    double D[NE], f[NF];
    double complex *H = malloc(sizeof(double complex) * NE * NF);
    for (int e = 0; e < NE; e++) {
        R[e] = (1.0 + e) + I * (2.0 - 0.5 * e);
        R[e + NE] = conj(R[e]);
        R[e + 2 * NE] = 3.0 - e;
        R[e + 3 * NE] = 0.5 * e - 1.0;
        D[e] = 0.1 * (e + 1);
    }
    for (int k = 0; k < NF; k++) {
        f[k] = 0.5 + 29.5 * k / (NF - 1.0);
        double complex s = I * 2 * M_PI * f[k];
        for (int e = 0; e < NE; e++) {
            H[e + NE * k] = D[e];
            for (int n = 0; n < N4; n++)
                H[e + NE * k] += R[e + NE * n] / (s - p[n]);
        }
    }
    double complex pf[N4], Rf[NE * N4], Hf[NE * 2];
    double Df[NE];
    gfst_ctrl_tf_stats st;
    assert_int_equal(gfst_ctrl_tf_fit(NU, NY, NF, f, H, NULL, N4, NULL, NULL, pf, Rf, Df, &st, NULL),
                     GFST_OK);
    assert_true(pole_err(pf, p, N4) < 1e-10);
    assert_true(st.rms < 1e-12);
    for (int e = 0; e < NE; e++)
        assert_close(Df[e], D[e], 1e-10);
    const double fe[2] = {4.0, 17.0};
    assert_int_equal(gfst_ctrl_tf_eval(NU, NY, N4, pf, Rf, Df, 2, fe, Hf, NULL), GFST_OK);
    double A[NX4 * NX4], B[NX4 * NU], C[NY * NX4], Dm[NE];
    double complex s[2], Gs[NE * 2];
    assert_int_equal(gfst_ctrl_tf_ss(NU, NY, N4, pf, Rf, Df, A, B, C, Dm, NULL), GFST_OK);
    for (int k = 0; k < 2; k++)
        s[k] = I * 2 * M_PI * fe[k];
    assert_int_equal(gfst_la_ss_freqresp_direct(NX4, NU, NY, A, B, C, Dm, 2, s, Gs, NULL), GFST_OK);
    for (int k = 0; k < 2; k++)
        for (int e = 0; e < NE; e++) {
            double complex h = D[e];
            for (int n = 0; n < N4; n++)
                h += R[e + NE * n] / (s[k] - p[n]);
            assert_cclose(Hf[e + NE * k], h, 1e-10 * cabs(h));
            assert_cclose(Gs[e + NE * k], h, 1e-10 * cabs(h));
        }
    free(H);
}

typedef struct progress_log {
    int n, done[64], total[64];
} progress_log;

static void log_progress(void *ctx, int done, int total)
{
    progress_log *l = ctx;
    if (l->n < 64) {
        l->done[l->n] = done;
        l->total[l->n] = total;
    }
    l->n++;
}

/* The progress callback: once per relocation, done = 1, 2, ... of max_iter, on either
 * route; none without relocations. */
static void test_fit_progress(void **state)
{
    (void)state;
    sysdata *d = malloc(sizeof *d);
    make_system(d);
    for (int k = 0; k < NO * NI * NF; k++)
        d->H[k] *= 1.0 + 0.01 * sin(0.7 * k);
    double complex p[4], R[4 * 4];
    double D[4];
    gfst_ctrl_tf_stats st;
    for (int r = 0; r < 3; r++) {
        progress_log lg = {0};
        gfst_ctrl_tf_opts o;
        gfst_ctrl_tf_opts_default(&o);
        o.max_iter = r == 2 ? 0 : 7;
        o.tol = 0.0;
        o.sigma = r == 1 ? GFST_CTRL_SIGMA_QR : GFST_CTRL_SIGMA_AUTO;
        o.progress = log_progress;
        o.progress_ctx = &lg;
        assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, 4, NULL, &o, p, R, D, &st,
                                          NULL),
                         GFST_OK);
        assert_int_equal(lg.n, o.max_iter);
        assert_int_equal(st.iterations, o.max_iter);
        for (int i = 0; i < lg.n; i++) {
            assert_int_equal(lg.done[i], i + 1);
            assert_int_equal(lg.total[i], 7);
        }
    }
    free(d);
}

/* The route enum: GFST_CTRL_SIGMA_NORMAL solves every relocation of a well-posed fit by
 * the normal equations and refuses per-entry weights; a value outside the enum is
 * refused. */
static void test_fit_sigma_enum(void **state)
{
    (void)state;
    sysdata *d = malloc(sizeof *d);
    make_system(d);
    double complex p[NP], R[4 * NP];
    double D[4];
    gfst_ctrl_tf_stats st;
    gfst_ctrl_tf_opts o;
    gfst_ctrl_tf_opts_default(&o);
    assert_int_equal(o.sigma, GFST_CTRL_SIGMA_AUTO);
    assert_int_equal(o.nthreads, 0);
    assert_null(o.progress);
    o.sigma = GFST_CTRL_SIGMA_NORMAL;
    o.max_iter = 5;
    o.tol = 0.0;
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, 4, NULL, &o, p, R, D, &st, NULL),
                     GFST_OK);
    assert_int_equal(st.normal_steps, 5);
    double *W = malloc(sizeof(double) * 4 * NF);
    for (int i = 0; i < 4 * NF; i++)
        W[i] = 1.0 + (i % 4);
    gfst_err err;
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, W, 4, NULL, &o, p, R, D, &st, &err),
                     GFST_EARG);
    assert_string_equal(err.arg, "sigma");
    o.sigma = GFST_CTRL_SIGMA_AUTO; /* per-entry weights: the QR route */
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, W, 4, NULL, &o, p, R, D, &st, NULL),
                     GFST_OK);
    assert_int_equal(st.normal_steps, 0);
    o.sigma = (gfst_ctrl_sigma_route)7;
    assert_int_equal(gfst_ctrl_tf_fit(NI, NO, NF, d->f, d->H, NULL, 4, NULL, &o, p, R, D, &st, &err),
                     GFST_EARG);
    assert_string_equal(err.arg, "sigma");
    free(W);
    free(d);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fit_exact),
        cmocka_unit_test(test_fit_best_iteration),
        cmocka_unit_test(test_fit_threads),
        cmocka_unit_test(test_fit_sigma_routes),
        cmocka_unit_test(test_fit_normal_branches),
        cmocka_unit_test(test_fit_nonsquare),
        cmocka_unit_test(test_fit_progress),
        cmocka_unit_test(test_fit_sigma_enum),
        cmocka_unit_test(test_state_space_and_inverse),
        cmocka_unit_test(test_model_inverse),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
