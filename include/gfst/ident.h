/* Shaker identification from free decay (paper section 3.1.2, Eq. 26-28). */
#ifndef GFST_IDENT_H
#define GFST_IDENT_H

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A free-decay fit y(t) = amp exp(-sigma tau) cos(wd tau + phase) + offset, tau = t - t[0]. */
typedef struct gfst_ident_decay_fit {
    double f_hz;      /* undamped natural frequency sqrt(sigma^2 + wd^2) / 2 pi */
    double zeta;      /* damping ratio sigma / sqrt(sigma^2 + wd^2) */
    double fd_hz;     /* damped frequency wd / 2 pi */
    double sigma;     /* decay rate [1/s] */
    double amp, phase, offset;
    double rms_resid; /* rms of y - fit over the fitted samples */
    double snr_db;    /* 10 log10 of fitted-oscillation power over residual power */
    int skip;         /* leading samples left out of the fit (release transient) */
    int iterations;   /* Levenberg-Marquardt iterations */
} gfst_ident_decay_fit;

/* Fit one free-decay record: a matrix-pencil estimate (Hua & Sarkar 1990; SVD of the
 * Hankel matrix, model order 3 = one damped mode + offset) refined by Levenberg-Marquardt
 * on all fitted samples.  t must be uniformly sampled (n values, increasing).
 * skip >= 0 leaves out that many leading samples; skip < 0 finds them: leading samples
 * whose residual exceeds 6 robust standard deviations are dropped and the fit repeated.
 * resid (n values, may be NULL) receives y - fit at every sample.
 * Errors: a record too short (fewer than 16 samples or 3 periods), one without an
 * oscillation (or one weaker than the residual: fitted power < 4 x residual power), or
 * one that does not decay to half its amplitude give GFST_EARG on "y". */
gfst_status gfst_ident_free_decay(int n, const double *t, const double *y, int skip,
                                  gfst_ident_decay_fit *fit, double *resid, gfst_err *err);

/* Shaker moving-body parameters from the natural frequencies without (f1) and with (f2)
 * an added mass dm and the damping ratio zeta1 without it:
 * m = dm / ((f1/f2)^2 - 1) (Eq. 28), k = m (2 pi f1)^2 (Eq. 26), c = 2 zeta1 sqrt(k m). */
gfst_status gfst_ident_shaker_from_decay(double f1, double f2, double zeta1, double dm, double *m,
                                         double *k, double *c, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
