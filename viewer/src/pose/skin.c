#include "skin.h"

#include "util/math3d.h"

#include <string.h>

bool bvi_skin_joint_matrices(const bvi_skin *skin, const float *world, uint32_t mesh_node, float *out)
{
    float to_mesh[16];
    bool relative = bvi_mat4_inverse(&world[16 * mesh_node], to_mesh);
    for (uint32_t j = 0; j < skin->joint_count; j++) {
        float joint_world[16];
        bvi_mat4_multiply(&world[16 * skin->joints[j]], &skin->inverse_bind[16 * j], joint_world);
        if (relative) {
            bvi_mat4_multiply(to_mesh, joint_world, &out[16 * j]);
        } else {
            memcpy(&out[16 * j], joint_world, sizeof joint_world);
        }
    }
    return relative;
}
