/* Parameters shared by the block tests: a 2-mode structure with one shaker and one
 * measurement point (an 'sscs' block) and a one-lag RFA on it, 1 x 1 ('rfa_aero'). */
#ifndef GFST_TEST_BLOCKS_FIXTURE_H
#define GFST_TEST_BLOCKS_FIXTURE_H

#include "gfst/blocks.h"

static inline void fixture_set(gfst_diagram *d, const char *blk, const char *p, int r, int c,
                               const double *v)
{
    gfst_err e;
    int rc = gfst_diagram_set_param(d, blk, p, r, c, v, &e);
    if (rc)
        print_error("%s\n", e.msg);
    assert_int_equal(rc, GFST_OK);
}

static inline void fixture_sscs(gfst_diagram *d, const char *blk)
{
    const double Mq[4] = {1, 0, 0, 1}, Cq[4] = {0.4, 0, 0, 0.9}, Kq[4] = {400, 0, 0, 2500};
    const double Pe[2] = {1.0, 0.6}, Pm[2] = {0.8, -0.5};
    fixture_set(d, blk, "Mq", 2, 2, Mq);
    fixture_set(d, blk, "Cq", 2, 2, Cq);
    fixture_set(d, blk, "Kq", 2, 2, Kq);
    fixture_set(d, blk, "Phi_e", 1, 2, Pe);
    fixture_set(d, blk, "Phi_m", 1, 2, Pm);
    const char *names[] = {"m", "c", "k", "gain", "fa"};
    const double v[] = {0.2, 2.0, 6000.0, 3.0, 0.5};
    for (int i = 0; i < 5; i++)
        fixture_set(d, blk, names[i], 1, 1, &v[i]);
}

static inline void fixture_rfa_aero(gfst_diagram *d, const char *blk)
{
    const char *names[] = {"A0", "A1", "A2", "D", "E", "R", "b", "rho", "V"};
    const double v[] = {-0.3, -0.1, -0.01, 0.2, 0.1, -0.3, 0.3, 1.2, 20.0};
    for (int i = 0; i < 9; i++)
        fixture_set(d, blk, names[i], 1, 1, &v[i]);
}

#endif
