#include "scene.h"

#include "util/clock.h"
#include "util/error.h"
#include "flat_normals.h"
#include "glue.h"
#include "image/image_codec.h"
#include "util/large_alloc.h"
#include "util/math3d.h"
#include "sample_scene.h"
#include "pose/pose.h"
#include "scene_load.h"
#include "tangents/tangents.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEFAULT_MAX_BUFFER_BYTES (1ull << 30)
#define DEFAULT_MAX_IMAGE_SIDE 16384u

bv_result bvi_scene_data_load(const bv_scene_desc *desc, bvi_scene_data *data,
                              bv_load_report *report, bvi_gltf_facts *facts)
{
    if (!desc->path) {
        return bvi_sample_scene_build(data);
    }
    bvi_load_options options = {
        .path = desc->path,
        .scene = desc->override_scene ? desc->scene : -1,
        .allow_outside_uris = desc->allow_outside_uris,
        .max_buffer_bytes = desc->max_buffer_bytes ? desc->max_buffer_bytes : DEFAULT_MAX_BUFFER_BYTES,
        .max_image_side = desc->max_image_side ? desc->max_image_side : DEFAULT_MAX_IMAGE_SIDE,
        .log = desc->log,
        .log_user_data = desc->log_user_data,
        .facts = facts,
        .normal_map_pixels_only = facts != NULL,
        .keep_encoded_images = desc->drop_decoded_images,
        .variant = desc->variant,
    };
    if (desc->override_scene && desc->scene < 0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: scene %d does not exist", desc->path,
                        desc->scene);
    }
    return bvi_glue_load_gltf(&options, data, report);
}

/* Supplied tangents as they are, except that quantized ones (KHR_mesh_quantization's normalized
 * bytes and shorts) are renormalized: their xyz is unit only to within the quantization step.
 * Float tangents from authoring tools are unit to within 1e-6 and left alone; w becomes exactly
 * +1 or -1 either way. */
