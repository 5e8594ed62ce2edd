/* The GFST loop run from C alone with the real-time step (rt.h): a rigid typical section
 * (plunge h, pitch alpha) with two shakers and two displacement sensors.
 *
 * - Aerodynamics: Theodorsen's strip theory (Bisplinghoff, Ashley and Halfman,
 *   Aeroelasticity, 1955, Eq. 5-308 form) with R. T. Jones' approximation of C(k),
 *   C(p) = 1 - 0.165 p/(p + 0.0455) - 0.335 p/(p + 0.3), p = s b/V (NACA Report 681, 1940):
 *   an exact Roger-form RFA with two lag roots, so no fit is needed.
 * - Condensed force (paper Eq. 34): f_e = qinf Q_em(p) z_m with Q_em = Phi_e^-T Q Phi_m^-1,
 *   which gives exactly the modal forces Phi_e' f_e = qinf Q q.
 * - Structure and shakers: the SSCS of src/sscs.c (u_c -> f_er, z_m), discretised by ZOH,
 *   the force controller u_c = f_e / gain through a first-order 200 Hz low-pass.
 * - The force path (RFA + controller) runs in gfst_rt_step at fs; the accelerations are
 *   sampled just before the new u_c is applied.
 * It prints the flutter speed of the section alone (gfst_flutter_ss) and the growth rate
 * of the sensor-1 response of the loop at 0.9 and 1.1 times that speed, with and without
 * the one-sample compute delay, and with displacement sensors whose estimators and delay
 * compensation gfst_rt_create designs (gfst_rt_opts), next to the least-damped root of
 * the section alone.
 *
 * Build: make (-> build/examples/gfst_rt_loop); run: build/examples/gfst_rt_loop; or, after
 * make install, cc gfst_rt_loop.c $(pkg-config --cflags --libs gfst).  Only gfst's API is
 * used (the few small products here are plain loops). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/gfst.h"

/* Assumed values, in one place: a section with a = -0.2, x_alpha = 0.1, r_alpha^2 = 0.24,
 * mass ratio 20, w_h / w_alpha = 0.4, f_alpha = 10 Hz, b = 0.5 m, 1 m span. */
static const double b = 0.5, a_ea = -0.2, x_alpha = 0.1, r2 = 0.24, mu = 20.0;
static const double f_alpha = 10.0, w_ratio = 0.4, rho = 1.225;
static const double x_meas[2] = {-0.3, 0.3}, x_exc[2] = {-0.2, 0.4};  /* m aft of the axis */
static const double sh_m[2] = {0.05, 0.05}, sh_c[2] = {0.5, 0.5}, sh_k[2] = {500.0, 500.0};
static const double sh_gain[2] = {50.0, 50.0}, sh_fa[2] = {0.0, 0.0};
static const double f_lp = 200.0, fs = 5000.0, t_end = 3.0;
static const double jones_a[2] = {0.165, 0.335}, jones_beta[2] = {0.0455, 0.3};

enum { NQ = 2, NL = 2, NSL = NQ * NL };

/* Q(p) q = generalised forces / qinf on [h (down), alpha (nose up)], in Roger form:
 * each entry c0 + c1 p + c2 p^2 + sum_l g_l p/(p + beta_l).  From
 * L/qinf = h [2 pi p^2 + 4 pi C p] + alpha b [2 pi p - 2 pi a p^2 + 4 pi C + 4 pi (1/2 - a) C p],
 * M/qinf = h b [2 pi a p^2 + 4 pi (a + 1/2) C p]
 *        + alpha b^2 [-2 pi (1/2 - a) p - 2 pi (1/8 + a^2) p^2 + 4 pi (a + 1/2) C + 4 pi (a + 1/2)(1/2 - a) C p],
 * Q_h = -L, Q_alpha = M, with C = 1 - sum a_l p/(p + beta_l) and
 * C p = (1 - sum a_l) p + sum a_l beta_l p/(p + beta_l). */
