/* gfst-rt-run: the sampled GFST force path run at fs against a plant, as a rig runs it.
 *
 *   gfst-rt-run [--no-realtime] [--log FILE] [--decimate N] [--steps N] LOOPFILE
 *
 * LOOPFILE (written by gfst_rt_run in Octave) holds the force path from the measured
 * signals y to the voltages u_c (with its sensors, estimators, delay compensation and
 * one-sample compute delay: x[k+1] = A x + B y, u_c[k] = C x[k], D = 0) and the plant
 * of the in-box backend (rt_backend.h: the SSCS and structure over one sample), as
 *   gfst-rt-run 1
 *   fs <Hz>
 *   steps <n>
 *   matrix <name> <rows> <cols>  followed by the values, column-major
 * with the matrices F.A F.B F.C F.D (force path) and P.A P.B P.C P.D P.x0 (plant).
 * Instead of F.*, the file may give the force path's design, which the runner then
 * makes itself with gfst_rt_create (rt.h; the same estimators as gfst_loop designs):
 *   scalar <name> <value>  for V, b, rho, sensors (0 ideal, 1 displacement,
 *                          2 acceleration), sensor_bandwidth (inf: none), sensor_order,
 *                          sensor_highpass, compensate (0, 1), tau (nan: the known delay)
 *   matrix rfa.A0 rfa.A1 rfa.A2 rfa.D rfa.E rfa.R (the lag roots), ctrl.A ctrl.B ctrl.C
 *          ctrl.D and, optionally, feedthrough (sensors x shakers)
 * and the path's inputs are then the measured signals (gfst_rt_opts.measured_inputs).
 * Either way, "scalar sensor_noise <sd>" and "scalar seed <n>" add white Gaussian noise
 * of that standard deviation to every measured signal at each read (the simulated
 * backend's gfst_rt_backend_sim_noise).
 *
 * Each sample k waits for its absolute deadline t0 + k/fs (clock_nanosleep,
 * CLOCK_MONOTONIC, TIMER_ABSTIME), writes u_c[k], reads y[k] and computes u_c[k+1]
 * (gfst_rt_step_measured).  With permission it runs under SCHED_FIFO with its memory
 * locked (mlockall) and says so, or why not, on stderr and in the log.  --no-realtime
 * runs the steps as fast as possible (no waits, no scheduling change): the signals are
 * the same.  The log (default gfst-rt-run.log) is a text header (fs, steps, the
 * scheduling, latency and period jitter in us as median, p99, p99.9, max, the deadline
 * misses, a latency histogram) then "data <rows> <cols>" and the rows as raw doubles:
 * k, t, y (ny), u_c (nu), step latency (ns), period jitter (ns), every --decimate'th
 * sample.  Step latency: from the wake-up to the end of the step; jitter: wake-up minus
 * deadline; a miss: a step that ends after the next deadline. */
#include <cblas.h>
#include <errno.h>
#include <math.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <time.h>

#include "gfst/gfst.h"

enum { NMAT = 20, NPLANT = 9, NSCAL = 11, NHIST = 100 };
static const char *const names[NMAT] = {"F.A",    "F.B",    "F.C",    "F.D",    "P.A",    "P.B",   "P.C",
                                        "P.D",    "P.x0",   "rfa.A0", "rfa.A1", "rfa.A2", "rfa.D", "rfa.E",
                                        "rfa.R",  "ctrl.A", "ctrl.B", "ctrl.C", "ctrl.D", "feedthrough"};
static const char *const scal_names[NSCAL] = {"V",          "b",      "rho",        "sensors", "sensor_bandwidth",
                                              "sensor_order", "sensor_highpass", "compensate", "tau",
                                              "sensor_noise", "seed"};

typedef struct mat {
    int r, c;
    double *v;
} mat;

