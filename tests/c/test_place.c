/* Unit tests: point placement objective (against the splines of gfst/spline.h and the
 * formula), condensed force, genetic algorithm (against enumeration), constraints, errors. */
#include "testutil.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"

enum { NC = 10, NA = 24, NM = 2, NKF = 2 };

/* A small problem: 10 candidates on a 1 x 0.5 plate, 24 aero points, two smooth "modes"
 * known in closed form (values and x-slopes). */
typedef struct fixture {
    double xy[2 * NC], xa[2 * NA], xl[2 * NA];
    double phi[NC * NM], pc[NA * NM], px[NA * NM], pl[NA * NM];
    int m;
    double *Gz, *Gx, *Ge, *Rz, *Rx, *Re, nz[NM], nx[NM], ne[NM];
    gfst_place_data d;
} fixture;

static double mode(int i, double x, double y, double *dx)
{
    if (i == 0) {   /* bending */
        *dx = 0.2 * y * y;
        return y * y * (1.0 + 0.2 * x);
    }
    *dx = -y * cos(x);   /* twist */
    return -y * sin(x) + 0.1 * y;
}

static void setup(fixture *f)
{
    for (int c = 0; c < NC; c++) {
        f->xy[c] = 0.1 + 0.85 * fmod(0.37 * c + 0.11 * c * c, 1.0);
        f->xy[NC + c] = 0.05 + 0.42 * fmod(0.61 * c + 0.07, 1.0);
    }
    for (int a = 0; a < NA; a++) {
        double x = 0.05 + 0.9 * (a % 6) / 5.0, y = 0.06 + 0.4 * (a / 6) / 3.0;
        f->xa[a] = x + 0.1;
        f->xa[NA + a] = y;
        f->xl[a] = x - 0.02;
        f->xl[NA + a] = y;
    }
    for (int i = 0; i < NM; i++) {
        double dx;
        for (int c = 0; c < NC; c++)
            f->phi[c + NC * i] = mode(i, f->xy[c], f->xy[NC + c], &dx);
        for (int a = 0; a < NA; a++) {
            f->pc[a + NA * i] = mode(i, f->xa[a], f->xa[NA + a], &f->px[a + NA * i]);
            f->pl[a + NA * i] = mode(i, f->xl[a], f->xl[NA + a], &dx);
        }
    }
    f->m = gfst_place_npoly(GFST_PLACE_IPS) + NC;
    size_t mm = (size_t)f->m * f->m, mr = (size_t)f->m * NM;
    f->Gz = malloc(mm * sizeof(double));
    f->Gx = malloc(mm * sizeof(double));
    f->Ge = malloc(mm * sizeof(double));
    f->Rz = malloc(mr * sizeof(double));
    f->Rx = malloc(mr * sizeof(double));
    f->Re = malloc(mr * sizeof(double));
    gfst_err e;
    assert_int_equal(gfst_place_factor(GFST_PLACE_IPS, NC, f->xy, NA, f->xa, NA, f->xl, NM, f->pc, f->px, f->pl,
                                       f->Gz, f->Gx, f->Ge, f->Rz, f->Rx, f->Re, f->nz, f->nx, f->ne, &e),
                     GFST_OK);
    memset(&f->d, 0, sizeof f->d);
    f->d.ncand = NC;
    f->d.nmodes = NM;
    f->d.spline = GFST_PLACE_IPS;
    f->d.xy = f->xy;
    f->d.phi = f->phi;
    f->d.objective = GFST_PLACE_MODES;
    f->d.w_s = 0.7;
    f->d.Gz = f->Gz;
    f->d.Gx = f->Gx;
    f->d.Ge = f->Ge;
    f->d.Rz = f->Rz;
    f->d.Rx = f->Rx;
    f->d.Re = f->Re;
    f->d.nz = f->nz;
    f->d.nx = f->nx;
    f->d.ne = f->ne;
}

static void teardown(fixture *f)
{
    free(f->Gz);
    free(f->Gx);
    free(f->Ge);
    free(f->Rz);
    free(f->Rx);
    free(f->Re);
}