static void section_rfa(double *A0, double *A1, double *A2, double *D, double *E, double *Rd)
{
    const double a = a_ea, pi = M_PI;
    /* per entry (row-major h, alpha): plain p, plain p^2, coefficient of C, of C p */
    double cp[4], cp2[4], g0[4], g1[4];
    double Lh[4] = {0.0, 2 * pi, 0.0, 4 * pi};
    double La[4] = {2 * pi * b, -2 * pi * b * a, 4 * pi * b, 4 * pi * b * (0.5 - a)};
    double Mh[4] = {0.0, 2 * pi * b * a, 0.0, 4 * pi * b * (a + 0.5)};
    double Ma[4] = {-2 * pi * b * b * (0.5 - a), -2 * pi * b * b * (0.125 + a * a), 4 * pi * b * b * (a + 0.5),
                    4 * pi * b * b * (a + 0.5) * (0.5 - a)};
    const double *rows[4] = {Lh, La, Mh, Ma};
    const double sgn[4] = {-1.0, -1.0, 1.0, 1.0};
    for (int e = 0; e < 4; e++) {
        cp[e] = sgn[e] * rows[e][0];
        cp2[e] = sgn[e] * rows[e][1];
        g0[e] = sgn[e] * rows[e][2];
        g1[e] = sgn[e] * rows[e][3];
    }
    double asum = jones_a[0] + jones_a[1];
    memset(D, 0, sizeof(double) * NQ * NSL);
    for (int e = 0; e < 4; e++) {
        int i = e / 2, j = e % 2, idx = i + NQ * j;   /* column-major */
        A0[idx] = g0[e];
        A1[idx] = cp[e] + g1[e] * (1.0 - asum);
        A2[idx] = cp2[e];
        for (int l = 0; l < NL; l++)
            E[(l * NQ + i) + NSL * j] = -g0[e] * jones_a[l] + g1[e] * jones_a[l] * jones_beta[l];
    }
    /* Roger: D = [I I], R = blkdiag(-beta_l I) */
    for (int l = 0; l < NL; l++)
        for (int i = 0; i < NQ; i++) {
            D[i + NQ * (l * NQ + i)] = 1.0;
            Rd[l * NQ + i] = -jones_beta[l];
        }
}

/* X = inv(P) for a 2 x 2 P (column-major), by its adjugate; 1 if P is singular. */
static int inverse2(const double *P, double *X)
{
    double det = P[0] * P[3] - P[1] * P[2];
    if (!(fabs(det) > 1e-12 * (fabs(P[0] * P[3]) + fabs(P[1] * P[2]))))
        return 1;
    X[0] = P[3] / det;
    X[1] = -P[1] / det;
    X[2] = -P[2] / det;
    X[3] = P[0] / det;
    return 0;
}

/* C = op(A) B, op(A) m x k (A' when ta), B k x n, all column-major. */
static void matmul(int ta, int m, int n, int k, const double *A, const double *B, double *C)
{
    for (int j = 0; j < n; j++)
        for (int i = 0; i < m; i++) {
            double sum = 0.0;
            for (int l = 0; l < k; l++)
                sum += (ta ? A[l + k * i] : A[i + m * l]) * B[l + k * j];
            C[i + m * j] = sum;
        }
}

/* y = A x (+ y when acc), A m x n column-major. */
static void matvec(int m, int n, const double *A, const double *x, int acc, double *y)
{
    for (int i = 0; i < m; i++) {
        double sum = acc ? y[i] : 0.0;
        for (int j = 0; j < n; j++)
            sum += A[i + m * j] * x[j];
        y[i] = sum;
    }
}

/* Y = Pei' A Pmi for 2 x 2 matrices. */
static void condense(const double *Pei, const double *A, const double *Pmi, double *Y)
{
    double T[4];
    matmul(1, 2, 2, 2, Pei, A, T);
    matmul(0, 2, 2, 2, T, Pmi, Y);
}

/* Growth rate (1/s) of y from the rms of two windows. */
static double growth(const double *y, long n, double dt)
{
    long w = lround(0.5 / dt), i1 = lround(0.5 / dt), i2 = n - w;
    double s1 = 0.0, s2 = 0.0;
    for (long k = 0; k < w; k++) {
        s1 += y[i1 + k] * y[i1 + k];
        s2 += y[i2 + k] * y[i2 + k];
    }
    return log(sqrt(s2 / s1)) / ((double)(i2 - i1) * dt);
}

