/* The sensors, estimators and delay compensation of the real-time step: the design of
 * octave/private/gfst_loop_sensing.m (which documents each estimator and its error),
 * step for step, so that C and Octave build the same system. */
#include <complex.h>
#include <lapacke.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"
#include "rt_internal.h"

enum { NDISP = 4 };   /* compensated: quartic extrapolation of z */

#define AT(M, ld, i, j) ((M)[(i) + (size_t)(ld) * (j)])

gfst_rt_ss *gfst_rt_ss_new(int n, int m, int p)
{
    gfst_rt_ss *s = malloc(sizeof *s);
    size_t k = (size_t)n * n + (size_t)n * m + (size_t)p * n + (size_t)p * m;
    double *v = calloc(k > 0 ? k : 1, sizeof *v);
    if (!s || !v) {
        free(s);
        free(v);
        return NULL;
    }
    s->n = n;
    s->m = m;
    s->p = p;
    s->A = v;
    s->B = s->A + (size_t)n * n;
    s->C = s->B + (size_t)n * m;
    s->D = s->C + (size_t)p * n;
    return s;
}

void gfst_rt_ss_free(gfst_rt_ss *s)
{
    if (s) {
        free(s->A);
        free(s);
    }
}

/* y = s2(s1(u)):  A = [A1 0; B2 C1, A2], B = [B1; B2 D1], C = [D2 C1, C2], D = D2 D1 */
static gfst_rt_ss *series(const gfst_rt_ss *s1, const gfst_rt_ss *s2)
{
    if (!s1 || !s2)
        return NULL;
    int n1 = s1->n, n2 = s2->n, n = n1 + n2, m = s1->m, p = s2->p, q = s1->p;
    gfst_rt_ss *s = gfst_rt_ss_new(n, m, p);
    if (!s)
        return NULL;
    for (int j = 0; j < n1; j++)
        for (int i = 0; i < n1; i++)
            AT(s->A, n, i, j) = AT(s1->A, n1, i, j);
    for (int j = 0; j < n2; j++)
        for (int i = 0; i < n2; i++)
            AT(s->A, n, n1 + i, n1 + j) = AT(s2->A, n2, i, j);
    for (int j = 0; j < n1; j++)
        for (int i = 0; i < n2; i++) {
            double v = 0.0;
            for (int l = 0; l < q; l++)
                v += AT(s2->B, n2, i, l) * AT(s1->C, q, l, j);
            AT(s->A, n, n1 + i, j) = v;
        }
    for (int j = 0; j < m; j++) {
        for (int i = 0; i < n1; i++)
            AT(s->B, n, i, j) = AT(s1->B, n1, i, j);
        for (int i = 0; i < n2; i++) {
            double v = 0.0;
            for (int l = 0; l < q; l++)
                v += AT(s2->B, n2, i, l) * AT(s1->D, q, l, j);
            AT(s->B, n, n1 + i, j) = v;
        }
        for (int i = 0; i < p; i++) {
            double v = 0.0;
            for (int l = 0; l < q; l++)
                v += AT(s2->D, p, i, l) * AT(s1->D, q, l, j);
            AT(s->D, p, i, j) = v;
        }
    }
    for (int i = 0; i < p; i++) {
        for (int j = 0; j < n1; j++) {
            double v = 0.0;
            for (int l = 0; l < q; l++)
                v += AT(s2->D, p, i, l) * AT(s1->C, q, l, j);
            AT(s->C, p, i, j) = v;
        }
        for (int j = 0; j < n2; j++)
            AT(s->C, p, i, n1 + j) = AT(s2->C, p, i, j);
    }
    return s;
}

/* the block-diagonal system of k copies of s */
static gfst_rt_ss *blk_copies(const gfst_rt_ss *s, int k)
{
    if (!s)
        return NULL;
    int n = s->n, m = s->m, p = s->p, N = k * n, M = k * m, P = k * p;
    gfst_rt_ss *r = gfst_rt_ss_new(N, M, P);
    if (!r)
        return NULL;
    for (int c = 0; c < k; c++) {
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++)
                AT(r->A, N, c * n + i, c * n + j) = AT(s->A, n, i, j);
            for (int i = 0; i < p; i++)
                AT(r->C, P, c * p + i, c * n + j) = AT(s->C, p, i, j);
        }
        for (int j = 0; j < m; j++) {
            for (int i = 0; i < n; i++)
                AT(r->B, N, c * n + i, c * m + j) = AT(s->B, n, i, j);
            for (int i = 0; i < p; i++)
                AT(r->D, P, c * p + i, c * m + j) = AT(s->D, p, i, j);
        }
    }
    return r;
}

