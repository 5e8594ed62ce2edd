/* Inner loops of the Welch accumulation and of the blocked H1 solve (src/frf.c).
 * Included once per instruction set: KERN(name) names the variant and KERN_ATTR gives
 * its target attribute.  The bins of a block are the innermost (vector) index; every
 * lane does the same operations in the same order (no FMA contraction in ISO C mode),
 * so all variants give bit-identical results. */

/* Add X_a conj(X_b) of the kb segments' spectra X (segment s, channel c at
 * X + (s nch + c) nf) to the accumulators, or set them (first).  xs: scratch of
 * 2 kb nch ACC_BLOCK doubles. */
KERN_ATTR static void KERN(acc_batch)(welch_acc *w, const fftw_complex *X, int kb,
                                      double *restrict xs, int first)
{
    const int nch = w->nch, nf = w->nf, nt = kb * nch;
    const size_t st = (size_t)2 * nch * ACC_BLOCK;  /* segment stride in xs */
    for (int j0 = 0; j0 < nf; j0 += ACC_BLOCK) {
        const int nb = nf - j0 < ACC_BLOCK ? nf - j0 : ACC_BLOCK;
        /* de-interleave the block: real parts, then imaginary parts; zeros past nf */
        for (int t = 0; t < nt; t++) {
            const double *x = (const double *)(X + (size_t)t * nf + j0);
            double *xr = xs + (size_t)2 * t * ACC_BLOCK, *xi = xr + ACC_BLOCK;
            if (nb == ACC_BLOCK) {
                for (int jj = 0; jj < ACC_BLOCK; jj++)
                    xr[jj] = x[2 * jj], xi[jj] = x[2 * jj + 1];
            } else {
                for (int jj = 0; jj < nb; jj++)
                    xr[jj] = x[2 * jj], xi[jj] = x[2 * jj + 1];
                for (int jj = nb; jj < ACC_BLOCK; jj++)
                    xr[jj] = xi[jj] = 0.0;
            }
        }
        for (int p = 0; p < w->npair; p++) {
            const welch_pair *pp = &w->pair[p];
            const double *xa = xs + (size_t)2 * pp->a * ACC_BLOCK;
            const double *xb = xs + (size_t)2 * pp->b * ACC_BLOCK;
            double *restrict gr = w->acc + (size_t)pp->qre * w->nfp + j0;
            double *restrict gi = pp->qim < 0 ? gr : w->acc + (size_t)pp->qim * w->nfp + j0;
            if (first)
                for (int jj = 0; jj < ACC_BLOCK; jj++)
                    gr[jj] = gi[jj] = 0.0;
            if (pp->qim < 0) {
                for (int l0 = 0; l0 < ACC_BLOCK; l0 += ACC_LANES) {
                    double r[ACC_LANES];
                    for (int l = 0; l < ACC_LANES; l++)
                        r[l] = gr[l0 + l];
                    for (int s = 0; s < kb; s++) {
                        const double *ar = xa + s * st + l0, *ai = ar + ACC_BLOCK;
                        for (int l = 0; l < ACC_LANES; l++)
                            r[l] += ar[l] * ar[l] + ai[l] * ai[l];
                    }
                    for (int l = 0; l < ACC_LANES; l++)
                        gr[l0 + l] = r[l];
                }
                continue;
            }
            for (int l0 = 0; l0 < ACC_BLOCK; l0 += ACC_LANES) {
                double r[ACC_LANES], m[ACC_LANES];
                for (int l = 0; l < ACC_LANES; l++)
                    r[l] = gr[l0 + l], m[l] = gi[l0 + l];
                for (int s = 0; s < kb; s++) {
                    const double *ar = xa + s * st + l0, *ai = ar + ACC_BLOCK;
                    const double *br = xb + s * st + l0, *bi = br + ACC_BLOCK;
                    for (int l = 0; l < ACC_LANES; l++) {
                        r[l] += ar[l] * br[l] + ai[l] * bi[l];
                        m[l] += ai[l] * br[l] - ar[l] * bi[l];
                    }
                }
                for (int l = 0; l < ACC_LANES; l++)
                    gr[l0 + l] = r[l], gi[l0 + l] = m[l];
            }
        }
    }
}

