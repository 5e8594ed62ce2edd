/* Shaker-structure coupling system (SSCS), paper section 2, Eq. (1)-(25).
 * The structure is a modal model (Mq, Cq, Kq, nm modes; Phi_e its rows at the
 * n excitation DOFs); each shaker is a moving body m, c, k attached rigidly at its
 * excitation point, driven by the Lorentz force F_c = g a(s) u_c with the amplifier
 * gain g = K_alpha K_beta and corner a(s) = s / (s + 2 pi fa) (a = 1 when fa = 0). */
#ifndef GFST_SSCS_H
#define GFST_SSCS_H


#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A view of the coupled system: all pointers are borrowed, column-major. */
typedef struct gfst_sscs {
    int nm;              /* number of modes */
    int n;               /* number of shakers */
    const double *Mq;    /* nm x nm modal mass (symmetric positive definite) */
    const double *Cq;    /* nm x nm modal damping */
    const double *Kq;    /* nm x nm modal stiffness */
    const double *Phi_e; /* n x nm mode shapes at the excitation DOFs */
    const double *m;     /* n shaker moving masses [kg] */
    const double *c;     /* n shaker dampings [N s/m] */
    const double *k;     /* n shaker stiffnesses [N/m] */
    const double *gain;  /* n amplifier gains K_alpha K_beta [N/V] */
    const double *fa_hz; /* n amplifier corners [Hz], 0 = pure gain */
} gfst_sscs;

/* Check sizes, finiteness, symmetry and signs; names the faulty field. */
gfst_status gfst_sscs_check(const gfst_sscs *sys, gfst_err *err);

/* Coupled modal matrices, Eq. (10)/(11): Mc = Mq + Phi_e' m_c Phi_e etc. (nm x nm each). */
gfst_status gfst_sscs_coupled_matrices(const gfst_sscs *sys, double *Mc, double *Cc, double *Kc,
                                       gfst_err *err);

/* Coupled modes, lowest first: f_hz from Eq. (12) (undamped), zeta from the damped
 * eigenvalues of the Eq. (16) state matrix, Phi_g (nm x nm, Mc-normalised) so that the
 * physical shapes are Phi_c = Phi_s Phi_g (Eq. 13). */
gfst_status gfst_sscs_coupled_modes(const gfst_sscs *sys, double *f_hz, double *zeta, double *Phi_g,
                                    gfst_err *err);

/* Number of states of the u_c -> f_er state space: 2 nm plus one per shaker with fa > 0. */
int gfst_sscs_nstates(const gfst_sscs *sys);

/* State space of Eq. (16)/(18) with the amplifiers: x = [q; qdot; x_a], input u_c (n),
 * outputs [f_er (n); z_rows (nrows)] where z_rows = Phi_rows q.  Phi_rows is nrows x nm
 * (NULL when nrows = 0).  A: nx x nx, B: nx x n, C: (n+nrows) x nx, D: (n+nrows) x n. */
gfst_status gfst_sscs_state_space(const gfst_sscs *sys, int nrows, const double *Phi_rows,
                                  double *A, double *B, double *C, double *D, gfst_err *err);

/* Forward force FRF, Eq. (19): G(:,:,j) = f_er / u_c at f_hz[j]; G is n x n x nf. */
gfst_status gfst_sscs_force_frf(const gfst_sscs *sys, int nf, const double *f_hz,
                                gfst_complex *G, gfst_err *err);

/* The same by a dense solve of (Mc s^2 + Cc s + Kc) per frequency (reference path). */
gfst_status gfst_sscs_force_frf_direct(const gfst_sscs *sys, int nf, const double *f_hz,
                                       gfst_complex *G, gfst_err *err);

/* Inverse force FRF, Eq. (23)-(25): Gi(:,:,j) = u_c / f_e; G Gi = I.  Undefined at f = 0
 * for shakers with fa > 0 (the amplifier blocks DC): such a point gives GFST_EARG. */
gfst_status gfst_sscs_inverse_frf(const gfst_sscs *sys, int nf, const double *f_hz,
                                  gfst_complex *Gi, gfst_err *err);

/* Model-based inverse controller u_c = Gi(s) f_e of Eq. (23)-(25) as a state space,
 * states x = [q; qdot; x_h]: the structure alone (Mq, Cq, Kq), so its poles are the
 * structure's own, and one state per channel with fa > 0 (all channels when fc_hz > 0).
 * The exact inverse of an amplifier with a corner, (s + wa)/s, has a pole at s = 0; the
 * controller is the exact inverse times the high-pass s/(s + wc), wc = 2 pi fc_hz, in
 * every channel, so that G_u Gi = s/(s + wc) I.  fc_hz = 0 gives the exact inverse (an
 * integrator per channel with fa > 0); else 0 < fc_hz < min fa.
 * A nx x nx, B nx x n, C n x nx, D n x n with nx = gfst_sscs_inverse_nstates(sys, fc_hz). */
int gfst_sscs_inverse_nstates(const gfst_sscs *sys, double fc_hz);
gfst_status gfst_sscs_inverse_state_space(const gfst_sscs *sys, double fc_hz, double *A, double *B,
                                          double *C, double *D, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