/* sum_i ||G phi_i(S) - ref_i||^2 / ||ref_i||^2 with G from the public spline. */
static double misfit_direct(const fixture *f, int n, const int *S, const double *xa, const double *ref, int slope)
{
    double xs[NC], ys[NC], Gz[NA * NC], Gx[NA * NC], J = 0.0;
    for (int q = 0; q < n; q++) {
        xs[q] = f->xy[S[q]];
        ys[q] = f->xy[NC + S[q]];
    }
    assert_int_equal(gfst_spline_ips(n, xs, ys, NA, xa, xa + NA, Gz, Gx, NULL), GFST_OK);
    const double *G = slope ? Gx : Gz;
    for (int i = 0; i < NM; i++) {
        double e2 = 0.0, r2 = 0.0;
        for (int a = 0; a < NA; a++) {
            double w = 0.0;
            for (int q = 0; q < n; q++)
                w += G[a + NA * q] * f->phi[S[q] + NC * i];
            e2 += (w - ref[a + NA * i]) * (w - ref[a + NA * i]);
            r2 += ref[a + NA * i] * ref[a + NA * i];
        }
        J += e2 / r2;
    }
    return J;
}

static void test_objective_direct(void **state)
{
    (void)state;
    fixture f;
    setup(&f);
    int im[2 * 5] = {0, 1, 2, 3, 4, 9, 8, 6, 5, 7}, ie[2 * 4] = {1, 2, 3, 5, 6, 7, 8, 9};   /* 2 subsets */
    double J[2];
    gfst_err e;
    assert_int_equal(gfst_place_objective(&f.d, 2, 5, im, 4, ie, J, &e), GFST_OK);
    for (int s = 0; s < 2; s++) {
        int m[5], x[4];
        for (int q = 0; q < 5; q++)
            m[q] = im[s + 2 * q];
        for (int q = 0; q < 4; q++)
            x[q] = ie[s + 2 * q];
        double ref = misfit_direct(&f, 5, m, f.xa, f.pc, 0) + 0.7 * misfit_direct(&f, 5, m, f.xa, f.px, 1) +
                     misfit_direct(&f, 4, x, f.xl, f.pl, 0);
        assert_close(J[s], ref, 1e-10 * ref);
        assert_true(ref > 1e-4);
    }
    teardown(&f);
}

static void test_objective_plane_and_collinear(void **state)
{
    (void)state;
    fixture f;
    setup(&f);
    /* plane "modes": the plate spline reproduces them, J = 0 */
    for (int i = 0; i < NM; i++) {
        for (int c = 0; c < NC; c++)
            f.phi[c + NC * i] = 0.3 + (i + 1) * f.xy[c] - 0.5 * f.xy[NC + c];
        for (int a = 0; a < NA; a++) {
            f.pc[a + NA * i] = 0.3 + (i + 1) * f.xa[a] - 0.5 * f.xa[NA + a];
            f.px[a + NA * i] = i + 1;
            f.pl[a + NA * i] = 0.3 + (i + 1) * f.xl[a] - 0.5 * f.xl[NA + a];
        }
    }
    assert_int_equal(gfst_place_factor(GFST_PLACE_IPS, NC, f.xy, NA, f.xa, NA, f.xl, NM, f.pc, f.px, f.pl, f.Gz,
                                       f.Gx, f.Ge, f.Rz, f.Rx, f.Re, f.nz, f.nx, f.ne, NULL),
                     GFST_OK);
    int im[3] = {0, 4, 7}, ie[3] = {2, 5, 9};
    double J;
    assert_int_equal(gfst_place_objective(&f.d, 1, 3, im, 3, ie, &J, NULL), GFST_OK);
    assert_close(J, 0.0, 1e-9);
    /* three collinear candidates: J = Inf */
    f.xy[1] = 0.2; f.xy[NC + 1] = 0.1;
    f.xy[2] = 0.4; f.xy[NC + 2] = 0.2;
    f.xy[3] = 0.6; f.xy[NC + 3] = 0.3;
    int col[3] = {1, 2, 3};
    assert_int_equal(gfst_place_objective(&f.d, 1, 3, col, 3, ie, &J, NULL), GFST_OK);
    assert_true(isinf(J) && J > 0);
    teardown(&f);
}

