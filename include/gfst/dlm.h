/* Doublet-lattice method (DLM) for oscillating lifting surfaces in subsonic flow.
 *
 * Conventions (used by every function here and by the Octave front ends):
 * - Axes: x streamwise (downstream), y spanwise, z up; the free stream is +x at speed V.
 * - A panel is a CAERO1-like trapezoid: root leading edge p1, root chord c1 (along +x),
 *   tip leading edge p4, tip chord c4.  Its normal is x^ x (p4 - p1) normalised, so a
 *   right wing (p4 at larger y) has its normal up (+z).  Dihedral g: normal (0, -sin g, cos g).
 * - Boxes are numbered panel by panel, chordwise fastest: box = off_p + strip*nchord + row.
 * - Normalwash w: the fluid's perturbation velocity along the box normal at the control point
 *   (3/4 chord, mid-strip); for a surface displaced h along its normal (h = h0 e^{i w t}),
 *   w/V = dh/dx + i (k/b) h.  A flat plate at incidence alpha (nose up) has w/V = -alpha.
 * - dCp: lifting pressure coefficient (p_lower - p_upper)/q, positive along the normal;
 *   the box force along its normal is q * area * dCp, applied at the load point (1/4 chord).
 * - Reduced frequency k = omega b / V with a reference semichord b.
 * The AIC D maps dCp to w/V: w/V = D dCp.  Its steady part is a horseshoe vortex lattice
 * (Biot-Savart, Prandtl-Glauert stretched), the oscillatory increment follows Rodden, Taylor
 * and McIntosh (J. Aircraft 35(5), 1998) with the quartic (or parabolic) approximation of the
 * kernel numerators and Desmarais' (1982) or Laschka's (1963) exponential fits of the kernel
 * integrals. */
#ifndef GFST_DLM_H
#define GFST_DLM_H

#include <stddef.h>

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* One trapezoidal panel.  span_div / chord_div: NULL for uniform boxes, else nspan+1
 * (nchord+1) strictly increasing fractions from 0 to 1 (root to tip, LE to TE). */
typedef struct gfst_caero {
    double p1[3], c1, p4[3], c4;
    int nspan, nchord;
    const double *span_div, *chord_div;
} gfst_caero;

/* Box geometry; nbox x 3 arrays are column-major (row i = box i). */
typedef struct gfst_aero_mesh {
    int nbox, npanel;
    double *area;        /* nbox: planform area of the box in its plane */
    double *load;        /* nbox x 3: 1/4 chord, mid-strip */
    double *ctrl;        /* nbox x 3: 3/4 chord, mid-strip */
    double *normal;      /* nbox x 3: unit normal */
    double *chord;       /* nbox: box chord at mid-strip */
    double *edge_a;      /* nbox x 3: inboard (root-side) end of the doublet line (1/4 chord) */
    double *edge_b;      /* nbox x 3: outboard end */
    double *dihedral;    /* nbox: g, normal = (0, -sin g, cos g) */
    int *panel_off;      /* npanel+1: first box of each panel */
    int *panel_nspan, *panel_nchord; /* npanel */
} gfst_aero_mesh;

/* Build the boxes of npanel panels.  Fails on a degenerate panel (zero chord or span,
 * bad divisions).  Free with gfst_dlm_mesh_free. */
gfst_status gfst_dlm_mesh_build(int npanel, const gfst_caero *panels, gfst_aero_mesh *mesh,
                                gfst_err *err);
void gfst_dlm_mesh_free(gfst_aero_mesh *mesh);

enum { GFST_DLM_SYM_NONE = 0, GFST_DLM_SYM_SYMMETRIC = 1, GFST_DLM_SYM_ANTISYMMETRIC = -1 };
enum { GFST_DLM_QUARTIC = 0, GFST_DLM_PARABOLIC = 1 };
enum { GFST_DLM_DESMARAIS = 0, GFST_DLM_LASCHKA = 1 };

typedef struct gfst_dlm_opts {
    int sym;        /* image about y = 0: GFST_DLM_SYM_* */
    int scheme;     /* GFST_DLM_QUARTIC (default) or GFST_DLM_PARABOLIC */
    int approx;     /* GFST_DLM_DESMARAIS (default, 12 terms) or GFST_DLM_LASCHKA (11 terms) */
    int nthreads;   /* OpenMP threads for the AIC build; 0: the OpenMP default */
} gfst_dlm_opts;

/* Fill o with the default options: no symmetry, quartic, Desmarais, default threads
 * (the style of every gfst options struct: <type>_default(&o), then set fields). */
void gfst_dlm_opts_default(gfst_dlm_opts *o);

/* AIC D (nbox x nbox x nk, column-major): w/V = D dCp, for Mach 0 <= mach < 1 and the
 * reduced frequencies k[nk] >= 0 (semichord b > 0).  Geometry work is shared over k. */
gfst_status gfst_dlm_aic(const gfst_aero_mesh *mesh, double mach, int nk, const double *k, double b,
                         const gfst_dlm_opts *opts, gfst_complex *D, gfst_err *err);

/* A = D^-1 per k (dCp = A w/V), by LU (zgesv).  D is overwritten with its LU factors. */
gfst_status gfst_dlm_invert(int nbox, int nk, gfst_complex *D, gfst_complex *A, gfst_err *err);

/* LU factorisation of each D(:,:,j) in place (zgetrf); ipiv is nbox x nk. */
gfst_status gfst_dlm_factor(int nbox, int nk, gfst_complex *D, int *ipiv, gfst_err *err);

/* Aerodynamic forces projected on displacement shapes, per k (generalised forces, Eq. 31):
 *   Q(:,:,j) = H' diag(area) D_j^-1 (Gx + i k_j/b Gz)
 * where Gz, Gx (nbox x ncol) are the shapes' normal displacement and streamwise slope at the
 * control points (the normalwash is w/V = Gx + i k/b Gz per unit amplitude), and H
 * (nbox x nrow) the weighting shapes at the load points.  Q is nrow x ncol x nk; the force
 * is q_inf Q.  D is solved by LU with the ncol right-hand sides (no inverse is formed).
 * With H = G_e (excitation points), Gz, Gx = G_m, G_m' this is the condensed matrix of the
 * paper's Eq. (31); with modes, the generalised aerodynamic forces. */
gfst_status gfst_dlm_forces(const gfst_aero_mesh *mesh, double mach, int nk, const double *k, double b,
                            const gfst_dlm_opts *opts, int ncol, const double *Gz, const double *Gx,
                            int nrow, const double *H, gfst_complex *Q, gfst_err *err);

/* The oscillatory increments of the kernel numerators of Rodden et al. (1998),
 * P1 = (K1 e^{-i kr x0} - K10) T1 and P2 = (K2 e^{-i kr x0} - K20) T2*, at n points
 * (x0, y0, z0) = receiver - sender, for receiver / sender dihedrals gr, gs and kr = omega/V.
 * Exposed for tests and benchmarks. */
gfst_status gfst_dlm_kernel(double mach, double kr, int approx, size_t n, const double *x0,
                            const double *y0, const double *z0, double gr, double gs,
                            gfst_complex *P1, gfst_complex *P2, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
