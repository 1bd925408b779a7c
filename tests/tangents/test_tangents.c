/* Tangent generation without the oracle: numerical stability on hostile input, the re-indexing
 * that splits only the vertices that must split, KHR_texture_transform turning the frame, and
 * the same results whatever the number of threads. */
#include "check.h"
#include "meshes.h"
#include "tangents/mikk_tangents.h"
#include "tangents/tangents.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static double angle_deg(const float *a, const float *b)
{
    double dot = 0, la = 0, lb = 0;
    for (int k = 0; k < 3; k++) {
        dot += (double)a[k] * b[k], la += (double)a[k] * a[k], lb += (double)b[k] * b[k];
    }
    double c = dot / sqrt(la * lb);
    return acos(c > 1 ? 1 : c < -1 ? -1 : c) * 57.29577951308232;
}

/* Every corner: finite, unit within 1e-5, w exactly +1 or -1, perpendicular to a usable normal. */
static void check_well_formed(const char *name, const bvi_primitive *p, const float *corners)
{
    int bad = 0;
    for (uint32_t k = 0; k < p->index_count; k++) {
        const float *t = &corners[4 * k], *n = &p->normals[3 * p->indices[k]];
        double length = sqrt((double)t[0] * t[0] + (double)t[1] * t[1] + (double)t[2] * t[2]);
        double nl = sqrt((double)n[0] * n[0] + (double)n[1] * n[1] + (double)n[2] * n[2]);
        bool perpendicular = !(nl > 1e-6 && isfinite(nl)) ||
                             fabs((t[0] * n[0] + t[1] * n[1] + t[2] * n[2]) / nl) < 1e-4;
        if (!(fabs(length - 1.0) <= 1e-5) || (t[3] != 1.0f && t[3] != -1.0f) || !perpendicular) {
            if (bad++ < 3) {
                fprintf(stderr, "%s: corner %u: tangent (%g %g %g %g)\n", name, k, t[0], t[1], t[2], t[3]);
            }
        }
    }
    CHECK(bad == 0, "%s: %d corners not finite, unit, w = +-1 and perpendicular", name, bad);
}

static float *corners_of(const bvi_primitive *p, bvi_mikk_stats *stats)
{
    float *corners = malloc((size_t)p->index_count * 4 * sizeof(float) + 16);
    bvi_mikk_input in = {p->positions, p->normals, p->uv0, p->vertex_count, p->indices, p->index_count, 0};
    CHECK(bvi_mikktspace_corners(&in, corners, NULL, stats) == BV_SUCCESS, "generation failed");
    return corners;
}

static void run_case(const char *name, bvi_primitive *p, uint32_t min_fallbacks)
{
    bvi_mikk_stats stats;
    float *corners = corners_of(p, &stats);
    check_well_formed(name, p, corners);
    CHECK(stats.fallback_corners >= min_fallbacks, "%s: %u fallback corners, expected at least %u",
          name, stats.fallback_corners, min_fallbacks);
    printf("%-28s %6u triangles, %5u degenerate, %5u fallback corners\n", name, p->index_count / 3,
           stats.degenerate_triangles, stats.fallback_corners);
    free(corners);
}

/* Scaling the positions must not change the tangents (they depend on directions only). */
static void test_scales(void)
{
    bvi_primitive base;
    mesh_mirrored_grid(&base, 12);
    bvi_mikk_stats stats;
    float *reference = corners_of(&base, &stats);
    const double scales[] = {1e-30, 1e-20, 1e20, 1e30};
    for (size_t s = 0; s < sizeof scales / sizeof scales[0]; s++) {
        bvi_primitive p;
        mesh_mirrored_grid(&p, 12);
        for (uint32_t i = 0; i < 3 * p.vertex_count; i++) {
            p.positions[i] = (float)(p.positions[i] * scales[s]);
        }
        char name[64];
        snprintf(name, sizeof name, "grid scaled by %g", scales[s]);
        float *corners = corners_of(&p, &stats);
        check_well_formed(name, &p, corners);
        double worst = 0;
        for (uint32_t k = 0; k < p.index_count; k++) {
            worst = fmax(worst, angle_deg(&corners[4 * k], &reference[4 * k]));
            CHECK(corners[4 * k + 3] == reference[4 * k + 3], "%s: w differs at corner %u", name, k);
        }
        CHECK(worst < 1e-3, "%s: tangents turn by %g degrees against scale 1", name, worst);
        printf("%-28s max angle to scale 1: %.2e degrees\n", name, worst);
        free(corners);
        mesh_free(&p);
    }
    free(reference);
    mesh_free(&base);
}

