/* Internal: the arithmetic of a normal map's mip chain, one texel at a time. The float reference
 * chain (normal_chain.c) and the direct encoder (normal_direct.c) both use it, so that a level
 * made either way has the same bits. */
#ifndef BV_NORMAL_FILTER_H
#define BV_NORMAL_FILTER_H

#include "texture/mip_taps.h"
#include "normal_formats.h"

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

/* glTF samples .rgb: an image of one or two channels (grey, grey + alpha) reads as (L, L, L). */
static inline void bvi_normal_texel_vector(const uint8_t *texel, int channels, float out[3])
{
    const float to_signed = 2.0f / 255.0f;
    for (int c = 0; c < 3; c++) {
        out[c] = (float)texel[channels >= 3 ? c : 0] * to_signed - 1.0f;
    }
}

/* The unit vector along v (+z where v has no direction), and |v|. */
static inline void bvi_normal_store_unit(const float v[3], float *normal, float *length)
{
    float len = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (len > 1e-12f) {
        float inverse = 1.0f / len;
        normal[0] = v[0] * inverse;
        normal[1] = v[1] * inverse;
        normal[2] = v[2] * inverse;
    } else {
        normal[0] = normal[1] = 0.0f;
        normal[2] = 1.0f;
    }
    *length = len;
}

/* The area-weighted sum of the vectors a texel covers in the level above (3 floats per texel,
 * rows of `source_width`): level 0's unit vectors, or a later level's means. */
static inline void bvi_normal_filter_texel(const float *source, size_t source_width,
                                           const bvi_axis_taps *tx, const bvi_axis_taps *ty,
                                           float sum[3])
{
    sum[0] = sum[1] = sum[2] = 0.0f;
    for (int j = 0; j < ty->count; j++) {
        const float *row = &source[3 * ((size_t)(ty->first + (uint32_t)j) * source_width)];
        for (int i = 0; i < tx->count; i++) {
            const float *m = &row[3 * (tx->first + (uint32_t)i)];
            float w = ty->weight[j] * tx->weight[i];
            sum[0] += w * m[0];
            sum[1] += w * m[1];
            sum[2] += w * m[2];
        }
    }
}

/* Channels this close count as "near grey": a height map saved as RGB JPEG is grey to within
 * its chroma noise, a tangent-space normal map (blue near 255, red and green near 128) nowhere. */
#define BVI_NEAR_GREY 8

/* Counts one source texel (its bytes, its vector 2c - 1 and that vector's length) into `stats`;
 * `texels` is counted by the caller. */
static inline void bvi_normal_stats_add(bvi_normal_source_stats *stats, const uint8_t *texel,
                                        int channels, const float v[3], float length)
{
    stats->below_horizon += v[2] < 0.0f;
    stats->far_from_unit += fabsf(length - 1.0f) > 0.1f;
    stats->grey = stats->grey && (channels < 3 || (texel[0] == texel[1] && texel[1] == texel[2]));
    stats->near_grey += channels < 3 || (abs(texel[0] - texel[1]) <= BVI_NEAR_GREY &&
                                         abs(texel[1] - texel[2]) <= BVI_NEAR_GREY &&
                                         abs(texel[0] - texel[2]) <= BVI_NEAR_GREY);
}

/* The sums of two per-thread counts. */
static inline void bvi_normal_stats_merge(bvi_normal_source_stats *into,
                                          const bvi_normal_source_stats *from)
{
    into->below_horizon += from->below_horizon;
    into->far_from_unit += from->far_from_unit;
    into->near_grey += from->near_grey;
    into->grey = into->grey && from->grey;
}

#endif
