#include "sample_scene.h"

#include "util/error.h"
#include "util/math3d.h"
#include "sample_textures.h"

#include <math.h>
#include <stdlib.h>

#define PI 3.14159265358979f
#define TEXTURE_SIZE 512
#define PANEL_CELLS 8
#define SPHERE_SEGMENTS 64
#define SPHERE_RINGS 32

enum { IMAGE_BRICK_NORMAL, IMAGE_BRICK_ALBEDO, IMAGE_BUMP_NORMAL, IMAGE_COUNT };
enum { MATERIAL_BRICK, MATERIAL_BUMPS, MATERIAL_COUNT };

static bool allocate_primitive(bvi_primitive *p, uint32_t vertex_count, uint32_t index_count)
{
    p->vertex_count = vertex_count;
    p->index_count = index_count;
    p->positions = malloc(vertex_count * 3 * sizeof(float));
    p->normals = malloc(vertex_count * 3 * sizeof(float));
    p->uv0 = malloc(vertex_count * 2 * sizeof(float));
    p->indices = malloc(index_count * sizeof(uint32_t));
    return p->positions && p->normals && p->uv0 && p->indices;
}

/* Two triangles per grid cell, counter-clockwise seen from the side the normals face. */
static void grid_indices(uint32_t *indices, int columns, int rows)
{
    uint32_t *out = indices;
    for (int row = 0; row < rows; row++) {
        for (int column = 0; column < columns; column++) {
            uint32_t top_left = (uint32_t)(row * (columns + 1) + column);
            uint32_t bottom_left = top_left + (uint32_t)(columns + 1);
            *out++ = top_left;
            *out++ = bottom_left;
            *out++ = top_left + 1;
            *out++ = top_left + 1;
            *out++ = bottom_left;
            *out++ = bottom_left + 1;
        }
    }
}

/* A square panel in the XY plane facing +Z, UVs repeating twice, v running down (glTF). */
static bool build_panel(bvi_primitive *p, float size)
{
    const int n = PANEL_CELLS;
    if (!allocate_primitive(p, (n + 1) * (n + 1), n * n * 6)) {
        return false;
    }
    for (int row = 0; row <= n; row++) {
        for (int column = 0; column <= n; column++) {
            int v = row * (n + 1) + column;
            float s = (float)column / n, t = (float)row / n;
            p->positions[3 * v + 0] = (s - 0.5f) * size;
            p->positions[3 * v + 1] = (0.5f - t) * size;
            p->positions[3 * v + 2] = 0.0f;
            p->normals[3 * v + 0] = 0.0f;
            p->normals[3 * v + 1] = 0.0f;
            p->normals[3 * v + 2] = 1.0f;
            p->uv0[2 * v + 0] = 2.0f * s;
            p->uv0[2 * v + 1] = 2.0f * t;
        }
    }
    grid_indices(p->indices, n, n);
    return true;
}

/* A UV sphere: u runs around from +Z toward +X, v from the north pole (0) to the south (1);
 * the seam's vertices are doubled so that u can reach 1. */
static bool build_sphere(bvi_primitive *p, float radius)
{
    const int segments = SPHERE_SEGMENTS, rings = SPHERE_RINGS;
    if (!allocate_primitive(p, (segments + 1) * (rings + 1), segments * rings * 6)) {
        return false;
    }
    for (int ring = 0; ring <= rings; ring++) {
        float theta = PI * ring / rings;
        for (int segment = 0; segment <= segments; segment++) {
            float phi = 2.0f * PI * segment / segments;
            int v = ring * (segments + 1) + segment;
            float n[3] = {sinf(theta) * sinf(phi), cosf(theta), sinf(theta) * cosf(phi)};
            for (int axis = 0; axis < 3; axis++) {
                p->normals[3 * v + axis] = n[axis];
                p->positions[3 * v + axis] = radius * n[axis];
            }
            p->uv0[2 * v + 0] = (float)segment / segments;
            p->uv0[2 * v + 1] = (float)ring / rings;
        }
    }
    grid_indices(p->indices, segments, rings);
    return true;
}

static void translation(float x, float y, float z, float out[16])
{
    bvi_mat4_identity(out);
    out[12] = x;
    out[13] = y;
    out[14] = z;
}

static bv_result build_materials(bvi_scene_data *data)
{
    data->materials = malloc(MATERIAL_COUNT * sizeof *data->materials);
    if (!data->materials) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "sample scene: out of memory");
    }
    data->material_count = MATERIAL_COUNT;
    bvi_material brick = bvi_material_default();
    brick.metallic_factor = 0.0f;
    brick.roughness_factor = 0.8f;
    brick.base_color_texture.image = IMAGE_BRICK_ALBEDO;
    brick.normal_texture.image = IMAGE_BRICK_NORMAL;
    bvi_material bumps = bvi_material_default();
    bumps.metallic_factor = 0.0f;
    bumps.roughness_factor = 0.4f;
    bumps.base_color_factor[0] = 0.62f;
    bumps.base_color_factor[1] = 0.42f;
    bumps.base_color_factor[2] = 0.20f;
    bumps.normal_texture.image = IMAGE_BUMP_NORMAL;
    bumps.normal_texture.wrap_t = BVI_WRAP_CLAMP_TO_EDGE; /* the poles must not blend */
    data->materials[MATERIAL_BRICK] = brick;
    data->materials[MATERIAL_BUMPS] = bumps;
    return BV_SUCCESS;
}

static bv_result build_images(bvi_scene_data *data)
{
    data->images = calloc(IMAGE_COUNT, sizeof *data->images);
    if (!data->images) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "sample scene: out of memory");
    }
    data->image_count = IMAGE_COUNT;
    bv_result result = bvi_sample_brick_textures(TEXTURE_SIZE, &data->images[IMAGE_BRICK_NORMAL],
                                                 &data->images[IMAGE_BRICK_ALBEDO]);
    if (result == BV_SUCCESS) {
        result = bvi_sample_bump_texture(TEXTURE_SIZE, TEXTURE_SIZE / 2,
                                         &data->images[IMAGE_BUMP_NORMAL]);
    }
    return result;
}

static bv_result build_geometry(bvi_scene_data *data)
{
    data->primitives = calloc(2, sizeof *data->primitives);
    data->draws = calloc(2, sizeof *data->draws);
    if (!data->primitives || !data->draws) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "sample scene: out of memory");
    }
    data->primitive_count = 2;
    data->draw_count = 2;
    if (!build_panel(&data->primitives[0], 2.2f) || !build_sphere(&data->primitives[1], 1.0f)) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "sample scene: out of memory");
    }
    data->primitives[0].material = MATERIAL_BRICK;
    data->primitives[1].material = MATERIAL_BUMPS;
    for (uint32_t i = 0; i < 2; i++) {
        bvi_primitive_compute_bounds(&data->primitives[i]);
        data->draws[i].primitive = i;
    }
    translation(-1.25f, 0.0f, 0.0f, data->draws[0].world);
    translation(1.25f, 0.0f, 0.0f, data->draws[1].world);
    return BV_SUCCESS;
}

bv_result bvi_sample_scene_build(bvi_scene_data *out)
{
    *out = (bvi_scene_data){0};
    bv_result result = build_materials(out);
    if (result == BV_SUCCESS) {
        result = build_images(out);
    }
    if (result == BV_SUCCESS) {
        result = build_geometry(out);
    }
    if (result != BV_SUCCESS) {
        bvi_scene_data_free(out);
    }
    return result;
}
