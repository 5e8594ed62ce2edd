/* Pieces of the plate and beam splines (src/spline.c) that the point placement
 * (src/place.c) reuses: the point checks and frame, the spline system, the rows at the
 * aero points, and the LU with its conditioning test.  Both splines are invariant to the
 * frame (centre, scale; the polynomial part absorbs the change of the kernel), so a subset
 * of points may be splined in the frame of a larger set. */
#ifndef GFST_SPLINE_INTERNAL_H
#define GFST_SPLINE_INTERNAL_H

#include <lapacke.h>

#include "gfst/status.h"

enum { GFST_SPLINE_IPS = 0, GFST_SPLINE_BEAM = 1 };

/* Centre (cx, cy) and scale sc of the points; tx, ty: the beam spline's line direction. */
typedef struct gfst_spline_frame {
    int kind, npoly;   /* npoly: 3 (a0 + a1 x + a2 y) or 2 (a0 + a1 s) */
    double cx, cy, sc, tx, ty;
} gfst_spline_frame;

/* The frame of ns points (no checks). */
void gfst_spline_frame_of(int kind, int ns, const double *xs, const double *ys, gfst_spline_frame *f);

/* Check ns structural points for the spline kind (finite, distinct; plate: ns >= 3 and
 * not collinear; beam: ns >= 2 and collinear) and return their frame.  Errors name arg. */
gfst_status gfst_spline_points(int kind, int ns, const double *xs, const double *ys, const char *arg,
                               gfst_spline_frame *f, gfst_err *err);

/* The symmetric (npoly + ns)^2 spline system of the points in frame f (leading dimension
 * ldc): [0 P'; P K], unknowns [a; F]. */
void gfst_spline_system(const gfst_spline_frame *f, int ns, const double *xs, const double *ys,
                        double *C, int ldc);

/* Rows of na aero points (na x (npoly + ns), leading dimension ldb): values Bz and
 * streamwise slopes Bx (may be NULL) of the polynomial and kernel terms. */
void gfst_spline_rows(const gfst_spline_frame *f, int ns, const double *xs, const double *ys,
                      int na, const double *xa, const double *ya, double *Bz, double *Bx, int ldb);

/* LU of a spline system (m x m, in place) with the conditioning test; a singular system
 * gives GFST_ESINGULAR naming arg. */
gfst_status gfst_spline_lu(int m, double *C, lapack_int *ipiv, const char *arg, gfst_err *err);

#endif
