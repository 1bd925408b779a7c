/* Drawing a view of a scene into a target: camera framing, per-draw program choice, uniforms. */
#include "error.h"
#include "math3d.h"
#include "programs.h"
#include "scene.h"
#include "target.h"

#include <math.h>

#define DEFAULT_FOV_DEG 45.0f
#define DEFAULT_SHININESS 16.0f
#define AMBIENT 0.06f
#define DEG_TO_RAD 0.017453292519943295f

/* The key light when the view gives none: from the upper left, in front of the scene. */
static const float default_light_direction[3] = {-0.45f, 0.55f, 0.70f};
/* Linear clear colour: a dark grey that neither black nor white objects vanish into. */
static const float background[3] = {0.035f, 0.04f, 0.05f};

typedef struct view_setup {
    float view_projection[16];
    float eye[3];
    float light_direction[3];
    float shininess;
    bv_normal_format normal_format;
    bool derivative_tangents;
    bool toksvig;
} view_setup;

static bv_result check_view(const bv_view_desc *desc)
{
    const bv_camera *camera = &desc->camera;
    if (!isfinite(camera->yaw_deg) || !isfinite(camera->pitch_deg) ||
        !(camera->distance >= 0.0f) || !isfinite(camera->distance)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "camera: yaw and pitch must be finite and distance finite and >= 0");
    }
    if (camera->fov_deg != 0.0f && !(camera->fov_deg > 0.0f && camera->fov_deg < 180.0f)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "camera field of view %g: must be in (0, 180)",
                        (double)camera->fov_deg);
    }
    if (!(desc->shininess >= 0.0f) || !isfinite(desc->shininess)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "shininess %g: must be finite and >= 0",
                        (double)desc->shininess);
    }
    if ((unsigned)desc->normal_format >= BV_NORMAL_FORMAT_COUNT) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "unknown normal format %d",
                        (int)desc->normal_format);
    }
    for (int i = 0; i < 3; i++) {
        if (!isfinite(desc->light_direction[i])) {
            return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "light direction must be finite");
        }
    }
    return BV_SUCCESS;
}

/* The distance at which every corner of the bounds lies inside the frustum, seen along `toward`
 * (unit, from the centre toward the eye): a corner at depth z toward the eye and lateral x, y
 * needs distance >= z + max(|x| / tan(half_fov_x), |y| / tan(half_fov_y)). */
static float framing_distance(const bv_scene_info *info, const float center[3],
                              const float toward[3], float tan_half_x, float tan_half_y)
{
    float right[3], up[3];
    bvi_vec3_cross((const float[3]){0.0f, 1.0f, 0.0f}, toward, right);
    bvi_vec3_normalize(right);
    bvi_vec3_cross(toward, right, up);
    float distance = 0.0f;
    for (int corner = 0; corner < 8; corner++) {
        float d[3];
        for (int axis = 0; axis < 3; axis++) {
            d[axis] = ((corner >> axis & 1) ? info->bounds_max[axis] : info->bounds_min[axis]) -
                      center[axis];
        }
        float needed = bvi_vec3_dot(d, toward) + fmaxf(fabsf(bvi_vec3_dot(d, right)) / tan_half_x,
                                                       fabsf(bvi_vec3_dot(d, up)) / tan_half_y);
        distance = fmaxf(distance, needed);
    }
    return distance * 1.06f; /* a small margin, so that nothing touches the edge */
}

