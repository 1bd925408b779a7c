/* Where the view is seen from: the orbit about the drawn scene's bounds (framed so that every
 * corner is inside the frustum), or a camera of the file. */
#include "camera.h"

#include "util/math3d.h"

#include <math.h>

#define DEG_TO_RAD 0.017453292519943295f

/* The orbit's axes about its centre, and the drawn scene's bounds (read once per view: each read
 * is a pass over every draw). */
typedef struct orbit_frame {
    float center[3], toward[3], right[3], up[3];
    float radius;
    float bounds_min[3], bounds_max[3];
} orbit_frame;

static float vertical_fov(const bv_camera *camera)
{
    return (camera->fov_deg > 0.0f ? camera->fov_deg : BV_DEFAULT_FOV_DEG) * DEG_TO_RAD;
}

static orbit_frame orbit_about_bounds(const bv_scene *scene, const bv_camera *camera)
{
    bv_scene_info info;
    bv_scene_get_info(scene, &info);
    orbit_frame o;
    float radius_sq = 0.0f;
    float offset_sq = 0.0f;
    for (int axis = 0; axis < 3; axis++) {
        o.bounds_min[axis] = info.bounds_min[axis];
        o.bounds_max[axis] = info.bounds_max[axis];
        o.center[axis] = 0.5f * (info.bounds_min[axis] + info.bounds_max[axis]);
        float half = 0.5f * (info.bounds_max[axis] - info.bounds_min[axis]);
        radius_sq += half * half;
        offset_sq += camera->center_offset[axis] * camera->center_offset[axis];
    }
    o.radius = radius_sq > 0.0f ? sqrtf(radius_sq) : 1.0f;
    /* A moved centre (a pan, or a target): the bounds still lie within `radius` of the bounds'
     * centre, so within radius + |shift| of the new one (the clip planes need that). */
    if (camera->has_target) {
        float shift_sq = 0.0f;
        for (int axis = 0; axis < 3; axis++) {
            float center = camera->target[axis] + camera->center_offset[axis];
            shift_sq += (center - o.center[axis]) * (center - o.center[axis]);
            o.center[axis] = center;
        }
        o.radius += sqrtf(shift_sq);
    } else {
        o.radius += sqrtf(offset_sq);
        for (int axis = 0; axis < 3; axis++) {
            o.center[axis] += camera->center_offset[axis];
        }
    }
    /* Just short of the poles, where "up" would be undefined. */
    float pitch = fmaxf(-89.5f, fminf(89.5f, camera->pitch_deg)) * DEG_TO_RAD;
    float yaw = camera->yaw_deg * DEG_TO_RAD;
    o.toward[0] = cosf(pitch) * sinf(yaw);
    o.toward[1] = sinf(pitch);
    o.toward[2] = cosf(pitch) * cosf(yaw);
    bvi_vec3_cross((const float[3]){0.0f, 1.0f, 0.0f}, o.toward, o.right);
    bvi_vec3_normalize(o.right);
    bvi_vec3_cross(o.toward, o.right, o.up);
    return o;
}

/* Each corner of the bounds relative to the centre, in the orbit's axes: depth toward the eye,
 * lateral x and y. */
static void corner_in_frame(const orbit_frame *o, int corner, float out[3])
{
    float d[3];
    for (int axis = 0; axis < 3; axis++) {
        d[axis] = ((corner >> axis & 1) ? o->bounds_max[axis] : o->bounds_min[axis]) - o->center[axis];
    }
    out[0] = bvi_vec3_dot(d, o->right);
    out[1] = bvi_vec3_dot(d, o->up);
    out[2] = bvi_vec3_dot(d, o->toward);
}

/* The distance at which every corner of the bounds lies inside the frustum: a corner at depth z
 * and lateral x, y needs distance >= z + max(|x| / tan(half_fov_x), |y| / tan(half_fov_y)). */
static float framing_distance(const orbit_frame *o, float tan_half_x, float tan_half_y)
{
    float distance = 0.0f;
    for (int corner = 0; corner < 8; corner++) {
        float c[3];
        corner_in_frame(o, corner, c);
        distance = fmaxf(distance, c[2] + fmaxf(fabsf(c[0]) / tan_half_x, fabsf(c[1]) / tan_half_y));
    }
    return distance * 1.06f; /* a small margin, so that nothing touches the edge */
}

/* The half height an orthographic view needs to hold every corner. */
static float framing_half_height(const orbit_frame *o, float aspect)
{
    float half = 0.0f;
    for (int corner = 0; corner < 8; corner++) {
        float c[3];
        corner_in_frame(o, corner, c);
        half = fmaxf(half, fmaxf(fabsf(c[0]) / aspect, fabsf(c[1])));
    }
    return half > 0.0f ? half * 1.06f : 1.0f;
}

static float orbit_distance(const bv_camera *camera, const orbit_frame *o, float aspect)
{
    float tan_half_y = tanf(vertical_fov(camera) * 0.5f), tan_half_x = tan_half_y * aspect;
    float distance = camera->orthographic ? 2.0f * o->radius
                                          : framing_distance(o, tan_half_x, tan_half_y);
    return distance > 0.0f ? distance : 1.0f; /* 1: an empty or point-like scene */
}

float bv_camera_framing_distance(const bv_scene *scene, const bv_camera *camera, float aspect)
{
    if (!scene || !camera || !(aspect > 0.0f)) {
        return 1.0f;
    }
    orbit_frame o = orbit_about_bounds(scene, camera);
    return orbit_distance(camera, &o, aspect);
}

void bvi_camera_orbit(const bv_scene *scene, const bv_camera *camera, float aspect,
                      bvi_view_matrices *setup)
{
    orbit_frame o = orbit_about_bounds(scene, camera);
    float distance = camera->distance > 0.0f ? camera->distance : orbit_distance(camera, &o, aspect);
    for (int axis = 0; axis < 3; axis++) {
        setup->eye[axis] = o.center[axis] + distance * o.toward[axis];
    }
    float near_z = fmaxf(distance - 1.5f * o.radius, distance * 1e-3f);
    float far_z = distance + 1.5f * o.radius;
    float projection[16];
    bvi_mat4_look_at(setup->eye, o.center, (const float[3]){0.0f, 1.0f, 0.0f}, setup->view);
    if (camera->orthographic) {
        float half_height = framing_half_height(&o, aspect);
        bvi_mat4_orthographic(half_height * aspect, half_height, near_z, far_z, projection);
    } else {
        bvi_mat4_perspective(vertical_fov(camera), aspect, near_z, far_z, projection);
    }
    bvi_mat4_multiply(projection, setup->view, setup->view_projection);
}

void bvi_camera_from_file(const bvi_camera *camera, float aspect, bvi_view_matrices *setup)
{
    float projection[16];
    bvi_mat4_affine_inverse(camera->world, setup->view);
    for (int axis = 0; axis < 3; axis++) {
        setup->eye[axis] = camera->world[12 + axis];
    }
    float near_z = camera->znear > 0.0f ? camera->znear : 0.01f;
    float far_z = camera->zfar > near_z ? camera->zfar : near_z * 1e6f;
    if (camera->type == BVI_CAMERA_ORTHOGRAPHIC) {
        bvi_mat4_orthographic(camera->xmag, camera->ymag, near_z, far_z, projection);
    } else {
        float file_aspect = camera->aspect_ratio > 0.0f ? camera->aspect_ratio : aspect;
        bvi_mat4_perspective(camera->yfov, file_aspect, near_z, far_z, projection);
    }
    bvi_mat4_multiply(projection, setup->view, setup->view_projection);
}
