/* Drawing a view of a scene into a target: camera, lights, per-draw program choice, material
 * uniforms and textures, opaque then blended draws. */
#include "util/clock.h"
#include "util/error.h"
#include "util/large_alloc.h"
#include "util/math3d.h"
#include "util/srgb.h"
#include "gpu/programs.h"
#include "camera.h"
#include "layer_uniforms_lightpath.h"
#include "layer_uniforms_coat.h"
#include "material_slots.h"
#include "view_lighting.h"
#include "scene_gpu.h"
#include "texture/texture_detail.h"
#include "target.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define DEFAULT_SHININESS 16.0f
#define DEFAULT_ERROR_SCALE_DEG 2.0f
#define PHONG_AMBIENT 0.06f
/* PBR without an environment: a uniform sky this bright, and a key light whose irradiance on a
 * surface facing it is pi, so that a white Lambertian surface there reflects 1. */
#define PBR_AMBIENT 0.25f
#define KEY_LIGHT_INTENSITY 3.14159265f

/* The key light when the view gives none: from the upper left, in front of the scene. */
static const float default_light_direction[3] = BV_DEFAULT_LIGHT_DIRECTION;
/* Clear colour (sRGB): a dark grey that neither black nor white objects vanish into. */
static const float default_background[3] = {0.21f, 0.22f, 0.25f};

typedef struct light_uniforms {
    int count;
    int type[BVI_MAX_LIGHTS];
    float position[BVI_MAX_LIGHTS][3], direction[BVI_MAX_LIGHTS][3], radiance[BVI_MAX_LIGHTS][3];
    float range[BVI_MAX_LIGHTS], cone[BVI_MAX_LIGHTS][2];
} light_uniforms;

typedef struct view_setup {
    const bv_view_desc *desc;
    bvi_detail_view detail; /* for desc->visible_texture_detail */
    bvi_view_matrices camera;
    float shininess, error_scale;
    light_uniforms lights; /* the file's (PBR) or the key light */
    bvi_view_lighting lighting;
    /* Drawing the opaque scene behind transmissive surfaces (transmission_pass.c), and the
     * levels of the texture it made for the draws after it. */
    bool transmission_source;
    float transmission_levels;
} view_setup;

static bv_result check_view(const bv_view_desc *desc, const bv_scene *scene)
{
    const bv_camera *camera = &desc->camera;
    if (!isfinite(camera->yaw_deg) || !isfinite(camera->pitch_deg) ||
        !(camera->distance >= 0.0f) || !isfinite(camera->distance) ||
        !isfinite(camera->center_offset[0]) || !isfinite(camera->center_offset[1]) ||
        !isfinite(camera->center_offset[2]) ||
        (camera->has_target && (!isfinite(camera->target[0]) || !isfinite(camera->target[1]) ||
                                !isfinite(camera->target[2])))) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "camera: yaw, pitch, centre offset and target must be finite and distance "
                        "finite and >= 0");
    }
    if (camera->fov_deg != 0.0f && !(camera->fov_deg > 0.0f && camera->fov_deg < 180.0f)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "camera field of view %g: must be in (0, 180)",
                        (double)camera->fov_deg);
    }
    if (camera->file_camera < 0 || (uint32_t)camera->file_camera > scene->data.camera_count) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: camera %d: the drawn scene has %u camera%s",
                        scene->name, camera->file_camera - 1, scene->data.camera_count,
                        scene->data.camera_count == 1 ? "" : "s");
    }
    if (!(desc->shininess >= 0.0f) || !isfinite(desc->shininess) ||
        !(desc->error_scale_deg >= 0.0f) || !isfinite(desc->error_scale_deg)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "shininess %g, error scale %g: must be finite and >= 0",
                        (double)desc->shininess, (double)desc->error_scale_deg);
    }
    if (!isfinite(desc->exposure_ev) || !(fabsf(desc->exposure_ev) <= 64.0f) ||
        (unsigned)desc->tone_map >= BV_TONE_MAP_COUNT) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "exposure %g EV (at most 64 either way) or tone "
                        "map %d", (double)desc->exposure_ev, (int)desc->tone_map);
    }
    if (!isfinite(desc->environment_intensity) || desc->environment_intensity < 0.0f ||
        !isfinite(desc->environment_rotation_deg) || (unsigned)desc->sky >= BV_SKY_COUNT) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "environment intensity %g (finite, >= 0), rotation "
                        "%g degrees (finite) or sky %d", (double)desc->environment_intensity,
                        (double)desc->environment_rotation_deg, (int)desc->sky);
    }
    if ((unsigned)desc->normal_format >= BV_NORMAL_FORMAT_COUNT ||
        (unsigned)desc->view >= BV_VIEW_COUNT ||
        (desc->shading != BV_SHADING_PBR && desc->shading != BV_SHADING_PHONG)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "unknown normal format %d, view %d or shading %d",
                        (int)desc->normal_format, (int)desc->view, (int)desc->shading);
    }
    for (int i = 0; i < 3; i++) {
        if (!isfinite(desc->light_direction[i]) ||
            (desc->custom_background && !(desc->background[i] >= 0.0f && desc->background[i] <= 1.0f))) {
            return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                            "light direction must be finite and background channels in [0, 1]");
        }
    }
    return BV_SUCCESS;
}

