/* A closed loop built and run from C alone (no Octave): a two-mode structure
 * (modal state space) excited by a shaker force that a velocity-feedback
 * controller computes from the measured response, plus a white-noise
 * disturbance.  It steps the loop as a real-time target would
 * (gfst_diagram_start, then gfst_diagram_step once per tick), sweeps the
 * feedback gain between runs without rebuilding the diagram, and reads the
 * closed-loop poles from the linearisation.
 *
 * Build: make (-> build/examples/closed_loop); run: build/examples/closed_loop.
 * Against an installed libgfst: cc closed_loop.c $(pkg-config --cflags --libs gfst) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "gfst/gfst.h"

/* Assumed values, in one place. */
static const double f_hz[2] = {4.0, 11.0};  /* modal frequencies */
static const double zeta[2] = {0.01, 0.015}; /* modal damping */
static const double phi[2] = {1.0, -0.6};     /* mode shapes at the shaker/sensor point */
static const double dt = 1e-4, tfinal = 2.0;  /* the paper's step and duration */
static const double noise_var = 1.0;          /* N^2, disturbance force */

static int check(int rc, const gfst_err *e)
{
    if (rc)
        fprintf(stderr, "gfst error %d (%s): %s\n", rc, gfst_error_id(rc), e->msg);
    return rc;
}

int main(void)
{
    gfst_err e;
    gfst_err_clear(&e);
    gfst_diagram *d = gfst_diagram_new();
    if (!d)
        return 1;
    /* structure: q'' + 2 zeta w q' + w^2 q = phi f, outputs displacement and velocity */
    double A[16] = {0}, B[4] = {0}, C[8] = {0};
    for (int m = 0; m < 2; m++) {
        double w = 2.0 * M_PI * f_hz[m];
        A[(2 * m) + 4 * (2 * m + 1)] = 1.0;
        A[(2 * m + 1) + 4 * (2 * m)] = -w * w;
        A[(2 * m + 1) + 4 * (2 * m + 1)] = -2.0 * zeta[m] * w;
        B[2 * m + 1] = phi[m];
        C[0 + 2 * (2 * m)] = phi[m];      /* displacement */
        C[1 + 2 * (2 * m + 1)] = phi[m];  /* velocity */
    }
    double Cv[2] = {0.0, 1.0}, kv = 5.0, var = noise_var, seed = 1.0;
    double num[1] = {1.0}, den[2] = {5e-4, 1.0};  /* sensor lag 1/(tau s + 1), tau = 0.5 ms */
    gfst_status rc = GFST_OK;
    rc = rc ? rc : gfst_diagram_add_block(d, "disturbance", "white_noise", &e);
    rc = rc ? rc : gfst_diagram_add_block(d, "force", "sum", &e);
    rc = rc ? rc : gfst_diagram_add_block(d, "structure", "state_space", &e);
    rc = rc ? rc : gfst_diagram_add_block(d, "pick_velocity", "gain", &e);
    rc = rc ? rc : gfst_diagram_add_block(d, "sensor", "transfer_function", &e);
    rc = rc ? rc : gfst_diagram_add_block(d, "controller", "gain", &e);
    rc = rc ? rc : gfst_diagram_add_block(d, "log", "logger", &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "disturbance", "variance", 1, 1, &var, &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "disturbance", "seed", 1, 1, &seed, &e);
    rc = rc ? rc : gfst_diagram_set_param_str(d, "force", "signs", "+-", &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "structure", "A", 4, 4, A, &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "structure", "B", 4, 1, B, &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "structure", "C", 2, 4, C, &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "pick_velocity", "K", 1, 2, Cv, &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "sensor", "num", 1, 1, num, &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "sensor", "den", 1, 2, den, &e);
    rc = rc ? rc : gfst_diagram_set_param(d, "controller", "K", 1, 1, &kv, &e);
    rc = rc ? rc : gfst_diagram_connect(d, "disturbance", "force.1", &e);
    rc = rc ? rc : gfst_diagram_connect(d, "controller", "force.2", &e);
    rc = rc ? rc : gfst_diagram_connect(d, "force", "structure.u", &e);
    rc = rc ? rc : gfst_diagram_connect(d, "structure.y", "pick_velocity", &e);
    rc = rc ? rc : gfst_diagram_connect(d, "pick_velocity", "sensor", &e);
    rc = rc ? rc : gfst_diagram_connect(d, "sensor", "controller", &e);
    rc = rc ? rc : gfst_diagram_connect(d, "structure.y", "log", &e);
    if (check(rc, &e)) {
        gfst_diagram_free(d);
        return 1;
    }

    printf("velocity feedback on a 2-mode structure, dt = %g s, %g s per run\n", dt, tfinal);
    printf("%8s %14s %14s %22s\n", "gain", "rms disp (m)", "rms vel (m/s)", "least damping ratio");
    const double gains[4] = {0.0, 2.0, 5.0, 10.0};
    for (int g = 0; g < 4 && rc == 0; g++) {
        kv = gains[g];
        rc = gfst_diagram_set_param(d, "controller", "K", 1, 1, &kv, &e);
        long nsteps = lround(tfinal / dt);
        rc = rc ? rc : gfst_diagram_start(d, dt, nsteps, NULL, &e);
        /* the real-time loop: one call per tick, no allocation inside */
        for (long k = 0; k < nsteps && rc == 0; k++)
            rc = gfst_diagram_step(d, &e);
        long n;
        int w, dec;
        const double *y;
        rc = rc ? rc : gfst_diagram_log(d, "log", &n, &w, &dec, &y, &e);
        if (check(rc, &e))
            break;
        double s0 = 0.0, s1 = 0.0;
        for (long k = 0; k < n; k++) {
            s0 += y[2 * k] * y[2 * k];
            s1 += y[2 * k + 1] * y[2 * k + 1];
        }
        /* closed-loop poles from the linearisation */
        gfst_lin lin;
        rc = gfst_diagram_linearise(d, 0, NULL, 0, NULL, &lin, &e);
        if (check(rc, &e))
            break;
        /* the poles are the eigenvalues of A: the pole-residue form computes them */
        gfst_la_pr pr;
        rc = gfst_la_pr_from_ss(lin.nx, lin.nu, lin.ny, lin.A, lin.B, lin.C, lin.D, 0.0, &pr, &e);
        if (check(rc, &e)) {
            gfst_diagram_lin_free(&lin);
            break;
        }
        double zmin = 1.0;
        for (int i = 0; i < pr.nx; i++)
            if (cimag(pr.lambda[i]) != 0.0)
                zmin = fmin(zmin, -creal(pr.lambda[i]) / cabs(pr.lambda[i]));
        gfst_la_pr_free(&pr);
        printf("%8.1f %14.4e %14.4e %22.4f\n", kv, sqrt(s0 / n), sqrt(s1 / n), zmin);
        gfst_diagram_lin_free(&lin);
    }
    gfst_diagram_free(d);
    return rc ? 1 : 0;
}
