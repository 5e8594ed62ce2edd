/* The built-in block types (layer 2 of blocks/, see block_kit.h): the one place a
 * type is registered.  Each entry has the line of help that gfst_diagram's help
 * table shows for it (make contents writes that table from this one, and a test
 * there compares them); tests/c/test_blocks_noalloc.c steps every type listed
 * here and tests/c/test_blocks_lti.c checks every .lti one. */
#include "gfst/blocks.h"

/* The types' tables (blocks/lib_*.c): declared here only, since the registry is
 * the one place that names them. */
extern const gfst_block_type gfst_type_constant, gfst_type_step, gfst_type_sine, gfst_type_chirp,
    gfst_type_white_noise, gfst_type_gain, gfst_type_sum, gfst_type_product, gfst_type_mux,
    gfst_type_demux, gfst_type_saturation, gfst_type_state_space, gfst_type_transfer_function,
    gfst_type_discrete_state_space, gfst_type_discrete_transfer_function,
    gfst_type_zero_order_hold, gfst_type_transport_delay, gfst_type_logger, gfst_type_sscs,
    gfst_type_rfa_aero;

#include <string.h>

typedef struct entry {
    const gfst_block_type *type;
    const char *help;   /* parameters and defaults [in brackets] */
} entry;

static const entry builtin[] = {
    {&gfst_type_constant, "value [1]"},
    {&gfst_type_step, "time [0], initial [0], final [1]"},
    {&gfst_type_sine, "amplitude [1], frequency (Hz) [1], phase (rad) [0], bias [0]"},
    {&gfst_type_chirp, "amplitude [1], f0 [0], f1 [10], t1 (time to reach f1) [1], phase [0]"},
    {&gfst_type_white_noise,
     "variance [1], seed [0], sample_time [dt]: Gaussian samples held over sample_time, "
     "band-limited to 1/(2 sample_time); one generator per block"},
    {&gfst_type_gain, "K: a matrix (y = K u) or a scalar (elementwise)"},
    {&gfst_type_sum, "signs ['++'], e.g. '+-'"},
    {&gfst_type_product, "ops ['**'], '*' multiplies, '/' divides (elementwise)"},
    {&gfst_type_mux, "inputs [2]"},
    {&gfst_type_demux, "widths (the output widths)"},
    {&gfst_type_saturation, "lower [-1], upper [1]"},
    {&gfst_type_state_space, "A, B, C, D, x0"},
    {&gfst_type_transfer_function,
     "num, den (descending powers of s); for MIMO cell arrays @{ny x nu@}"},
    {&gfst_type_discrete_state_space, "A, B, C, D, x0, sample_time [dt]"},
    {&gfst_type_discrete_transfer_function, "num, den (as for @code{filter}), sample_time [dt]"},
    {&gfst_type_zero_order_hold, "sample_time"},
    {&gfst_type_transport_delay, "delay (at least dt), initial [0]"},
    {&gfst_type_sscs,
     "Mq, Cq, Kq, Phi_e (the modal model, shaker rows), m, c, k, gain, fa (the shakers, "
     "one each), Phi_m (measurement rows): input u_c, outputs f_er, z_m, zdot_m, zddot_m "
     "(@code{gfst_sscs}, Eq. 16-18)"},
    {&gfst_type_rfa_aero,
     "A0, A1, A2, D, E, R (an RFA from @code{gfst_rfa}), b, rho, V: inputs z_m, zdot_m, "
     "zddot_m, output f_e (Eq. 33 at q = rho V^2 / 2)"},
    {&gfst_type_logger, "decimation [1]: @code{r.<name>} of @code{gfst_simulate}"},
};

const gfst_block_type *gfst_block_type_find(const char *name)
{
    for (size_t i = 0; i < sizeof builtin / sizeof builtin[0]; i++)
        if (strcmp(builtin[i].type->name, name) == 0)
            return builtin[i].type;
    return NULL;
}

const gfst_block_type *gfst_block_type_at(int i, const char **help)
{
    if (i < 0 || (size_t)i >= sizeof builtin / sizeof builtin[0])
        return NULL;
    if (help)
        *help = builtin[i].help;
    return builtin[i].type;
}
