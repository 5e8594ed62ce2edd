/* libFuzzer target for the block engine's parameter parsing: the input bytes are read
 * as a script of diagram edits (add a block of a built-in type, set a numeric or a
 * string parameter, connect two ports, check a block, run a few steps, linearise).
 * Every call must succeed or return a status of the enum with a message; ASan and
 * UBSan catch what goes wrong in between.  tests/c/test_fuzz_blocks.c replays the
 * corpus in make check. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "gfst/blocks.h"

#define FB_MAX_BLOCKS 8
#define FB_MAX_DIM 4
#define FB_MAX_STEPS 20

typedef struct fb_reader {
    const uint8_t *p;
    size_t n;
} fb_reader;

static unsigned fb_byte(fb_reader *r)
{
    if (r->n == 0)
        return 0;
    r->n--;
    return *r->p++;
}

/* Values that reach every branch of the checks: signs, zero, extremes, NaN and Inf. */
static double fb_value(fb_reader *r)
{
    static const double v[16] = {0.0, 1.0, -1.0, 0.5, 2.0, 1e-3, 1e3, NAN,
                                 INFINITY, -INFINITY, 1e308, 1e-308, 3.0, -2.5, 10.0, 100.0};
    return v[fb_byte(r) % 16];
}

/* A status must be one of the enum, and an error must carry a message. */
static void fb_check(int st, const gfst_err *e)
{
    if (st == GFST_OK)
        return;
    if (st < 0 || st > GFST_EUNSUP || e->msg[0] == '\0')
        abort();
}

static const char *const fb_ports[8] = {"y", "u", "in1", "in2", "out", "y2", "u3", "zz"};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fb_reader r = {data, size};
    gfst_diagram *d = gfst_diagram_new();
    if (!d)
        return 0;
    int ntypes = 0;
    while (gfst_block_type_at(ntypes, NULL))
        ntypes++;
    int nblocks = 0;
    const gfst_block_type *types[FB_MAX_BLOCKS];
    gfst_err e;
    char name[16], other[16], from[48], to[48];
    while (r.n > 0) {
        gfst_err_clear(&e);
        unsigned op = fb_byte(&r) % 7;
        int bi = nblocks > 0 ? (int)(fb_byte(&r) % (unsigned)nblocks) : 0;
        snprintf(name, sizeof name, "b%d", bi);
        const char *pname = "K";
        if (nblocks > 0 && types[bi]->params && types[bi]->params[0]) {
            int np = 0;
            while (types[bi]->params[np])
                np++;
            pname = types[bi]->params[fb_byte(&r) % (unsigned)np];
        }
        switch (op) {
        case 0:
            if (nblocks < FB_MAX_BLOCKS) {
                const gfst_block_type *t = gfst_block_type_at((int)(fb_byte(&r) % (unsigned)ntypes), NULL);
                snprintf(name, sizeof name, "b%d", nblocks);
                int st = gfst_diagram_add_block(d, name, t->name, &e);
                fb_check(st, &e);
                if (st == GFST_OK)
                    types[nblocks++] = t;
            }
            break;
        case 1: {
            int rows = (int)(fb_byte(&r) % (FB_MAX_DIM + 1)), cols = (int)(fb_byte(&r) % (FB_MAX_DIM + 1));
            double val[FB_MAX_DIM * FB_MAX_DIM];
            for (int i = 0; i < rows * cols; i++)
                val[i] = fb_value(&r);
            fb_check(gfst_diagram_set_param(d, name, pname, rows, cols, val, &e), &e);
            break;
        }
        case 2: {
            char s[12];
            int len = (int)(fb_byte(&r) % 11);
            for (int i = 0; i < len; i++)
                s[i] = (char)(' ' + fb_byte(&r) % 95);
            s[len] = '\0';
            fb_check(gfst_diagram_set_param_str(d, name, pname, s, &e), &e);
            break;
        }
        case 3:
            snprintf(other, sizeof other, "b%u", nblocks > 0 ? fb_byte(&r) % (unsigned)nblocks : 0u);
            snprintf(from, sizeof from, "%s.%s", name, fb_ports[fb_byte(&r) % 8]);
            snprintf(to, sizeof to, "%s.%s", other, fb_ports[fb_byte(&r) % 8]);
            fb_check(gfst_diagram_connect(d, from, to, &e), &e);
            break;
        case 4:
            fb_check(gfst_diagram_check_block(d, name, &e), &e);
            break;
        case 5: {
            gfst_sim_opts o;
            gfst_sim_opts_default(&o);
            o.solver = fb_byte(&r) % 2 ? GFST_SOLVER_DP45 : GFST_SOLVER_RK4;
            o.fuse = (int)(fb_byte(&r) % 2);
            o.maxsteps = 200;
            fb_check(gfst_diagram_set_algebraic(d, (int)(fb_byte(&r) % 2), &e), &e);
            gfst_err_clear(&e);
            double dt = 1e-3 * (1 + fb_byte(&r) % 4);
            fb_check(gfst_diagram_simulate(d, dt * (double)(1 + fb_byte(&r) % FB_MAX_STEPS), dt, &o, &e), &e);
            break;
        }
        default: {
            gfst_lin lin;
            memset(&lin, 0, sizeof lin);
            int st = gfst_diagram_linearise(d, 0, NULL, 0, NULL, &lin, &e);
            fb_check(st, &e);
            if (st == GFST_OK)
                gfst_diagram_lin_free(&lin);
        }
        }
    }
    gfst_diagram_free(d);
    return 0;
}