static void test_hostile_input(void)
{
    bvi_primitive p;
    mesh_uv_sphere(&p, 24, 12);
    for (uint32_t v = 0; v < p.vertex_count; v += 17) {
        p.positions[3 * v] = NAN;
        p.normals[3 * v + 1] = INFINITY;
        p.uv0[2 * v + 1] = NAN;
    }
    run_case("NaN and infinite values", &p, 1);
    mesh_free(&p);

    mesh_uv_sphere(&p, 24, 12);
    memset(p.normals, 0, (size_t)p.vertex_count * 3 * sizeof(float));
    run_case("zero normals", &p, p.index_count);
    mesh_free(&p);

    mesh_uv_sphere(&p, 24, 12);
    memset(p.uv0, 0, (size_t)p.vertex_count * 2 * sizeof(float));
    run_case("all-zero UVs", &p, 1);
    mesh_free(&p);

    mesh_mirrored_grid(&p, 30);
    for (uint32_t t = 0; t < p.index_count / 3; t += 10) { /* 10% collinear slivers */
        uint32_t *tri = &p.indices[3 * t];
        for (int k = 0; k < 3; k++) {
            p.positions[3 * tri[2] + k] = 0.5f * (p.positions[3 * tri[0] + k] + p.positions[3 * tri[1] + k]);
        }
    }
    run_case("10% collinear slivers", &p, 0);
    mesh_free(&p);

    mesh_mirrored_grid(&p, 10);
    uint32_t *doubled = malloc((size_t)p.index_count * 2 * sizeof(uint32_t));
    memcpy(doubled, p.indices, (size_t)p.index_count * sizeof(uint32_t));
    memcpy(doubled + p.index_count, p.indices, (size_t)p.index_count * sizeof(uint32_t));
    free(p.indices);
    p.indices = doubled;
    p.index_count *= 2;
    run_case("duplicated triangles", &p, 0);
    mesh_free(&p);

    mesh_triangle_soup(&p, 1, 3);
    run_case("a single triangle", &p, 0);
    p.index_count = 0;
    run_case("no triangles", &p, 0);
    mesh_free(&p);

    mesh_with_degenerates(&p, 16);
    run_case("degenerate and zero-UV-area", &p, 1);
    mesh_free(&p);
}

/* After re-indexing, every corner's vertex holds the corner's tangent and attributes, and the
 * vertex count grows by exactly the number of distinct extra (vertex, tangent) pairs. */