/* ---- lights ----------------------------------------------------------------------------------- */

static void add_key_light(const bv_view_desc *desc, light_uniforms *lights)
{
    const float *light = desc->light_direction;
    bool given = light[0] != 0.0f || light[1] != 0.0f || light[2] != 0.0f;
    int i = lights->count++;
    lights->type[i] = BVI_LIGHT_DIRECTIONAL;
    memcpy(lights->direction[i], given ? light : default_light_direction, sizeof lights->direction[i]);
    bvi_vec3_normalize(lights->direction[i]);
    float intensity = desc->shading == BV_SHADING_PBR ? KEY_LIGHT_INTENSITY : 1.0f;
    for (int c = 0; c < 3; c++) {
        lights->radiance[i][c] = intensity;
    }
}

/* KHR_lights_punctual: lights shine down their node's -Z; spot cones fall off smoothly between
 * the inner and outer angles (the extension's recommended formula). */
static void add_file_lights(const bvi_scene_data *data, light_uniforms *lights)
{
    for (uint32_t l = 0; l < data->light_count && lights->count < BVI_MAX_LIGHTS; l++) {
        const bvi_light *light = &data->lights[l];
        int i = lights->count++;
        lights->type[i] = (int)light->type;
        for (int axis = 0; axis < 3; axis++) {
            lights->position[i][axis] = light->world[12 + axis];
            lights->direction[i][axis] = light->world[8 + axis]; /* +Z: toward the light */
            lights->radiance[i][axis] = light->color[axis] * light->intensity;
        }
        bvi_vec3_normalize(lights->direction[i]);
        lights->range[i] = light->range;
        float cos_outer = cosf(light->outer_cone_angle), cos_inner = cosf(light->inner_cone_angle);
        float scale = 1.0f / fmaxf(1e-4f, cos_inner - cos_outer);
        lights->cone[i][0] = scale;
        lights->cone[i][1] = -cos_outer * scale;
    }
}

/* ---- per draw -------------------------------------------------------------------------------- */

/* Each slot's feature where its texture can be sampled: an image, a texture coordinate set the
 * primitive has, and (for the normal map) a tangent frame and a format that maps. */
static uint64_t texture_features(const bvi_material *material, const bvi_primitive *primitive,
                                 const bv_view_desc *desc, uint64_t features)
{
    bool has_uv[2] = {primitive->uv0 != NULL, primitive->uv1 != NULL};
    bool frame = (desc->derivative_tangents || primitive->tangents) && primitive->normals;
    int count = 0;
    const bvi_material_slot *slots = bvi_material_slots(&count);
    uint64_t sampled = 0;
    for (int s = 0; s < count; s++) {
        const bvi_texture_ref *ref = bvi_material_slot_ref(material, &slots[s]);
        bool usable = ref->image >= 0 && ref->texcoord >= 0 && ref->texcoord <= 1 &&
                      has_uv[ref->texcoord] && (features & slots[s].needs) == slots[s].needs;
        if (slots[s].normal_map) {
            usable = usable && frame && desc->normal_format != BV_NORMAL_FORMAT_NONE;
        }
        if (!usable) {
            continue;
        }
        sampled |= slots[s].feature;
        features |= ref->texcoord == 1 ? BVI_FEATURE_UV1 : 0;
        features |= ref->transform.present ? BVI_FEATURE_TEXTURE_TRANSFORM : 0;
    }
    /* The clearcoat's normal map is stored and framed as the base's (Toksvig is the base's). */
    if (sampled & (BVI_FEATURE_NORMAL_MAP | BVI_FEATURE_CLEARCOAT_NORMAL_MAP)) {
        sampled |= bvi_normal_format_feature(desc->normal_format);
        sampled |= desc->derivative_tangents ? BVI_FEATURE_DERIVATIVE_TBN : 0;
    }
    if (sampled & BVI_FEATURE_NORMAL_MAP) {
        sampled |= desc->toksvig ? BVI_FEATURE_TOKSVIG : 0;
    }
    return features | sampled;
}