static void renormalize_tangents(bvi_scene_data *data)
{
    for (uint32_t i = 0; i < data->primitive_count; i++) {
        bvi_primitive *p = &data->primitives[i];
        for (uint32_t v = 0; p->tangents && v < p->vertex_count; v++) {
            float *t = &p->tangents[4 * v];
            float length = sqrtf(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
            if (length > 0.0f && fabsf(length - 1.0f) > 1e-4f) {
                t[0] /= length, t[1] /= length, t[2] /= length;
            }
            t[3] = t[3] < 0.0f ? -1.0f : 1.0f;
        }
    }
}

/* Flat normals where a primitive has none (the spec's MUST). */
static bv_result add_missing_normals(bvi_scene_data *data)
{
    for (uint32_t i = 0; i < data->primitive_count; i++) {
        /* Points and lines have no faces to take a normal from: drawn unlit (render.c). */
        if (!data->primitives[i].normals && data->primitives[i].mode == BVI_MODE_TRIANGLES) {
            bv_result result = bvi_flat_normals_generate(&data->primitives[i]);
            if (result != BV_SUCCESS) {
                return result;
            }
        }
    }
    return BV_SUCCESS;
}

/* The normal map whose texture coordinates the tangents follow: the base layer's, else the
 * clearcoat's (KHR_materials_clearcoat: the same tangent frame), NULL for neither. */
static const bvi_texture_ref *normal_map_of(const bvi_material *material)
{
    if (material->normal_texture.image >= 0) {
        return &material->normal_texture;
    }
    return material->clearcoat_normal_texture.image >= 0 ? &material->clearcoat_normal_texture : NULL;
}

/* Tangents for normal-mapped primitives that have none (only those: others never need them),
 * or for all normal-mapped ones when `replace_supplied`. */
static bv_result add_missing_tangents(bvi_scene_data *data, bool replace_supplied,
                                      bv_load_report *report)
{
    double started = bvi_now_ms();
    for (uint32_t i = 0; i < data->primitive_count; i++) {
        bvi_primitive *primitive = &data->primitives[i];
        const bvi_texture_ref *ref = primitive->material >= 0 ? normal_map_of(&data->materials[primitive->material])
                                                              : NULL;
        if (!ref || primitive->mode != BVI_MODE_TRIANGLES) {
            continue;
        }
        if (primitive->tangents && !replace_supplied) {
            continue;
        }
        free(primitive->tangents);
        primitive->tangents = NULL;
        bool owned = false;
        float *uvs = bvi_tangent_uvs(primitive, ref, &owned);
        bvi_tangent_stats stats;
        bv_result result = bvi_tangents_generate(primitive, uvs, &stats);
        if (owned) {
            free(uvs);
        }
        if (result != BV_SUCCESS) {
            return result;
        }
        report->tangent_primitives++;
        report->tangent_fallback_corners += stats.fallback_corners;
    }
    report->tangents_ms = bvi_now_ms() - started;
    return BV_SUCCESS;
}

bv_result bv_scene_create(const bv_scene_desc *desc, bv_scene **out_scene)
{
    if (!desc || !out_scene) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_scene_create: NULL argument");
    }
    *out_scene = NULL;
    bv_scene *scene = calloc(1, sizeof *scene);
    if (!scene) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "bv_scene_create: out of memory");
    }
    scene->name = strdup(desc->path ? desc->path : "the built-in sample");
    if (!scene->name) {
        free(scene);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "bv_scene_create: out of memory");
    }
    scene->drop_decoded_images = desc->drop_decoded_images;
    scene->max_image_side = desc->max_image_side ? desc->max_image_side : DEFAULT_MAX_IMAGE_SIDE;
    bv_result result = bvi_scene_data_load(desc, &scene->data, &scene->load_report, NULL);
    if (result == BV_SUCCESS) {
        renormalize_tangents(&scene->data);
        result = add_missing_normals(&scene->data);
    }
    if (result == BV_SUCCESS) {
        result = add_missing_tangents(&scene->data, desc->generate_tangents, &scene->load_report);
    }
    scene->log = (bvi_log_sink){desc->log, desc->log_user_data};
    if (result == BV_SUCCESS && bvi_scene_data_poseable(&scene->data)) {
        result = bvi_scene_data_pose(&scene->data, scene->name, NULL, &scene->log); /* as authored */
    }
    if (result != BV_SUCCESS) {
        bv_scene_destroy(scene);
        return result;
    }
    *out_scene = scene;
    return BV_SUCCESS;
}

void bv_scene_destroy(bv_scene *scene)
{
    if (!scene) {
        return;
    }
    if (scene->gpu) {
        scene->release_gpu(scene->gpu);
    }
    bvi_scene_data_free(&scene->data);
    free(scene->name);
    free(scene);
}

bv_result bvi_scene_image_pixels(bv_scene *scene, int index, const bvi_image **out_image)
{
    bvi_image *image = &scene->data.images[index];
    if (!image->pixels && image->encoded) {
        bv_result result = bvi_image_decode_again(image, scene->max_image_side, &image->pixels);
        if (result != BV_SUCCESS) {
            return result;
        }
    }
    if (!image->pixels) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "image %d: its pixels were not decoded", index);
    }
    *out_image = image;
    return BV_SUCCESS;
}

void bvi_scene_image_uploaded(bv_scene *scene, int index)
{
    bvi_image *image = &scene->data.images[index];
    if (scene->drop_decoded_images && image->encoded) {
        bvi_large_free(image->pixels);
        image->pixels = NULL;
    }
}

static void extend_bounds(const bvi_draw *draw, const bvi_primitive *primitive, float min[3],
                          float max[3])
{
    for (int corner = 0; corner < 8; corner++) {
        float local[3], world[3];
        for (int axis = 0; axis < 3; axis++) {
            local[axis] = (corner >> axis & 1) ? primitive->bounds_max[axis]
                                               : primitive->bounds_min[axis];
        }
        bvi_mat4_transform_point(draw->world, local, world);
        for (int axis = 0; axis < 3; axis++) {
            if (world[axis] < min[axis]) min[axis] = world[axis];
            if (world[axis] > max[axis]) max[axis] = world[axis];
        }
    }
}

