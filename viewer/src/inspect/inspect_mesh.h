/* Internal: what bv_inspect_file measures on one primitive: its triangles, normals, UV islands
 * and tangents (supplied ones against MikkTSpace computed on the same mesh). */
#ifndef BV_INSPECT_MESH_H
#define BV_INSPECT_MESH_H

#include "bumpview.h"
#include "model/scene_data.h"

/* Fills the measured fields of `out` (counts, islands, tangents; not mesh, primitive, material,
 * draws) from `primitive` as loaded (before flat normals and generated tangents). `uvs` are the
 * normal texture's coordinates as it samples them (bvi_tangent_uvs), NULL when the primitive is
 * not normal-mapped or lacks them. */
bv_result bvi_inspect_mesh(const bvi_primitive *primitive, bool normal_mapped, const float *uvs,
                           float tangent_threshold_deg, int threads, bv_inspect_primitive *out);

#endif
