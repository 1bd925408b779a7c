#include "scene_data.h"

#include "util/error.h"
#include "util/large_alloc.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void bvi_primitive_free(bvi_primitive *primitive)
{
    free(primitive->positions);
    free(primitive->normals);
    free(primitive->tangents);
    free(primitive->uv0);
    free(primitive->uv1);
    free(primitive->colors);
    free(primitive->indices);
    free(primitive->joints);
    free(primitive->weights);
    for (uint32_t t = 0; t < primitive->target_count && primitive->targets; t++) {
        free(primitive->targets[t].positions);
        free(primitive->targets[t].normals);
        free(primitive->targets[t].tangents);
    }
    free(primitive->targets);
    free(primitive->rest_positions);
    free(primitive->rest_normals);
    free(primitive->rest_tangents);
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
    for (uint32_t i = 0; i < data->draw_count; i++) {
        free(data->draws[i].joint_matrices);
        free(data->draws[i].morph_weights);
    }
    free(data->draws);
    free(data->cameras);
    free(data->lights);
    bvi_scene_data_free_animation(data);
    *data = (bvi_scene_data){0};
}

void bvi_scene_data_free_animation(bvi_scene_data *data)
{
    for (uint32_t i = 0; i < data->node_count; i++) {
        free(data->nodes[i].weights);
    }
    for (uint32_t i = 0; i < data->skin_count; i++) {
        free(data->skins[i].joints);
        free(data->skins[i].inverse_bind);
    }
    for (uint32_t i = 0; i < data->animation_count; i++) {
        bvi_animation *a = &data->animations[i];
        for (uint32_t s = 0; s < a->sampler_count && a->samplers; s++) {
            free(a->samplers[s].times);
            free(a->samplers[s].values);
        }
        free(a->samplers);
        free(a->channels);
        free(a->name);
    }
    free(data->nodes);
    free(data->skins);
    free(data->animations);
    data->nodes = NULL;
    data->skins = NULL;
    data->animations = NULL;
    data->node_count = data->skin_count = data->animation_count = 0;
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

/* `components` elements of `size` bytes per vertex, gathered by source_of; NULL in, NULL out. */
static bool gather(void **array, size_t element, const uint32_t *source_of, uint32_t count)
{
    if (!*array) {
        return true;
    }
    unsigned char *out = malloc((size_t)count * element + 1);
    if (!out) {
        return false;
    }
    for (uint32_t i = 0; i < count; i++) {
        memcpy(&out[(size_t)i * element], (unsigned char *)*array + (size_t)source_of[i] * element, element);
    }
    free(*array);
    *array = out;
    return true;
}

bv_result bvi_primitive_reindex_deform(bvi_primitive *p, const uint32_t *source_of, uint32_t count)
{
    bool ok = gather((void **)&p->joints, p->influence_count * sizeof(uint16_t), source_of, count) &&
              gather((void **)&p->weights, p->influence_count * sizeof(float), source_of, count);
    for (uint32_t t = 0; ok && t < p->target_count; t++) {
        ok = gather((void **)&p->targets[t].positions, 3 * sizeof(float), source_of, count) &&
             gather((void **)&p->targets[t].normals, 3 * sizeof(float), source_of, count) &&
             gather((void **)&p->targets[t].tangents, 3 * sizeof(float), source_of, count);
    }
    return ok ? BV_SUCCESS : bvi_fail(BV_ERROR_OUT_OF_MEMORY, "out of memory");
}