/* H1 and the coherences of the ACC_BLOCK bins from j0 (nu <= FUSED_NU_MAX): Cholesky
 * factor of Guu (lower, as zpotrf 'L') and H1^H = Guu^-1 Gyu^H (as zpotrs), with the
 * singularity test of gfst_frf_from_spectra.  trmax: largest trace of Guu. */
KERN_ATTR static void KERN(frf_block)(const welch_acc *w, int j0, double trmax,
                                      double complex *H1, double *coh_ord, double *coh_mult)
{
    enum { B = ACC_BLOCK, M = FUSED_NU_MAX };
    const int nu = w->nu, ny = w->ny, nf = w->nf;
    const double *A = w->acc;
    const size_t P = w->nfp;
    const double nan = NAN, dens = 1.0 / (w->fs * w->wss * w->nseg);
    const int nb = nf - j0 < B ? nf - j0 : B;
    double sc[B], Lr[M][M][B], Li[M][M][B], gr[M][B], gi[M][B], zr[M][B], zi[M][B];
    double dmin[B], dmax[B], ok[B], rd[M][B];  /* rd: 1 / L_kk */
    for (int jj = 0; jj < B; jj++) {
        int j = j0 + jj;
        sc[jj] = (j == 0 || (w->nfft % 2 == 0 && j == nf - 1) ? 1.0 : 2.0) * dens;
    }
    /* scaled lower triangle of Guu */
    for (int b = 0; b < nu; b++)
        for (int a = b; a < nu; a++) {
            const double *qr = A + w->uu[2 * (a + nu * b)] * P + j0;
            int qi = w->uu[2 * (a + nu * b) + 1];
            for (int jj = 0; jj < B; jj++)
                Lr[a][b][jj] = qr[jj] * sc[jj];
            if (qi < 0)
                for (int jj = 0; jj < B; jj++)
                    Li[a][b][jj] = 0.0;
            else
                for (int jj = 0; jj < B; jj++)
                    Li[a][b][jj] = A[qi * P + j0 + jj] * sc[jj];
        }
    for (int jj = 0; jj < B; jj++)
        ok[jj] = 1.0, dmin[jj] = INFINITY, dmax[jj] = 0.0;
    for (int k = 0; k < nu; k++) {
        double d[B];
        for (int jj = 0; jj < B; jj++)
            d[jj] = Lr[k][k][jj];
        for (int p = 0; p < k; p++)
            for (int jj = 0; jj < B; jj++)
                d[jj] -= Lr[k][p][jj] * Lr[k][p][jj] + Li[k][p][jj] * Li[k][p][jj];
        for (int jj = 0; jj < B; jj++) {
            /* zpotrf fails on a pivot that is not positive (or NaN) */
            int pos = d[jj] > 0.0;
            ok[jj] = pos ? ok[jj] : 0.0;
            double s = sqrt(pos ? d[jj] : 1.0);
            Lr[k][k][jj] = s;
            rd[k][jj] = 1.0 / s;
            dmin[jj] = s < dmin[jj] ? s : dmin[jj];
            dmax[jj] = s > dmax[jj] ? s : dmax[jj];
        }
        for (int i = k + 1; i < nu; i++) {
            double re[B], im[B];
            for (int jj = 0; jj < B; jj++)
                re[jj] = Lr[i][k][jj], im[jj] = Li[i][k][jj];
            for (int p = 0; p < k; p++)  /* - L_ip conj(L_kp) */
                for (int jj = 0; jj < B; jj++) {
                    re[jj] -= Lr[i][p][jj] * Lr[k][p][jj] + Li[i][p][jj] * Li[k][p][jj];
                    im[jj] -= Li[i][p][jj] * Lr[k][p][jj] - Lr[i][p][jj] * Li[k][p][jj];
                }
            for (int jj = 0; jj < B; jj++)
                Lr[i][k][jj] = re[jj] * rd[k][jj], Li[i][k][jj] = im[jj] * rd[k][jj];
        }
    }
    for (int jj = 0; jj < B; jj++)
        ok[jj] = (ok[jj] != 0.0 && dmax[jj] > 0.0 && dmin[jj] > 1e-7 * dmax[jj] &&
                  dmax[jj] * dmax[jj] > 1e-24 * trmax) ? 1.0 : 0.0;
    for (int a = 0; a < ny; a++) {
        /* g = Gyu(a, :)^H; forward L z = g, back L^H x = z; H1(a, :) = x^H */
        for (int b = 0; b < nu; b++) {
            const double *qr = A + w->yu[2 * (a + ny * b)] * P + j0;
            const double *qi = A + w->yu[2 * (a + ny * b) + 1] * P + j0;
            for (int jj = 0; jj < B; jj++)
                gr[b][jj] = qr[jj] * sc[jj], gi[b][jj] = -(qi[jj] * sc[jj]);
        }
        for (int k = 0; k < nu; k++) {
            double re[B], im[B];
            for (int jj = 0; jj < B; jj++)
                re[jj] = gr[k][jj], im[jj] = gi[k][jj];
            for (int p = 0; p < k; p++)
                for (int jj = 0; jj < B; jj++) {
                    re[jj] -= Lr[k][p][jj] * zr[p][jj] - Li[k][p][jj] * zi[p][jj];
                    im[jj] -= Lr[k][p][jj] * zi[p][jj] + Li[k][p][jj] * zr[p][jj];
                }
            for (int jj = 0; jj < B; jj++)
                zr[k][jj] = re[jj] * rd[k][jj], zi[k][jj] = im[jj] * rd[k][jj];
        }
        for (int k = nu - 1; k >= 0; k--) {
            double re[B], im[B];
            for (int jj = 0; jj < B; jj++)
                re[jj] = zr[k][jj], im[jj] = zi[k][jj];
            for (int p = k + 1; p < nu; p++)  /* - conj(L_pk) x_p */
                for (int jj = 0; jj < B; jj++) {
                    re[jj] -= Lr[p][k][jj] * zr[p][jj] + Li[p][k][jj] * zi[p][jj];
                    im[jj] -= Lr[p][k][jj] * zi[p][jj] - Li[p][k][jj] * zr[p][jj];
                }
            for (int jj = 0; jj < B; jj++)
                zr[k][jj] = re[jj] * rd[k][jj], zi[k][jj] = im[jj] * rd[k][jj];
        }
        const double *yy = A + w->yy[2 * (a + ny * a)] * P + j0;
        for (int jj = 0; jj < nb; jj++) {
            const size_t j = (size_t)j0 + jj;
            double s = 0.0, gyy = yy[jj] * sc[jj];
            for (int b = 0; b < nu; b++) {
                double hr = ok[jj] != 0.0 ? zr[b][jj] : nan;
                double hi = ok[jj] != 0.0 ? -zi[b][jj] : nan;
                if (H1)
                    H1[(size_t)ny * nu * j + a + ny * b] = CMPLX(hr, hi);
                /* Re(H1 conj(Gyu)), Gyu = conj(g) */
                s += hr * gr[b][jj] - hi * gi[b][jj];
                if (coh_ord) {
                    double den = gyy * (A[w->uu[2 * (b + nu * b)] * P + j] * sc[jj]);
                    double g2 = gr[b][jj] * gr[b][jj] + gi[b][jj] * gi[b][jj];
                    coh_ord[(size_t)ny * nu * j + a + ny * b] = den > 0.0 ? g2 / den : nan;
                }
            }
            if (coh_mult)
                coh_mult[(size_t)ny * j + a] = (ok[jj] != 0.0 && gyy > 0.0) ? s / gyy : nan;
        }
    }
}
