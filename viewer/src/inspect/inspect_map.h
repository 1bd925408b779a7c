/* Internal: what bv_inspect_file measures on an image used as a normal map: its texels and its
 * green-channel convention. */
#ifndef BV_INSPECT_MAP_H
#define BV_INSPECT_MAP_H

#include "bumpview.h"
#include "normalmap/normal_formats.h"
#include "model/scene_data.h"

/* The curl energies of a level's implied gradient field, read as +Y and with green flipped. */
typedef struct bvi_curl_energy {
    double as_stored, flipped;
    uint64_t cells; /* 2x2 texel cells with every normal's z over the floor */
} bvi_curl_energy;

bvi_curl_energy bvi_normal_level_curl(const bvi_normal_level *level, int threads);

/* Fills the texel counts, the height-map verdict and the green convention of `out` (not its
 * image index or colour tags). */
bv_result bvi_inspect_normal_map(const bvi_image *image, double green_min_confidence, int threads,
                                 bv_inspect_normal_map *out);

#endif