static void test_condensed(void **state)
{
    (void)state;
    fixture f;
    setup(&f);
    /* a synthetic aero operator W_j (NA x NA complex): Qc = B_lp' W (B_x + i k B_z) */
    const double k[NKF] = {0.1, 0.7};
    int m = f.m;
    double *Bz = malloc(sizeof(double) * NA * m), *Bx = malloc(sizeof(double) * NA * m);
    double *Bl = malloc(sizeof(double) * NA * m);
    double complex *W = malloc(sizeof(double complex) * NA * NA * NKF);
    double complex *Qc = calloc((size_t)m * m * NKF, sizeof(double complex));
    double complex Qhh[NM * NM * NKF], Q[NM * NM * NKF];
    assert_int_equal(gfst_place_basis(GFST_PLACE_IPS, NC, f.xy, NA, f.xa, Bz, Bx, NULL), GFST_OK);
    assert_int_equal(gfst_place_basis(GFST_PLACE_IPS, NC, f.xy, NA, f.xl, Bl, NULL, NULL), GFST_OK);
    for (int j = 0; j < NKF; j++)
        for (int b = 0; b < NA; b++)
            for (int a = 0; a < NA; a++)
                W[a + NA * b + NA * NA * j] = (a == b ? 2.0 : 0.0) + 0.1 * sin(a + 2.0 * b + j) + 0.05 * I * cos(3.0 * a - b);
    for (int j = 0; j < NKF; j++)
        for (int c2 = 0; c2 < m; c2++)
            for (int c1 = 0; c1 < m; c1++) {
                double complex s = 0.0;
                for (int a = 0; a < NA; a++)
                    for (int b = 0; b < NA; b++)
                        s += Bl[a + NA * c1] * W[a + NA * b + NA * NA * j] * (Bx[b + NA * c2] + I * k[j] * Bz[b + NA * c2]);
                Qc[c1 + m * c2 + (size_t)m * m * j] = s;
            }
    memset(Qhh, 0, sizeof Qhh);
    f.d.objective = GFST_PLACE_GAF;
    f.d.nk = NKF;
    f.d.Qc = Qc;
    f.d.Qhh = Qhh;
    int im[5] = {0, 1, 2, 3, 4}, ie[4] = {5, 6, 7, 8};
    assert_int_equal(gfst_place_condensed(&f.d, 5, im, 4, ie, Q, NULL), GFST_OK);
    /* direct: Phi_e' Ge' W (Gx + i k Gz) Phi_m with the public spline */
    double xs[5], ys[5], xe[4], ye[4], Gz[NA * 5], Gx[NA * 5], Ge[NA * 4];
    for (int q = 0; q < 5; q++) {
        xs[q] = f.xy[im[q]];
        ys[q] = f.xy[NC + im[q]];
    }
    for (int q = 0; q < 4; q++) {
        xe[q] = f.xy[ie[q]];
        ye[q] = f.xy[NC + ie[q]];
    }
    assert_int_equal(gfst_spline_ips(5, xs, ys, NA, f.xa, f.xa + NA, Gz, Gx, NULL), GFST_OK);
    assert_int_equal(gfst_spline_ips(4, xe, ye, NA, f.xl, f.xl + NA, Ge, NULL, NULL), GFST_OK);
    for (int j = 0; j < NKF; j++)
        for (int i2 = 0; i2 < NM; i2++)
            for (int i1 = 0; i1 < NM; i1++) {
                double complex s = 0.0;
                for (int a = 0; a < NA; a++) {
                    double u = 0.0;
                    for (int q = 0; q < 4; q++)
                        u += Ge[a + NA * q] * f.phi[ie[q] + NC * i1];
                    for (int b = 0; b < NA; b++) {
                        double complex v = 0.0;
                        for (int q = 0; q < 5; q++)
                            v += (Gx[b + NA * q] + I * k[j] * Gz[b + NA * q]) * f.phi[im[q] + NC * i2];
                        s += u * W[a + NA * b + NA * NA * j] * v;
                    }
                }
                assert_cclose(Q[i1 + NM * i2 + NM * NM * j], s, 1e-10 * cabs(s) + 1e-13);
                Qhh[i1 + NM * i2 + NM * NM * j] = s * (1.0 + 0.1 * (i1 == i2));
            }
    /* the GAF objective: relative Frobenius error against Qhh */
    double J, e2 = 0.0, r2 = 0.0;
    for (int i = 0; i < NM * NM * NKF; i++) {
        e2 += pow(cabs(Q[i] - Qhh[i]), 2);
        r2 += pow(cabs(Qhh[i]), 2);
    }
    assert_int_equal(gfst_place_objective(&f.d, 1, 5, im, 4, ie, &J, NULL), GFST_OK);
    assert_close(J, sqrt(e2 / r2), 1e-10);
    free(Bz);
    free(Bx);
    free(Bl);
    free(W);
    free(Qc);
    teardown(&f);
}

/* next 3-subset of 0..n-1 in lexicographic order; 0 at the end */
static int next3(int *s, int n)
{
    for (int i = 2; i >= 0; i--)
        if (s[i] < n - 3 + i) {
            s[i]++;
            for (int j = i + 1; j < 3; j++)
                s[j] = s[j - 1] + 1;
            return 1;
        }
    return 0;
}

