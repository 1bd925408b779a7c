/* Internal: the mip chain of a colour texture (base colour, emissive, occlusion,
 * metallic-roughness), built on the CPU instead of by glGenerateMipmap, so that the levels are
 * the same bytes whichever level a texture starts at: a shot that uploads only the levels its
 * view can sample (texture_detail.h) draws exactly the pixels of one that uploads them all.
 * Each level is the area-weighted mean of the level above (kept in float, so rounding does not
 * build up), of sRGB colour in linear light, of alpha and linear data as stored. */
#ifndef BV_COLOR_CHAIN_H
#define BV_COLOR_CHAIN_H

#include "bumpview.h"
#include "mip_taps.h"
#include "model/scene_data.h"

typedef struct bvi_color_level {
    int width, height;
    const uint8_t *pixels; /* tightly packed rows, top first; NULL above first_level */
} bvi_color_level;

typedef struct bvi_color_chain {
    int channels, level_count, first_level;
    bvi_color_level levels[BVI_MAX_MIP_LEVELS];
    uint8_t *owned[BVI_MAX_MIP_LEVELS]; /* what the chain allocated (level 0 is the source's) */
} bvi_color_chain;

/* Levels first_level and below of `source` (1 to 4 channels; `srgb`: the first three are sRGB
 * encoded). `first_level` is clamped to the last level. */
bv_result bvi_color_chain_build(const bvi_image *source, bool srgb, int first_level,
                                bvi_color_chain *out);
void bvi_color_chain_free(bvi_color_chain *chain);

#endif
