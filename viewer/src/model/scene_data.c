#include "scene_data.h"

#include "util/error.h"
#include "util/large_alloc.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

void bvi_primitive_free(bvi_primitive *primitive)
{
    free(primitive->positions);
    free(primitive->normals);
    free(primitive->tangents);
    free(primitive->uv0);
    free(primitive->uv1);
    free(primitive->colors);
    free(primitive->indices);
    *primitive = (bvi_primitive){0};
}

void bvi_scene_data_free(bvi_scene_data *data)
{
    if (!data) {
        return;
    }
    for (uint32_t i = 0; i < data->primitive_count; i++) {
        bvi_primitive_free(&data->primitives[i]);
    }
    for (uint32_t i = 0; i < data->image_count; i++) {
        bvi_image_release(&data->images[i]);
    }
    free(data->primitives);
    free(data->materials);
    free(data->images);
    free(data->draws);
    free(data->cameras);
    free(data->lights);
    *data = (bvi_scene_data){0};
}

void bvi_image_release(bvi_image *image)
{
    bvi_large_free(image->pixels);
    bvi_large_free(image->encoded);
    free(image->name);
    image->pixels = image->encoded = NULL;
    image->name = NULL;
}

void bvi_primitive_compute_bounds(bvi_primitive *primitive)
{
    for (int axis = 0; axis < 3; axis++) {
        primitive->bounds_min[axis] = FLT_MAX;
        primitive->bounds_max[axis] = -FLT_MAX;
    }
    for (uint32_t v = 0; v < primitive->vertex_count; v++) {
        for (int axis = 0; axis < 3; axis++) {
            float value = primitive->positions[3 * v + axis];
            if (value < primitive->bounds_min[axis]) primitive->bounds_min[axis] = value;
            if (value > primitive->bounds_max[axis]) primitive->bounds_max[axis] = value;
        }
    }
}

bvi_material bvi_material_default(void)
{
    return (bvi_material){
        .base_color_factor = {1.0f, 1.0f, 1.0f, 1.0f},
        .base_color_texture = {.image = -1},
        .metallic_factor = 1.0f,
        .roughness_factor = 1.0f,
        .metallic_roughness_texture = {.image = -1},
        .normal_texture = {.image = -1},
        .normal_scale = 1.0f,
        .occlusion_texture = {.image = -1},
        .occlusion_strength = 1.0f,
        .emissive_texture = {.image = -1},
        .emissive_strength = 1.0f,
        .alpha_cutoff = 0.5f,
        /* The light-path layers' defaults (their extensions' READMEs). */
        .transmission_texture = {.image = -1},
        .thickness_texture = {.image = -1},
        .attenuation_distance = INFINITY,
        .attenuation_color = {1.0f, 1.0f, 1.0f},
        .iridescence_texture = {.image = -1},
        .iridescence_ior = 1.3f,
        .iridescence_thickness_min = 100.0f,
        .iridescence_thickness_max = 400.0f,
        .iridescence_thickness_texture = {.image = -1},
        .anisotropy_texture = {.image = -1},
        /* The coat layers' spec defaults: each extension's README, "Extending Materials". */
        .ior = 1.5f,
        .specular_factor = 1.0f,
        .specular_texture = {.image = -1},
        .specular_color_factor = {1.0f, 1.0f, 1.0f},
        .specular_color_texture = {.image = -1},
        .clearcoat_texture = {.image = -1},
        .clearcoat_roughness_texture = {.image = -1},
        .clearcoat_normal_texture = {.image = -1},
        .clearcoat_normal_scale = 1.0f,
        .sheen_color_texture = {.image = -1},
        .sheen_roughness_texture = {.image = -1},
    };
}