static int read_loop(const char *path, double *fs, long *steps, mat *m, double *sc, int *has)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "gfst-rt-run: cannot open %s: %s\n", path, strerror(errno));
        return 1;
    }
    char key[64];
    int ver = 0, rc = 0;
    if (fscanf(f, "%63s %d", key, &ver) != 2 || strcmp(key, "gfst-rt-run") || ver != 1) {
        fprintf(stderr, "gfst-rt-run: %s is not a gfst-rt-run 1 loop file\n", path);
        fclose(f);
        return 1;
    }
    while (!rc && fscanf(f, "%63s", key) == 1) {
        if (!strcmp(key, "fs"))
            rc = fscanf(f, "%lf", fs) != 1;
        else if (!strcmp(key, "steps"))
            rc = fscanf(f, "%ld", steps) != 1;
        else if (!strcmp(key, "scalar")) {
            char name[64];
            int i;
            if (fscanf(f, "%63s", name) != 1) {
                rc = 1;
                break;
            }
            for (i = 0; i < NSCAL && strcmp(name, scal_names[i]); i++)
                ;
            if (i == NSCAL) {
                fprintf(stderr, "gfst-rt-run: unknown scalar %s\n", name);
                rc = 1;
                break;
            }
            rc = fscanf(f, "%lf", &sc[i]) != 1;
            has[i] = 1;
        }
        else if (!strcmp(key, "matrix")) {
            char name[64];
            int r, c, i;
            if (fscanf(f, "%63s %d %d", name, &r, &c) != 3 || r < 0 || c < 0) {
                rc = 1;
                break;
            }
            for (i = 0; i < NMAT && strcmp(name, names[i]); i++)
                ;
            if (i == NMAT) {
                fprintf(stderr, "gfst-rt-run: unknown matrix %s\n", name);
                rc = 1;
                break;
            }
            m[i].r = r;
            m[i].c = c;
            m[i].v = calloc((size_t)r * c + 1, sizeof *m[i].v);
            for (size_t j = 0; m[i].v && j < (size_t)r * c; j++)
                if (fscanf(f, "%lf", &m[i].v[j]) != 1)
                    rc = 1;
        } else if (!strcmp(key, "end"))
            break;
        else {
            fprintf(stderr, "gfst-rt-run: unknown key %s\n", key);
            rc = 1;
        }
    }
    fclose(f);
    int design = !m[0].v && m[9].v;   /* the force path to be designed here */
    for (int i = design ? 4 : 0; !rc && i < (design ? 19 : NPLANT); i++)
        if (!m[i].v) {
            fprintf(stderr, "gfst-rt-run: matrix %s missing\n", names[i]);
            rc = 1;
        }
    if (rc)
        fprintf(stderr, "gfst-rt-run: %s: malformed\n", path);
    return rc;
}