static void add_animation_info(const bvi_scene_data *data, bv_scene_info *info)
{
    info->animation_count = data->animation_count;
    info->skin_count = data->skin_count;
    for (uint32_t i = 0; i < data->primitive_count; i++) {
        info->morphed_primitive_count += data->primitives[i].target_count > 0;
    }
    for (uint32_t a = 0; a < data->animation_count; a++) {
        const bvi_animation *animation = &data->animations[a];
        if (a == 0 || animation->start < info->animation_start) info->animation_start = animation->start;
        if (a == 0 || animation->end > info->animation_end) info->animation_end = animation->end;
    }
}

void bv_scene_get_info(const bv_scene *scene, bv_scene_info *out_info)
{
    const bvi_scene_data *data = &scene->data;
    bv_scene_info info = {
        .draw_count = data->draw_count,
        .primitive_count = data->primitive_count,
        .material_count = data->material_count,
        .image_count = data->image_count,
        .camera_count = data->camera_count,
        .light_count = data->light_count,
        .load = scene->load_report,
        .bounds_min = {FLT_MAX, FLT_MAX, FLT_MAX},
        .bounds_max = {-FLT_MAX, -FLT_MAX, -FLT_MAX},
    };
    for (uint32_t i = 0; i < data->draw_count; i++) {
        const bvi_primitive *primitive = &data->primitives[data->draws[i].primitive];
        info.triangle_count += primitive->mode == BVI_MODE_TRIANGLES ? primitive->index_count / 3 : 0;
        extend_bounds(&data->draws[i], primitive, info.bounds_min, info.bounds_max);
    }
    if (data->draw_count == 0) {
        for (int axis = 0; axis < 3; axis++) {
            info.bounds_min[axis] = info.bounds_max[axis] = 0.0f;
        }
    }
    add_animation_info(data, &info);
    *out_info = info;
}

bv_result bv_scene_pose(bv_scene *scene, const bv_pose_desc *desc)
{
    if (!scene) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_scene_pose: NULL scene");
    }
    return bvi_scene_data_pose(&scene->data, scene->name, desc, &scene->log);
}

bv_result bv_scene_write_glb(const bv_scene *scene, const char *path, const bv_export_desc *desc)
{
    if (!scene || !path) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_scene_write_glb: NULL argument");
    }
    /* Posed on the GPU, the vertices are still at rest: move them here first. The scene stays
     * the same scene, only its vertices catch up, hence the cast. */
    bv_result posed = bvi_scene_data_deform_vertices((bvi_scene_data *)&scene->data);
    if (posed != BV_SUCCESS) {
        return posed;
    }
    bv_export_desc defaults = {0};
    bool generated = (desc ? desc : &defaults)->generated_tangents;
    const bvi_scene_data *data = &scene->data;
    bool dropped = false;
    for (uint32_t i = 0; i < data->image_count; i++) {
        dropped = dropped || (!data->images[i].pixels && data->images[i].encoded);
    }
    if (!dropped) {
        return bvi_glue_write_glb(data, generated, path);
    }
    /* Images dropped after an upload (drop_decoded_images) are decoded again for the file, into
     * a copy of the image list: the scene stays as it was. */
    bvi_scene_data copy = *data;
    copy.images = calloc(data->image_count, sizeof *copy.images);
    if (!copy.images) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", path);
    }
    bv_result result = BV_SUCCESS;
    for (uint32_t i = 0; i < data->image_count && result == BV_SUCCESS; i++) {
        const bvi_image *image = &data->images[i];
        copy.images[i] = *image;
        if (!image->pixels && image->encoded) {
            result = bvi_image_decode_again(image, scene->max_image_side, &copy.images[i].pixels);
        }
    }
    if (result == BV_SUCCESS) {
        result = bvi_glue_write_glb(&copy, generated, path);
    }
    for (uint32_t i = 0; i < data->image_count; i++) {
        if (copy.images[i].pixels != data->images[i].pixels) {
            bvi_large_free(copy.images[i].pixels);
        }
    }
    free(copy.images);
    return result;
}
