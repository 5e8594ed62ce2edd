/* Doublet-lattice AIC: steady horseshoe vortex lattice plus the oscillatory increment
 * (Rodden, Taylor and McIntosh 1998), images about y = 0, several k sharing geometry. */
#include "gfst/dlm.h"
#include "dlm_internal.h"

#include <lapacke.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#include "bump_internal.h"
#include "nonnull_internal.h"
#endif

/* The hot loops below run over the sending points of a row with `omp simd`: sqrt only
 * vectorises without errno (-fno-math-errno for this file, Makefile); O3 and no traps let the
 * selects if-convert; row_geom and row_eval are cloned for AVX-512 and AVX2 (chosen at load
 * time, the SSE2 default elsewhere). No FMA contraction (C11 mode): the same round-off. */
#pragma GCC optimize("O3", "no-trapping-math")
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(GFST_NO_TARGET_CLONES)
#define DLM_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define DLM_CLONES
#endif

/* exp(x) for x <= 0, branch-free so that it vectorises: x = n ln2 + r (fdlibm's split of
 * ln 2), Taylor polynomial of degree 13 on |r| <= ln2/2 (truncation < 5e-18), 2^n from the
 * exponent bits. Clamped at x = -700 (exp < 1e-304, negligible in the kernel sums). */
static inline double vexp_neg(double x)
{
    x = x < -700.0 ? -700.0 : x;
    const double shift = 0x1.8p52;
    double t = x * M_LOG2E + shift, n = t - shift;
    double r = (x - n * 6.93147180369123816490e-01) - n * 1.90821492927058770002e-10;
    double p = 1.0 / 6227020800.0;
    p = p * r + 1.0 / 479001600;
    p = p * r + 1.0 / 39916800;
    p = p * r + 1.0 / 3628800;
    p = p * r + 1.0 / 362880;
    p = p * r + 1.0 / 40320;
    p = p * r + 1.0 / 5040;
    p = p * r + 1.0 / 720;
    p = p * r + 1.0 / 120;
    p = p * r + 1.0 / 24;
    p = p * r + 1.0 / 6;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    uint64_t bits, eb;
    memcpy(&bits, &t, sizeof bits);            /* low bits: 2^51 + n */
    eb = (bits + 1023) << 52;                  /* biased exponent n + 1023 in [13, 1023] */
    double scale;
    memcpy(&scale, &eb, sizeof scale);
    return p * scale;
}

/* sin, cos of x for |x| < 1e5, branch-free (as dlm_sincos; the caller handles larger x). */
typedef struct { double s, c; } sincos_pair;
static inline sincos_pair vsincos(double x)
{
    const double shift = 0x1.8p52;
    double t = x * M_2_PI + shift, n = t - shift;
    double r = ((x - n * 1.57079632673412561417e+00) - n * 6.07710050630396597660e-11) -
               n * 2.02226624871116645580e-21;
    double r2 = r * r;
    double ps = -1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
                r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800.0 + r2 * (-1.0 / 1307674368000.0 +
                r2 * (1.0 / 355687428096000.0)))))));
    double pc = 1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
                r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200.0 + r2 * (1.0 / 20922789888000.0 +
                r2 * (-1.0 / 6402373705728000.0)))))));
    double s = r + r * r2 * ps, c = 1.0 - 0.5 * r2 + r2 * r2 * pc;
    /* quadrant m = n mod 4 in double arithmetic (exact; SSE2 has no 64-bit compares) */
    double fl = ((n * 0.25 - 0.375) + shift) - shift, m = n - 4.0 * fl;
    double odd = (m == 1.0 ? 1.0 : 0.0) + (m == 3.0 ? 1.0 : 0.0);
    double sgs = m >= 2.0 ? -1.0 : 1.0, sgc = (m - 1.5) * (m - 1.5) < 1.0 ? -1.0 : 1.0;
    sincos_pair v = {sgs * (odd * c + (1.0 - odd) * s), sgc * (odd * s + (1.0 - odd) * c)};
    return v;
}

/* k-independent kernel geometry of one receiver against the np sending points of a row,
 * structure of arrays (field f of point q at G[f * ld + q], the terms w_n at W[n * ld + q]);
 * the same formulas as dlm_kernel_geom. Returns max |phase|. */
_Static_assert(DLM_MAXTERM == 12, "row_eval writes out 12 terms");
enum { DLM_BLOCK = 64 };   /* points per block: 31 work arrays of 64 doubles stay in L1 */
enum { G_X0, G_R1, G_U1, G_F, G_G, G_MRS, G_MR2S, G_TAIL, G_K10, G_K20, G_T2, G_PHASE, G_KIND, G_NF };

DLM_CLONES __attribute__((noinline)) static double row_geom(const dlm_kconst *kc, const double P[3], double cgr, double sgr, double cgs,
                       double sgs, int np, const double *restrict qx, const double *restrict qy,
                       const double *restrict qz,
                       int ld, double *restrict G, double *restrict W)
{
    const double M = kc->mach, b2 = kc->beta2, ib2 = kc->ibeta2, p0 = kc->p[0];
    const int geometric = kc->geometric;
    double *restrict gx0 = G + G_X0 * ld, *restrict gr1 = G + G_R1 * ld, *restrict gu1 = G + G_U1 * ld,
           *restrict gf = G + G_F * ld, *restrict gg = G + G_G * ld, *restrict gmrs = G + G_MRS * ld,
           *restrict gmr2s = G + G_MR2S * ld, *restrict gtail = G + G_TAIL * ld,
           *restrict gk10 = G + G_K10 * ld, *restrict gk20 = G + G_K20 * ld, *restrict gt2 = G + G_T2 * ld,
           *restrict gph = G + G_PHASE * ld, *restrict gkind = G + G_KIND * ld;
    const double xr0 = P[0], yr0 = P[1], zr0 = P[2];
    double phmax = 0.0;
#pragma omp simd reduction(max : phmax)
    for (int q = 0; q < np; q++) {
        double x0 = xr0 - qx[q], y0 = yr0 - qy[q], z0 = zr0 - qz[q];
        double r1sq = y0 * y0 + z0 * z0, r1 = sqrt(r1sq);
        int line = (r1 <= 1e-12 * fabs(x0)) | (r1sq == 0.0);
        gkind[q] = line ? (x0 > 0.0 ? 1.0 : 2.0) : 0.0;
        gx0[q] = x0;
        gr1[q] = r1;
        gt2[q] = (z0 * cgr - y0 * sgr) * (z0 * cgs - y0 * sgs);
        /* on the line the general formulas are evaluated at a harmless r1 = 1 and discarded */
        double rs = line ? 1.0 : r1, rsq = line ? 1.0 : r1sq;
        double R = sqrt(x0 * x0 + b2 * rsq);
        double qq = 1.0 / (rs * R), iR = rs * qq, ib2r1 = ib2 * (R * qq);
        double u1 = (M * R - x0) * ib2r1;
        double s = (R - M * x0) * ib2r1;
        double u = fabs(u1);
        double f = 1.0 / (s * (s + u)), is = f * (s + u), is3 = is * is * is;
        gu1[q] = u1;
        gf[q] = f;
        gg[q] = u * is3;
        double rR = rs * iR, mr = M * rR;
        gmrs[q] = mr * is;
        gmr2s[q] = mr * mr * is;
        gtail[q] = mr * (s * s * b2 * rR * rR + 2.0 + M * u1 * rR) * is3;
        double xr = x0 * iR;
        gk10[q] = -1.0 - xr;
        gk20[q] = 2.0 + xr * (2.0 + b2 * rR * rR);
        double ph = M * (R - M * x0) * ib2;
        gph[q] = ph;
        phmax = fabs(ph) > phmax ? fabs(ph) : phmax;
        W[q] = vexp_neg(-p0 * u);
    }
    /* the terms w_n = a_n e_n: e_{n+1} = e_n^2 (Desmarais) or e_n e_1 (Laschka) */
    for (int n = 1; n < DLM_MAXTERM; n++) {
        const double *restrict prev = W + (n - 1) * ld;
        double *restrict cur = W + n * ld;
        if (geometric)
            for (int q = 0; q < np; q++)
                cur[q] = prev[q] * prev[q];
        else
            for (int q = 0; q < np; q++)
                cur[q] = prev[q] * W[q];
    }
    for (int n = DLM_MAXTERM - 1; n >= 0; n--) {
        const double an = kc->a[n];
        for (int q = 0; q < np; q++)
            W[n * ld + q] *= an;
    }
    return phmax;
}