static uint64_t draw_features(const bvi_material *material, const bvi_primitive *primitive,
                              const view_setup *setup)
{
    const bv_view_desc *desc = setup->desc;
    uint64_t features = (uint64_t)desc->view << BVI_FEATURE_VIEW_SHIFT;
    bool pbr = desc->shading == BV_SHADING_PBR;
    features |= pbr ? BVI_FEATURE_SHADING_PBR : 0;
    features |= pbr && desc->tone_map == BV_TONE_MAP_ACES ? BVI_FEATURE_TONE_MAP_ACES : 0;
    features |= pbr && desc->tone_map == BV_TONE_MAP_NONE ? BVI_FEATURE_TONE_MAP_NONE : 0;
    features |= pbr && desc->tone_map == BV_TONE_MAP_AGX ? BVI_FEATURE_TONE_MAP_AGX : 0;
    features |= pbr && desc->environment ? BVI_FEATURE_ENVIRONMENT : 0;
    features |= primitive->colors ? BVI_FEATURE_VERTEX_COLOR : 0;
    features |= material->alpha_mode == BVI_ALPHA_MASK ? BVI_FEATURE_ALPHA_MASK : 0;
    features |= material->alpha_mode == BVI_ALPHA_BLEND ? BVI_FEATURE_ALPHA_BLEND : 0;
    features |= material->unlit ? BVI_FEATURE_UNLIT : 0;
    features |= material->double_sided ? BVI_FEATURE_DOUBLE_SIDED : 0;
    /* The layers' own bits come first: a layer's textures are sampled only where it is drawn. */
    features |= bvi_lightpath_features(material, pbr, setup->transmission_source);
    features |= bvi_coat_features(material, desc);
    return texture_features(material, primitive, desc, features);
}

static GLint gl_wrap(bvi_wrap wrap)
{
    switch (wrap) {
    case BVI_WRAP_CLAMP_TO_EDGE: return GL_CLAMP_TO_EDGE;
    case BVI_WRAP_MIRRORED_REPEAT: return GL_MIRRORED_REPEAT;
    case BVI_WRAP_REPEAT: break;
    }
    return GL_REPEAT;
}

/* The sampler's filters where the file gives them (glTF's enums are OpenGL's), else trilinear. */
static void bind_sampled(GLuint texture, const bvi_texture_ref *ref, GLenum unit)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(ref->wrap_s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(ref->wrap_t));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    ref->min_filter ? ref->min_filter : GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, ref->mag_filter ? ref->mag_filter : GL_LINEAR);
}

/* What a draw binds textures for: its primitive as placed, in its view. */
typedef struct texture_use {
    bv_scene *scene;
    const bvi_draw *draw;
    const bvi_material *material;
    const view_setup *setup;
} texture_use;

/* The finest level of `ref`'s image that the draw can sample: 0 unless the view asks to skip. */
static int first_level_for(const texture_use *use, const bvi_texture_ref *ref)
{
    if (!use->setup->desc->visible_texture_detail) {
        return 0;
    }
    const bvi_scene_data *data = &use->scene->data;
    const bvi_image *image = &data->images[ref->image];
    const bvi_primitive *primitive = &data->primitives[use->draw->primitive];
    /* As draw_one culls: back faces of single-sided materials, the winding flipped by a
     * mirroring transform. */
    bool double_sided = use->material->double_sided;
    bool mirrored = bvi_mat4_determinant3(use->draw->world) < 0.0f;
    bvi_detail_faces faces = double_sided ? BVI_DETAIL_BOTH_FACES
                             : mirrored   ? BVI_DETAIL_CW_FACES
                                          : BVI_DETAIL_CCW_FACES;
    return bvi_texture_finest_level(primitive, use->draw->world, faces, &use->setup->detail, ref,
                                    image->width, image->height);
}