static void test_reindex(void)
{
    bvi_primitive p;
    mesh_mirrored_grid(&p, 16);
    bvi_primitive original;
    mesh_mirrored_grid(&original, 16);
    bvi_mikk_stats mikk;
    float *corners = corners_of(&p, &mikk);
    bvi_tangent_stats stats;
    CHECK(bvi_tangents_generate(&p, p.uv0, &stats) == BV_SUCCESS, "generate failed");
    CHECK(p.tangents_generated, "not marked generated");
    uint32_t distinct = 0;
    for (uint32_t k = 0; k < p.index_count; k++) {
        bool seen = false;
        for (uint32_t j = 0; j < k && !seen; j++) {
            seen = original.indices[j] == original.indices[k] &&
                   memcmp(&corners[4 * j], &corners[4 * k], 16) == 0;
        }
        distinct += !seen;
        uint32_t v = p.indices[k], o = original.indices[k];
        CHECK(memcmp(&p.tangents[4 * v], &corners[4 * k], 16) == 0, "corner %u lost its tangent", k);
        CHECK(memcmp(&p.positions[3 * v], &original.positions[3 * o], 12) == 0 &&
                  memcmp(&p.uv0[2 * v], &original.uv0[2 * o], 8) == 0,
              "corner %u lost its attributes", k);
    }
    CHECK(p.vertex_count == distinct, "%u vertices for %u distinct corner tangents", p.vertex_count, distinct);
    /* Only vertices on the grid's UV fold lines (every other column, every third row: see
     * mesh_mirrored_grid) join triangles of opposite orientation; no other may split. */
    int interior_splits = 0;
    for (uint32_t v = original.vertex_count; v < p.vertex_count; v++) {
        for (uint32_t o = 0; o < original.vertex_count; o++) {
            if (memcmp(&p.positions[3 * v], &original.positions[3 * o], 12) == 0) {
                uint32_t column = o % 17, row = o / 17;
                interior_splits += !(column % 2 == 0 || row % 3 == 0);
                break;
            }
        }
    }
    CHECK(stats.split_vertices > 0 && interior_splits == 0,
          "%u vertices split, %d of them off the fold lines", stats.split_vertices, interior_splits);
    printf("mirrored grid: %u vertices, %u split where UV orientation changes\n", original.vertex_count,
           stats.split_vertices);
    free(corners);
    mesh_free(&p);
    mesh_free(&original);
}

/* KHR_texture_transform rotating UVs by 90 degrees turns the tangent from +X to +Y. */
static void test_texture_transform(void)
{
    bvi_primitive p;
    mesh_mirrored_grid(&p, 4);
    for (uint32_t v = 0; v < p.vertex_count; v++) { /* flat, uv = (x, y) */
        p.positions[3 * v + 2] = 0.0f;
        memcpy(&p.normals[3 * v], (const float[3]){0, 0, 1}, 12);
        p.uv0[2 * v] = p.positions[3 * v];
        p.uv0[2 * v + 1] = p.positions[3 * v + 1];
    }
    bvi_texture_ref ref = {.image = 0, .transform = {.present = true, .rotation = 1.5707963f, .scale = {1, 1}}};
    bool owned = false;
    float *uvs = bvi_tangent_uvs(&p, &ref, &owned);
    CHECK(uvs && owned, "no transformed coordinates");
    bvi_tangent_stats stats;
    CHECK(bvi_tangents_generate(&p, uvs, &stats) == BV_SUCCESS, "generate failed");
    double worst = 0;
    for (uint32_t v = 0; v < p.vertex_count; v++) {
        worst = fmax(worst, angle_deg(&p.tangents[4 * v], (const float[3]){0, 1, 0}));
    }
    CHECK(worst < 1e-3, "rotated transform: tangent %g degrees from +Y", worst);
    free(uvs);
    mesh_free(&p);
}

/* The results must not depend on the number of threads: every corner's tangent and defined flag
 * and the counts, bit for bit, on 1, 2, 3 and 7 threads, on meshes large enough to be split (at
 * least 20,000 triangles) and shaped to reach every parallel path: welding that merges vertices,
 * shuffled triangles, degenerate and group-with-any triangles, hubs shared by many triangles. */