/* Kernel increments (P1 re, im, P2 re, im) at the np points for one kr, from row_geom's
 * arrays, into O[part * ldo + q]; (crx, srx) = e^{-i kr x_receiver}, (sc, ss) the sending
 * points' e^{+i kr x_q}. The same formulas as dlm_kernel_eval, evaluated branch-free. */
DLM_CLONES __attribute__((noinline)) static void row_eval(const dlm_kconst *kc, double kr, double T1, double crx, double srx,
                     const double *sc, const double *ss, int np, int ld, const double *restrict G,
                     const double *restrict W, int ldo, double *restrict O)
{
    const double *p = kc->p, *p2 = kc->p2, *a = kc->a;
    const double *gr1 = G + G_R1 * ld, *gu1 = G + G_U1 * ld, *gf = G + G_F * ld, *gg = G + G_G * ld,
                 *gmrs = G + G_MRS * ld, *gmr2s = G + G_MR2S * ld, *gtail = G + G_TAIL * ld,
                 *gk10 = G + G_K10 * ld, *gk20 = G + G_K20 * ld, *gt2 = G + G_T2 * ld,
                 *gph = G + G_PHASE * ld, *gkind = G + G_KIND * ld;
    double *restrict o1r = O, *restrict o1i = O + ldo, *restrict o2r = O + 2 * ldo, *restrict o2i = O + 3 * ldo;
#pragma omp simd
    for (int q = 0; q < np; q++) {
        double cx = crx * sc[q] - srx * ss[q], sx = crx * ss[q] + srx * sc[q];
        const double k1 = kr * gr1[q], k1s = k1 * k1;
        /* the six exponential sums, written out term by term so that they vectorise */
        double S1 = 0.0, S2 = 0.0, S3 = 0.0, S4 = 0.0, S20 = 0.0, S30 = 0.0;
#define DLM_TERM(n)                                                                     \
        {                                                                               \
            double inv = 1.0 / (p2[n] + k1s), wi = W[(n) * ld + q] * inv, wi2 = wi * inv; \
            double ai = a[n] * inv;                                                     \
            S1 += p[n] * wi;                                                            \
            S2 += wi;                                                                   \
            S3 += (p2[n] - k1s) * wi2;                                                  \
            S4 += p[n] * wi2;                                                           \
            S20 += ai;                                                                  \
            S30 += (p2[n] - k1s) * (ai * inv);                                          \
        }
        DLM_TERM(0) DLM_TERM(1) DLM_TERM(2) DLM_TERM(3) DLM_TERM(4) DLM_TERM(5)
        DLM_TERM(6) DLM_TERM(7) DLM_TERM(8) DLM_TERM(9) DLM_TERM(10) DLM_TERM(11)
#undef DLM_TERM
        const double u1 = gu1[q], u = fabs(u1), f = gf[q];
        const int neg = u1 < 0.0;
        double J0r = S3 + u * S1, J0i = -k1 * (2.0 * S4 + u * S2);
        double A1r = f - k1s * S2, A1i = -k1 * S1;
        double B1r = 2.0 * f - gg[q] - k1s * S2 + k1s * J0r;
        double B1i = k1 * u * f - k1 * S1 + k1s * J0i;
        const double sgn = neg ? -1.0 : 1.0, mrs = gmrs[q];
        double C1r = -(sgn * A1r + mrs), C1i = -A1i;
        double C2r = sgn * B1r + gtail[q], C2i = B1i + k1 * gmr2s[q];
        const sincos_pair sp = vsincos(kr * gph[q]);
        const double ce = sp.c, se = -sp.s;
        double K1r = ce * C1r - se * C1i, K1i = ce * C1i + se * C1r;
        double K2r = ce * C2r - se * C2i, K2i = ce * C2i + se * C2r;
        double reI10 = 1.0 - k1s * S20, re3I20 = 2.0 - k1s * S20 + k1s * S30;
        /* branches as exact 0/1 masks (all terms are finite): vectorisable */
        const double mneg = neg ? 2.0 : 0.0;
        K1r -= mneg * reI10 * cx;
        K1i -= mneg * reI10 * sx;
        K2r += mneg * re3I20 * cx;
        K2i += mneg * re3I20 * sx;
        double kind = gkind[q], t2 = gt2[q], k10 = gk10[q], k20 = gk20[q];
        const double m0 = kind == 0.0 ? 1.0 : 0.0, m1 = kind == 1.0 ? 2.0 * T1 : 0.0;
        o1r[q] = m0 * ((K1r - k10) * T1) + m1 * (1.0 - cx);
        o1i[q] = m0 * (K1i * T1) - m1 * sx;
        o2r[q] = m0 * ((K2r - k20) * t2);
        o2i[q] = m0 * (K2i * t2);
    }
}