static bv_result bind_color_texture(const texture_use *use, const bvi_texture_ref *ref,
                                    bvi_color_space space, GLenum unit)
{
    GLuint texture = 0;
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_UPLOAD);
    bv_result result = bvi_scene_texture(use->scene, ref->image, space,
                                         first_level_for(use, ref), &texture);
    if (result == BV_SUCCESS) {
        bind_sampled(texture, ref, unit);
    }
    return result;
}

/* A normal map in the view's storage format; the base layer's (on BVI_UNIT_NORMAL) with its
 * Toksvig and error-view textures, a layer's (the clearcoat's) on its own unit alone. */
static bv_result bind_normal_texture(const texture_use *use, const bvi_texture_ref *ref, GLenum unit)
{
    const bv_view_desc *desc = use->setup->desc;
    bool base = unit == BVI_UNIT_NORMAL;
    bvi_normal_request request = {.format = desc->normal_format, .toksvig = base && desc->toksvig,
                                  .reference = base && desc->view == BV_VIEW_ERROR,
                                  .first_level = first_level_for(use, ref)};
    bvi_normal_textures textures;
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_UPLOAD);
    bv_result result = bvi_scene_normal_texture(use->scene, ref->image, &request, &textures);
    if (result == BV_SUCCESS) {
        bind_sampled(textures.normal, ref, unit);
        if (textures.toksvig) {
            bind_sampled(textures.toksvig, ref, BVI_UNIT_TOKSVIG);
        }
        if (textures.reference) {
            bind_sampled(textures.reference, ref, BVI_UNIT_REFERENCE_NORMAL);
        }
    }
    return result;
}

static bv_result bind_material_textures(const texture_use *use, const bvi_material *m,
                                        uint64_t features)
{
    int count = 0;
    const bvi_material_slot *slots = bvi_material_slots(&count);
    bv_result result = BV_SUCCESS;
    for (int s = 0; s < count && result == BV_SUCCESS; s++) {
        if (!(features & slots[s].feature)) {
            continue;
        }
        const bvi_texture_ref *ref = bvi_material_slot_ref(m, &slots[s]);
        result = slots[s].normal_map ? bind_normal_texture(use, ref, (GLenum)slots[s].unit)
                                     : bind_color_texture(use, ref, slots[s].space, (GLenum)slots[s].unit);
    }
    return result;
}

/* KHR_texture_transform as a 3x3 matrix (column-major): T(offset) * R(rotation) * S(scale),
 * the rotation counter-clockwise in UV space as the extension defines it. */
static void texture_transform_matrix(const bvi_texture_transform *t, float out[9])
{
    if (!t->present) {
        const float identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        memcpy(out, identity, sizeof identity);
        return;
    }
    float c = cosf(t->rotation), s = sinf(t->rotation);
    const float m[9] = {c * t->scale[0], -s * t->scale[0], 0.0f, s * t->scale[1], c * t->scale[1],
                        0.0f, t->offset[0], t->offset[1], 1.0f};
    memcpy(out, m, sizeof m);
}

static void set_material_uniforms(const bvi_program *p, const bvi_material *m)
{
    glUniform4fv(p->u_base_color, 1, m->base_color_factor);
    glUniform1f(p->u_metallic, m->metallic_factor);
    glUniform1f(p->u_roughness, m->roughness_factor);
    glUniform1f(p->u_normal_scale, m->normal_scale);
    glUniform1f(p->u_occlusion_strength, m->occlusion_strength);
    float emissive[3];
    for (int c = 0; c < 3; c++) {
        emissive[c] = m->emissive_factor[c] * m->emissive_strength;
    }
    glUniform3fv(p->u_emissive, 1, emissive);
    glUniform1f(p->u_alpha_cutoff, m->alpha_cutoff);
    bvi_coat_set_uniforms(p, m);
    int count = 0;
    const bvi_material_slot *slots = bvi_material_slots(&count);
    GLint sets[BVI_MAX_MATERIAL_SLOTS] = {0};
    float transforms[BVI_MAX_MATERIAL_SLOTS][9] = {{0}};
    int used = 0;
    for (int s = 0; s < count; s++) {
        const bvi_texture_ref *ref = bvi_material_slot_ref(m, &slots[s]);
        int slot = slots[s].slot;
        sets[slot] = ref->texcoord == 1 ? 1 : 0;
        texture_transform_matrix(&ref->transform, transforms[slot]);
        used = slot + 1 > used ? slot + 1 : used;
    }
    glUniform1iv(p->u_uv_set, used, sets);
    glUniformMatrix3fv(p->u_uv_transform, used, GL_FALSE, &transforms[0][0]);
    bvi_lightpath_set_uniforms(p, m);
}

