/* The viewer's keys and mouse: each input changes the view descriptor that the next frame draws. */
#include "viewer_state.h"


#include <math.h>
#include <stdio.h>
#include <string.h>

#define DEG_TO_RAD 0.017453292519943295f
#define RAD_TO_DEG 57.29577951308232f
#define ORBIT_DEG_PER_PIXEL 0.4f
#define LIGHT_DEG_PER_PIXEL 0.5f
#define ZOOM_PER_CLICK 0.85f /* distance factor of one wheel click */
#define PITCH_LIMIT_DEG 89.0f

static const char *const tangent_source_names[BVI_TANGENT_SOURCE_COUNT] = {
    "file", "generate", "derivative", "ignored",
};

static const char help_text[] =
    "bumpview view: keys and mouse\n"
    "  left drag            orbit\n"
    "  right or middle drag, shift+left drag   pan\n"
    "  wheel                zoom\n"
    "  ctrl+left drag       move the light (alt+left drag too)\n"
    "  drop a file          open it\n"
    "  n / N                next / previous normal format (rgb8 rg8 bc5 bc5-driver oct8 rgb16f)\n"
    "  m                    normal map on / off\n"
    "  g                    flip the green channel (a map made for the other convention)\n"
    "  p                    shading: PBR / Phong\n"
    "  v / V                next / previous debug view (lit normal tangent bitangent uv0\n"
    "                       normal-texel tangent-normal error)\n"
    "  t / T                next / previous tangent source (file generate derivative ignored)\n"
    "  k                    Toksvig specular anti-aliasing on / off\n"
    "  r                    reset the camera\n"
    "  l                    reset the light\n"
    "  s                    save a screenshot (bumpview-NNN.png)\n"
    "  space                animation: play / pause (the title shows the animation and time)\n"
    "  , / .                animation: a frame (1/30 s) back / forward, paused\n"
    "  [ / ]                animation: a tenth of its length back / forward\n"
    "  a / A                animation: next / previous (all, 0, 1, ...)\n"
    "  + / -                animation: twice / half the speed\n"
    "  0                    animation: back to the start\n"
    "  ? or h or F1         this list\n"
    "  q or Escape          quit\n";

const char *bv_viewer_help_text(void)
{
    return help_text;
}

const char *bvi_tangent_source_name(bvi_tangent_source source)
{
    return (unsigned)source < BVI_TANGENT_SOURCE_COUNT ? tangent_source_names[source] : "?";
}

static const float default_light_direction[3] = BV_DEFAULT_LIGHT_DIRECTION;

static void light_angles(const float direction[3], float *azimuth_deg, float *elevation_deg)
{
    bool given = direction[0] != 0.0f || direction[1] != 0.0f || direction[2] != 0.0f;
    const float *d = given ? direction : default_light_direction;
    float length = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    *azimuth_deg = atan2f(d[0], d[2]) * RAD_TO_DEG;
    *elevation_deg = asinf(d[1] / length) * RAD_TO_DEG;
}

static bvi_tangent_source initial_tangents(const bv_view_desc *view, bool generate_tangents)
{
    if (view->derivative_tangents) {
        return BVI_TANGENTS_DERIVATIVE;
    }
    if (view->ignore_tangents) {
        return BVI_TANGENTS_IGNORED;
    }
    return generate_tangents ? BVI_TANGENTS_GENERATE : BVI_TANGENTS_FILE;
}

void bvi_viewer_state_init(bvi_viewer_state *state, const bv_view_desc *view, bool generate_tangents)
{
    *state = (bvi_viewer_state){.view = *view, .initial = *view, .generate_tangents = generate_tangents};
    state->map_format = view->normal_format != BV_NORMAL_FORMAT_NONE ? view->normal_format
                                                                     : BV_NORMAL_FORMAT_RGB8;
    state->tangents = initial_tangents(view, generate_tangents);
    light_angles(view->light_direction, &state->light_azimuth_deg, &state->light_elevation_deg);
    state->playback = (bvi_playback){.animation = -1, .speed = 1.0f}; /* all animations, paused */
}

void bvi_viewer_reset_camera(bvi_viewer_state *state, float framed_distance)
{
    state->framed_distance = framed_distance;
    state->view.camera = state->initial.camera;
    if (!(state->view.camera.distance > 0.0f)) {
        state->view.camera.distance = framed_distance;
    }
}