/* Points whose phase is beyond vsincos's range: the scalar kernel (libm sin, cos). */
static void row_eval_far(const dlm_kconst *kc, double kr, double T1, double crx, double srx,
                         const double *sc, const double *ss, int np, int ld, const double *G,
                         const double *W, int ldo, double *O)
{
    for (int q = 0; q < np; q++) {
        if (fabs(kr * G[G_PHASE * ld + q]) < 1e5 || G[G_KIND * ld + q] != 0.0)
            continue;
        dlm_kpt g;
        g.kind = 0;
        g.x0 = G[G_X0 * ld + q];
        g.r1 = G[G_R1 * ld + q];
        g.u1 = G[G_U1 * ld + q];
        g.f = G[G_F * ld + q];
        g.g = G[G_G * ld + q];
        g.mrs = G[G_MRS * ld + q];
        g.mr2s = G[G_MR2S * ld + q];
        g.tail = G[G_TAIL * ld + q];
        g.K10 = G[G_K10 * ld + q];
        g.K20 = G[G_K20 * ld + q];
        g.T1 = T1;
        g.T2 = G[G_T2 * ld + q];
        g.phase = G[G_PHASE * ld + q];
        g.s = 1.0;   /* not used by the evaluation */
        for (int n = 0; n < DLM_MAXTERM; n++)
            g.w[n] = W[n * ld + q];
        double cx = crx * sc[q] - srx * ss[q], sx = crx * ss[q] + srx * sc[q];
        dlm_kernel_eval(kc, &g, kr, cx, sx, &O[q], &O[ldo + q], &O[2 * ldo + q], &O[3 * ldo + q]);
    }
}

void gfst_dlm_opts_default(gfst_dlm_opts *o)
{
    *o = (gfst_dlm_opts){GFST_DLM_SYM_NONE, GFST_DLM_QUARTIC, GFST_DLM_DESMARAIS, 0};
}

/* The public point-wise kernel, through the same vectorised code as the AIC: the points
 * are sent from -(x0, y0, z0) to a receiver at the origin, in blocks. */
gfst_status gfst_dlm_kernel(double mach, double kr, int approx, size_t n, const double *x0,
                            const double *y0, const double *z0, double gr, double gs,
                            double complex *P1, double complex *P2, gfst_err *err)
{
    GFST_NONNULL(err, x0, y0, z0, P1, P2);
    if (!(mach >= 0.0 && mach < 1.0))
        return gfst_fail(err, GFST_EARG, "mach", "mach must lie in [0, 1), got %g", mach);
    if (!(kr >= 0.0) || !isfinite(kr))
        return gfst_fail(err, GFST_EARG, "kr", "kr must be finite and >= 0");
    if (approx != GFST_DLM_DESMARAIS && approx != GFST_DLM_LASCHKA)
        return gfst_fail(err, GFST_EARG, "approx", "unknown kernel-integral approximation %d", approx);
    for (size_t i = 0; i < n; i++)
        if (!isfinite(x0[i]) || !isfinite(y0[i]) || !isfinite(z0[i]))
            return gfst_fail(err, GFST_ENONFINITE, "x0", "point %zu is not finite", i + 1);
    dlm_kconst kc;
    dlm_kconst_init(&kc, mach, approx);
    const double cgr = cos(gr), sgr = sin(gr), cgs = cos(gs), sgs = sin(gs);
    const double T1 = cgr * cgs + sgr * sgs, origin[3] = {0.0, 0.0, 0.0};
    enum { B = DLM_BLOCK };
    double G[G_NF * B], W[DLM_MAXTERM * B], O[4 * B], qx[B], qy[B], qz[B], sc[B], ss[B];
    for (size_t i0 = 0; i0 < n; i0 += B) {
        const int nb = n - i0 < (size_t)B ? (int)(n - i0) : B;
        for (int q = 0; q < nb; q++) {
            qx[q] = -x0[i0 + q];
            qy[q] = -y0[i0 + q];
            qz[q] = -z0[i0 + q];
            sc[q] = cos(kr * x0[i0 + q]);       /* e^{-i kr x0} */
            ss[q] = -sin(kr * x0[i0 + q]);
        }
        double phmax = row_geom(&kc, origin, cgr, sgr, cgs, sgs, nb, qx, qy, qz, B, G, W);
        if (kr == 0.0) {
            memset(O, 0, sizeof O);
        } else {
            row_eval(&kc, kr, T1, 1.0, 0.0, sc, ss, nb, B, G, W, B, O);
            if (kr * phmax >= 1e5)
                row_eval_far(&kc, kr, T1, 1.0, 0.0, sc, ss, nb, B, G, W, B, O);
        }
        for (int q = 0; q < nb; q++) {
            P1[i0 + q] = CMPLX(O[q], O[B + q]);
            P2[i0 + q] = CMPLX(O[2 * B + q], O[3 * B + q]);
        }
    }
    return GFST_OK;
}

/* One chordwise row of boxes of a panel, or its image in y = 0. */
typedef struct dlm_row {
    int ns, np;          /* strips; sending points (ns+1 edges, then ni per strip) */
    const int *box;      /* ns box indices, strip order of this row */
    double *pt;          /* np x 3 (interleaved x, y, z) */
    double *mid;         /* ns x 3 doublet-line midpoints */
    double *half;        /* ns half-spans e (in the y-z plane) */
    double *chord;       /* ns box chords */
    double cg, sg;       /* dihedral cos, sin */
    double factor;       /* 1, or +-1 for an image */
    double *phase;       /* nk x 2 x np: cos, sin of kr x_q at each sending point (set per call) */
    double *px, *py, *pz; /* np: the sending points, structure of arrays (set per call) */
    double *xs;           /* ns+1: the edges' x / beta (Prandtl-Glauert stretch, set per call) */
    double *ie, *cI, *cJ; /* ns: 1/e and the line-integral factors -dx/(8 pi e), -dx/(8 pi e^3) */
    double *midy, *midz;  /* ns: doublet-line midpoints, structure of arrays */
} dlm_row;

typedef struct dlm_setup {
    int nrow, maxns, maxnp, ni, nk;
    size_t nboxref, nstore, nphase; /* sizes of boxes, store and phase */
    dlm_row *rows;
    int *boxes;
    double *store;
    double *phase; /* the rows' per-call arrays (dlm_row.phase .. midz) */
    double *kr;    /* nk: k / b */
    gfst_bump mem; /* the one allocation behind them */
} dlm_setup;

static void setup_free(dlm_setup *s)
{
    gfst_bump_close(&s->mem);
}

