/* One primitive's geometry, UVs and tangents, as bv_inspect_file reports them. */
#include "inspect_mesh.h"

#include "normalmap/angle_stats.h"
#include "util/error.h"
#include "tangents/mikk_tangents.h"
#include "tangents/tangents.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* A triangle "has no area" when its cross product is this small against its two edges: the sine
 * of its angle is under 1e-6, which float data only reaches by collapsed or collinear corners. */
#define ZERO_AREA_SINE 1e-6f
/* 5 degrees: sin(5 deg). A tangent further from perpendicular to its normal is reported. */
#define PERPENDICULAR_SINE 0.0871557f
#define UNIT_TOLERANCE 1e-3f
#define ZERO_LENGTH 1e-6f

enum { ORIENT_NONE = 0, ORIENT_NORMAL = 1, ORIENT_MIRRORED = 2, DEGENERATE = 3 };

static float length3(const float *v)
{
    return sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* Classifies every triangle: degenerate in space, else by the sign of its area in UV space
 * (glTF's v runs down the image: a positive area is a mirrored layout, MikkTSpace's w = -1). */
static void classify_triangles(const bvi_primitive *p, const float *uvs, uint8_t *kind,
                               bv_inspect_primitive *out)
{
    uint32_t triangles = p->mode == BVI_MODE_TRIANGLES ? p->index_count / 3 : 0;
    for (uint32_t t = 0; t < triangles; t++) {
        const uint32_t *i = &p->indices[3 * t];
        const float *a = &p->positions[3 * i[0]], *b = &p->positions[3 * i[1]], *c = &p->positions[3 * i[2]];
        float e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
        float e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
        float cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                          e1[0] * e2[1] - e1[1] * e2[0]};
        bool repeated = i[0] == i[1] || i[1] == i[2] || i[0] == i[2];
        /* Written so that NaN counts as no area. */
        if (repeated || !(length3(cross) > ZERO_AREA_SINE * length3(e1) * length3(e2))) {
            kind[t] = DEGENERATE;
            out->degenerate_triangles++;
            continue;
        }
        if (!uvs) {
            kind[t] = ORIENT_NONE;
            continue;
        }
        const float *u0 = &uvs[2 * i[0]], *u1 = &uvs[2 * i[1]], *u2 = &uvs[2 * i[2]];
        float d1[2] = {u1[0] - u0[0], u1[1] - u0[1]}, d2[2] = {u2[0] - u0[0], u2[1] - u0[1]};
        float area = d1[0] * d2[1] - d1[1] * d2[0];
        float scale = sqrtf(d1[0] * d1[0] + d1[1] * d1[1]) * sqrtf(d2[0] * d2[0] + d2[1] * d2[1]);
        if (!(fabsf(area) > ZERO_AREA_SINE * scale)) {
            kind[t] = ORIENT_NONE;
            out->zero_uv_area_triangles++;
        } else {
            kind[t] = area > 0.0f ? ORIENT_MIRRORED : ORIENT_NORMAL;
        }
    }
}

static void check_normals(const bvi_primitive *p, bv_inspect_primitive *out)
{
    for (uint32_t v = 0; p->normals && v < p->vertex_count; v++) {
        float length = length3(&p->normals[3 * v]);
        if (!(length >= ZERO_LENGTH)) {
            out->zero_normals++;
        } else if (!(fabsf(length - 1.0f) <= UNIT_TOLERANCE)) {
            out->non_unit_normals++;
        }
    }
}

static void check_perpendicular(const bvi_primitive *p, bv_inspect_primitive *out)
{
    for (uint32_t v = 0; p->normals && p->tangents && v < p->vertex_count; v++) {
        const float *n = &p->normals[3 * v], *t = &p->tangents[4 * v];
        float ln = length3(n), lt = length3(t);
        if (ln < ZERO_LENGTH || lt < ZERO_LENGTH) {
            continue; /* counted as zero normals, or as disagreeing tangents */
        }
        float dot = (n[0] * t[0] + n[1] * t[1] + n[2] * t[2]) / (ln * lt);
        out->non_perpendicular_tangents += !(fabsf(dot) <= PERPENDICULAR_SINE);
    }
}

