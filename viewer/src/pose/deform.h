/* Internal: a primitive's vertices morphed and skinned (glTF 2.0 sections 3.7.2.2, 3.7.3.3). */
#ifndef BV_DEFORM_H
#define BV_DEFORM_H

#include "model/scene_data.h"

typedef struct bvi_deform {
    const float *morph_weights;  /* target_count weights; NULL: no morphing */
    const float *joint_matrices; /* 16 floats per joint of the skin (skin.h); NULL: no skinning */
} bvi_deform;

/* Keeps the primitive's positions, normals and tangents as its rest arrays (once). */
bv_result bvi_primitive_keep_rest(bvi_primitive *primitive);

/* The posed vertices from the rest arrays into positions, normals and tangents: morph deltas
 * first (tangent deltas only onto tangents the file gave), the frame then made orthonormal again
 * (normal unit, tangent Gram-Schmidt against it), then the blended joint matrix M: positions by
 * M, normals by its inverse transpose, tangents' xyz by M with w negated where det(M) < 0 (a
 * mirroring matrix flips the bitangent's handedness). Recomputes the bounds; allocates nothing. */
void bvi_primitive_deform(bvi_primitive *primitive, const bvi_deform *deform);

/* Only the bounds of the posed positions (the rest arrays, or the vertices when none are kept,
 * morphed and skinned as above), for a primitive that the vertex shader deforms: framing follows
 * the drawn pose while the vertices stay at rest. */
void bvi_primitive_posed_bounds(bvi_primitive *primitive, const bvi_deform *deform);

#endif