/* The setup's arrays, in one pass of the bump allocator (measure, then place). */
static void setup_layout(dlm_setup *s, gfst_bump *b)
{
    s->rows = gfst_bump_take(b, (size_t)s->nrow, sizeof *s->rows);
    s->boxes = gfst_bump_take(b, s->nboxref, sizeof *s->boxes);
    s->store = gfst_bump_take(b, s->nstore, sizeof *s->store);
    s->phase = gfst_bump_take(b, s->nphase, sizeof *s->phase);
    s->kr = gfst_bump_take(b, (size_t)s->nk, sizeof *s->kr);
}

/* The rows of boxes (and their images) of the mesh, their geometry, and room for the
 * per-call arrays of nk reduced frequencies (setup_phase). */
static gfst_status setup_rows(const gfst_aero_mesh *m, int sym, int ni, int nk, dlm_setup *s,
                              gfst_err *err)
{
    memset(s, 0, sizeof *s);
    int nimg = sym ? 2 : 1, nrow = 0;
    for (int p = 0; p < m->npanel; p++) {
        int ns = m->panel_nspan[p];
        size_t rows = (size_t)m->panel_nchord[p] * nimg, np = ns + 1 + (size_t)ni * ns;
        nrow += m->panel_nchord[p] * nimg;
        s->nstore += (3 * np + 3 * (size_t)ns + 2 * (size_t)ns) * rows;
        s->nboxref += (size_t)ns * rows;
        s->nphase += ((2 * (size_t)nk + 3) * np + (ns + 1) + 5 * (size_t)ns) * rows;
        if (ns > s->maxns)
            s->maxns = ns;
    }
    s->nrow = nrow;
    s->ni = ni;
    s->nk = nk;
    s->maxnp = s->maxns + 1 + ni * s->maxns;
    setup_layout(s, &s->mem);
    if (gfst_bump_open(&s->mem) != 0)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    setup_layout(s, &s->mem);
    memset(s->rows, 0, (size_t)nrow * sizeof *s->rows);
    const int n = m->nbox;
    int r = 0;
    double *st = s->store;
    int *bx = s->boxes;
    for (int p = 0; p < m->npanel; p++) {
        int ns = m->panel_nspan[p], nc = m->panel_nchord[p], off = m->panel_off[p];
        for (int img = 0; img < nimg; img++)
            for (int c = 0; c < nc; c++, r++) {
                dlm_row *row = &s->rows[r];
                row->ns = ns;
                row->np = ns + 1 + ni * ns;
                row->pt = st;
                st += 3 * (size_t)row->np;
                row->mid = st;
                st += 3 * (size_t)ns;
                row->half = st;
                st += ns;
                row->chord = st;
                st += ns;
                row->box = bx;
                double g = m->dihedral[off + c];
                double ysign = img ? -1.0 : 1.0;
                row->factor = img ? (double)sym : 1.0;
                row->cg = cos(g);
                row->sg = img ? -sin(g) : sin(g);
                /* edges: the image runs from the mirrored tip to the mirrored root */
                for (int q = 0; q <= ns; q++) {
                    int js = img ? ns - q : q;
                    const double *src = (js < ns) ? m->edge_a : m->edge_b;
                    int b = off + (js < ns ? js : ns - 1) * nc + c;
                    row->pt[3 * q] = src[b];
                    row->pt[3 * q + 1] = ysign * src[b + (size_t)n];
                    row->pt[3 * q + 2] = src[b + (size_t)2 * n];
                }
                for (int j = 0; j < ns; j++) {
                    int js = img ? ns - 1 - j : j;
                    bx[j] = off + js * nc + c;
                    const double *A = &row->pt[3 * j], *B = &row->pt[3 * (j + 1)];
                    for (int d = 0; d < 3; d++)
                        row->mid[3 * j + d] = 0.5 * (A[d] + B[d]);
                    row->half[j] = 0.5 * hypot(B[1] - A[1], B[2] - A[2]);
                    row->chord[j] = m->chord[bx[j]];
                    for (int q = 0; q < ni; q++) {
                        double t = (ni == 3) ? 0.25 * (q + 1) : 0.5;
                        double *P = &row->pt[3 * (ns + 1 + ni * j + q)];
                        for (int d = 0; d < 3; d++)
                            P[d] = A[d] + t * (B[d] - A[d]);
                    }
                }
                bx += ns;
            }
    }
    return GFST_OK;
}

/* Steady vortex-lattice normalwash at the receiver Ps (stretched coordinates, normal nr) of
 * every horseshoe of a row, times half the chord: w0[s] = dx/2 (bound A -> B + trailing legs
 * from B and A to +x). Biot-Savart for unit vortices, zero on a segment's line; branch-free
 * so that it vectorises over the strips. legw (ns+1) is work space. */
DLM_CLONES __attribute__((noinline)) static void row_steady(const double Ps[3], const double nr[3],
                                                            int ns, const double *restrict xs,
                                                            const double *restrict py,
                                                            const double *restrict pz,
                                                            const double *restrict chord,
                                                            double *restrict legw, double *restrict w0)
{
    const double P0 = Ps[0], P1 = Ps[1], P2 = Ps[2], n0 = nr[0], n1 = nr[1], n2 = nr[2];
#pragma omp simd
    for (int q = 0; q <= ns; q++) {
        /* semi-infinite leg from Q along +x: x^ x r = (0, -rz, ry) */
        double rx = P0 - xs[q], ry = P1 - py[q], rz = P2 - pz[q];
        double d2 = ry * ry + rz * rz, l = sqrt(rx * rx + d2);
        double t = 1.0 / (d2 * l);
        double v = (-rz * n1 + ry * n2) * (l * t) * (1.0 + rx * (d2 * t)) * (0.25 / M_PI);
        legw[q] = d2 <= 1e-24 * l * l ? 0.0 : v;
    }
#pragma omp simd
    for (int s = 0; s < ns; s++) {
        double ax = xs[s], ay = py[s], az = pz[s], bx = xs[s + 1], by = py[s + 1], bz = pz[s + 1];
        double r1x = P0 - ax, r1y = P1 - ay, r1z = P2 - az, r2x = P0 - bx, r2y = P1 - by, r2z = P2 - bz;
        double cx = r1y * r2z - r1z * r2y, cy = r1z * r2x - r1x * r2z, cz = r1x * r2y - r1y * r2x;
        double c2 = cx * cx + cy * cy + cz * cz;
        double l1 = sqrt(r1x * r1x + r1y * r1y + r1z * r1z), l2 = sqrt(r2x * r2x + r2y * r2y + r2z * r2z);
        double t = 1.0 / (l1 * l2), il1 = l2 * t, il2 = l1 * t;
        double r0r = (bx - ax) * (r1x * il1 - r2x * il2) + (by - ay) * (r1y * il1 - r2y * il2) +
                     (bz - az) * (r1z * il1 - r2z * il2);
        double v = (cx * n0 + cy * n1 + cz * n2) * r0r * (0.25 / M_PI) / c2;
        double seg = c2 <= 1e-24 * (l1 * l1) * (l2 * l2) ? 0.0 : v;
        w0[s] = 0.5 * chord[s] * (seg + legw[s + 1] - legw[s]);
    }
}

