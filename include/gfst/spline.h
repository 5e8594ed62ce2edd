/* Surface and beam splines from scattered structural points to aerodynamic points.
 * Points are (x, y) pairs in the plane of the lifting surface; displacements are along its
 * normal.  G (na x ns, column-major) interpolates: w_aero = Gz w_struct, and
 * dw/dx at the aero points = Gx w_struct.  The transpose carries forces back: structural
 * forces f_s = Gz' f_aero (same virtual work). */
#ifndef GFST_SPLINE_H
#define GFST_SPLINE_H

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Infinite-plate spline (Harder and Desmarais, J. Aircraft 9(2), 1972):
 * w = a0 + a1 x + a2 y + sum_i F_i r_i^2 ln r_i^2 with sum F = sum x F = sum y F = 0.
 * xs, ys: ns structural points (ns >= 3, not all collinear, no duplicates);
 * xa, ya: na aerodynamic points.  Gx may be NULL. */
gfst_status gfst_spline_ips(int ns, const double *xs, const double *ys, int na, const double *xa,
                            const double *ya, double *Gz, double *Gx, gfst_err *err);

/* Beam spline for collinear structural points: a cubic spline w(s) = a0 + a1 s +
 * sum_i F_i |s - s_i|^3 (sum F = sum s F = 0, the free-free beam) along the line through the
 * points; aero points take the value at their projection s on the line, and dw/dx = dw/ds
 * times the x-component of the line direction.  ns >= 2 distinct points, all on one line. */
gfst_status gfst_spline_beam(int ns, const double *xs, const double *ys, int na, const double *xa,
                             const double *ya, double *Gz, double *Gx, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
