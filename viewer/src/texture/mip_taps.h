/* Internal: the filter taps of one mip level along one axis: each texel of the smaller level is
 * the area-weighted mean of the texels of the level above that it covers, so odd sizes weigh
 * their partial texels and nothing is dropped. Shared by the normal and colour chains. */
#ifndef BV_MIP_TAPS_H
#define BV_MIP_TAPS_H

#include <stdint.h>

/* 16 levels: sides up to 32768, twice the largest image we accept by default. */
#define BVI_MAX_MIP_LEVELS 16

typedef struct bvi_axis_taps {
    uint32_t first;
    int count; /* at most 4: a texel covers under 3 texels of the level above */
    float weight[4];
} bvi_axis_taps;

/* `taps` has `size` entries, for a level of `size` texels made from one of `source_size`. */
void bvi_mip_taps(int source_size, int size, bvi_axis_taps *taps);

/* The size of the level below one of `size` texels, as OpenGL counts: floor(size / 2), at least 1. */
static inline int bvi_mip_next_size(int size)
{
    return size > 1 ? size / 2 : 1;
}

/* The number of levels of a full chain from a level 0 of width x height. */
int bvi_mip_level_count(int width, int height);

#endif
