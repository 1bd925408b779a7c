/* PLACEHOLDER tangent generation, to be replaced by the MikkTSpace-compatible generator (issue 4).
 *
 * Per-vertex accumulation of the triangles' UV-derivative tangents (Lengyel, "Computing Tangent
 * Space Basis Vectors for an Arbitrary Mesh", 2001), projected onto the vertex normal. It does not
 * split vertices at UV mirror seams nor weight by corner angle, so its tangents differ from
 * MikkTSpace's on general meshes; on the built-in sample (one UV chart per primitive) it is exact
 * enough. Handedness follows glTF: w = +1 when cross(N, T) points along -dP/dv, since glTF's v
 * runs down the image while the normal map's green channel points up it. */
#include "tangents.h"

#include "error.h"
#include "math3d.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void accumulate_triangle(const bvi_primitive *p, const uint32_t corner[3], float *tangent_sum,
                                float *bitangent_sum)
{
    const float *p0 = &p->positions[3 * corner[0]], *p1 = &p->positions[3 * corner[1]],
                *p2 = &p->positions[3 * corner[2]];
    const float *t0 = &p->uv0[2 * corner[0]], *t1 = &p->uv0[2 * corner[1]],
                *t2 = &p->uv0[2 * corner[2]];
    float e1[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    float e2[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
    float du1 = t1[0] - t0[0], dv1 = t1[1] - t0[1];
    float du2 = t2[0] - t0[0], dv2 = t2[1] - t0[1];
    float det = du1 * dv2 - du2 * dv1;
    if (fabsf(det) < 1e-20f) {
        return; /* no UV area: no direction to contribute */
    }
    float r = 1.0f / det;
    for (int axis = 0; axis < 3; axis++) {
        float dp_du = (e1[axis] * dv2 - e2[axis] * dv1) * r;
        float dp_dv = (e2[axis] * du1 - e1[axis] * du2) * r;
        for (int k = 0; k < 3; k++) {
            tangent_sum[3 * corner[k] + axis] += dp_du;
            bitangent_sum[3 * corner[k] + axis] += dp_dv;
        }
    }
}

/* Any unit vector perpendicular to n, for vertices whose UVs give no direction. */
static void perpendicular(const float n[3], float out[3])
{
    float axis[3] = {0.0f, 0.0f, 0.0f};
    axis[fabsf(n[0]) < 0.9f ? 0 : 1] = 1.0f;
    bvi_vec3_cross(n, axis, out);
    bvi_vec3_normalize(out);
}

bv_result bvi_tangents_generate(bvi_primitive *p)
{
    if (!p->normals || !p->uv0) {
        return BV_SUCCESS; /* nothing to derive them from; the renderer leaves the map off */
    }
    size_t n = p->vertex_count;
    float *tangents = malloc(n * 4 * sizeof(float));
    float *sums = calloc(n * 6, sizeof(float));
    if (!tangents || !sums) {
        free(tangents);
        free(sums);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent generation: out of memory");
    }
    float *tangent_sum = sums, *bitangent_sum = sums + 3 * n;
    for (uint32_t i = 0; i + 2 < p->index_count; i += 3) {
        accumulate_triangle(p, &p->indices[i], tangent_sum, bitangent_sum);
    }
    for (size_t v = 0; v < n; v++) {
        const float *normal = &p->normals[3 * v];
        float *t = &tangent_sum[3 * v];
        float along = bvi_vec3_dot(normal, t);
        float projected[3] = {t[0] - normal[0] * along, t[1] - normal[1] * along,
                              t[2] - normal[2] * along};
        if (bvi_vec3_dot(projected, projected) < 1e-24f) {
            perpendicular(normal, projected);
        }
        bvi_vec3_normalize(projected);
        float cross[3];
        bvi_vec3_cross(normal, projected, cross);
        float down_v = -bvi_vec3_dot(cross, &bitangent_sum[3 * v]);
        memcpy(&tangents[4 * v], projected, sizeof projected);
        tangents[4 * v + 3] = (down_v < 0.0f) ? -1.0f : 1.0f;
    }
    free(sums);
    p->tangents = tangents;
    p->tangents_generated = true;
    return BV_SUCCESS;
}