static void set_view_uniforms(const bvi_program *p, const view_setup *setup)
{
    const light_uniforms *l = &setup->lights;
    bool pbr = setup->desc->shading == BV_SHADING_PBR;
    glUniformMatrix4fv(p->u_view_projection, 1, GL_FALSE, setup->camera.view_projection);
    glUniform3fv(p->u_eye_position, 1, setup->camera.eye);
    glUniform1f(p->u_shininess, setup->shininess);
    glUniform1f(p->u_ambient, pbr ? PBR_AMBIENT : PHONG_AMBIENT);
    glUniform1f(p->u_error_scale, setup->error_scale);
    glUniform1f(p->u_green_sign, setup->desc->flip_green ? -1.0f : 1.0f);
    glUniform1f(p->u_exposure, exp2f(setup->desc->exposure_ev));
    glUniform1i(p->u_light_count, l->count);
    glUniform1iv(p->u_light_type, l->count, l->type);
    glUniform3fv(p->u_light_position, l->count, &l->position[0][0]);
    glUniform3fv(p->u_light_direction, l->count, &l->direction[0][0]);
    glUniform3fv(p->u_light_radiance, l->count, &l->radiance[0][0]);
    glUniform1fv(p->u_light_range, l->count, l->range);
    glUniform2fv(p->u_light_cone, l->count, &l->cone[0][0]);
    if (p->features & BVI_FEATURE_ENVIRONMENT) {
        bvi_view_lighting_set_uniforms(p, &setup->lighting);
    }
    glUniform1f(p->u_transmission_levels, setup->transmission_levels);
}

/* Attributes a primitive lacks read these constants (generic attributes are not VAO state). */
static void set_missing_attributes(const bvi_primitive *primitive, bool ignore_tangents)
{
    if (ignore_tangents) {
        glDisableVertexAttribArray(BVI_ATTRIBUTE_TANGENT);
    }
    if (!primitive->tangents || ignore_tangents) {
        glVertexAttrib4f(BVI_ATTRIBUTE_TANGENT, 1.0f, 0.0f, 0.0f, 1.0f);
    }
    if (!primitive->uv0) {
        glVertexAttrib2f(BVI_ATTRIBUTE_UV0, 0.0f, 0.0f);
    }
    if (!primitive->uv1) {
        glVertexAttrib2f(BVI_ATTRIBUTE_UV1, 0.0f, 0.0f);
    }
    if (!primitive->colors) {
        glVertexAttrib4f(BVI_ATTRIBUTE_COLOR, 1.0f, 1.0f, 1.0f, 1.0f);
    }
    if (!primitive->normals) {
        glVertexAttrib3f(BVI_ATTRIBUTE_NORMAL, 0.0f, 0.0f, 1.0f);
    }
}

/* The draw's program, vertex array and textures, each made on first use and timed. */
static bv_result prepare_draw(bv_scene *scene, const bvi_draw *draw, const bvi_material *material,
                              const view_setup *setup, const bvi_program **program,
                              GLuint *vertex_array)
{
    const bvi_primitive *primitive = &scene->data.primitives[draw->primitive];
    uint64_t features = draw_features(material, primitive, setup) | bvi_scene_draw_deform_features(scene, draw);
    bv_render_stats *stats = &scene->gpu->render_stats;
    double started = bvi_now_ms();
    bv_result result = bvi_program_get(bvi_context_programs(scene->gpu->context), features, program);
    double programmed = bvi_now_ms();
    stats->program_ms += programmed - started;
    if (result == BV_SUCCESS) {
        result = bvi_scene_primitive_vertex_array(scene, draw->primitive, vertex_array);
    }
    double uploaded = bvi_now_ms();
    stats->geometry_upload_ms += uploaded - programmed;
    if (result == BV_SUCCESS) {
        texture_use use = {scene, draw, material, setup};
        result = bind_material_textures(&use, material, features);
    }
    /* Texture time less its CPU part is the upload; both are summed per draw. */
    stats->texture_upload_ms += bvi_now_ms() - uploaded;
    return result;
}

