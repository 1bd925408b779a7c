/* Internal: MikkTSpace-compatible tangents per triangle corner (mikk_tangents.c, our own code). */
#ifndef BV_MIKKTSPACE_H
#define BV_MIKKTSPACE_H

#include "bumpview.h"

typedef struct bvi_mikk_input {
    const float *positions; /* xyz per vertex */
    const float *normals;   /* xyz per vertex */
    const float *uvs;       /* the normal texture's coordinates per vertex, glTF's convention */
    uint32_t vertex_count;
    const uint32_t *indices; /* 3 per triangle */
    uint32_t index_count;
    int threads; /* 0: one per core; 1: the calling thread only */
} bvi_mikk_input;

typedef struct bvi_mikk_stats {
    uint32_t degenerate_triangles; /* two corners alike, or non-finite data */
    uint32_t fallback_corners;     /* no tangent defined: a perpendicular to the normal instead */
    uint32_t groups;
} bvi_mikk_stats;

/* Writes 4 floats per corner (index_count x 4): the unit tangent and glTF's w (+1 or -1).
 * `corner_defined`, when not NULL, receives 1 per corner that got a MikkTSpace tangent and 0 per
 * corner that got the fallback. */
bv_result bvi_mikktspace_corners(const bvi_mikk_input *input, float *corner_tangents,
                                 uint8_t *corner_defined, bvi_mikk_stats *stats);

#endif