/* Line moments (as dlm_moments) of the receiver against every box of a row, vectorised over
 * the boxes for the Gauss range; M[n * ld + s] = I_n, M[(5 + n) * ld + s] = J_n (0 when
 * planar), M[10 * ld + s] = 1 for planar, M[11 * ld + s] = 1 when box s is near (closed form:
 * the caller calls dlm_moments), h and al in M[12 ..] and M[13 ..]. */
DLM_CLONES __attribute__((noinline)) static void row_moments(double Py, double Pz, double cg, double sg,
                                                             int ns, const double *restrict midy,
                                                             const double *restrict midz,
                                                             const double *restrict ie, int ld,
                                                             double *restrict M)
{
#pragma omp simd
    for (int s = 0; s < ns; s++) {
        /* receiver in the sending box's local frame */
        double dy = Py - midy[s], dz = Pz - midz[s];
        double yb = dy * cg + dz * sg, zb = -dy * sg + dz * cg;
        double al = fabs(zb) * ie[s], h = yb * ie[s];
        const int planar = al <= 1e-6;
        al = planar ? 0.0 : al;
        double ah = fabs(h) - 1.0;
        double dist2 = (ah > 0.0 ? ah * ah : 0.0) + al * al, a2 = al * al;
        const int far = dist2 >= 16.0;
        double i0 = 0.0, i1 = 0.0, i2 = 0.0, i3 = 0.0, i4 = 0.0;
        double j0 = 0.0, j1 = 0.0, j2 = 0.0, j3 = 0.0, j4 = 0.0;
        for (int q = 0; q < 5; q++) {
            double x = far ? gl6_x[q] : gl10_x[q], w = far ? gl6_w[q] : gl10_w[q];
            double x2 = x * x, dm = (x + h) * (x + h) + a2, dp = (x - h) * (x - h) + a2;
            double u = 1.0 / (dm * dp), wm = w * dp * u, wp = w * dm * u;
            double ev = wp + wm, od = wp - wm;
            i0 += ev;
            i1 += x * od;
            i2 += x2 * ev;
            i3 += x2 * x * od;
            i4 += x2 * x2 * ev;
            double vm = wm * dp * u, vp = wp * dm * u, jev = vp + vm, jod = vp - vm;
            j0 += jev;
            j1 += x * jod;
            j2 += x2 * jev;
            j3 += x2 * x * jod;
            j4 += x2 * x2 * jev;
        }
        const double mj = planar ? 0.0 : 1.0;
        M[s] = i0, M[ld + s] = i1, M[2 * ld + s] = i2, M[3 * ld + s] = i3, M[4 * ld + s] = i4;
        M[5 * ld + s] = mj * j0, M[6 * ld + s] = mj * j1, M[7 * ld + s] = mj * j2;
        M[8 * ld + s] = mj * j3, M[9 * ld + s] = mj * j4;
        M[10 * ld + s] = planar ? 1.0 : 0.0;
        M[11 * ld + s] = dist2 >= 2.25 ? 0.0 : 1.0;
        M[12 * ld + s] = h;
        M[13 * ld + s] = al;
    }
}

/* int f(s) s^n-moment combination for the quartic through s = -1, -1/2, 0, 1/2, 1 */
static inline double quartic_int(double fm1, double fmh, double f0, double fph, double fp1, double m0,
                                 double m1, double m2, double m3, double m4)
{
    double D1 = 0.5 * (fp1 - fm1), D2 = fph - fmh;
    double S1 = fp1 + fm1 - 2.0 * f0, S2 = fph + fmh - 2.0 * f0;
    double c3 = 4.0 / 3.0 * (D1 - D2), c1 = D1 - c3;
    double c4 = 2.0 / 3.0 * (S1 - 4.0 * S2), c2 = 0.5 * S1 - c4;
    return f0 * m0 + c1 * m1 + c2 * m2 + c3 * m3 + c4 * m4;
}

/* the same for the parabola through s = -1, 0, 1 */
static inline double parabolic_int(double fm1, double f0, double fp1, double m0, double m1, double m2)
{
    double c1 = 0.5 * (fp1 - fm1), c2 = 0.5 * (fp1 + fm1) - f0;
    return f0 * m0 + c1 * m1 + c2 * m2;
}

/* Chordwise-integrated increments of a row for one k: the quartic (or parabolic) fit of the
 * kernel along each doublet line against the line moments, re/im into V[s], V[ld + s]. */
DLM_CLONES __attribute__((noinline)) static void row_quad(int ns, int ni, const double *restrict F,
                                                          int ldf, const double *restrict M, int ld,
                                                          const double *restrict cI,
                                                          const double *restrict cJ,
                                                          double *restrict V)
{
    /* part 0/1: P1 re/im with I; 2/3: P2 re/im with J (0 when planar) */
    const double *F0 = F, *F1 = F + ldf, *F2 = F + 2 * (size_t)ldf, *F3 = F + 3 * (size_t)ldf;
    const double *I0 = M, *I1 = M + ld, *I2 = M + 2 * ld, *I3 = M + 3 * ld, *I4 = M + 4 * ld;
    const double *J0 = M + 5 * ld, *J1 = M + 6 * ld, *J2 = M + 7 * ld, *J3 = M + 8 * ld, *J4 = M + 9 * ld;
    if (ni == 3) {
#pragma omp simd
        for (int s = 0; s < ns; s++) {
            const int qi = ns + 1 + 3 * s;
            double a0 = quartic_int(F0[s], F0[qi], F0[qi + 1], F0[qi + 2], F0[s + 1], I0[s], I1[s], I2[s], I3[s], I4[s]);
            double a1 = quartic_int(F1[s], F1[qi], F1[qi + 1], F1[qi + 2], F1[s + 1], I0[s], I1[s], I2[s], I3[s], I4[s]);
            double a2 = quartic_int(F2[s], F2[qi], F2[qi + 1], F2[qi + 2], F2[s + 1], J0[s], J1[s], J2[s], J3[s], J4[s]);
            double a3 = quartic_int(F3[s], F3[qi], F3[qi + 1], F3[qi + 2], F3[s + 1], J0[s], J1[s], J2[s], J3[s], J4[s]);
            V[s] = cI[s] * a0 + cJ[s] * a2;
            V[ld + s] = cI[s] * a1 + cJ[s] * a3;
        }
    } else {
#pragma omp simd
        for (int s = 0; s < ns; s++) {
            const int qi = ns + 1 + s;
            double a0 = parabolic_int(F0[s], F0[qi], F0[s + 1], I0[s], I1[s], I2[s]);
            double a1 = parabolic_int(F1[s], F1[qi], F1[s + 1], I0[s], I1[s], I2[s]);
            double a2 = parabolic_int(F2[s], F2[qi], F2[s + 1], J0[s], J1[s], J2[s]);
            double a3 = parabolic_int(F3[s], F3[qi], F3[s + 1], J0[s], J1[s], J2[s]);
            V[s] = cI[s] * a0 + cJ[s] * a2;
            V[ld + s] = cI[s] * a1 + cJ[s] * a3;
        }
    }
}

