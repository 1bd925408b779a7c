/* Internal: a skin's joint matrices for one skinned mesh node (glTF 2.0 section 3.7.3.3). */
#ifndef BV_SKIN_H
#define BV_SKIN_H

#include "model/scene_data.h"

/* Writes skin->joint_count matrices (16 floats each, column-major) to `out`:
 * inverse(world[mesh_node]) * world[joint] * inverse_bind[joint], the joint matrices relative to
 * the node whose mesh the skin deforms, so that drawing the skinned vertices with that node's
 * world matrix applies the joints' transforms alone, as the spec requires. `world` holds 16
 * floats per node. Returns false when the mesh node's matrix is singular: `out` then holds
 * world[joint] * inverse_bind[joint] and the skinned vertices are in world space. */
bool bvi_skin_joint_matrices(const bvi_skin *skin, const float *world, uint32_t mesh_node, float *out);

#endif