static double ns_of(const struct timespec *t)
{
    return 1e9 * (double)t->tv_sec + (double)t->tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* median, p99, p99.9, max of v (n), sorted in place */
static void stats(double *v, long n, double *q)
{
    qsort(v, (size_t)n, sizeof *v, cmp);
    q[0] = v[n / 2];
    q[1] = v[(long)(0.99 * (double)(n - 1))];
    q[2] = v[(long)(0.999 * (double)(n - 1))];
    q[3] = v[n - 1];
}

/* The force path designed here (gfst_rt_create) into F.A, F.B, F.C, F.D (m[0..3]). */
static int design_path(mat *m, const double *sc, const int *has)
{
    for (int i = 0; i < 3; i++)
        if (!has[i]) {
            fprintf(stderr, "gfst-rt-run: scalar %s missing for the design\n", scal_names[i]);
            return 1;
        }
    gfst_rt_aero a = {m[9].r, m[9].c, m[14].r * m[14].c, m[9].v, m[10].v, m[11].v, m[12].v, m[13].v, m[14].v,
                      sc[0], sc[1], sc[2]};
    gfst_rt_ctrl c = {m[15].r, m[15].v, m[16].v, m[17].v, m[18].v};
    if (m[10].r != a.ne || m[10].c != a.nm || m[11].r != a.ne || m[11].c != a.nm || m[12].r != a.ne ||
        m[12].c != a.ns || m[13].r != a.ns || m[13].c != a.nm || m[15].c != c.nc || m[16].r != c.nc ||
        m[16].c != a.ne || m[17].r != a.ne || m[17].c != c.nc || m[18].r != a.ne || m[18].c != a.ne ||
        (m[19].v && (m[19].r != a.nm || m[19].c != a.ne))) {
        fprintf(stderr, "gfst-rt-run: the design's matrices have inconsistent sizes\n");
        return 1;
    }
    gfst_rt_opts o;
    gfst_rt_opts_default(&o);
    o.measured_inputs = 1;
    if (has[3])
        o.sensors = (gfst_rt_sensors)(int)sc[3];
    if (has[4])
        o.sensor_bandwidth = sc[4];
    if (has[5])
        o.sensor_order = (int)sc[5];
    if (has[6])
        o.sensor_highpass = sc[6];
    if (has[7])
        o.compensate = (int)sc[7];
    if (has[8])
        o.tau = sc[8];
    o.feedthrough = m[19].v;
    gfst_err e;
    gfst_err_clear(&e);
    gfst_rt *rt;
    if (gfst_rt_create(&a, &c, sc[NSCAL], &o, &rt, &e)) {
        fprintf(stderr, "gfst-rt-run: the design: %s\n", e.msg);
        return 1;
    }
    int nx, nu, ny;
    gfst_rt_dims(rt, &nx, &nu, &ny);
    int rr[4] = {nx, nx, ny, ny}, cc[4] = {nx, nu, nx, nu};
    for (int i = 0; i < 4; i++) {
        m[i].r = rr[i];
        m[i].c = cc[i];
        m[i].v = calloc((size_t)rr[i] * cc[i] + 1, sizeof *m[i].v);
        if (!m[i].v) {
            gfst_rt_free(rt);
            return 1;
        }
    }
    gfst_rt_matrices(rt, m[0].v, m[1].v, m[2].v, m[3].v);
    gfst_rt_free(rt);
    return 0;
}

int main(int argc, char **argv)
{
    int realtime = 1;
    long decim = 1, steps_opt = -1;
    const char *logpath = "gfst-rt-run.log", *in = NULL;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--no-realtime"))
            realtime = 0;
        else if (!strcmp(argv[i], "--log") && i + 1 < argc)
            logpath = argv[++i];
        else if (!strcmp(argv[i], "--decimate") && i + 1 < argc)
            decim = atol(argv[++i]);
        else if (!strcmp(argv[i], "--steps") && i + 1 < argc)
            steps_opt = atol(argv[++i]);
        else if (argv[i][0] != '-' && !in)
            in = argv[i];
        else {
            fprintf(stderr, "usage: gfst-rt-run [--no-realtime] [--log FILE] [--decimate N] [--steps N] LOOPFILE\n");
            return 2;
        }
    }
    if (!in || decim < 1) {
        fprintf(stderr, "usage: gfst-rt-run [--no-realtime] [--log FILE] [--decimate N] [--steps N] LOOPFILE\n");
        return 2;
    }
    double fs = 0.0;
    long steps = 0;
    mat m[NMAT];
    double sc[NSCAL + 1] = {0};
    int has[NSCAL] = {0};
    memset(m, 0, sizeof m);
    if (read_loop(in, &fs, &steps, m, sc, has))
        return 1;
    sc[NSCAL] = fs;   /* the design's sample rate */
    if (!m[0].v && design_path(m, sc, has))
        return 1;
    if (steps_opt > 0)
        steps = steps_opt;
    const mat *FA = &m[0], *FB = &m[1], *FC = &m[2], *FD = &m[3], *PA = &m[4], *PB = &m[5], *PC = &m[6],
              *PD = &m[7], *x0 = &m[8];
    int nf = FA->r, ny = FB->c, nu = FC->r, np = PA->r;
    if (!(fs > 0.0) || steps < 1 || FA->c != nf || FB->r != nf || FC->c != nf || FD->r != nu || FD->c != ny ||
        PA->c != np || PB->r != np || PB->c != nu || PC->r != ny || PC->c != np || PD->r != ny ||
        PD->c != nu || x0->r != np) {
        fprintf(stderr, "gfst-rt-run: %s: inconsistent sizes, fs or steps\n", in);
        return 1;
    }
    for (size_t j = 0; j < (size_t)nu * ny; j++)
        if (FD->v[j] != 0.0) {
            fprintf(stderr, "gfst-rt-run: F.D must be zero (the force path needs its one-sample compute delay)\n");
            return 1;
        }
    /* the step computes u_c[k+1] = C x[k+1] = (C A) x[k] + (C B) y[k] */
    double *CA = calloc((size_t)nu * nf + 1, sizeof *CA), *CB = calloc((size_t)nu * ny + 1, sizeof *CB);
    if (!CA || !CB)
        return 1;
    if (nf > 0) {
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nu, nf, nf, 1.0, FC->v, nu, FA->v, nf, 0.0, CA, nu);
        cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, nu, ny, nf, 1.0, FC->v, nu, FB->v, nf, 0.0, CB, nu);
    }
    gfst_err e;
    gfst_err_clear(&e);
    gfst_rt *rt;
    gfst_rt_backend be;
    if (gfst_rt_create_ss(nf, ny, nu, FA->v, FB->v, CA, CB, &rt, &e) ||
        gfst_rt_backend_sim(np, nu, ny, PA->v, PB->v, PC->v, PD->v, x0->v, &be, &e)) {
        fprintf(stderr, "gfst-rt-run: %s\n", e.msg);
        return 1;
    }
    if (has[9] && sc[9] > 0.0) {   /* sensor noise */
        double *sig = malloc((size_t)ny * sizeof *sig);
        if (!sig)
            return 1;
        for (int i = 0; i < ny; i++)
            sig[i] = sc[9];
        int rn = gfst_rt_backend_sim_noise(&be, sig, (uint64_t)(has[10] ? sc[10] : 0.0), &e);
        free(sig);
        if (rn) {
            fprintf(stderr, "gfst-rt-run: %s\n", e.msg);
            return 1;
        }
    }
    long rows = (steps + decim - 1) / decim;
    int cols = 2 + ny + nu + 2;
    double *log = calloc((size_t)rows * cols, sizeof *log);
    double *lat = calloc((size_t)steps, sizeof *lat), *jit = calloc((size_t)steps, sizeof *jit);
    double *y = calloc((size_t)ny, sizeof *y), *u = calloc((size_t)nu, sizeof *u),
           *un = calloc((size_t)nu, sizeof *un);
    if (!log || !lat || !jit || !y || !u || !un) {
        fprintf(stderr, "gfst-rt-run: out of memory for %ld steps\n", steps);
        return 1;
    }
    char fifo[160] = "off", lock[160] = "off";
    if (realtime) {
        struct sched_param sp = {.sched_priority = 80};
        if (sched_setscheduler(0, SCHED_FIFO, &sp) == 0)
            strcpy(fifo, "ok");
        else
            snprintf(fifo, sizeof fifo, "failed: %s", strerror(errno));
        if (mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
            strcpy(lock, "ok");
        else
            snprintf(lock, sizeof lock, "failed: %s", strerror(errno));
        fprintf(stderr, "gfst-rt-run: SCHED_FIFO %s, mlockall %s\n", fifo, lock);
    }
    /* touch the buffers before the run (page faults out of the loop) */
    memset(log, 0, (size_t)rows * cols * sizeof *log);
    memset(lat, 0, (size_t)steps * sizeof *lat);
    memset(jit, 0, (size_t)steps * sizeof *jit);
    const long period = lround(1e9 / fs);
    struct timespec dl, now, end;
    clock_gettime(CLOCK_MONOTONIC, &dl);
    long misses = 0;
    int fail = 0;
    for (long k = 0; k < steps && !fail; k++) {
        dl.tv_nsec += period;
        while (dl.tv_nsec >= 1000000000L) {
            dl.tv_nsec -= 1000000000L;
            dl.tv_sec++;
        }
        if (realtime)
            while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &dl, NULL) == EINTR)
                ;
        clock_gettime(CLOCK_MONOTONIC, &now);
        fail = be.write_shakers(be.ctx, u) || be.read_sensors(be.ctx, y);
        gfst_rt_step_measured(rt, y, un);
        clock_gettime(CLOCK_MONOTONIC, &end);
        double tw = ns_of(&now), te = ns_of(&end), td = ns_of(&dl);
        lat[k] = te - tw;
        jit[k] = realtime ? tw - td : 0.0;
        if (realtime && te > td + (double)period)
            misses++;
        if (k % decim == 0) {
            double *row = log + (size_t)(k / decim) * cols;
            row[0] = (double)k;
            row[1] = (double)k / fs;
            memcpy(row + 2, y, (size_t)ny * sizeof *y);
            memcpy(row + 2 + ny, u, (size_t)nu * sizeof *u);
            row[2 + ny + nu] = lat[k];
            row[3 + ny + nu] = jit[k];
        }
        memcpy(u, un, (size_t)nu * sizeof *u);
    }
    if (fail)
        fprintf(stderr, "gfst-rt-run: the backend failed; the run stopped\n");
    double ql[4], qj[4];
    double lmax = 0.0;
    for (long k = 0; k < steps; k++)
        lmax = fmax(lmax, lat[k]);
    double width = fmax(1.0, ceil(lmax / NHIST));
    long hist[NHIST] = {0};
    for (long k = 0; k < steps; k++) {
        int b = (int)(lat[k] / width);
        hist[b < NHIST ? b : NHIST - 1]++;
    }
    stats(lat, steps, ql);
    stats(jit, steps, qj);
    FILE *f = fopen(logpath, "wb");
    if (!f) {
        fprintf(stderr, "gfst-rt-run: cannot write %s: %s\n", logpath, strerror(errno));
        return 1;
    }
    fprintf(f, "gfst-rt-run log 1\nfs %.17g\nsteps %ld\nrealtime %d\nsched_fifo %s\nmlockall %s\nny %d\nnu %d\n",
            fs, steps, realtime, fifo, lock, ny, nu);
    fprintf(f, "latency_us %.4f %.4f %.4f %.4f\n", ql[0] * 1e-3, ql[1] * 1e-3, ql[2] * 1e-3, ql[3] * 1e-3);
    fprintf(f, "jitter_us %.4f %.4f %.4f %.4f\n", qj[0] * 1e-3, qj[1] * 1e-3, qj[2] * 1e-3, qj[3] * 1e-3);
    fprintf(f, "misses %ld\nhist_latency_ns %d %.17g\n", misses, NHIST, width);
    for (int b = 0; b < NHIST; b++)
        fprintf(f, "%ld%c", hist[b], b + 1 < NHIST ? ' ' : '\n');
    fprintf(f, "data %ld %d\n", rows, cols);
    fwrite(log, sizeof *log, (size_t)rows * cols, f);
    fclose(f);
    printf("gfst-rt-run: %ld steps at %g Hz, %s: latency median %.3f us, p99 %.3f, p99.9 %.3f, max %.1f; "
           "jitter median %.2f us, p99 %.2f, p99.9 %.2f, max %.1f; misses %ld\n",
           steps, fs, realtime ? "real time" : "as fast as possible", ql[0] * 1e-3, ql[1] * 1e-3, ql[2] * 1e-3,
           ql[3] * 1e-3, qj[0] * 1e-3, qj[1] * 1e-3, qj[2] * 1e-3, qj[3] * 1e-3, misses);
    if (be.close)
        be.close(be.ctx);
    gfst_rt_free(rt);
    for (int i = 0; i < NMAT; i++)
        free(m[i].v);
    free(CA);
    free(CB);
    free(log);
    free(lat);
    free(jit);
    free(y);
    free(u);
    free(un);
    return fail;
}