static void test_ga_enumeration(void **state)
{
    (void)state;
    fixture f;
    setup(&f);
    /* all 120 x 120 pairs of 3-subsets */
    double best = INFINITY;
    int a[3] = {0, 1, 2}, n = 0;
    do {
        int b[3] = {0, 1, 2};
        do {
            double J;
            assert_int_equal(gfst_place_objective(&f.d, 1, 3, a, 3, b, &J, NULL), GFST_OK);
            best = fmin(best, J);
            n++;
        } while (next3(b, NC));
    } while (next3(a, NC));
    assert_int_equal(n, 120 * 120);
    gfst_place_ga_opts o;
    gfst_place_ga_opts_default(&o);
    o.population = 24;
    o.generations = 50;
    int hits = 0;
    for (int seed = 1; seed <= 10; seed++) {
        o.seed = (uint64_t)seed;
        int m[3], e[3], ngen;
        long nev;
        double J, hist[2 * 51];
        assert_int_equal(gfst_place_ga(&f.d, 3, 3, &o, m, e, &J, hist, &ngen, &nev, NULL), GFST_OK);
        assert_true(nev < n / 10);
        assert_true(J >= best * (1 - 1e-12));
        hits += fabs(J - best) <= 1e-12 * best;
        assert_int_equal(ngen, 50);
        assert_true(J <= hist[50]);
        double Jc;
        assert_int_equal(gfst_place_objective(&f.d, 1, 3, m, 3, e, &Jc, NULL), GFST_OK);
        assert_close(Jc, J, 1e-14 * J);
    }
    assert_true(hits >= 9);
    teardown(&f);
}

static void test_ga_constraints(void **state)
{
    (void)state;
    fixture f;
    setup(&f);
    gfst_place_ga_opts o;
    gfst_place_ga_opts_default(&o);
    unsigned char allow[NC];
    for (int c = 0; c < NC; c++)
        allow[c] = c != 4;
    int fixed = 7;
    o.generations = 15;
    o.dmin_exc = 0.25;
    o.allow_exc = allow;
    o.nfixed_exc = 1;
    o.fixed_exc = &fixed;
    int m[4], e[3], ngen, m2[4], e2[3];
    long nev;
    double J, J2;
    assert_int_equal(gfst_place_ga(&f.d, 4, 3, &o, m, e, &J, NULL, &ngen, &nev, NULL), GFST_OK);
    int has = 0;
    for (int i = 0; i < 3; i++) {
        assert_true(e[i] != 4);
        has |= e[i] == fixed;
        for (int j = i + 1; j < 3; j++)
            assert_true(hypot(f.xy[e[i]] - f.xy[e[j]], f.xy[NC + e[i]] - f.xy[NC + e[j]]) >= 0.25);
        if (i)
            assert_true(e[i] > e[i - 1]);
    }
    assert_true(has);
    assert_int_equal(gfst_place_ga(&f.d, 4, 3, &o, m2, e2, &J2, NULL, &ngen, &nev, NULL), GFST_OK);
    assert_true(J2 == J && !memcmp(m, m2, sizeof m) && !memcmp(e, e2, sizeof e));   /* same seed */
    /* no set satisfies the distance */
    gfst_err err;
    o.dmin_exc = 5.0;
    o.nfixed_exc = 0;
    assert_int_equal(gfst_place_ga(&f.d, 4, 3, &o, m, e, &J, NULL, &ngen, &nev, &err), GFST_EARG);
    assert_string_equal(err.arg, "dmin_exc");
    teardown(&f);
}

/* A caller's objective: J = sum of squared distances of the chosen candidates from a target
 * point, minimal for the candidates nearest to it; the call count is the GA's evaluations. */
typedef struct user_ctx {
    const double *xy;
    long calls;
    int fail_at;
} user_ctx;

static int user_J(void *ctx, int nmeas, const int *meas, int nexc, const int *exc, double *J)
{
    user_ctx *u = ctx;
    if (++u->calls == u->fail_at)
        return 1;
    double s = 0.0;
    for (int q = 0; q < nmeas + nexc; q++) {
        int i = q < nmeas ? meas[q] : exc[q - nmeas];
        double dx = u->xy[i] - 0.8, dy = u->xy[NC + i] - 0.1;
        s += dx * dx + dy * dy;
    }
    *J = s;
    return 0;
}