/* The arguments of gfst_dlm_aic. */
static gfst_status check_aic_args(const gfst_aero_mesh *m, double mach, int nk, const double *k,
                                  double b, const gfst_dlm_opts *o, gfst_err *err)
{
    if (!m || m->nbox < 1)
        return gfst_fail(err, GFST_ESIZE, "aero", "the mesh has no boxes");
    if (!(mach >= 0.0 && mach < 1.0))
        return gfst_fail(err, GFST_EARG, "mach", "mach must lie in [0, 1), got %g", mach);
    if (!(b > 0.0) || !isfinite(b))
        return gfst_fail(err, GFST_EARG, "b", "b (reference semichord) must be positive");
    if (nk < 1)
        return gfst_fail(err, GFST_ESIZE, "k", "at least one reduced frequency is needed");
    for (int j = 0; j < nk; j++)
        if (!(k[j] >= 0.0) || !isfinite(k[j]))
            return gfst_fail(err, GFST_EARG, "k", "k must be finite and >= 0 (k(%d) = %g)", j + 1, k[j]);
    if (o->sym != 0 && o->sym != 1 && o->sym != -1)
        return gfst_fail(err, GFST_EARG, "sym", "sym must be 0, 1 or -1");
    if (o->scheme != GFST_DLM_QUARTIC && o->scheme != GFST_DLM_PARABOLIC)
        return gfst_fail(err, GFST_EARG, "scheme", "unknown kernel scheme %d", o->scheme);
    if (o->approx != GFST_DLM_DESMARAIS && o->approx != GFST_DLM_LASCHKA)
        return gfst_fail(err, GFST_EARG, "approx", "unknown kernel-integral approximation %d", o->approx);
    const int n = m->nbox;
    if (o->sym != 0)
        for (int i = 0; i < n; i++)
            if (m->ctrl[i + (size_t)n] < -1e-12 || m->edge_a[i + (size_t)n] < -1e-9 ||
                m->edge_b[i + (size_t)n] < -1e-9)
                return gfst_fail(err, GFST_EARG, "sym",
                                 "with symmetry all boxes must lie at y >= 0 (box %d does not)", i + 1);
    return GFST_OK;
}

/* The rows' per-call arrays for the reduced frequencies k (kr = k / b): the sending
 * points' phases cos, sin(kr x), the points as structure of arrays, the stretched edges,
 * the line-integral factors.  Returns whether any k > 0. */
static int setup_phase(dlm_setup *su, const double *k, double b, double beta)
{
    const int nk = su->nk;
    int any_k = 0;
    for (int j = 0; j < nk; j++) {
        su->kr[j] = k[j] / b;
        any_k |= (k[j] > 0.0);
    }
    const double *kr = su->kr;
    for (size_t r = 0, off = 0; r < (size_t)su->nrow; r++) {
        dlm_row *row = &su->rows[r];
        const int np = row->np;
        row->phase = su->phase + off;
        row->px = row->phase + (size_t)2 * nk * np;
        row->py = row->px + np;
        row->pz = row->py + np;
        row->xs = row->pz + np;
        row->ie = row->xs + row->ns + 1;
        row->cI = row->ie + row->ns;
        row->cJ = row->cI + row->ns;
        row->midy = row->cJ + row->ns;
        row->midz = row->midy + row->ns;
        for (int q = 0; q <= row->ns; q++)
            row->xs[q] = row->pt[3 * q] / beta;
        for (int j = 0; j < row->ns; j++) {
            const double e = row->half[j], dx = row->chord[j];
            /* 1/e from ds = deta/e scaling: int s^n/r^2 deta = I/e, int s^n/r^4 = J/e^3 */
            row->ie[j] = 1.0 / e;
            row->cI[j] = -dx / (8.0 * M_PI) / e;
            row->cJ[j] = -dx / (8.0 * M_PI) / (e * e * e);
            row->midy[j] = row->mid[3 * j + 1];
            row->midz[j] = row->mid[3 * j + 2];
        }
        for (int q = 0; q < np; q++) {
            row->px[q] = row->pt[3 * q];
            row->py[q] = row->pt[3 * q + 1];
            row->pz[q] = row->pt[3 * q + 2];
            for (int j = 0; j < nk; j++) {
                row->phase[(size_t)2 * j * np + q] = cos(kr[j] * row->pt[3 * q]);
                row->phase[(size_t)(2 * j + 1) * np + q] = sin(kr[j] * row->pt[3 * q]);
            }
        }
        off += (size_t)(2 * nk + 3) * np + (row->ns + 1) + 5 * (size_t)row->ns;
    }
    return any_k;
}

/* What every receiver shares: the mesh, its rows, the kernel constants, the output. */
typedef struct aic_ctx {
    const gfst_aero_mesh *m;
    const dlm_setup *su;
    const dlm_kconst *kc;
    int n, nk, ni, any_k;
    double beta;
    double complex *D;
} aic_ctx;

/* One thread's work arrays; leading dimensions ld, lds rounded up to whole cache lines. */
typedef struct aic_ws {
    int ld, lds;
    double *buf;  /* 4 x ld x nk: the kernel increments at a row's sending points */
    double *legw; /* 2 maxns + 1: row_steady's legs, then w0 */
    double *gp;   /* DLM_BLOCK x (G_NF + DLM_MAXTERM): row_geom's */
    double *rph;  /* 2 nk: the receiver's phases */
    double *mom;  /* 16 x lds: row_moments, then V */
    gfst_bump mem;
} aic_ws;