/* An orbit camera about the centre of the drawn scene's bounds. */
static void setup_camera(const bv_scene *scene, const bv_camera *camera, float aspect,
                         view_setup *setup)
{
    bv_scene_info info;
    bv_scene_get_info(scene, &info);
    float center[3], radius_sq = 0.0f;
    for (int axis = 0; axis < 3; axis++) {
        center[axis] = 0.5f * (info.bounds_min[axis] + info.bounds_max[axis]);
        float half = 0.5f * (info.bounds_max[axis] - info.bounds_min[axis]);
        radius_sq += half * half;
    }
    float radius = radius_sq > 0.0f ? sqrtf(radius_sq) : 1.0f;
    float fov = (camera->fov_deg > 0.0f ? camera->fov_deg : DEFAULT_FOV_DEG) * DEG_TO_RAD;
    float tan_half_y = tanf(fov * 0.5f), tan_half_x = tan_half_y * aspect;

    /* Just short of the poles, where "up" would be undefined. */
    float pitch = fmaxf(-89.5f, fminf(89.5f, camera->pitch_deg)) * DEG_TO_RAD;
    float yaw = camera->yaw_deg * DEG_TO_RAD;
    float toward[3] = {cosf(pitch) * sinf(yaw), sinf(pitch), cosf(pitch) * cosf(yaw)};
    float distance = camera->distance > 0.0f
                         ? camera->distance
                         : framing_distance(&info, center, toward, tan_half_x, tan_half_y);
    if (!(distance > 0.0f)) {
        distance = 1.0f; /* an empty or point-like scene */
    }
    for (int axis = 0; axis < 3; axis++) {
        setup->eye[axis] = center[axis] + distance * toward[axis];
    }
    float near_z = fmaxf(distance - 1.5f * radius, distance * 1e-3f);
    float far_z = distance + 1.5f * radius;
    float view[16], projection[16];
    bvi_mat4_look_at(setup->eye, center, (const float[3]){0.0f, 1.0f, 0.0f}, view);
    bvi_mat4_perspective(fov, aspect, near_z, far_z, projection);
    bvi_mat4_multiply(projection, view, setup->view_projection);
}

static uint32_t draw_features(const bvi_material *material, const bvi_primitive *primitive,
                              const view_setup *setup)
{
    uint32_t features = 0;
    bool frame = setup->derivative_tangents || primitive->tangents;
    if (material->normal_texture.image >= 0 && frame && primitive->normals && primitive->uv0 &&
        setup->normal_format != BV_NORMAL_FORMAT_NONE) {
        features |= BVI_FEATURE_NORMAL_MAP | bvi_normal_format_feature(setup->normal_format);
        features |= setup->derivative_tangents ? BVI_FEATURE_DERIVATIVE_TBN : 0;
        features |= setup->toksvig ? BVI_FEATURE_TOKSVIG : 0;
    }
    if (material->base_color_texture.image >= 0 && primitive->uv0) {
        features |= BVI_FEATURE_BASE_COLOR_TEXTURE;
    }
    return features;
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

static void bind_sampled(GLuint texture, const bvi_texture_ref *ref, GLenum unit)
{
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(ref->wrap_s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(ref->wrap_t));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

static bv_result bind_color_texture(bv_scene *scene, const bvi_texture_ref *ref,
                                    bvi_color_space space, GLenum unit)
{
    GLuint texture = 0;
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_UPLOAD);
    bv_result result = bvi_scene_texture(scene, ref->image, space, &texture);
    if (result == BV_SUCCESS) {
        bind_sampled(texture, ref, unit);
    }
    return result;
}

static bv_result bind_normal_texture(bv_scene *scene, const bvi_texture_ref *ref,
                                     const view_setup *setup)
{
    GLuint normal = 0, toksvig = 0;
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_UPLOAD);
    bv_result result = bvi_scene_normal_texture(scene, ref->image, setup->normal_format,
                                                setup->toksvig, &normal, &toksvig);
    if (result == BV_SUCCESS) {
        bind_sampled(normal, ref, BVI_UNIT_NORMAL);
        if (toksvig) {
            bind_sampled(toksvig, ref, BVI_UNIT_TOKSVIG);
        }
    }
    return result;
}