static void test_user_objective(void **state)
{
    (void)state;
    fixture f;
    setup(&f);
    user_ctx u = {f.xy, 0, 0};
    gfst_place_data d = f.d;
    d.objective = GFST_PLACE_USER;
    d.user = user_J;
    d.user_ctx = &u;
    /* the 2 candidates nearest to the target, by enumeration */
    double best = INFINITY;
    for (int a = 0; a < NC; a++)
        for (int b = a + 1; b < NC; b++)
            for (int c = 0; c < NC; c++) {
                int m[2] = {a, b}, e[1] = {c};
                double J;
                assert_int_equal(gfst_place_objective(&d, 1, 2, m, 1, e, &J, NULL), GFST_OK);
                best = fmin(best, J);
            }
    gfst_place_ga_opts o;
    gfst_place_ga_opts_default(&o);
    o.population = 12;
    o.generations = 20;
    int m[2], e[1], ngen;
    long nev;
    double J;
    u.calls = 0;
    assert_int_equal(gfst_place_ga(&d, 2, 1, &o, m, e, &J, NULL, &ngen, &nev, NULL), GFST_OK);
    assert_close(J, best, 1e-14);
    assert_int_equal(u.calls, nev);        /* one call per distinct subset */
    /* sets of one point are allowed (no spline), a failing objective stops with GFST_ESTATE */
    u.fail_at = (int)u.calls + 5;
    gfst_err err;
    gfst_err_clear(&err);
    assert_int_equal(gfst_place_ga(&d, 1, 1, &o, m, e, &J, NULL, &ngen, &nev, &err), GFST_ESTATE);
    assert_string_equal(err.arg, "user");
    d.user = NULL;
    assert_int_equal(gfst_place_objective(&d, 1, 2, m, 1, e, &J, NULL), GFST_EARG);
    teardown(&f);
}

static void test_bad_input(void **state)
{
    (void)state;
    fixture f;
    setup(&f);
    gfst_err e;
    double J;
    int ok[3] = {0, 1, 2}, dup[3] = {0, 1, 1}, out[3] = {0, 1, NC};
    assert_int_equal(gfst_place_objective(&f.d, 1, 3, dup, 3, ok, &J, &e), GFST_EARG);
    assert_string_equal(e.arg, "imeas");
    assert_int_equal(gfst_place_objective(&f.d, 1, 3, ok, 3, out, &J, &e), GFST_EARG);
    assert_string_equal(e.arg, "iexc");
    assert_int_equal(gfst_place_objective(&f.d, 1, 2, ok, 3, ok, &J, &e), GFST_ESIZE);
    assert_int_equal(gfst_place_objective(NULL, 1, 3, ok, 3, ok, &J, &e), GFST_EARG);
    f.d.w_s = -1;
    assert_int_equal(gfst_place_objective(&f.d, 1, 3, ok, 3, ok, &J, &e), GFST_EARG);
    assert_string_equal(e.arg, "w_s");
    f.d.w_s = 1;
    gfst_place_ga_opts o;
    gfst_place_ga_opts_default(&o);
    int m[NC + 1], x[3];
    assert_int_equal(gfst_place_ga(&f.d, NC + 1, 3, &o, m, x, &J, NULL, NULL, NULL, &e), GFST_ESIZE);
    assert_string_equal(e.arg, "nmeas");
    o.population = 2;
    assert_int_equal(gfst_place_ga(&f.d, 3, 3, &o, m, x, &J, NULL, NULL, NULL, &e), GFST_EARG);
    assert_string_equal(e.arg, "population");
    /* NaN modes, coincident candidates */
    f.pc[3] = NAN;
    assert_int_equal(gfst_place_factor(GFST_PLACE_IPS, NC, f.xy, NA, f.xa, NA, f.xl, NM, f.pc, f.px, f.pl, f.Gz,
                                       f.Gx, f.Ge, f.Rz, f.Rx, f.Re, f.nz, f.nx, f.ne, &e),
                     GFST_ENONFINITE);
    assert_string_equal(e.arg, "phi_cp");
    f.pc[3] = 0.1;
    f.xy[1] = f.xy[0];
    f.xy[NC + 1] = f.xy[NC];
    assert_int_equal(gfst_place_factor(GFST_PLACE_IPS, NC, f.xy, NA, f.xa, NA, f.xl, NM, f.pc, f.px, f.pl, f.Gz,
                                       f.Gx, f.Ge, f.Rz, f.Rx, f.Re, f.nz, f.nx, f.ne, &e),
                     GFST_EARG);
    assert_string_equal(e.arg, "cand");
    teardown(&f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_objective_direct),
        cmocka_unit_test(test_objective_plane_and_collinear),
        cmocka_unit_test(test_condensed),
        cmocka_unit_test(test_ga_enumeration),
        cmocka_unit_test(test_ga_constraints),
        cmocka_unit_test(test_user_objective),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