static void aic_ws_layout(aic_ws *w, const aic_ctx *c, gfst_bump *b)
{
    const dlm_setup *su = c->su;
    w->ld = (su->maxnp + 7) & ~7;
    w->lds = (su->maxns + 1 + 7) & ~7;
    w->buf = gfst_bump_take(b, (size_t)w->ld * c->nk * 4, sizeof *w->buf);
    w->legw = gfst_bump_take(b, (size_t)(2 * su->maxns + 1), sizeof *w->legw);
    w->gp = gfst_bump_take(b, (size_t)DLM_BLOCK * (G_NF + DLM_MAXTERM), sizeof *w->gp);
    w->rph = gfst_bump_take(b, (size_t)2 * c->nk, sizeof *w->rph);
    w->mom = gfst_bump_take(b, (size_t)16 * w->lds, sizeof *w->mom);
}

/* The kernel increments of receiver P (dihedral cos, sin cgr, sgr) at every sending point
 * of a row, for all k, into w->buf: geometry once per block of points, then every k. */
static void row_kernels(const aic_ctx *c, const dlm_row *row, const double P[3], double cgr,
                        double sgr, aic_ws *w)
{
    const int np = row->np, nk = c->nk, ld = w->ld;
    const double *kr = c->su->kr;
    /* e^{-i kr x0} = e^{-i kr x_r} e^{+i kr x_q}: the sender part is tabulated */
    for (int j = 0; j < nk; j++) {
        w->rph[2 * j] = cos(kr[j] * P[0]);
        w->rph[2 * j + 1] = -sin(kr[j] * P[0]);
    }
    double *G = w->gp, *W = w->gp + (size_t)G_NF * DLM_BLOCK;
    const double T1 = cgr * row->cg + sgr * row->sg;
    /* blocks of points whose work arrays stay in L1 */
    for (int q0 = 0; q0 < np; q0 += DLM_BLOCK) {
        const int nb = np - q0 < DLM_BLOCK ? np - q0 : DLM_BLOCK;
        double phmax = row_geom(c->kc, P, cgr, sgr, row->cg, row->sg, nb, row->px + q0,
                                row->py + q0, row->pz + q0, DLM_BLOCK, G, W);
        for (int j = 0; j < nk; j++) {
            double *O = w->buf + (size_t)4 * ld * j + q0;
            const double *sc = row->phase + (size_t)2 * j * np + q0, *ss = sc + np;
            if (kr[j] == 0.0) {
                for (int part = 0; part < 4; part++)
                    memset(O + (size_t)part * ld, 0, (size_t)nb * sizeof *O);
                continue;
            }
            row_eval(c->kc, kr[j], T1, w->rph[2 * j], w->rph[2 * j + 1], sc, ss, nb, DLM_BLOCK,
                     G, W, ld, O);
            if (kr[j] * phmax >= 1e5)
                row_eval_far(c->kc, kr[j], T1, w->rph[2 * j], w->rph[2 * j + 1], sc, ss, nb,
                             DLM_BLOCK, G, W, ld, O);
        }
    }
}

/* Closed-form line moments for the boxes of a row near the receiver (flagged by
 * row_moments).  Returns -1, or the box whose side-edge line the receiver lies on. */
static int row_near_moments(const dlm_row *row, int lds, double *mom)
{
    for (int s = 0; s < row->ns; s++) {
        if (mom[11 * lds + s] == 0.0)
            continue;
        double Im[5], Jm[5];
        const int planar = mom[10 * lds + s] != 0.0;
        if (dlm_moments(mom[12 * lds + s], mom[13 * lds + s], planar, Im, Jm))
            return row->box[s];
        for (int q = 0; q < 5; q++) {
            mom[q * lds + s] = Im[q];
            mom[(5 + q) * lds + s] = planar ? 0.0 : Jm[q];
        }
    }
    return -1;
}

/* Row i of every D(:, :, j): receiver i (control point, normal) against every row of
 * sending boxes.  Returns -1, or the box whose side-edge line the receiver lies on. */
static int aic_receiver(const aic_ctx *c, int i, aic_ws *w)
{
    const gfst_aero_mesh *m = c->m;
    const dlm_setup *su = c->su;
    const int n = c->n, nk = c->nk, ld = w->ld, lds = w->lds;
    const size_t nn = (size_t)n * n;
    double complex *D = c->D;
    const double P[3] = {m->ctrl[i], m->ctrl[i + (size_t)n], m->ctrl[i + (size_t)2 * n]};
    const double Ps[3] = {P[0] / c->beta, P[1], P[2]};
    const double nr[3] = {m->normal[i], m->normal[i + (size_t)n], m->normal[i + (size_t)2 * n]};
    const double cgr = cos(m->dihedral[i]), sgr = sin(m->dihedral[i]);
    for (int r = 0; r < su->nrow; r++) {
        const dlm_row *row = &su->rows[r];
        const int ns = row->ns;
        const double fac = row->factor;
        /* steady: horseshoes, the legs shared by neighbouring strips */
        double *w0s = w->legw + su->maxns + 1;
        row_steady(Ps, nr, ns, row->xs, row->py, row->pz, row->chord, w->legw, w0s);
        if (!c->any_k) {
            for (int s = 0; s < ns; s++) {
                double complex *Dcol = &D[(size_t)n * row->box[s] + i];
                for (int j = 0; j < nk; j++)
                    Dcol[nn * j] += fac * w0s[s];
            }
            continue;
        }
        row_kernels(c, row, P, cgr, sgr, w);
        row_moments(P[1], P[2], row->cg, row->sg, ns, row->midy, row->midz, row->ie, lds, w->mom);
        int bad = row_near_moments(row, lds, w->mom);
        if (bad >= 0)
            return bad;
        double *V = w->mom + (size_t)14 * lds;
        for (int j = 0; j < nk; j++) {
            row_quad(ns, c->ni, w->buf + (size_t)4 * ld * j, ld, w->mom, lds, row->cI, row->cJ, V);
            for (int s = 0; s < ns; s++)
                D[nn * j + (size_t)n * row->box[s] + i] += fac * CMPLX(w0s[s] + V[s], V[lds + s]);
        }
    }
    return -1;
}

