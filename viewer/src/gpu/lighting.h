/* Internal: what image-based lighting puts on the GPU, once per context: the split-sum lookup
 * table, the environment last drawn with (its GGX and Charlie cube chains, kept under the
 * environment's id, so that views after the first with the same environment upload nothing), and
 * the sky's programs. The context owns one and releases it with its programs. */
#ifndef BV_LIGHTING_H
#define BV_LIGHTING_H

#include "bumpview.h"
#include "gl.h"

#include <stdint.h>

typedef struct bvi_lighting_cache {
    GLuint brdf_lut;
    uint64_t environment_id; /* of the textures below; 0: none */
    GLuint specular, sheen;
    int specular_levels, sheen_levels;
    size_t environment_bytes;
    GLuint sky_programs[BV_TONE_MAP_COUNT];
    GLuint sky_vertex_array;
} bvi_lighting_cache;

/* Binds the lookup table to BVI_UNIT_BRDF_LUT, made on first use. */
bv_result bvi_lighting_bind_lut(bvi_lighting_cache *cache);
/* Binds the environment's chains to BVI_UNIT_ENVIRONMENT_SPECULAR and _SHEEN, uploaded when it is
 * not the one already there (the previous one is deleted: one environment at a time). */
bv_result bvi_lighting_bind_environment(bvi_lighting_cache *cache, const bv_environment *environment);
void bvi_lighting_cache_release(bvi_lighting_cache *cache);

#endif
