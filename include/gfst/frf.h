/* FRF estimation from time records (paper section 3.1.4): Welch-averaged
 * cross-spectral matrices by FFTW3, MIMO H1 / H2 estimators, ordinary and
 * multiple coherence.  Records are column-major: n samples x channels. */
#ifndef GFST_FRF_H
#define GFST_FRF_H


#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gfst_frf_window {
    GFST_FRF_WINDOW_HANN = 0,   /* periodic Hann: random excitation, Welch averaging */
    GFST_FRF_WINDOW_RECT = 1    /* no window: burst random or periodic signals within a frame */
} gfst_frf_window;

typedef struct gfst_frf_welch_opts {
    int nfft;       /* segment (frame) length in samples, >= 2 */
    int noverlap;   /* samples shared by consecutive segments, 0 <= noverlap < nfft */
    int window;     /* a gfst_frf_window */
} gfst_frf_welch_opts;

/* Number of segments Welch averaging takes from n samples (0 if n < nfft). */
int gfst_frf_welch_nseg(int n, const gfst_frf_welch_opts *o);

/* One-sided cross-spectral density matrices, averaged over the segments
 * (nf = nfft/2 + 1 bins, bin j at j fs / nfft):
 *   Guu(:,:,j) = E[U U^H] (nu x nu),  Gyu(:,:,j) = E[Y U^H] (ny x nu),
 *   Gyy(:,:,j) = E[Y Y^H] (ny x ny; may be NULL).
 * u is n x nu, y is n x ny.  Density scaling: 2 / (fs sum(w^2)) except at DC and
 * Nyquist, so that the integral of Guu over frequency is the mean square. */
gfst_status gfst_frf_welch_spectra(int nu, int ny, int n, const double *u, const double *y, double fs,
                                   const gfst_frf_welch_opts *o, gfst_complex *Guu, gfst_complex *Gyu,
                                   gfst_complex *Gyy, gfst_err *err);

/* FRF estimators from the spectra, per bin:
 *   H1 = Gyu Guu^-1 (ny x nu x nf), H2 = Gyy Gyu^-H (needs ny == nu; may be NULL),
 *   coh_ord(i,j) = |Gyu_ij|^2 / (Gyy_ii Guu_jj) (ny x nu x nf; may be NULL),
 *   coh_mult(i) = (H1 Gyu^H)_ii / Gyy_ii (ny x nf; may be NULL).
 * Bins where Guu (or Gyu for H2) is singular give NaN, not an error. */
gfst_status gfst_frf_from_spectra(int nu, int ny, int nf, const gfst_complex *Guu,
                                  const gfst_complex *Gyu, const gfst_complex *Gyy,
                                  gfst_complex *H1, gfst_complex *H2, double *coh_ord,
                                  double *coh_mult, gfst_err *err);

/* Outputs of gfst_frf_welch; any pointer may be NULL (that output is not computed).
 * Layouts as in gfst_frf_welch_spectra and gfst_frf_from_spectra. */
typedef struct gfst_frf_out {
    gfst_complex *H1;     /* ny x nu x nf */
    gfst_complex *H2;     /* ny x nu x nf, needs ny == nu */
    double *coh_ord;        /* ny x nu x nf */
    double *coh_mult;       /* ny x nf */
    gfst_complex *Guu;    /* nu x nu x nf */
    gfst_complex *Gyu;    /* ny x nu x nf */
    gfst_complex *Gyy;    /* ny x ny x nf */
} gfst_frf_out;

/* gfst_frf_welch_spectra followed by gfst_frf_from_spectra, fused: the spectra are kept
 * per bin only as far as the requested outputs need them, and for up to 4 inputs the
 * H1 solves run over blocks of bins without LAPACK calls (same results to round-off). */
gfst_status gfst_frf_welch(int nu, int ny, int n, const double *u, const double *y, double fs,
                           const gfst_frf_welch_opts *o, const gfst_frf_out *out, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
