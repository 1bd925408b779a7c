/* Tangents for a normal-mapped primitive without usable ones: MikkTSpace per corner
 * (mikk_tangents.c), then an indexed mesh again in which only the vertices whose corners got
 * different tangents are split. */
#include "tangents.h"

#include "util/error.h"
#include "mikk_tangents.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Per-vertex attribute arrays to carry over to split vertices, with their component counts. */
typedef struct attribute_array {
    float **data;
    int components;
} attribute_array;

/* Appends a copy of vertex `from` to every attribute array (already sized for `capacity`). */
static void copy_vertex(attribute_array *arrays, int count, uint32_t from, uint32_t to)
{
    for (int a = 0; a < count; a++) {
        if (*arrays[a].data) {
            int c = arrays[a].components;
            memcpy(&(*arrays[a].data)[(size_t)to * c], &(*arrays[a].data)[(size_t)from * c],
                   (size_t)c * sizeof(float));
        }
    }
}

/* The split vertices n.. take the skin influences and morph deltas of their origins too. */
static bool split_deform(bvi_primitive *p, const uint32_t *origin, uint32_t n, uint32_t vertex_count)
{
    if (vertex_count == n || (!p->influence_count && !p->target_count)) {
        return true;
    }
    uint32_t *source_of = malloc((size_t)vertex_count * sizeof(uint32_t));
    if (!source_of) {
        return false;
    }
    for (uint32_t v = 0; v < vertex_count; v++) {
        source_of[v] = v < n ? v : origin[v - n];
    }
    bool ok = bvi_primitive_reindex_deform(p, source_of, vertex_count) == BV_SUCCESS;
    free(source_of);
    return ok;
}

static bool grow_arrays(attribute_array *arrays, int count, size_t vertices)
{
    for (int a = 0; a < count; a++) {
        if (*arrays[a].data) {
            float *grown = realloc(*arrays[a].data, vertices * (size_t)arrays[a].components * sizeof(float));
            if (!grown) {
                return false;
            }
            *arrays[a].data = grown;
        }
    }
    return true;
}

/* Corner k keeps its vertex when it is the first to claim it or agrees with it bit for bit;
 * otherwise it goes to an earlier split of the same vertex that agrees, or to a new one. The
 * attribute arrays grow once, by the splits actually made, after the corners are assigned. */
static bv_result reindex(bvi_primitive *p, const float *corner_tangents, uint32_t *split_count)
{
    uint32_t n = p->vertex_count, corners = p->index_count;
    /* Each corner can split off at most one vertex: n + corners bounds the result. */
    size_t capacity = (size_t)n + corners;
    float *tangents = bvi_mikk_corner_buffer(capacity); /* 4 floats per vertex, like a corner's */
    uint32_t *next_split = malloc(capacity * sizeof(uint32_t)); /* chain of a vertex's splits */
    uint32_t *origin = malloc(((size_t)corners + 1) * sizeof(uint32_t)); /* split -> its vertex */
    uint8_t *claimed = calloc(n + 1, 1);
    if (!tangents || !next_split || !origin || !claimed) {
        free(tangents), free(next_split), free(origin), free(claimed);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent generation: out of memory");
    }
    uint32_t vertex_count = n;
    for (uint32_t k = 0; k < corners; k++) {
        const float *t = &corner_tangents[4 * k];
        uint32_t v = p->indices[k];
        if (!claimed[v]) {
            claimed[v] = 1;
            memcpy(&tangents[4 * (size_t)v], t, 4 * sizeof(float));
            next_split[v] = UINT32_MAX;
            continue;
        }
        uint32_t candidate = v, last = v;
        while (candidate != UINT32_MAX && memcmp(&tangents[4 * (size_t)candidate], t, 4 * sizeof(float)) != 0) {
            last = candidate;
            candidate = next_split[candidate];
        }
        if (candidate == UINT32_MAX) {
            candidate = vertex_count++;
            origin[candidate - n] = v;
            memcpy(&tangents[4 * (size_t)candidate], t, 4 * sizeof(float));
            next_split[candidate] = UINT32_MAX;
            next_split[last] = candidate;
        }
        p->indices[k] = candidate;
    }
    /* Vertices no triangle uses keep a defined tangent too. */
    for (uint32_t v = 0; v < n; v++) {
        if (!claimed[v]) {
            memcpy(&tangents[4 * (size_t)v], (const float[4]){1.0f, 0.0f, 0.0f, 1.0f}, 4 * sizeof(float));
        }
    }
    free(next_split), free(claimed);
    attribute_array arrays[] = {{&p->positions, 3}, {&p->normals, 3}, {&p->uv0, 2}, {&p->uv1, 2},
                                {&p->colors, 4}};
    int array_count = (int)(sizeof arrays / sizeof arrays[0]);
    if (vertex_count > n && !grow_arrays(arrays, array_count, vertex_count)) {
        free(tangents), free(origin);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent generation: out of memory");
    }
    for (uint32_t split = n; split < vertex_count; split++) {
        copy_vertex(arrays, array_count, origin[split - n], split);
    }
    if (!split_deform(p, origin, n, vertex_count)) {
        free(tangents), free(origin);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent generation: out of memory");
    }
    free(origin);
    float *fitted = realloc(tangents, (size_t)vertex_count * 4 * sizeof(float));
    free(p->tangents);
    p->tangents = fitted ? fitted : tangents;
    *split_count = vertex_count - n;
    p->vertex_count = vertex_count;
    return BV_SUCCESS;
}