static void reset_light(bvi_viewer_state *state)
{
    memcpy(state->view.light_direction, state->initial.light_direction,
           sizeof state->view.light_direction);
    light_angles(state->view.light_direction, &state->light_azimuth_deg, &state->light_elevation_deg);
}

/* The storage formats in key order: every format but "none", which is the normal map's off. */
static bv_normal_format step_format(bv_normal_format format, int step)
{
    int count = BV_NORMAL_FORMAT_COUNT;
    int f = (int)format;
    do {
        f = (f + step + count) % count;
    } while (f == BV_NORMAL_FORMAT_NONE);
    return (bv_normal_format)f;
}

static unsigned cycle_format(bvi_viewer_state *state, int step)
{
    state->map_format = step_format(state->map_format, step);
    state->view.normal_format = state->map_format;
    return BVI_INPUT_REDRAW;
}

static unsigned toggle_normal_map(bvi_viewer_state *state)
{
    bool on = state->view.normal_format != BV_NORMAL_FORMAT_NONE;
    state->view.normal_format = on ? BV_NORMAL_FORMAT_NONE : state->map_format;
    return BVI_INPUT_REDRAW;
}

static unsigned cycle_view(bvi_viewer_state *state, int step)
{
    state->view.view = (bv_debug_view)(((int)state->view.view + step + BV_VIEW_COUNT) % BV_VIEW_COUNT);
    return BVI_INPUT_REDRAW;
}

/* Derivative and ignored frames use no vertex tangents: the scene loaded for them stays. */
static unsigned cycle_tangents(bvi_viewer_state *state, int step)
{
    int count = BVI_TANGENT_SOURCE_COUNT;
    state->tangents = (bvi_tangent_source)(((int)state->tangents + step + count) % count);
    state->view.derivative_tangents = state->tangents == BVI_TANGENTS_DERIVATIVE;
    state->view.ignore_tangents = state->tangents == BVI_TANGENTS_IGNORED;
    bool generate = state->generate_tangents;
    if (state->tangents == BVI_TANGENTS_FILE || state->tangents == BVI_TANGENTS_GENERATE) {
        generate = state->tangents == BVI_TANGENTS_GENERATE;
    }
    unsigned effect = BVI_INPUT_REDRAW;
    if (generate != state->generate_tangents) {
        state->generate_tangents = generate;
        effect |= BVI_INPUT_RELOAD;
    }
    return effect;
}

unsigned bvi_viewer_key(bvi_viewer_state *state, uint32_t codepoint)
{
    bv_view_desc *view = &state->view;
    switch (codepoint) {
    case 'n': return cycle_format(state, 1);
    case 'N': return cycle_format(state, -1);
    case 'm': return toggle_normal_map(state);
    case 'g': view->flip_green = !view->flip_green; return BVI_INPUT_REDRAW;
    case 'p':
        view->shading = view->shading == BV_SHADING_PBR ? BV_SHADING_PHONG : BV_SHADING_PBR;
        return BVI_INPUT_REDRAW;
    case 'v': return cycle_view(state, 1);
    case 'V': return cycle_view(state, -1);
    case 't': return cycle_tangents(state, 1);
    case 'T': return cycle_tangents(state, -1);
    case 'k': view->toksvig = !view->toksvig; return BVI_INPUT_REDRAW;
    case 'r': bvi_viewer_reset_camera(state, state->framed_distance); return BVI_INPUT_REDRAW;
    case 'l': reset_light(state); return BVI_INPUT_REDRAW;
    case 's': return BVI_INPUT_SCREENSHOT;
    case '?':
    case 'h': return BVI_INPUT_HELP;
    case 'q': return BVI_INPUT_QUIT;
    default: return bvi_playback_key(&state->playback, codepoint) ? BVI_INPUT_POSE | BVI_INPUT_REDRAW : 0;
    }
}

/* The orbit's right and up axes, as the renderer builds them (render.c, orbit_about_bounds). */
static void orbit_axes(const bv_camera *camera, float right[3], float up[3])
{
    float pitch = fmaxf(-89.5f, fminf(89.5f, camera->pitch_deg)) * DEG_TO_RAD;
    float yaw = camera->yaw_deg * DEG_TO_RAD;
    float toward[3] = {cosf(pitch) * sinf(yaw), sinf(pitch), cosf(pitch) * cosf(yaw)};
    /* right = normalize(cross(+Y, toward)), up = cross(toward, right) */
    float length = sqrtf(toward[2] * toward[2] + toward[0] * toward[0]);
    right[0] = toward[2] / length, right[1] = 0.0f, right[2] = -toward[0] / length;
    up[0] = toward[1] * right[2] - toward[2] * right[1];
    up[1] = toward[2] * right[0] - toward[0] * right[2];
    up[2] = toward[0] * right[1] - toward[1] * right[0];
}

