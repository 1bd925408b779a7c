#include "meshes.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define PI 3.14159265358979

static bool allocate(bvi_primitive *p, uint32_t vertices, uint32_t indices)
{
    *p = (bvi_primitive){.vertex_count = vertices, .index_count = indices, .material = -1};
    p->positions = malloc((size_t)vertices * 3 * sizeof(float));
    p->normals = malloc((size_t)vertices * 3 * sizeof(float));
    p->uv0 = malloc((size_t)vertices * 2 * sizeof(float));
    p->indices = malloc((size_t)indices * sizeof(uint32_t));
    return p->positions && p->normals && p->uv0 && p->indices;
}

void mesh_free(bvi_primitive *p)
{
    bvi_primitive_free(p);
}

static void grid_indices(uint32_t *out, int columns, int rows)
{
    for (int r = 0; r < rows; r++) {
        for (int c = 0; c < columns; c++) {
            uint32_t a = (uint32_t)(r * (columns + 1) + c), b = a + (uint32_t)(columns + 1);
            uint32_t quad[6] = {a, b, a + 1, a + 1, b, b + 1};
            memcpy(out, quad, sizeof quad);
            out += 6;
        }
    }
}

bool mesh_uv_sphere(bvi_primitive *p, int segments, int rings)
{
    if (!allocate(p, (uint32_t)((segments + 1) * (rings + 1)), (uint32_t)(segments * rings * 6))) {
        return false;
    }
    for (int r = 0; r <= rings; r++) {
        double theta = PI * r / rings;
        for (int s = 0; s <= segments; s++) {
            double phi = 2 * PI * s / segments;
            int v = r * (segments + 1) + s;
            double n[3] = {sin(theta) * sin(phi), cos(theta), sin(theta) * cos(phi)};
            for (int k = 0; k < 3; k++) {
                p->normals[3 * v + k] = (float)n[k];
                p->positions[3 * v + k] = (float)n[k];
            }
            p->uv0[2 * v] = (float)s / segments;
            p->uv0[2 * v + 1] = (float)r / rings;
        }
    }
    grid_indices(p->indices, segments, rings);
    return true;
}

/* A wavy grid whose UVs fold back at every other cell column and row, as mirrored islands do;
 * vertices on the fold lines are shared by both orientations. */
bool mesh_mirrored_grid(bvi_primitive *p, int cells)
{
    int n = cells + 1;
    if (!allocate(p, (uint32_t)(n * n), (uint32_t)(cells * cells * 6))) {
        return false;
    }
    for (int r = 0; r < n; r++) {
        for (int c = 0; c < n; c++) {
            int v = r * n + c;
            double x = (double)c / cells, y = (double)r / cells;
            double h = 0.1 * sin(6 * x) * cos(5 * y);
            double dx = 0.6 * cos(6 * x) * cos(5 * y), dy = -0.5 * sin(6 * x) * sin(5 * y);
            double len = sqrt(dx * dx + dy * dy + 1);
            p->positions[3 * v] = (float)x, p->positions[3 * v + 1] = (float)y, p->positions[3 * v + 2] = (float)h;
            p->normals[3 * v] = (float)(-dx / len), p->normals[3 * v + 1] = (float)(-dy / len);
            p->normals[3 * v + 2] = (float)(1 / len);
            int fold_u = c % 4, fold_v = r % 6;
            p->uv0[2 * v] = (float)((fold_u <= 2 ? fold_u : 4 - fold_u) * 0.25);
            p->uv0[2 * v + 1] = (float)((fold_v <= 3 ? fold_v : 6 - fold_v) * 0.2);
        }
    }
    grid_indices(p->indices, cells, cells);
    return true;
}

static uint32_t next_random(uint32_t *state)
{
    *state ^= *state << 13;
    *state ^= *state >> 17;
    *state ^= *state << 5;
    return *state;
}

static float random_unit(uint32_t *state)
{
    return (float)(next_random(state) & 0xffffff) / 16777216.0f;
}

bool mesh_triangle_soup(bvi_primitive *p, uint32_t triangles, uint32_t seed)
{
    if (!allocate(p, triangles * 3, triangles * 3)) {
        return false;
    }
    uint32_t state = seed ? seed : 1;
    for (uint32_t v = 0; v < triangles * 3; v++) {
        double n[3];
        for (int k = 0; k < 3; k++) {
            p->positions[3 * v + k] = random_unit(&state) * 2 - 1;
            n[k] = random_unit(&state) * 2 - 1;
        }
        double len = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) + 1e-9;
        for (int k = 0; k < 3; k++) {
            p->normals[3 * v + k] = (float)(n[k] / len);
        }
        p->uv0[2 * v] = random_unit(&state);
        p->uv0[2 * v + 1] = random_unit(&state);
        p->indices[v] = v;
    }
    return true;
}

/* A grid where every 7th triangle collapses two corners and every 5th has all-equal UVs. */
bool mesh_with_degenerates(bvi_primitive *p, int cells)
{
    if (!mesh_mirrored_grid(p, cells)) {
        return false;
    }
    for (uint32_t t = 0; t < p->index_count / 3; t++) {
        uint32_t *tri = &p->indices[3 * t];
        if (t % 7 == 3) {
            tri[2] = tri[1];
        } else if (t % 5 == 1) {
            for (int k = 1; k < 3; k++) {
                p->uv0[2 * tri[k]] = p->uv0[2 * tri[0]];
                p->uv0[2 * tri[k] + 1] = p->uv0[2 * tri[0] + 1];
            }
        }
    }
    return true;
}
