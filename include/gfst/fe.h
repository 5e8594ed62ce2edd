/* Finite-element models of test articles: planar Euler-Bernoulli beams, 3D frames,
 * MITC4 Mindlin-Reissner plates, structured quadrilateral meshes, shape-function
 * interpolation and sparse assembly (triplets; the caller builds the sparse matrix).
 *
 * Conventions: nodes are column-major nnode x dim arrays (Octave's layout);
 * connectivity is column-major nelem x nen, 0-based node indices; the global DOF of
 * node k, direction d is k * ndof_node + d (0-based).
 *   plate  (3 DOF/node): w, rx, ry   with rx = dw/dy, ry = -dw/dx (right-hand rotations)
 *   beam2  (2 DOF/node): w, theta    with theta = dw/ds along the beam axis
 *   frame  (6 DOF/node): ux, uy, uz, rx, ry, rz in global axes */
#ifndef GFST_FE_H
#define GFST_FE_H

#include "gfst/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum gfst_fe_kind {
    GFST_FE_PLATE = 1,   /* 4-node MITC4 plate in the x-y plane */
    GFST_FE_BEAM2 = 2,   /* 2-node Euler-Bernoulli beam, bending out of its plane (w) */
    GFST_FE_FRAME = 3    /* 2-node 3D frame: axial, torsion, bending about two axes */
} gfst_fe_kind;

/* Isotropic plate: thickness t, Young's modulus E, Poisson's ratio nu in (-1, 0.5), density rho. */
typedef struct gfst_fe_plate_prop {
    double t, E, nu, rho;
} gfst_fe_plate_prop;

/* Beam section and material.  A area, Iy / Iz second moments about the local y / z
 * axes, J Saint-Venant torsion constant; E, G moduli, rho density.  The torsional
 * inertia uses the polar moment Iy + Iz. */
typedef struct gfst_fe_beam_prop {
    double A, Iy, Iz, J, E, G, rho;
} gfst_fe_beam_prop;

/* DOFs per node and nodes per element of a kind (0 for an unknown kind). */
int gfst_fe_ndof_node(int kind);
int gfst_fe_nodes_per_elem(int kind);

/* GFST_OK if the property values are physical, else GFST_EARG naming the field. */
gfst_status gfst_fe_plate_prop_check(const gfst_fe_plate_prop *p, gfst_err *err);
gfst_status gfst_fe_beam_prop_check(const gfst_fe_beam_prop *p, int kind, gfst_err *err);

/* MITC4 element (Bathe-Dvorkin 1985 assumed covariant transverse shear, 2x2 Gauss).
 * xy: 4 corner nodes counter-clockwise, x then y for each node (x1 y1 x2 y2 ...).
 * ke, me: 12 x 12 column-major stiffness and consistent mass (either may be NULL). */
gfst_status gfst_fe_mitc4(const double xy[8], const gfst_fe_plate_prop *p, double *ke, double *me,
                          gfst_err *err);

/* Euler-Bernoulli beam of length L (4 x 4, DOFs w1 theta1 w2 theta2). */
gfst_status gfst_fe_beam2(double L, double EI, double rhoA, double *ke, double *me, gfst_err *err);

/* 3D frame element between points p0 and p1 (12 x 12, global axes).  The local
 * axes: x along p0 -> p1, y = normalise(Z x e_x), z = x cross y, with Z the global z
 * (global y when the element is parallel to z): local z is "up" for a beam in the
 * x-y plane, so Iy governs vertical bending. */
gfst_status gfst_fe_frame(const double p0[3], const double p1[3], const gfst_fe_beam_prop *p,
                          double *ke, double *me, gfst_err *err);

/* Rotation matrix of the frame element (rows: local x, y, z in global axes). */
gfst_status gfst_fe_frame_axes(const double p0[3], const double p1[3], double T[9], gfst_err *err);

/* Structured mesh of the convex quadrilateral corners (x1 y1 ... x4 y4, counter-clockwise)
 * with nx x ny bilinearly mapped elements.  nodes: (nx+1)(ny+1) x 2, node (i, j) at row
 * j (nx+1) + i, i along corner 1 -> 2.  elems: nx ny x 4, counter-clockwise. */
gfst_status gfst_fe_check_quad(const double corners[8], const char *arg, gfst_err *err);
gfst_status gfst_fe_mesh_quad(const double corners[8], int nx, int ny, double *nodes, int *elems,
                              gfst_err *err);

/* Triplets of the assembled matrices: ntrip = nelem * (nen * ndof_node)^2 entries,
 * rows ri, columns ci (0-based global DOFs), values Kv, Mv (Mv may be NULL).
 * For GFST_FE_PLATE nodes is nnode x 2 and prop a gfst_fe_plate_prop; for beams
 * nodes is nnode x 3 and prop a gfst_fe_beam_prop. */
gfst_status gfst_fe_assemble(int kind, int nnode, const double *nodes, int nelem, const int *elems,
                             const void *prop, int *ri, int *ci, double *Kv, double *Mv, gfst_err *err);

/* Rows interpolated at a point: plate 3 (w, dw/dx, dw/dy), beam2 2 (w, dw/ds),
 * frame 6 (ux, uy, uz, rx, ry, rz).  Per point there are nrows * nen * ndof_node
 * triplets. */
int gfst_fe_interp_rows(int kind);

/* Interpolation matrix N at npts points (plate: x, y; beams: x, y, z; column-major
 * npts x 2 or 3): triplets ri (row point*nrows + r), ci (global DOF), V.  Each point is
 * located in the first element that contains it within tol (a length); a point on no
 * element fails with GFST_EARG naming arg.  elem_of (may be NULL) gets the element. */
gfst_status gfst_fe_interp_matrix(int kind, int nnode, const double *nodes, int nelem, const int *elems,
                                  int npts, const double *pts, double tol, const char *arg,
                                  int *ri, int *ci, double *V, int *elem_of, gfst_err *err);

#ifdef __cplusplus
}
#endif
#endif