/* inverse of the n x n matrix A (n <= 8 here) into X; 0 on success */
static int inverse(int n, const double *A, double *X)
{
    double a[64];
    lapack_int ipiv[8];
    memcpy(a, A, (size_t)n * n * sizeof *a);
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            AT(X, n, i, j) = i == j;
    return LAPACKE_dgesv(LAPACK_COL_MAJOR, n, n, a, n, ipiv, X, n) != 0;
}

/* Butterworth low-pass of order n at fb Hz (unit gain at 0 Hz), bilinear at T
 * (gfst_loop_sensing's lowpass); *d its analog group delay at 0 Hz */
static gfst_rt_ss *lowpass(int n, double fb, double T, double *d)
{
    *d = 0.0;
    if (isinf(fb)) {
        gfst_rt_ss *s = gfst_rt_ss_new(0, 1, 1);
        if (s)
            s->D[0] = 1.0;
        return s;
    }
    double wb = 2.0 * M_PI * fb;
    double complex c[9] = {1.0};   /* poly of the left half-plane poles, c[0] = 1 */
    for (int k = 1; k <= n; k++) {
        double complex p = wb * cexp(I * M_PI * (2.0 * k + n - 1.0) / (2.0 * n));
        *d += -creal(p) / (creal(p) * creal(p) + cimag(p) * cimag(p));
        for (int j = k; j >= 1; j--)
            c[j] -= p * c[j - 1];
    }
    /* companion form: A = [0 I; -c(n) .. -c(1)], B = e_n, C = [c(n) 0 ..] */
    double A[64] = {0}, Bc[8] = {0}, Cc[8] = {0}, M[64], P[64];
    for (int i = 0; i + 1 < n; i++)
        AT(A, n, i, i + 1) = 1.0;
    for (int j = 0; j < n; j++)
        AT(A, n, n - 1, j) = -creal(c[n - j]);
    Bc[n - 1] = 1.0;
    Cc[0] = creal(c[n]);
    /* bilinear: M = (I - A T/2)^-1; Ad = M (I + A T/2), Bd = M B T, Cd = C M, Dd = C M B T/2 */
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++)
            AT(P, n, i, j) = (i == j) - AT(A, n, i, j) * T / 2.0;
    if (inverse(n, P, M))
        return NULL;
    gfst_rt_ss *s = gfst_rt_ss_new(n, 1, 1);
    if (!s)
        return NULL;
    for (int j = 0; j < n; j++)
        for (int i = 0; i < n; i++) {
            double v = 0.0;
            for (int l = 0; l < n; l++)
                v += AT(M, n, i, l) * ((l == j) + AT(A, n, l, j) * T / 2.0);
            AT(s->A, n, i, j) = v;
        }
    double cmb = 0.0;
    for (int i = 0; i < n; i++) {
        double v = 0.0, w = 0.0;
        for (int l = 0; l < n; l++) {
            v += AT(M, n, i, l) * Bc[l];
            w += Cc[l] * AT(M, n, l, i);
        }
        s->B[i] = v * T;
        s->C[i] = w;
        cmb += w * Bc[i];
    }
    s->D[0] = cmb * T / 2.0;
    return s;
}

/* FIR: the m-th derivatives (m = m0..m1) at t_k + a T of the polynomial of order n
 * through y[k], y[k-1], .., y[k-n] (gfst_loop_sensing's poly_fir); states y[k-1..k-n] */
static gfst_rt_ss *poly_fir(int n, double a, int m0, int m1, double T)
{
    double V[36], W[18];
    int np = n + 1, nr = m1 - m0 + 1;
    lapack_int ipiv[6];
    /* solve V' x = e' for each row: V(i, j) = t_i^j, t_i = -i */
    for (int i = 0; i < np; i++)
        for (int j = 0; j < np; j++)
            AT(V, np, j, i) = pow(-(double)i, j);   /* V' */
    for (int r = 0; r < nr; r++) {
        int m = m0 + r;
        for (int j = 0; j < np; j++) {
            double e = 0.0;
            if (j >= m) {
                double f = 1.0;
                for (int q = j - m + 1; q <= j; q++)
                    f *= q;
                e = f * pow(a, j - m);
            }
            AT(W, np, j, r) = e;   /* column r: e' */
        }
    }
    if (LAPACKE_dgesv(LAPACK_COL_MAJOR, np, nr, V, np, ipiv, W, np) != 0)
        return NULL;
    gfst_rt_ss *s = gfst_rt_ss_new(n, 1, nr);
    if (!s)
        return NULL;
    for (int i = 1; i < n; i++)
        AT(s->A, n, i, i - 1) = 1.0;
    s->B[0] = 1.0;
    for (int r = 0; r < nr; r++) {
        double sc = pow(T, m0 + r);
        s->D[r] = AT(W, np, 0, r) / sc;
        for (int j = 1; j < np; j++)
            AT(s->C, nr, r, j - 1) = AT(W, np, j, r) / sc;
    }
    return s;
}

