/* [area, load, ctrl, normal, chord, edge_a, edge_b, dihedral] = gfst_aero_mesh_mex(pd, sdiv, cdiv) */
#include <string.h>

#include "gfst_mex_dlm.h"

static mxArray *copy_out(const double *x, size_t m, size_t n)
{
    double *d;
    mxArray *a = gfst_mex_new_real(m, n, &d);
    memcpy(d, x, m * n * sizeof *d);
    return a;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
    const char *fn = "gfst_aero_mesh";
    gfst_mex_nargs(fn, nrhs, 3, 3, nlhs, 8);
    gfst_aero_mesh m;
    gfst_mex_mesh(fn, prhs[0], prhs[1], prhs[2], &m);
    size_t n = (size_t)m.nbox;
    mxArray *out[8] = {copy_out(m.area, n, 1), copy_out(m.load, n, 3), copy_out(m.ctrl, n, 3),
                       copy_out(m.normal, n, 3), copy_out(m.chord, n, 1), copy_out(m.edge_a, n, 3),
                       copy_out(m.edge_b, n, 3), copy_out(m.dihedral, n, 1)};
    gfst_dlm_mesh_free(&m);
    gfst_mex_outputs(nlhs, plhs, out, 8);
}