/* ---- UV islands ---------------------------------------------------------------------------------- */

static uint32_t hash_words(const uint32_t *words, int count)
{
    uint32_t h = 2166136261u; /* FNV-1a over the words */
    for (int i = 0; i < count; i++) {
        h = (h ^ words[i]) * 16777619u;
        h ^= h >> 15;
    }
    return h;
}

/* A vertex's key for welding: its position and UV, bit for bit. */
static void vertex_key(const bvi_primitive *p, const float *uvs, uint32_t v, uint32_t key[5])
{
    memcpy(key, &p->positions[3 * v], 3 * sizeof(float));
    memcpy(key + 3, &uvs[2 * v], 2 * sizeof(float));
}

static uint32_t table_size_for(uint32_t count)
{
    uint32_t size = 16;
    while (size < 2u * count && size < (1u << 31)) {
        size *= 2;
    }
    return size;
}

/* welded[v]: the first vertex with v's position and UV. Exporters split vertices for normals
 * and seams; only a seam (another UV) separates islands. */
static bool weld(const bvi_primitive *p, const float *uvs, uint32_t *welded)
{
    uint32_t size = table_size_for(p->vertex_count);
    uint32_t *slots = malloc((size_t)size * sizeof *slots);
    if (!slots) {
        return false;
    }
    memset(slots, 0xff, (size_t)size * sizeof *slots);
    for (uint32_t v = 0; v < p->vertex_count; v++) {
        uint32_t key[5], other[5];
        vertex_key(p, uvs, v, key);
        for (uint32_t at = hash_words(key, 5) & (size - 1);; at = (at + 1) & (size - 1)) {
            if (slots[at] == UINT32_MAX) {
                slots[at] = v;
                welded[v] = v;
                break;
            }
            vertex_key(p, uvs, slots[at], other);
            if (memcmp(key, other, sizeof key) == 0) {
                welded[v] = slots[at];
                break;
            }
        }
    }
    free(slots);
    return true;
}

static uint32_t find_root(uint32_t *parent, uint32_t t)
{
    while (parent[t] != t) {
        parent[t] = parent[parent[t]];
        t = parent[t];
    }
    return t;
}

typedef struct edge_slot {
    uint32_t a, b, triangle; /* b's top bit: the orientation */
} edge_slot;

/* Joins the triangles of one orientation that share an edge (by welded corners): each joins
 * the first triangle that registered the same edge and orientation. */
static bool join_across_edges(const bvi_primitive *p, const uint32_t *welded, const uint8_t *kind,
                              uint32_t *parent)
{
    uint32_t triangles = p->mode == BVI_MODE_TRIANGLES ? p->index_count / 3 : 0;
    uint32_t size = table_size_for(3 * triangles);
    edge_slot *slots = malloc((size_t)size * sizeof *slots);
    if (!slots) {
        return false;
    }
    for (uint32_t i = 0; i < size; i++) {
        slots[i].triangle = UINT32_MAX;
    }
    for (uint32_t t = 0; t < triangles; t++) {
        if (kind[t] != ORIENT_NORMAL && kind[t] != ORIENT_MIRRORED) {
            continue;
        }
        for (int e = 0; e < 3; e++) {
            uint32_t x = welded[p->indices[3 * t + e]], y = welded[p->indices[3 * t + (e + 1) % 3]];
            uint32_t key[2] = {x < y ? x : y, (x < y ? y : x) | (kind[t] == ORIENT_MIRRORED ? 1u << 31 : 0)};
            for (uint32_t at = hash_words(key, 2) & (size - 1);; at = (at + 1) & (size - 1)) {
                edge_slot *slot = &slots[at];
                if (slot->triangle == UINT32_MAX) {
                    *slot = (edge_slot){key[0], key[1], t};
                    break;
                }
                if (slot->a == key[0] && slot->b == key[1]) {
                    uint32_t r1 = find_root(parent, t), r2 = find_root(parent, slot->triangle);
                    parent[r1 > r2 ? r1 : r2] = r1 > r2 ? r2 : r1;
                    break;
                }
            }
        }
    }
    free(slots);
    return true;
}

