/* Internal: tangent generation for normal-mapped primitives that have no TANGENT attribute. */
#ifndef BV_TANGENTS_H
#define BV_TANGENTS_H

#include "bumpview.h"
#include "mikk_tangents.h"
#include "model/scene_data.h"

typedef struct bvi_tangent_stats {
    uint32_t split_vertices;       /* vertices added where corners needed different tangents */
    uint32_t degenerate_triangles;
    uint32_t fallback_corners;     /* no tangent defined there: a perpendicular to the normal */
} bvi_tangent_stats;

/* The coordinates the normal texture `ref` samples with on this primitive: its UV set through
 * its KHR_texture_transform (uv' = T * R * S * uv). Returns the set itself when untransformed
 * (*owned false), else a new array for the caller to free; NULL when the set is missing or
 * memory ran out. */
float *bvi_tangent_uvs(const bvi_primitive *primitive, const bvi_texture_ref *ref, bool *owned);

/* MikkTSpace's tangent of every corner of the primitive (4 floats each, in a buffer of
 * bvi_mikk_corner_buffer(index_count)), from its positions, normals and `uvs`; see
 * bvi_mikktspace_corners for `corner_defined` (may be NULL) and `threads`. */
bv_result bvi_primitive_mikk_corners(const bvi_primitive *primitive, const float *uvs, int threads,
                                     float *corner_tangents, uint8_t *corner_defined, bvi_mikk_stats *stats);

/* Fills primitive->tangents (xyzw per vertex) with MikkTSpace tangents from its positions,
 * normals and `uvs` (the normal texture's coordinates, transformed as it samples them),
 * splitting only the vertices whose corners need different tangents. */
bv_result bvi_tangents_generate(bvi_primitive *primitive, const float *uvs, bvi_tangent_stats *stats);

#endif