static bv_result draw_one(bv_scene *scene, const bvi_draw *draw, const view_setup *setup)
{
    const bvi_primitive *primitive = &scene->data.primitives[draw->primitive];
    bvi_material material = primitive->material >= 0 ? scene->data.materials[primitive->material]
                                                     : bvi_material_default();
    if (primitive->mode != BVI_MODE_TRIANGLES && !primitive->normals) {
        material.unlit = true; /* glTF 3.7.2.1 defines no normal for points and lines without NORMAL */
    }
    const bvi_program *program = NULL;
    GLuint vertex_array = 0;
    bv_result result = prepare_draw(scene, draw, &material, setup, &program, &vertex_array);
    if (result != BV_SUCCESS) {
        return result;
    }

    float normal_matrix[9];
    bvi_mat4_normal_matrix(draw->world, normal_matrix);
    glUseProgram(program->program);
    glUniformMatrix4fv(program->u_model, 1, GL_FALSE, draw->world);
    glUniformMatrix3fv(program->u_normal_matrix, 1, GL_FALSE, normal_matrix);
    set_view_uniforms(program, setup);
    set_material_uniforms(program, &material);

    /* A mirroring transform turns counter-clockwise front faces clockwise (glTF 3.7.4). */
    bool mirrored = bvi_mat4_determinant3(draw->world) < 0.0f;
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    if (material.double_sided) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
    }
    glBindVertexArray(vertex_array);
    bool ignore_tangents = setup->desc->ignore_tangents && primitive->tangents;
    set_missing_attributes(primitive, ignore_tangents);
    result = bvi_scene_bind_deform(scene, draw, program); /* skinning and morphing, if it does */
    if (result != BV_SUCCESS) {
        glBindVertexArray(0);
        return result;
    }
    /* Points and lines at OpenGL's default one-pixel size and width (glTF 3.7.2.1). */
    GLenum mode = primitive->mode == BVI_MODE_POINTS  ? GL_POINTS
                  : primitive->mode == BVI_MODE_LINES ? GL_LINES
                                                      : GL_TRIANGLES;
    glDrawElements(mode, (GLsizei)primitive->index_count, GL_UNSIGNED_INT, NULL);
    if (ignore_tangents) {
        glEnableVertexAttribArray(BVI_ATTRIBUTE_TANGENT); /* the VAO keeps its own state */
    }
    glBindVertexArray(0);
    return BV_SUCCESS;
}

/* ---- ordering --------------------------------------------------------------------------------- */

typedef struct blended_draw {
    uint32_t draw;
    float depth; /* view-space z of the bounds' centre: more negative is farther */
} blended_draw;

static int farther_first(const void *a, const void *b)
{
    float da = ((const blended_draw *)a)->depth, db = ((const blended_draw *)b)->depth;
    return (da > db) - (da < db);
}

static bool is_blended(const bv_scene *scene, const bvi_draw *draw)
{
    int material = scene->data.primitives[draw->primitive].material;
    return material >= 0 && scene->data.materials[material].alpha_mode == BVI_ALPHA_BLEND;
}

static bool is_transmissive(const bv_scene *scene, const bvi_draw *draw)
{
    int material = scene->data.primitives[draw->primitive].material;
    return material >= 0 && bvi_lightpath_transmissive(&scene->data.materials[material]);
}

/* Opaque and masked draws first, in file order; then the blended ones, back to front (glTF
 * 3.9.4 leaves the order to the viewer; this is the usual approximation). */
