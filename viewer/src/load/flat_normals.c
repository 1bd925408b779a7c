#include "flat_normals.h"

#include "util/error.h"
#include "util/math3d.h"

#include <stdlib.h>
#include <string.h>

/* Copies attribute `source` (components per vertex) into corner order. */
static float *deindex(const float *source, int components, const uint32_t *indices, uint32_t count)
{
    if (!source) {
        return NULL;
    }
    float *out = malloc((size_t)count * (size_t)components * sizeof(float));
    if (out) {
        for (uint32_t i = 0; i < count; i++) {
            memcpy(&out[(size_t)i * components], &source[(size_t)indices[i] * components],
                   (size_t)components * sizeof(float));
        }
    }
    return out;
}

bv_result bvi_flat_normals_generate(bvi_primitive *p)
{
    uint32_t n = p->index_count;
    float *positions = deindex(p->positions, 3, p->indices, n);
    float *uv0 = deindex(p->uv0, 2, p->indices, n);
    float *uv1 = deindex(p->uv1, 2, p->indices, n);
    float *colors = deindex(p->colors, 4, p->indices, n);
    float *normals = malloc((size_t)n * 3 * sizeof(float) + 1);
    uint32_t *indices = malloc((size_t)n * sizeof(uint32_t) + 1);
    bool failed = !positions || !normals || !indices || (p->uv0 && !uv0) || (p->uv1 && !uv1) ||
                  (p->colors && !colors);
    if (failed) {
        free(positions), free(uv0), free(uv1), free(colors), free(normals), free(indices);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "flat normals: out of memory");
    }
    for (uint32_t t = 0; t + 2 < n; t += 3) {
        const float *a = &positions[3 * t], *b = a + 3, *c = a + 6;
        float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        float normal[3];
        bvi_vec3_cross(e1, e2, normal);
        bvi_vec3_normalize(normal);
        for (int k = 0; k < 3; k++) {
            memcpy(&normals[3 * (t + k)], normal, sizeof normal);
        }
    }
    if (bvi_primitive_reindex_deform(p, p->indices, n) != BV_SUCCESS) {
        free(positions), free(uv0), free(uv1), free(colors), free(normals), free(indices);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "flat normals: out of memory");
    }
    for (uint32_t i = 0; i < n; i++) {
        indices[i] = i;
    }
    free(p->positions), free(p->uv0), free(p->uv1), free(p->colors), free(p->tangents), free(p->indices);
    p->positions = positions;
    p->normals = normals;
    p->tangents = NULL;
    p->uv0 = uv0;
    p->uv1 = uv1;
    p->colors = colors;
    p->indices = indices;
    p->vertex_count = n;
    return BV_SUCCESS;
}
