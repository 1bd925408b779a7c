/* Internal: normal-map storage formats. A normal map is decoded once into float vectors, its mip
 * chain built from those (averaged, then renormalized per level: never a box filter on the
 * encoded bytes), and each level encoded in the format asked for. The CPU decoders here do what
 * the shader does, so that the error of each format can be measured against the float chain. */
#ifndef BV_NORMAL_FORMATS_H
#define BV_NORMAL_FORMATS_H

#include "bumpview.h"
#include "texture/mip_taps.h"
#include "model/scene_data.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* One level of the float reference. */
typedef struct bvi_normal_level {
    int width, height;
    float *normals; /* unit vectors, 3 floats per texel, top row first (+z where undefined) */
    float *lengths; /* length of the mean of the covered level-0 normals before renormalizing,
                     * 1 per texel (Toksvig's factor comes from it); NULL at level 0, where
                     * every length is 1 */
} bvi_normal_level;

/* The float reference mip chain of a normal map, down to 1x1 (GL's sizes: each level halves and
 * rounds down, at least 1). */
typedef struct bvi_normal_chain {
    int level_count;
    bvi_normal_level levels[BVI_MAX_MIP_LEVELS];
} bvi_normal_chain;

/* What the source image looked like while it was decoded. */
typedef struct bvi_normal_source_stats {
    uint64_t texels;
    uint64_t below_horizon; /* z < 0 after 2c - 1 */
    uint64_t far_from_unit; /* | |n| - 1 | > 0.1 before normalizing */
    bool grey;              /* every texel has r == g == b (or one channel): a height map */
    uint64_t near_grey;     /* texels whose channels are within 8 of each other */
} bvi_normal_source_stats;

/* Decodes `source` (1 to 4 channels of 8 bits, 2c - 1 per channel; glTF samples .rgb, so one
 * or two channels, grey or grey + alpha, read as (L, L, L)) and builds the chain. `threads`: 0 for one per core. Stats may be NULL. */
bv_result bvi_normal_chain_build(const bvi_image *source, int threads, bvi_normal_chain *out,
                                 bvi_normal_source_stats *stats);
/* The first `max_levels` levels only (at least 1), for measuring the map itself. */
bv_result bvi_normal_chain_build_levels(const bvi_image *source, int threads, int max_levels,
                                        bvi_normal_chain *out, bvi_normal_source_stats *stats);
void bvi_normal_chain_free(bvi_normal_chain *chain);

/* One encoded level: the bytes as uploaded (tightly packed rows; BC5: 16-byte blocks of 4x4
 * texels, row-major, ceil(w/4) x ceil(h/4)). */
typedef struct bvi_encoded_level {
    int width, height;
    uint8_t *data;
    size_t bytes;
    bool borrowed; /* data is the source image's own bytes: not freed with the map */
} bvi_encoded_level;

typedef struct bvi_encoded_map {
    bv_normal_format format;
    int level_count;
    int first_level; /* levels above it are not encoded (their data is NULL) */
    bvi_encoded_level levels[BVI_MAX_MIP_LEVELS];
} bvi_encoded_map;

/* Encodes every level of `chain` in `format` (not BV_NORMAL_FORMAT_NONE). Level 0 keeps the
 * source's own bytes where the format stores them unchanged (RGB8's RGB, RG8's and BC5's red
 * and green); the other levels, and oct8 and rgb16f everywhere, come from the chain.
 * With `source` NULL every level comes from the chain (tests feed exact vectors so).
 * BV_NORMAL_FORMAT_BC5_DRIVER encodes to RG8: the driver compresses at upload. */
bv_result bvi_normal_map_encode(const bvi_image *source, const bvi_normal_chain *chain,
                                bv_normal_format format, int threads, bvi_encoded_map *out);
/* The same from `first_level` down only (clamped to the last level): what a view can sample. */
bv_result bvi_normal_map_encode_from(const bvi_image *source, const bvi_normal_chain *chain,
                                     bv_normal_format format, int first_level, int threads,
                                     bvi_encoded_map *out);
void bvi_encoded_map_free(bvi_encoded_map *map);

/* ---- pieces of the encoders, shared with normal_direct.c ---- */

/* Whether level 0 of `format` is the source's own bytes (RGB8's RGB, RG8's and BC5's RG). */
bool bvi_normal_keeps_bytes(bv_normal_format format);
/* Bytes per texel of a level as encoded before any block compression (BC5: its RG8). */
size_t bvi_normal_texel_bytes(bv_normal_format format);
/* `count` unit vectors (3 floats each) as texels of `format` (BC5: its RG8 before compression). */
void bvi_normal_encode_texels(bv_normal_format format, const float *normals, size_t count,
                              uint8_t *out);
/* The first `kept` channels of `count` stored texels from texel `first` (grey ones repeat
 * their one channel). */
void bvi_normal_copy_stored(const bvi_image *source, size_t first, size_t count, int kept,
                            uint8_t *out);

/* ---- the renderer's path: textures straight from the image ---- */

#define BVI_NORMAL_MAX_OUTPUTS 2

typedef struct bvi_normal_encode_desc {
    bv_normal_format formats[BVI_NORMAL_MAX_OUTPUTS];
    int format_count;
    bool toksvig;    /* also the mean lengths, one byte per texel (min(|mean|, 1) * 255) */
    int first_level; /* levels above it are left out (clamped to the last level) */
    int threads;     /* 0: one per core */
} bvi_normal_encode_desc;

typedef struct bvi_normal_encoded {
    bvi_encoded_map maps[BVI_NORMAL_MAX_OUTPUTS]; /* in the order of desc->formats */
    bvi_encoded_map toksvig;                      /* format NONE, 1 byte per texel */
    bvi_normal_source_stats stats;
} bvi_normal_encoded;

/* What bvi_normal_chain_build and bvi_normal_map_encode_from give, bit for bit, for each format
 * asked for (and the Toksvig lengths), without the float chain: each level's means are made from
 * the level above's (level 1's from the bytes) and encoded row by row as they are made. Only two
 * levels of means are held, level 1's the largest: a quarter of the float chain's level 0. */
bv_result bvi_normal_maps_encode(const bvi_image *source, const bvi_normal_encode_desc *desc,
                                 bvi_normal_encoded *out);
void bvi_normal_encoded_free(bvi_normal_encoded *encoded);

/* Decodes one encoded level as the shader does with scale 1: unit vectors, 3 floats per texel,
 * width * height * 3. `format` is the format of the bytes (a BC5_DRIVER map read back from the
 * driver is BC5; before upload it is RG8). */
void bvi_normal_level_decode(bv_normal_format format, const bvi_encoded_level *level,
                             float *out_normals);

/* Bytes the texture of one level takes on the GPU, as its format stores it. */
size_t bvi_normal_level_gpu_bytes(bv_normal_format format, int width, int height);


#ifdef __cplusplus
}
#endif

#endif