int main(void)
{
    gfst_err e;
    gfst_err_clear(&e);
    /* structure */
    double m = mu * M_PI * rho * b * b, S = m * x_alpha * b, Ia = m * r2 * b * b;
    double wa = 2 * M_PI * f_alpha, wh = w_ratio * wa;
    double Mq[4] = {m, S, S, Ia}, Cq[4] = {0.0, 0.0, 0.0, 0.0}, Kq[4] = {m * wh * wh, 0.0, 0.0, Ia * wa * wa};
    double A0[4], A1[4], A2[4], D[NQ * NSL], E[NSL * NQ], Rd[NSL];
    section_rfa(A0, A1, A2, D, E, Rd);
    /* flutter of the section alone */
    enum { NV = 400 };
    double Vg[NV];
    double complex s[NQ * NV];
    for (int i = 0; i < NV; i++)
        Vg[i] = 5.0 + 0.5 * i;
    gfst_flutter_res fr;
    gfst_status rc = gfst_flutter_ss(NQ, Mq, Cq, Kq, NSL, A0, A1, A2, D, E, Rd, NV, Vg, rho, b, NULL, s, &fr, &e);
    if (rc || !isfinite(fr.Vf)) {
        fprintf(stderr, "flutter of the section: %s\n", rc ? e.msg : "none found below 205 m/s");
        return 1;
    }
    printf("typical section (b = %g m, a = %g, mass ratio %g, f_alpha = %g Hz), Jones' C(k):\n", b, a_ea, mu,
           f_alpha);
    printf("  flutter of the section alone (gfst_flutter_ss): %.2f m/s, %.2f Hz\n", fr.Vf, fr.ff);

    /* condensed force: Q_em = Pe^-T Q Pm^-1 per matrix, D_em = Pe^-T D, E_em = E Pm^-1 */
    double Pm[4] = {1.0, 1.0, x_meas[0], x_meas[1]}, Pe[4] = {1.0, 1.0, x_exc[0], x_exc[1]};
    double Pmi[4], Pei[4];
    if (inverse2(Pm, Pmi) || inverse2(Pe, Pei))
        return 1;
    double B0[4], B1[4], B2[4], De[NQ * NSL], Ee[NSL * NQ];
    condense(Pei, A0, Pmi, B0);
    condense(Pei, A1, Pmi, B1);
    condense(Pei, A2, Pmi, B2);
    matmul(1, 2, NSL, 2, Pei, D, De);
    matmul(0, NSL, 2, 2, E, Pmi, Ee);

    /* SSCS: u_c -> [f_er; z_m], state [q; qdot] */
    gfst_sscs sys = {NQ, 2, Mq, Cq, Kq, Pe, sh_m, sh_c, sh_k, sh_gain, sh_fa};
    int nx = gfst_sscs_nstates(&sys), ny = 2 + 2;
    double *Ap = malloc(sizeof(double) * (size_t)nx * nx), *Bp = malloc(sizeof(double) * (size_t)nx * 2);
    double *Cp = malloc(sizeof(double) * (size_t)ny * nx), *Dp = malloc(sizeof(double) * (size_t)ny * 2);
    double *Ad = malloc(sizeof(double) * (size_t)nx * nx), *Bd = malloc(sizeof(double) * (size_t)nx * 2);
    double *xp = malloc(sizeof(double) * (size_t)nx), *xn = malloc(sizeof(double) * (size_t)nx);
    double *dx = malloc(sizeof(double) * (size_t)nx);
    long nstep = lround(t_end * fs);
    double *z1 = malloc(sizeof(double) * (size_t)nstep);
    if (!Ap || !Bp || !Cp || !Dp || !Ad || !Bd || !xp || !xn || !dx || !z1)
        return 1;
    rc = gfst_sscs_state_space(&sys, 2, Pm, Ap, Bp, Cp, Dp, &e);
    rc = rc ? rc : gfst_lsim_zoh(nx, 2, Ap, Bp, 1.0 / fs, Ad, Bd, &e);
    if (rc) {
        fprintf(stderr, "plant: %s\n", e.msg);
        return 1;
    }
    /* controller u_c = f_e / gain through w_lp / (s + w_lp) */
    double wl = 2 * M_PI * f_lp;
    double Ac[4] = {-wl, 0, 0, -wl}, Bc[4] = {wl / sh_gain[0], 0, 0, wl / sh_gain[1]}, Cc[4] = {1, 0, 0, 1},
           Dc[4] = {0, 0, 0, 0};
    gfst_rt_ctrl ctrl = {2, Ac, Bc, Cc, Dc};

    printf("  loop: shakers %g kg, SSCS discretised by ZOH at %g Hz, controller 1/gain with a %g Hz low-pass\n",
           sh_m[0], fs, f_lp);
    printf("%10s %24s %24s  %s\n", "V (m/s)", "loop growth z1 (1/s)", "section Re(s) max (1/s)", "compute delay");
    const double fac[2] = {0.9, 1.1};
    for (int iv = 0; iv < 2; iv++) {
        double V = fac[iv] * fr.Vf, sig = -INFINITY;
        double complex sv[NQ];
        gfst_flutter_res r1;
        if (gfst_flutter_ss(NQ, Mq, Cq, Kq, NSL, A0, A1, A2, D, E, Rd, 1, &V, rho, b, NULL, sv, &r1, &e) == GFST_OK)
            for (int i = 0; i < NQ; i++)
                sig = fmax(sig, creal(sv[i]));
        for (int variant = 0; variant < 3; variant++) {
            gfst_rt_aero aero = {2, 2, NSL, B0, B1, B2, De, Ee, Rd, V, b, rho};
            gfst_rt *rt;
            gfst_rt_opts o;
            gfst_rt_opts_default(&o);
            o.compute_delay = variant > 0;
            if (variant == 2) {   /* z measured alone; zdot, zddot estimated; predicted by tau */
                o.sensors = GFST_RT_SENSORS_DISPLACEMENT;
                o.compensate = 1;
            }
            if (gfst_rt_create(&aero, &ctrl, fs, &o, &rt, &e)) {
                fprintf(stderr, "gfst_rt_create: %s\n", e.msg);
                return 1;
            }
            memset(xp, 0, sizeof(double) * (size_t)nx);
            xp[1] = 0.01;   /* 0.01 rad initial pitch */
            double uc[2] = {0.0, 0.0};
            if (variant == 2) {   /* the estimators' memory filled with the initial z (at rest) */
                double z[2], zero[2] = {0.0, 0.0};
                matvec(2, NQ, Pm, xp, 0, z);
                for (int k = 0; k < 8; k++)
                    gfst_rt_step(rt, z, zero, zero, uc);
            }
            for (long k = 0; k < nstep; k++) {
                /* samples: z = Phi_m q, zdot = Phi_m qdot, zddot = Phi_m qdd at t_k^- (force held from k-1) */
                double z[2], zd[2], zdd[2];
                matvec(nx, nx, Ap, xp, 0, dx);
                matvec(nx, 2, Bp, uc, 1, dx);
                matvec(2, NQ, Pm, xp, 0, z);
                matvec(2, NQ, Pm, xp + NQ, 0, zd);
                matvec(2, NQ, Pm, dx + NQ, 0, zdd);
                z1[k] = z[0];
                gfst_rt_step(rt, z, zd, zdd, uc);
                /* the plant over [t_k, t_k+1) with u_c held */
                matvec(nx, nx, Ad, xp, 0, xn);
                matvec(nx, 2, Bd, uc, 1, xn);
                memcpy(xp, xn, sizeof(double) * (size_t)nx);
            }
            const char *label[3] = {"none", "1 sample", "1 sample, displacement sensors, compensated"};
            printf("%10.2f %24.4f %24.4f  %s\n", V, growth(z1, nstep, 1.0 / fs), sig, label[variant]);
            gfst_rt_free(rt);
        }
    }
    free(Ap);
    free(Bp);
    free(Cp);
    free(Dp);
    free(Ad);
    free(Bd);
    free(xp);
    free(xn);
    free(dx);
    free(z1);
    return 0;
}
