/* The built-in block types (layer 2 of blocks/, see block_kit.h): defined in
 * lib_basic.c, lib_ss.c and lib_gfst.c, listed once in registry.c.  Only the
 * types' own files and registry.c include this header; the engine finds
 * types through the registry (gfst_block_type_find). */
#ifndef GFST_BLOCKS_BLOCK_TYPES_H
#define GFST_BLOCKS_BLOCK_TYPES_H

#include "gfst/blocks.h"

extern const gfst_block_type gfst_type_constant, gfst_type_step, gfst_type_sine, gfst_type_chirp,
    gfst_type_white_noise, gfst_type_gain, gfst_type_sum, gfst_type_product, gfst_type_mux,
    gfst_type_demux, gfst_type_saturation, gfst_type_state_space, gfst_type_transfer_function,
    gfst_type_discrete_state_space, gfst_type_discrete_transfer_function,
    gfst_type_zero_order_hold, gfst_type_transport_delay, gfst_type_logger, gfst_type_sscs,
    gfst_type_rfa_aero;

#endif