static void compare_thread_counts(const char *name, const bvi_primitive *p)
{
    const int threads[] = {1, 2, 3, 7};
    size_t corners = p->index_count;
    float *reference = malloc(corners * 4 * sizeof(float) + 16), *other = malloc(corners * 4 * sizeof(float) + 16);
    uint8_t *reference_defined = malloc(corners + 1), *other_defined = malloc(corners + 1);
    bvi_mikk_input in = {p->positions, p->normals, p->uv0, p->vertex_count, p->indices, p->index_count, 1};
    bvi_mikk_stats first, stats;
    CHECK(bvi_mikktspace_corners(&in, reference, reference_defined, &first) == BV_SUCCESS, "%s: failed", name);
    for (size_t t = 1; t < sizeof threads / sizeof threads[0]; t++) {
        in.threads = threads[t];
        memset(other, 0xa5, corners * 4 * sizeof(float));
        memset(other_defined, 0xa5, corners);
        CHECK(bvi_mikktspace_corners(&in, other, other_defined, &stats) == BV_SUCCESS, "%s: failed", name);
        size_t k = 0;
        while (k < corners && memcmp(&reference[4 * k], &other[4 * k], 4 * sizeof(float)) == 0 &&
               reference_defined[k] == other_defined[k]) {
            k++;
        }
        CHECK(k == corners, "%s: corner %zu differs on %d threads from 1 thread", name, k, threads[t]);
        CHECK(stats.degenerate_triangles == first.degenerate_triangles &&
                  stats.fallback_corners == first.fallback_corners && stats.groups == first.groups,
              "%s: counts differ on %d threads", name, threads[t]);
    }
    printf("%-28s %6u triangles, %6u groups, %5u degenerate: the same on 1, 2, 3, 7 threads\n", name,
           p->index_count / 3, first.groups, first.degenerate_triangles);
    free(reference);
    free(other);
    free(reference_defined);
    free(other_defined);
}

/* Every corner its own vertex, as in a de-indexed mesh: the welding merges them back. */
static void de_index(bvi_primitive *p)
{
    uint32_t corners = p->index_count;
    float *positions = malloc((size_t)corners * 3 * sizeof(float)), *normals = malloc((size_t)corners * 3 * sizeof(float));
    float *uvs = malloc((size_t)corners * 2 * sizeof(float));
    for (uint32_t k = 0; k < corners; k++) {
        uint32_t v = p->indices[k];
        memcpy(&positions[3 * k], &p->positions[3 * v], 3 * sizeof(float));
        memcpy(&normals[3 * k], &p->normals[3 * v], 3 * sizeof(float));
        memcpy(&uvs[2 * k], &p->uv0[2 * v], 2 * sizeof(float));
        p->indices[k] = k;
    }
    free(p->positions), free(p->normals), free(p->uv0);
    p->positions = positions, p->normals = normals, p->uv0 = uvs, p->vertex_count = corners;
}

static void test_thread_counts(void)
{
    bvi_primitive p;
    mesh_mirrored_grid(&p, 120);
    compare_thread_counts("grid", &p);
    uint32_t state = 7, triangles = p.index_count / 3;
    for (uint32_t t = triangles - 1; t > 0; t--) { /* shuffled, so that slices share vertices */
        state ^= state << 13, state ^= state >> 17, state ^= state << 5;
        uint32_t u = state % (t + 1), swap[3];
        memcpy(swap, &p.indices[3 * t], sizeof swap);
        memcpy(&p.indices[3 * t], &p.indices[3 * u], sizeof swap);
        memcpy(&p.indices[3 * u], swap, sizeof swap);
    }
    de_index(&p);
    compare_thread_counts("grid shuffled, de-indexed", &p);
    mesh_free(&p);

    mesh_with_degenerates(&p, 120);
    de_index(&p);
    compare_thread_counts("degenerates, de-indexed", &p);
    mesh_free(&p);

    mesh_mirrored_grid(&p, 120);
    for (uint32_t v = 0; v < p.vertex_count; v += 5) { /* zero UV area around every 5th vertex */
        p.uv0[2 * v] = p.uv0[2 * v + 1] = 0.5f;
    }
    for (uint32_t t = 0; t < p.index_count / 3; t += 3) { /* 17 hubs of about 500 corners each */
        p.indices[3 * t] = (t / 3) % 17;
    }
    compare_thread_counts("group-with-any and hubs", &p);
    mesh_free(&p);
}

int main(void)
{
    test_scales();
    test_hostile_input();
    test_reindex();
    test_texture_transform();
    test_thread_counts();
    return check_exit_code();
}