static bv_result count_islands(const bvi_primitive *p, const float *uvs, const uint8_t *kind,
                               bv_inspect_primitive *out)
{
    uint32_t triangles = p->mode == BVI_MODE_TRIANGLES ? p->index_count / 3 : 0;
    uint32_t *welded = malloc(((size_t)p->vertex_count + 1) * sizeof *welded);
    uint32_t *parent = malloc(((size_t)triangles + 1) * sizeof *parent);
    bool ok = welded && parent && weld(p, uvs, welded);
    for (uint32_t t = 0; ok && t < triangles; t++) {
        parent[t] = t;
    }
    ok = ok && join_across_edges(p, welded, kind, parent);
    for (uint32_t t = 0; ok && t < triangles; t++) {
        if ((kind[t] == ORIENT_NORMAL || kind[t] == ORIENT_MIRRORED) && find_root(parent, t) == t) {
            out->uv_islands++;
            out->mirrored_uv_islands += kind[t] == ORIENT_MIRRORED;
        }
    }
    free(welded);
    free(parent);
    return ok ? BV_SUCCESS : bvi_fail(BV_ERROR_OUT_OF_MEMORY, "UV islands: out of memory");
}

/* ---- supplied tangents against MikkTSpace ---------------------------------------------------------- */

static bv_result compare_with_mikktspace(const bvi_primitive *p, const float *uvs, float threshold_deg,
                                         int threads, bv_inspect_primitive *out)
{
    float *corners = bvi_mikk_corner_buffer(p->index_count);
    uint8_t *defined = malloc((size_t)p->index_count + 1);
    if (!corners || !defined) {
        free(corners);
        free(defined);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "tangent comparison: out of memory");
    }
    bvi_mikk_stats stats;
    bv_result result = bvi_primitive_mikk_corners(p, uvs, threads, corners, defined, &stats);
    for (uint32_t k = 0; result == BV_SUCCESS && k < p->index_count; k++) {
        if (!defined[k]) {
            continue;
        }
        const float *supplied = &p->tangents[4 * p->indices[k]], *mikk = &corners[4 * k];
        float length = length3(supplied);
        float angle = 90.0f;
        if (length >= ZERO_LENGTH) {
            float unit[3] = {supplied[0] / length, supplied[1] / length, supplied[2] / length};
            angle = (float)bvi_angle_deg(unit, mikk);
        }
        out->compared_corners++;
        out->tangent_angle_corners += !(angle <= threshold_deg);
        out->tangent_w_corners += (supplied[3] < 0.0f) != (mikk[3] < 0.0f);
        if (angle > out->tangent_max_angle_deg) {
            out->tangent_max_angle_deg = angle;
        }
    }
    free(corners);
    free(defined);
    return result;
}

bv_result bvi_inspect_mesh(const bvi_primitive *p, bool normal_mapped, const float *uvs,
                           float tangent_threshold_deg, int threads, bv_inspect_primitive *out)
{
    out->vertices = p->vertex_count;
    out->triangles = p->mode == BVI_MODE_TRIANGLES ? p->index_count / 3 : 0;
    out->normal_mapped = normal_mapped;
    out->normals_supplied = p->normals != NULL;
    out->tangents_supplied = p->tangents != NULL;
    /* glTF 3.7.2.1: without normals, supplied tangents are ignored (and flat normals drawn). */
    out->tangents_used = p->tangents && p->normals;
    out->uvs_present = normal_mapped && uvs;
    uint8_t *kind = malloc((size_t)out->triangles + 1);
    if (!kind) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "inspecting a primitive: out of memory");
    }
    classify_triangles(p, normal_mapped ? uvs : NULL, kind, out);
    check_normals(p, out);
    bv_result result = BV_SUCCESS;
    if (normal_mapped && uvs) {
        result = count_islands(p, uvs, kind, out);
    }
    free(kind);
    if (normal_mapped) {
        check_perpendicular(p, out);
    }
    if (result == BV_SUCCESS && normal_mapped && uvs && out->tangents_used && p->index_count > 0) {
        result = compare_with_mikktspace(p, uvs, tangent_threshold_deg, threads, out);
    }
    return result;
}