/* the drift-free integration x' = Ah x + b y, x1 = Y/(s + wh)^3 (gfst_loop_sensing's
 * hp_integrator): Z = (s + 3 wh) x1, V = s Z */
static void hp_integrator(double wh, double *Ah, double *Ci)
{
    double A[9] = {0, 0, -wh * wh * wh, 1, 0, -3 * wh * wh, 0, 1, -3 * wh};
    double C[6] = {3 * wh, 0, 1, 3 * wh, 0, 1};
    memcpy(Ah, A, sizeof A);
    memcpy(Ci, C, sizeof C);
}

/* uncompensated: zero-order hold; outputs [z; zdot; zddot] */
static gfst_rt_ss *integrator(double wh, double T)
{
    double Ah[9], Ci[6], X[16] = {0}, E[16];
    hp_integrator(wh, Ah, Ci);
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++)
            AT(X, 4, i, j) = AT(Ah, 3, i, j) * T;
    AT(X, 4, 2, 3) = T;
    if (gfst_la_expm(4, X, E, NULL))
        return NULL;
    gfst_rt_ss *s = gfst_rt_ss_new(3, 1, 3);
    if (!s)
        return NULL;
    for (int j = 0; j < 3; j++) {
        for (int i = 0; i < 3; i++)
            AT(s->A, 3, i, j) = AT(E, 4, i, j);
        s->B[j] = AT(E, 4, j, 3);
        for (int i = 0; i < 2; i++)
            AT(s->C, 3, i, j) = AT(Ci, 2, i, j);
    }
    s->D[2] = 1.0;
    return s;
}

/* compensated: inputs [y; w], g = y - w by the first-order hold, w by the zero-order
 * hold; output z at t_k; states [x(t_(k-1)); g[k-1]; w[k-1]] */
static gfst_rt_ss *integrator_split(double wh, double T)
{
    double Ah[9], Ci[6], X[25] = {0}, E[25], M[15];
    hp_integrator(wh, Ah, Ci);
    for (int j = 0; j < 3; j++)
        for (int i = 0; i < 3; i++)
            AT(X, 5, i, j) = AT(Ah, 3, i, j) * T;
    AT(X, 5, 2, 3) = T;
    AT(X, 5, 3, 4) = T;
    if (gfst_la_expm(5, X, E, NULL))
        return NULL;
    /* M = [Phi, G0 - G1/T, G0] (3 x 5), Bg = (G1/T) [1 -1] */
    double G0[3], G1[3];
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            AT(M, 3, i, j) = AT(E, 5, i, j);
        G0[i] = AT(E, 5, i, 3);
        G1[i] = AT(E, 5, i, 4);
        AT(M, 3, i, 3) = G0[i] - G1[i] / T;
        AT(M, 3, i, 4) = G0[i];
    }
    gfst_rt_ss *s = gfst_rt_ss_new(5, 2, 1);
    if (!s)
        return NULL;
    for (int j = 0; j < 5; j++)
        for (int i = 0; i < 3; i++)
            AT(s->A, 5, i, j) = AT(M, 3, i, j);
    double cg = 0.0;
    for (int i = 0; i < 3; i++) {
        AT(s->B, 5, i, 0) = G1[i] / T;
        AT(s->B, 5, i, 1) = -G1[i] / T;
        cg += AT(Ci, 2, 0, i) * G1[i] / T;
    }
    AT(s->B, 5, 3, 0) = 1.0;
    AT(s->B, 5, 3, 1) = -1.0;
    AT(s->B, 5, 4, 1) = 1.0;
    for (int j = 0; j < 5; j++) {
        double v = 0.0;
        for (int l = 0; l < 3; l++)
            v += AT(Ci, 2, 0, l) * AT(M, 3, l, j);
        s->C[j] = v;
    }
    s->D[0] = cg;
    s->D[1] = -cg;
    return s;
}

double gfst_rt_known_delay(double fs, const gfst_rt_opts *o)
{
    gfst_rt_opts d;
    if (!o) {
        gfst_rt_opts_default(&d);
        o = &d;
    }
    double T = 1.0 / fs, g = 0.0;
    if (!isinf(o->sensor_bandwidth) && o->sensor_order >= 1 && o->sensor_order <= 8) {
        double wb = 2.0 * M_PI * o->sensor_bandwidth;
        int n = o->sensor_order;
        for (int k = 1; k <= n; k++) {
            double complex p = wb * cexp(I * M_PI * (2.0 * k + n - 1.0) / (2.0 * n));
            g += -creal(p) / (creal(p) * creal(p) + cimag(p) * cimag(p));
        }
    }
    return T + T / 2.0 + o->transport_delay + g;
}