/* The normal texture's coordinates as the shader samples them: the chosen UV set through the
 * reference's KHR_texture_transform (uv' = T * R * S * uv). Returns `set` itself when there is
 * no transform, else a new array the caller frees, or NULL. */
float *bvi_tangent_uvs(const bvi_primitive *primitive, const bvi_texture_ref *ref, bool *owned)
{
    const float *set = ref->texcoord == 1 ? primitive->uv1 : primitive->uv0;
    *owned = false;
    if (!set || !ref->transform.present) {
        return (float *)set;
    }
    float *out = malloc((size_t)primitive->vertex_count * 2 * sizeof(float) + 1);
    if (!out) {
        return NULL;
    }
    const bvi_texture_transform *t = &ref->transform;
    float c = cosf(t->rotation), s = sinf(t->rotation);
    for (uint32_t v = 0; v < primitive->vertex_count; v++) {
        float u = set[2 * v] * t->scale[0], w = set[2 * v + 1] * t->scale[1];
        out[2 * v] = c * u + s * w + t->offset[0];
        out[2 * v + 1] = -s * u + c * w + t->offset[1];
    }
    *owned = true;
    return out;
}

bv_result bvi_primitive_mikk_corners(const bvi_primitive *p, const float *uvs, int threads,
                                     float *corner_tangents, uint8_t *corner_defined, bvi_mikk_stats *stats)
{
    bvi_mikk_input input = {
        .positions = p->positions,
        .normals = p->normals,
        .uvs = uvs,
        .vertex_count = p->vertex_count,
        .indices = p->indices,
        .index_count = p->index_count,
        .threads = threads,
    };
    return bvi_mikktspace_corners(&input, corner_tangents, corner_defined, stats);
}

bv_result bvi_tangents_generate(bvi_primitive *p, const float *uvs, bvi_tangent_stats *stats)
{
    *stats = (bvi_tangent_stats){0};
    if (!p->normals || !uvs || p->index_count == 0) {
        return BV_SUCCESS; /* nothing to derive them from; the renderer leaves the map off */
    }
    float *corner_tangents = bvi_mikk_corner_buffer(p->index_count);
    if (!corner_tangents) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent generation: out of memory");
    }
    bvi_mikk_stats mikk;
    bv_result result = bvi_primitive_mikk_corners(p, uvs, 0, corner_tangents, NULL, &mikk);
    if (result == BV_SUCCESS) {
        result = reindex(p, corner_tangents, &stats->split_vertices);
        p->tangents_generated = true;
    }
    stats->degenerate_triangles = mikk.degenerate_triangles;
    stats->fallback_corners = mikk.fallback_corners;
    free(corner_tangents);
    return result;
}
