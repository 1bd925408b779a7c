/* Internal: the error of an encoded normal map against its float chain, level by level and over
 * the whole chain, from the CPU decode of exactly the bytes the GPU holds. */
#ifndef BV_NORMAL_MAP_MEASURE_H
#define BV_NORMAL_MAP_MEASURE_H

#include "normal_formats.h"

/* Fills report->levels[i].error and report->chain_error (nothing else) for `map`, whose levels
 * must have the chain's sizes. `threads`: 0 for one per core. */
bv_result bvi_normal_map_measure(const bvi_normal_chain *chain, const bvi_encoded_map *map,
                                 int threads, bv_normal_map_report *report);

#endif
