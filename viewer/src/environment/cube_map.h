/* Internal: cube maps on the CPU in OpenGL's layout (environment_data.h): the direction of each
 * texel by the specification's cube-map table, the face and texel a direction falls in, float
 * chains box-filtered level by level, trilinear lookups, and the half-float chains the renderer
 * uploads. */
#ifndef BV_CUBE_MAP_H
#define BV_CUBE_MAP_H

#include "environment_data.h"

/* Radiance in float RGB: level i is max(edge >> i, 1) texels on a side, faces in order. */
typedef struct bvi_cube_float {
    int edge, levels;
    float *level[BVI_ENVIRONMENT_MAX_LEVELS];
} bvi_cube_float;

static inline int bvi_cube_level_edge(int edge, int level)
{
    int e = edge >> level;
    return e < 1 ? 1 : e;
}

/* The unit direction at (s, t) of `face` (s, t in [0, 1], OpenGL's table). */
void bvi_cube_direction(int face, float s, float t, float out[3]);
/* The face that direction `d` (not zero, need not be unit) falls in, and its (s, t). */
void bvi_cube_locate(const float d[3], int *face, float *s, float *t);
/* The solid angle of texel (i, j) of a face `edge` texels on a side. */
double bvi_cube_texel_solid_angle(int edge, int i, int j);

bv_result bvi_cube_float_alloc(int edge, int levels, bvi_cube_float *out);
void bvi_cube_float_free(bvi_cube_float *cube);
/* Levels 1 and on, each the 2x2 box average of the one above (level 0 must be filled). */
void bvi_cube_float_box_mips(bvi_cube_float *cube);
/* Trilinear radiance toward `d` at mip `lod` (bilinear in a face, clamped at its edges). */
void bvi_cube_float_sample(const bvi_cube_float *cube, const float d[3], float lod, float out[3]);

bv_result bvi_cube_chain_alloc(int edge, int levels, bvi_cube_chain *out);
void bvi_cube_chain_free(bvi_cube_chain *chain);
/* The chain's size in bytes (all levels, halves). */
size_t bvi_cube_chain_bytes(const bvi_cube_chain *chain);
size_t bvi_cube_level_bytes(int edge, int level);

#endif