/* one channel: [z zdot zddot w] -> the selection (nin) -> low-pass each -> estimator */
static gfst_rt_ss *channel(double T, const gfst_rt_opts *o, double tc, gfst_status *rc)
{
    int kind = o->sensors, comp = o->compensate != 0, nin;
    double sel[12] = {0};   /* nin x 4 */
    gfst_rt_ss *est = NULL, *lp = NULL, *lpn = NULL, *s1 = NULL, *sl = NULL, *one = NULL;
    double a = tc / T, wh = 2.0 * M_PI * o->sensor_highpass, dl;
    if (kind == GFST_RT_SENSORS_IDEAL && !comp) {
        nin = 3;
        for (int i = 0; i < 3; i++)
            AT(sel, 3, i, i) = 1.0;
        est = gfst_rt_ss_new(0, 3, 3);
        if (est)
            for (int i = 0; i < 3; i++)
                AT(est->D, 3, i, i) = 1.0;
    } else if (kind != GFST_RT_SENSORS_ACCELERATION) {   /* ideal compensated: z alone */
        nin = 1;
        sel[0] = 1.0;
        est = comp ? poly_fir(NDISP, a, 0, 2, T) : poly_fir(2, -1.0, 0, 2, T);
    } else if (comp) {
        nin = 2;
        AT(sel, 2, 0, 2) = 1.0;
        AT(sel, 2, 1, 3) = 1.0;
        gfst_rt_ss *ig = integrator_split(wh, T), *pf = poly_fir(NDISP, a, 0, 2, T);
        est = series(ig, pf);
        gfst_rt_ss_free(ig);
        gfst_rt_ss_free(pf);
    } else {
        nin = 1;
        sel[2] = 1.0;
        est = integrator(wh, T);
    }
    lp = lowpass(o->sensor_order, o->sensor_bandwidth, T, &dl);
    lpn = blk_copies(lp, nin);
    sl = gfst_rt_ss_new(0, 4, nin);
    if (sl)
        memcpy(sl->D, sel, (size_t)4 * nin * sizeof *sel);
    s1 = series(lpn, est);
    one = series(sl, s1);
    *rc = one ? GFST_OK : GFST_ENOMEM;
    gfst_rt_ss_free(est);
    gfst_rt_ss_free(lp);
    gfst_rt_ss_free(lpn);
    gfst_rt_ss_free(sl);
    gfst_rt_ss_free(s1);
    return one;
}

gfst_status gfst_rt_sensing(int nm, double T, const gfst_rt_opts *o, gfst_rt_ss **S, double *tau, gfst_err *err)
{
    *S = NULL;
    *tau = gfst_rt_known_delay(1.0 / T, o);
    if (o->sensors == GFST_RT_SENSORS_IDEAL && isinf(o->sensor_bandwidth) && !o->compensate)
        return GFST_OK;
    double tc = o->compensate ? (isnan(o->tau) ? *tau : o->tau) : 0.0;
    gfst_status rc;
    gfst_rt_ss *one = channel(T, o, tc, &rc);
    if (!one)
        return gfst_fail(err, rc, "", "the sensing design failed (out of memory or a singular system)");
    gfst_rt_ss *all = blk_copies(one, nm);
    gfst_rt_ss_free(one);
    gfst_rt_ss *r = all ? gfst_rt_ss_new(all->n, 4 * nm, 3 * nm) : NULL;
    if (!r) {
        gfst_rt_ss_free(all);
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the sensing");
    }
    /* channel-major [q of channel c at 4 c + q] -> quantity-major [q nm + c] */
    int n = all->n, p = 3 * nm;
    memcpy(r->A, all->A, (size_t)n * n * sizeof *r->A);
    for (int c = 0; c < nm; c++) {
        for (int q = 0; q < 4; q++) {
            int jc = 4 * c + q, jq = q * nm + c;
            for (int i = 0; i < n; i++)
                AT(r->B, n, i, jq) = AT(all->B, n, i, jc);
            for (int c2 = 0; c2 < nm; c2++)
                for (int q2 = 0; q2 < 3; q2++)
                    AT(r->D, p, q2 * nm + c2, jq) = AT(all->D, p, 3 * c2 + q2, jc);
        }
        for (int q = 0; q < 3; q++)
            for (int j = 0; j < n; j++)
                AT(r->C, p, q * nm + c, j) = AT(all->C, p, 3 * c + q, j);
    }
    gfst_rt_ss_free(all);
    *S = r;
    return GFST_OK;
}
