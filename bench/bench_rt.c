/* Step time of the real-time force path (rt.h): median and 99.9th percentile over 1e6
 * steps for 6 measurement points, 3 shakers, 8 lag states (minimum-state RFA) and a
 * 20-state controller at 10 kHz, with and without the one-sample compute delay.
 * Each step is timed alone with CLOCK_MONOTONIC; the timer's own cost (an empty timed
 * region) is printed too.  Made-up, stable matrices: the numbers do not matter to the time.
 * Build: make (-> build/bench/bench_rt); make bench runs it through bench/bench_rt.m. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "gfst/gfst.h"

enum { NE = 3, NM = 6, NS = 8, NC = 20, NSTEP = 1000000, NWARM = 20000 };

static double now_ns(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return 1e9 * (double)t.tv_sec + (double)t.tv_nsec;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* deterministic pseudo-random numbers in [-1, 1) */
static double prand(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (double)(*s >> 8) / 8388608.0 - 1.0;
}

int main(void)
{
    static double A0[NE * NM], A1[NE * NM], A2[NE * NM], D[NE * NS], E[NS * NM], Rd[NS];
    static double Ac[NC * NC], Bc[NC * NE], Cc[NE * NC], Dc[NE * NE];
    static double t[NSTEP];
    unsigned s = 12345u;
    for (int i = 0; i < NE * NM; i++) {
        A0[i] = prand(&s);
        A1[i] = 0.3 * prand(&s);
        A2[i] = 0.05 * prand(&s);
    }
    for (int i = 0; i < NE * NS; i++)
        D[i] = prand(&s);
    for (int i = 0; i < NS * NM; i++)
        E[i] = prand(&s);
    for (int l = 0; l < NS; l++)
        Rd[l] = -0.05 * pow(1.6, l);
    /* controller: 10 damped second-order sections, 10-500 Hz, each fed by and feeding all shakers */
    for (int q = 0; q < NC / 2; q++) {
        double w = 2 * M_PI * (10.0 + 50.0 * q), z = 0.3;
        int i = 2 * q;
        Ac[i + NC * (i + 1)] = 1.0;
        Ac[i + 1 + NC * i] = -w * w;
        Ac[i + 1 + NC * (i + 1)] = -2 * z * w;
    }
    for (int i = 0; i < NC * NE; i++)
        Bc[i] = prand(&s);
    for (int i = 0; i < NE * NC; i++)
        Cc[i] = 100.0 * prand(&s);
    for (int i = 0; i < NE * NE; i++)
        Dc[i] = 0.01 * prand(&s);
    gfst_rt_aero aero = {NE, NM, NS, A0, A1, A2, D, E, Rd, 100.0, 0.25, 1.225};
    gfst_rt_ctrl ctrl = {NC, Ac, Bc, Cc, Dc};
    const double fs = 10000.0;
    printf("gfst_rt_step: %d measurement points, %d shakers, %d lag states, %d controller states, %g Hz, %d steps\n",
           NM, NE, NS, NC, fs, NSTEP);
    double t0 = 0.0;
    for (int k = 0; k < NSTEP; k++) {
        double a = now_ns();
        t[k] = now_ns() - a;
    }
    qsort(t, NSTEP, sizeof *t, cmp);
    t0 = t[NSTEP / 2];
    printf("  timer alone: median %.0f ns\n", t0);
    for (int delay = 0; delay < 2; delay++) {
        gfst_rt *rt;
        gfst_err e;
        gfst_rt_opts o;
        gfst_rt_opts_default(&o);
        o.compute_delay = delay;
        if (gfst_rt_create(&aero, &ctrl, fs, &o, &rt, &e) != GFST_OK) {
            fprintf(stderr, "gfst_rt_create: %s\n", e.msg);
            return 1;
        }
        int nx, nu, ny;
        gfst_rt_dims(rt, &nx, &nu, &ny);
        double z[NM], zd[NM], zdd[NM], uc[NE], sum = 0.0;
        for (int k = 0; k < NWARM + NSTEP; k++) {
            double ph = 2 * M_PI * 40.0 * k / fs;
            for (int j = 0; j < NM; j++) {
                z[j] = 1e-3 * sin(ph + j);
                zd[j] = 0.25 * cos(ph + j);
                zdd[j] = -63.0 * sin(ph + j);
            }
            double a = now_ns();
            gfst_rt_step(rt, z, zd, zdd, uc);
            double b = now_ns();
            if (k >= NWARM)
                t[k - NWARM] = b - a;
            sum += uc[0];
        }
        qsort(t, NSTEP, sizeof *t, cmp);
        double med = t[NSTEP / 2], p999 = t[(int)(0.999 * NSTEP)], mx = t[NSTEP - 1];
        printf("  delay %d (%d states, %d inputs, %d outputs): median %.3f us, 99.9%% %.3f us, max %.1f us"
               " (timer included)  [targets: median < 1 us, 99.9%% < 5 us: %s]  (checksum %.3g)\n",
               delay, nx, nu, ny, med * 1e-3, p999 * 1e-3, mx * 1e-3,
               med < 1000.0 && p999 < 5000.0 ? "met" : "NOT met", sum);
        gfst_rt_free(rt);
    }
    return 0;
}