static bv_result draw_scene(bv_scene *scene, const view_setup *setup)
{
    const bvi_scene_data *data = &scene->data;
    bv_result result = BV_SUCCESS;
    uint32_t blended_count = 0;
    for (uint32_t i = 0; i < data->draw_count && result == BV_SUCCESS; i++) {
        if (is_blended(scene, &data->draws[i])) {
            blended_count++;
        } else if (!setup->transmission_source || !is_transmissive(scene, &data->draws[i])) {
            result = draw_one(scene, &data->draws[i], setup);
        }
    }
    /* The scene behind transmissive surfaces is its opaque part (the Sample Viewer's). */
    if (result != BV_SUCCESS || blended_count == 0 || setup->transmission_source) {
        return result;
    }
    blended_draw *order = malloc(blended_count * sizeof *order);
    if (!order) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "render: out of memory");
    }
    uint32_t n = 0;
    for (uint32_t i = 0; i < data->draw_count; i++) {
        const bvi_draw *draw = &data->draws[i];
        if (is_blended(scene, draw)) {
            const bvi_primitive *p = &data->primitives[draw->primitive];
            float center[3], world[3], view[3];
            for (int axis = 0; axis < 3; axis++) {
                center[axis] = 0.5f * (p->bounds_min[axis] + p->bounds_max[axis]);
            }
            bvi_mat4_transform_point(draw->world, center, world);
            bvi_mat4_transform_point(setup->camera.view, world, view);
            order[n++] = (blended_draw){i, view[2]};
        }
    }
    qsort(order, blended_count, sizeof *order, farther_first);
    glEnable(GL_BLEND);
    /* Colour "over" as usual; coverage accumulates as a + (1 - a) * below, so that alpha is the
     * scene's coverage for a transparent background (colour stays premultiplied by it). */
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    for (uint32_t i = 0; i < blended_count && result == BV_SUCCESS; i++) {
        result = draw_one(scene, &data->draws[order[i].draw], setup);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    free(order);
    return result;
}

bv_result bv_target_get_frame_time(const bv_target *target, double *out_ms)
{
    if (!target || !out_ms || target->last_frame_ms < 0.0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "frame time: no target, or nothing rendered yet");
    }
    *out_ms = target->last_frame_ms;
    return BV_SUCCESS;
}

bv_result bv_target_get_render_stats(const bv_target *target, bv_render_stats *out_stats)
{
    if (!target || !out_stats || target->last_frame_ms < 0.0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "render stats: no target, or nothing rendered yet");
    }
    *out_stats = target->last_stats;
    return BV_SUCCESS;
}

/* The camera, the lights and the defaults of a view. */
static void setup_view(const bv_target *target, const bv_scene *scene, const bv_view_desc *desc,
                       view_setup *setup)
{
    *setup = (view_setup){
        .desc = desc,
        .shininess = desc->shininess > 0.0f ? desc->shininess : DEFAULT_SHININESS,
        .error_scale = desc->error_scale_deg > 0.0f ? desc->error_scale_deg : DEFAULT_ERROR_SCALE_DEG,
    };
    float aspect = (float)target->width / (float)target->height;
    if (desc->camera.file_camera > 0) {
        bvi_camera_from_file(&scene->data.cameras[desc->camera.file_camera - 1], aspect,
                             &setup->camera);
    } else {
        bvi_camera_orbit(scene, &desc->camera, aspect, &setup->camera);
    }
    setup->detail = (bvi_detail_view){setup->camera.view_projection, target->width, target->height};
    /* The key light always leads (Blinn-Phong lights with light 0 only); PBR uses the file's
     * lights instead when it has any. */
    if (desc->shading == BV_SHADING_PBR && scene->data.light_count > 0) {
        add_file_lights(&scene->data, &setup->lights);
    } else if (!desc->no_key_light) {
        add_key_light(desc, &setup->lights);
    }
}

/* The background as linear RGBA (no coverage for a transparent one). */
static void clear_color(const bv_view_desc *desc, float out[4])
{
    const float *background = desc->custom_background ? desc->background : default_background;
    for (int c = 0; c < 3; c++) {
        out[c] = desc->transparent_background ? 0.0f : bvi_srgb_to_linear(background[c]);
    }
    out[3] = desc->transparent_background ? 0.0f : 1.0f;
}