static bv_result draw_one(bv_scene *scene, const bvi_draw *draw, const view_setup *setup)
{
    const bvi_primitive *primitive = &scene->data.primitives[draw->primitive];
    bvi_material material = primitive->material >= 0 ? scene->data.materials[primitive->material]
                                                     : bvi_material_default();
    uint32_t features = draw_features(&material, primitive, setup);
    const bvi_program *program = NULL;
    GLuint vertex_array = 0;
    bv_result result = bvi_program_get(scene->context, features, &program);
    if (result == BV_SUCCESS) {
        result = bvi_scene_primitive_vertex_array(scene, draw->primitive, &vertex_array);
    }
    if (result == BV_SUCCESS && (features & BVI_FEATURE_NORMAL_MAP)) {
        result = bind_normal_texture(scene, &material.normal_texture, setup);
    }
    if (result == BV_SUCCESS && (features & BVI_FEATURE_BASE_COLOR_TEXTURE)) {
        result = bind_color_texture(scene, &material.base_color_texture, BVI_SRGB, BVI_UNIT_BASE_COLOR);
    }
    if (result != BV_SUCCESS) {
        return result;
    }

    float normal_matrix[9];
    bvi_mat4_normal_matrix(draw->world, normal_matrix);
    glUseProgram(program->program);
    glUniformMatrix4fv(program->u_model, 1, GL_FALSE, draw->world);
    glUniformMatrix3fv(program->u_normal_matrix, 1, GL_FALSE, normal_matrix);
    glUniformMatrix4fv(program->u_view_projection, 1, GL_FALSE, setup->view_projection);
    glUniform3fv(program->u_light_direction, 1, setup->light_direction);
    glUniform3fv(program->u_eye_position, 1, setup->eye);
    glUniform3f(program->u_light_color, 1.0f, 1.0f, 1.0f);
    glUniform4fv(program->u_base_color, 1, material.base_color_factor);
    glUniform1f(program->u_normal_scale, material.normal_scale);
    glUniform1f(program->u_shininess, setup->shininess);
    glUniform1f(program->u_ambient, AMBIENT);

    glBindVertexArray(vertex_array);
    /* Attributes a primitive lacks read these constants (generic attributes are not VAO state). */
    if (!primitive->tangents) {
        glVertexAttrib4f(BVI_ATTRIBUTE_TANGENT, 1.0f, 0.0f, 0.0f, 1.0f);
    }
    if (!primitive->uv0) {
        glVertexAttrib2f(BVI_ATTRIBUTE_UV0, 0.0f, 0.0f);
    }
    if (!primitive->normals) {
        glVertexAttrib3f(BVI_ATTRIBUTE_NORMAL, 0.0f, 0.0f, 1.0f);
    }
    glDrawElements(GL_TRIANGLES, (GLsizei)primitive->index_count, GL_UNSIGNED_INT, NULL);
    glBindVertexArray(0);
    return BV_SUCCESS;
}

bv_result bv_render(bv_target *target, bv_scene *scene, const bv_view_desc *desc)
{
    if (!target || !scene || !desc) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_render: NULL argument");
    }
    bv_result result = check_view(desc);
    if (result == BV_SUCCESS) {
        result = bvi_context_make_current(target->context);
    }
    if (result == BV_SUCCESS) {
        result = bvi_scene_bind_context(scene, target->context);
    }
    if (result != BV_SUCCESS) {
        return result;
    }

    view_setup setup = {
        .shininess = desc->shininess > 0.0f ? desc->shininess : DEFAULT_SHININESS,
        .normal_format = desc->normal_format,
        .derivative_tangents = desc->derivative_tangents,
        .toksvig = desc->toksvig,
    };
    setup_camera(scene, &desc->camera, (float)target->width / (float)target->height, &setup);
    const float *light = desc->light_direction;
    bool default_light = light[0] == 0.0f && light[1] == 0.0f && light[2] == 0.0f;
    for (int axis = 0; axis < 3; axis++) {
        setup.light_direction[axis] = default_light ? default_light_direction[axis] : light[axis];
    }
    bvi_vec3_normalize(setup.light_direction);

    glBindFramebuffer(GL_FRAMEBUFFER, target->draw_framebuffer);
    glViewport(0, 0, target->width, target->height);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glClearColor(background[0], background[1], background[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (uint32_t i = 0; i < scene->data.draw_count && result == BV_SUCCESS; i++) {
        result = draw_one(scene, &scene->data.draws[i], &setup);
    }
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    /* Waiting here makes the render's cost visible where it is spent, not in the read-back. */
    glFinish();
    GLenum error = glGetError();
    if (result == BV_SUCCESS && error != GL_NO_ERROR) {
        result = bvi_fail(BV_ERROR_GL, "rendering failed (GL error 0x%x)", error);
    }
    return result;
}