/* Orbiting from a file's camera starts from the initial orbit. */
static bv_camera *orbit_camera(bvi_viewer_state *state)
{
    bv_camera *camera = &state->view.camera;
    if (camera->file_camera != 0) {
        camera->file_camera = 0;
        if (!(camera->distance > 0.0f)) {
            camera->distance = state->framed_distance;
        }
    }
    return camera;
}

unsigned bvi_viewer_drag(bvi_viewer_state *state, bvi_drag drag, float dx, float dy,
                         int viewport_height)
{
    if (drag == BVI_DRAG_LIGHT) {
        state->light_azimuth_deg += dx * LIGHT_DEG_PER_PIXEL;
        state->light_elevation_deg = fmaxf(-PITCH_LIMIT_DEG, fminf(PITCH_LIMIT_DEG,
                                           state->light_elevation_deg - dy * LIGHT_DEG_PER_PIXEL));
        float az = state->light_azimuth_deg * DEG_TO_RAD, el = state->light_elevation_deg * DEG_TO_RAD;
        state->view.light_direction[0] = cosf(el) * sinf(az);
        state->view.light_direction[1] = sinf(el);
        state->view.light_direction[2] = cosf(el) * cosf(az);
        return BVI_INPUT_REDRAW;
    }
    bv_camera *camera = orbit_camera(state);
    if (drag == BVI_DRAG_ORBIT) {
        /* The scene follows the mouse: dragging right turns its front to the right. */
        camera->yaw_deg = fmodf(camera->yaw_deg - dx * ORBIT_DEG_PER_PIXEL, 360.0f);
        camera->pitch_deg = fmaxf(-PITCH_LIMIT_DEG, fminf(PITCH_LIMIT_DEG,
                                  camera->pitch_deg + dy * ORBIT_DEG_PER_PIXEL));
        return BVI_INPUT_REDRAW;
    }
    if (drag == BVI_DRAG_PAN && viewport_height > 0) {
        /* A pixel at the orbit's centre spans this much of the world: the scene there moves
         * with the mouse. */
        float fov = (camera->fov_deg > 0.0f ? camera->fov_deg : BV_DEFAULT_FOV_DEG) * DEG_TO_RAD;
        float per_pixel = 2.0f * camera->distance * tanf(0.5f * fov) / (float)viewport_height;
        float right[3], up[3];
        orbit_axes(camera, right, up);
        for (int axis = 0; axis < 3; axis++) {
            camera->center_offset[axis] += (-dx * right[axis] + dy * up[axis]) * per_pixel;
        }
        return BVI_INPUT_REDRAW;
    }
    return 0;
}

unsigned bvi_viewer_scroll(bvi_viewer_state *state, float clicks)
{
    bv_camera *camera = orbit_camera(state);
    float framed = state->framed_distance > 0.0f ? state->framed_distance : 1.0f;
    float distance = camera->distance * powf(ZOOM_PER_CLICK, clicks);
    camera->distance = fmaxf(framed * 1e-3f, fminf(framed * 1e3f, distance));
    return BVI_INPUT_REDRAW;
}

void bvi_viewer_describe(const bvi_viewer_state *state, char *out, size_t size)
{
    const bv_view_desc *view = &state->view;
    int n = snprintf(out, size, "%s | %s | %s", bv_normal_format_name(view->normal_format),
                     bv_shading_name(view->shading), bv_debug_view_name(view->view));
    if (state->tangents != BVI_TANGENTS_FILE && n >= 0 && (size_t)n < size) {
        n += snprintf(out + n, size - (size_t)n, " | tangents %s", bvi_tangent_source_name(state->tangents));
    }
    if (view->flip_green && n >= 0 && (size_t)n < size) {
        n += snprintf(out + n, size - (size_t)n, " | green flipped");
    }
    if (view->toksvig && n >= 0 && (size_t)n < size) {
        n += snprintf(out + n, size - (size_t)n, " | toksvig");
    }
    if (state->playback.animation_count && n >= 0 && (size_t)n + 3 < size) {
        n += snprintf(out + n, size - (size_t)n, " | ");
        bvi_playback_describe(&state->playback, out + n, size - (size_t)n);
    }
}
