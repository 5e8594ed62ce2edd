/* Modal models from FE matrices or identified modes (paper Eq. 4-6). */
#include "gfst/modal.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/la.h"
#include "nonnull_internal.h"

gfst_status gfst_modal_fe(int n, const double *M, const double *K, int nmodes,
                          double *omega, double *Phi, gfst_err *err)
{
    GFST_NONNULL(err, M, K, omega, Phi);
    if (n < 1)
        return gfst_fail(err, GFST_ESIZE, "M", "M must not be empty");
    if (nmodes < 1 || nmodes > n)
        return gfst_fail(err, GFST_EARG, "nmodes",
                         "nmodes must be between 1 and the number of DOFs (%d), got %d", n, nmodes);
    size_t nn = (size_t)n * n;
    int rc;
    if ((rc = gfst_la_check_finite(nn, M, "M", err)) || (rc = gfst_la_check_finite(nn, K, "K", err)))
        return rc;
    if ((rc = gfst_la_check_symmetric(n, M, 1e-10, "M", err)) ||
        (rc = gfst_la_check_symmetric(n, K, 1e-10, "K", err)))
        return rc;
    double *w2 = malloc((size_t)nmodes * sizeof *w2);
    if (!w2)
        return gfst_fail(err, GFST_ENOMEM, "", "out of memory");
    rc = gfst_la_sym_eig_gen(n, K, M, nmodes, w2, Phi, err);
    if (rc == GFST_OK) {
        /* Relative to the largest computed eigenvalue: round-off of rigid modes. */
        double tol = 1e-9 * fmax(fabs(w2[nmodes - 1]), 1e-300);
        for (int i = 0; i < nmodes && rc == GFST_OK; i++) {
            if (w2[i] < -tol)
                rc = gfst_fail(err, GFST_ENOTPD, "K",
                               "K must be positive semi-definite (eigenvalue %d is %.3g)", i + 1, w2[i]);
            omega[i] = sqrt(fmax(w2[i], 0.0));
        }
    }
    free(w2);
    return rc;
}

gfst_status gfst_modal_matrices(int nmodes, const double *omega, int nzeta, const double *zeta,
                                const double *mq, double *Mq, double *Cq, double *Kq, gfst_err *err)
{
    GFST_NONNULL(err, omega, zeta, Mq, Cq, Kq);
    if (nmodes < 1)
        return gfst_fail(err, GFST_ESIZE, "freq_hz", "at least one mode is needed");
    if (nzeta != 1 && nzeta != nmodes)
        return gfst_fail(err, GFST_ESIZE, "zeta", "zeta must be a scalar or have one entry per mode");
    size_t nn = (size_t)nmodes * nmodes;
    memset(Mq, 0, nn * sizeof *Mq);
    memset(Cq, 0, nn * sizeof *Cq);
    memset(Kq, 0, nn * sizeof *Kq);
    for (int i = 0; i < nmodes; i++) {
        double z = zeta[nzeta == 1 ? 0 : i], m = mq ? mq[i] : 1.0, w = omega[i];
        if (!(w >= 0.0) || !isfinite(w))
            return gfst_fail(err, GFST_EARG, "freq_hz", "frequencies must be finite and >= 0");
        if (!(z >= 0.0) || !isfinite(z))
            return gfst_fail(err, GFST_EARG, "zeta", "damping ratios must be finite and >= 0");
        if (!(m > 0.0) || !isfinite(m))
            return gfst_fail(err, GFST_EARG, "mq", "generalised masses must be positive");
        size_t d = (size_t)i * (nmodes + 1);
        Mq[d] = m;
        Cq[d] = 2.0 * z * m * w;
        Kq[d] = m * w * w;
        if (!isfinite(Kq[d]) || !isfinite(Cq[d]))
            return gfst_fail(err, GFST_ENONFINITE, "freq_hz", "mq omega^2 overflows for mode %d: scale the units", i + 1);
    }
    return GFST_OK;
}