gfst_status gfst_dlm_aic(const gfst_aero_mesh *m, double mach, int nk, const double *k, double b,
                         const gfst_dlm_opts *opts, double complex *D, gfst_err *err)
{
    GFST_NONNULL(err, k, D);
    gfst_dlm_opts o;
    if (opts)
        o = *opts;
    else
        gfst_dlm_opts_default(&o);
    int rc = check_aic_args(m, mach, nk, k, b, &o, err);
    if (rc)
        return rc;
    const int n = m->nbox, ni = (o.scheme == GFST_DLM_QUARTIC) ? 3 : 1;
    dlm_setup su;
    if ((rc = setup_rows(m, o.sym, ni, nk, &su, err)))
        return rc;
    dlm_kconst kc;
    dlm_kconst_init(&kc, mach, o.approx);
    const double beta = sqrt(1.0 - mach * mach);
    aic_ctx c = {.m = m, .su = &su, .kc = &kc, .n = n, .nk = nk, .ni = ni, .beta = beta, .D = D};
    c.any_k = setup_phase(&su, k, b, beta);
    memset(D, 0, (size_t)n * n * nk * sizeof *D);
    int bad = 0, bad_i = 0, bad_j = 0, nomem = 0;
    int nth = o.nthreads > 0 ? o.nthreads : 0;
#ifdef _OPENMP
    if (nth == 0)
        nth = omp_get_max_threads();
#else
    nth = 1;
#endif
#pragma omp parallel num_threads(nth) if (nth > 1)
    {
        aic_ws w;
        memset(&w, 0, sizeof w);
        aic_ws_layout(&w, &c, &w.mem);
        int ok = gfst_bump_open(&w.mem) == 0;
        if (ok)
            aic_ws_layout(&w, &c, &w.mem);
        else {
#pragma omp atomic write
            nomem = 1;
        }
        /* receivers shared out in small dynamic chunks (the other core may be busy); each
         * receiver against every row, no barrier between rows */
#pragma omp for schedule(dynamic, 8)
        for (int i = 0; i < n; i++) {
            int stop;
#pragma omp atomic read
            stop = bad;
            if (!ok || stop)
                continue;
            int j = aic_receiver(&c, i, &w);
            if (j >= 0) {
#pragma omp critical
                {
                    bad = 1;
                    bad_i = i;
                    bad_j = j;
                }
            }
        }
        gfst_bump_close(&w.mem);
    }
    setup_free(&su);
    if (nomem)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory for the AIC work space");
    if (bad)
        return gfst_fail(err, GFST_EARG, "aero",
                         "the control point of box %d lies on the side-edge line of box %d; "
                         "shift the panels' strip boundaries", bad_i + 1, bad_j + 1);
    return GFST_OK;
}

gfst_status gfst_dlm_factor(int nbox, int nk, double complex *D, int *ipiv, gfst_err *err)
{
    GFST_NONNULL(err, D, ipiv);
    size_t nn = (size_t)nbox * nbox;
    for (int j = 0; j < nk; j++) {
        lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, nbox, nbox, D + nn * j, nbox,
                                         (lapack_int *)(ipiv + (size_t)nbox * j));
        if (info > 0)
            return gfst_fail(err, GFST_ESINGULAR, "D", "the AIC of frequency %d is singular", j + 1);
        if (info < 0)
            return gfst_fail(err, GFST_ELAPACK, "D", "zgetrf failed (info %d)", (int)info);
    }
    return GFST_OK;
}

gfst_status gfst_dlm_invert(int nbox, int nk, double complex *D, double complex *A, gfst_err *err)
{
    GFST_NONNULL(err, D, A);
    size_t nn = (size_t)nbox * nbox;
    lapack_int *ipiv = malloc((size_t)nbox * sizeof *ipiv);
    if (!ipiv)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    int rc = GFST_OK;
    for (int j = 0; j < nk && rc == GFST_OK; j++) {
        double complex *Aj = A + nn * j;
        memset(Aj, 0, nn * sizeof *Aj);
        for (int i = 0; i < nbox; i++)
            Aj[i + (size_t)nbox * i] = 1.0;
        lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, nbox, nbox, D + nn * j, nbox, ipiv, Aj, nbox);
        if (info > 0)
            rc = gfst_fail(err, GFST_ESINGULAR, "D", "the AIC of frequency %d is singular", j + 1);
        else if (info < 0)
            rc = gfst_fail(err, GFST_ELAPACK, "D", "zgesv failed (info %d)", (int)info);
    }
    free(ipiv);
    return rc;
}

gfst_status gfst_dlm_forces(const gfst_aero_mesh *m, double mach, int nk, const double *k, double b,
                            const gfst_dlm_opts *opts, int ncol, const double *Gz, const double *Gx,
                            int nrow, const double *H, double complex *Q, gfst_err *err)
{
    GFST_NONNULL(err, k, Gz, Gx, H, Q);
    if (!m || m->nbox < 1)
        return gfst_fail(err, GFST_ESIZE, "aero", "the mesh has no boxes");
    if (ncol < 1 || nrow < 1)
        return gfst_fail(err, GFST_ESIZE, "Gz", "at least one shape is needed on each side");
    const int n = m->nbox;
    const size_t nn = (size_t)n * n;
    double complex *D = NULL, *W = NULL;
    lapack_int *ipiv = NULL;
    gfst_bump mem = {0};
    for (int pass = 0; pass < 2; pass++) { /* measure, then place */
        D = gfst_bump_take(&mem, nn * (size_t)nk, sizeof *D);
        W = gfst_bump_take(&mem, (size_t)n * ncol, sizeof *W);
        ipiv = gfst_bump_take(&mem, (size_t)n, sizeof *ipiv);
        if (pass == 0 && gfst_bump_open(&mem) != 0)
            return gfst_fail(err, GFST_ENOMEM, "", "out of memory for %d boxes", n);
    }
    int rc = gfst_dlm_aic(m, mach, nk, k, b, opts, D, err);
    for (int j = 0; j < nk && rc == GFST_OK; j++) {
        double kb = k[j] / b;
        for (size_t q = 0; q < (size_t)n * ncol; q++)
            W[q] = CMPLX(Gx[q], kb * Gz[q]);
        lapack_int info = LAPACKE_zgesv(LAPACK_COL_MAJOR, n, ncol, D + nn * j, n, ipiv, W, n);
        if (info > 0) {
            rc = gfst_fail(err, GFST_ESINGULAR, "D", "the AIC of frequency %d is singular", j + 1);
            break;
        }
        if (info < 0) {
            rc = gfst_fail(err, GFST_ELAPACK, "D", "zgesv failed (info %d)", (int)info);
            break;
        }
        /* Q_j = H' (area .* dCp) */
        double complex *Qj = Q + (size_t)nrow * ncol * j;
        for (int c = 0; c < ncol; c++)
            for (int r = 0; r < nrow; r++) {
                double complex acc = 0.0;
                const double *h = H + (size_t)n * r;
                const double complex *w = W + (size_t)n * c;
                for (int i = 0; i < n; i++)
                    acc += (h[i] * m->area[i]) * w[i];
                Qj[r + (size_t)nrow * c] = acc;
            }
    }
    gfst_bump_close(&mem);
    return rc;
}