static void clear_target(const bv_target *target, const bv_view_desc *desc)
{
    float clear[4];
    clear_color(desc, clear);
    glBindFramebuffer(GL_FRAMEBUFFER, target->draw_framebuffer);
    glViewport(0, 0, target->width, target->height);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS); /* the environment's rough levels are a few texels wide */
    glCullFace(GL_BACK);
    glClearColor(clear[0], clear[1], clear[2], clear[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* KHR_materials_transmission: when some drawn PBR material lets light through, the opaque scene
 * is drawn first into the transmission pass's texture for those surfaces to refract; other
 * scenes pay nothing. */
static bv_result draw_transmission_source(bv_target *target, bv_scene *scene, view_setup *setup)
{
    bool needed = false;
    for (uint32_t i = 0; i < scene->data.draw_count && !needed; i++) {
        needed = is_transmissive(scene, &scene->data.draws[i]);
    }
    if (!needed || setup->desc->shading != BV_SHADING_PBR || setup->desc->view != BV_VIEW_LIT) {
        return BV_SUCCESS;
    }
    float clear[4];
    clear_color(setup->desc, clear);
    bv_result result = bvi_transmission_pass_begin(&target->transmission, target->width, target->height, clear);
    if (result == BV_SUCCESS) {
        result = bvi_view_lighting_draw_sky(target->context, &setup->lighting, setup->desc,
                                            setup->camera.view_projection, true);
    }
    if (result == BV_SUCCESS) {
        setup->transmission_source = true;
        result = draw_scene(scene, setup);
        setup->transmission_source = false;
        bvi_transmission_pass_end(&target->transmission);
        setup->transmission_levels = bvi_transmission_pass_levels(&target->transmission);
    }
    return result;
}

/* The GPU's time of the draws, and the render's phases (the texture time less its CPU part is
 * the upload). */
static void record_times(bv_target *target, bv_render_stats *stats, double started)
{
    GLuint64 elapsed_ns = 0;
    glGetQueryObjectui64v(target->timer_query, GL_QUERY_RESULT, &elapsed_ns);
    target->last_frame_ms = (double)elapsed_ns / 1e6;
    stats->total_ms = bvi_now_ms() - started;
    stats->texture_upload_ms -= stats->texture_prepare_ms;
    stats->draw_ms = stats->total_ms - stats->texture_prepare_ms - stats->texture_upload_ms -
                     stats->geometry_upload_ms - stats->program_ms;
    target->last_stats = *stats;
}

bv_result bv_render(bv_target *target, bv_scene *scene, const bv_view_desc *desc)
{
    if (!target || !scene || !desc) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_render: NULL argument");
    }
    double started = bvi_now_ms();
    bvi_scene_gpu *gpu = NULL;
    bv_result result = check_view(desc, scene);
    if (result == BV_SUCCESS) {
        result = bvi_context_make_current(target->context);
    }
    if (result == BV_SUCCESS) {
        result = bvi_scene_gpu_begin(scene, target->context, &gpu);
    }
    if (result != BV_SUCCESS) {
        return result;
    }

    view_setup setup;
    setup_view(target, scene, desc, &setup);
    result = bvi_view_lighting_begin(target->context, desc, &setup.lighting);
    /* The scene behind transmissive surfaces first, into its own framebuffer (if any). */
    if (result == BV_SUCCESS) {
        result = draw_transmission_source(target, scene, &setup);
    }
    if (result == BV_SUCCESS) {
        clear_target(target, desc);
        result = bvi_view_lighting_draw_sky(target->context, &setup.lighting, desc,
                                            setup.camera.view_projection, false);
    }
    if (result != BV_SUCCESS) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return result;
    }
    if (!target->timer_query) {
        glGenQueries(1, &target->timer_query);
    }
    glBeginQuery(GL_TIME_ELAPSED, target->timer_query);
    result = draw_scene(scene, &setup);
    glEndQuery(GL_TIME_ELAPSED);
    glUseProgram(0);
    glFrontFace(GL_CCW);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    /* Waiting here makes the render's cost visible where it is spent, not in the read-back. */
    glFinish();
    bvi_large_trim(); /* the uploads are done: the blocks they freed go back */
    record_times(target, &gpu->render_stats, started);
    target->last_transparent = desc->transparent_background;
    GLenum error = glGetError();
    if (result == BV_SUCCESS && error != GL_NO_ERROR) {
        result = bvi_fail(BV_ERROR_GL, "rendering failed (GL error 0x%x)", error);
    }
    return result;
}
