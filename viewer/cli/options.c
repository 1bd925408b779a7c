#include "options.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG_TO_RAD 0.017453292519943295

/* ---- the values of the options --------------------------------------------------------------- */

bool bvc_size_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    bv_target_desc *target = field;
    int width = 0, height = 0, used = 0;
    if (sscanf(text, "%dx%d%n", &width, &height, &used) != 2 || text[used] != '\0' || width < 1 ||
        height < 1 || width > 16384 || height > 16384) {
        return bvc_usage_error(p, "%s: '%s' is not WIDTHxHEIGHT with sides from 1 to 16384",
                               option->name, text);
    }
    target->width = width;
    target->height = height;
    return true;
}

/* --light AZ,EL in degrees: azimuth about +Y from +Z toward +X, elevation above the horizon;
 * or none. */
static bool light_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    bv_view_desc *view = field;
    if (strcmp(text, "none") == 0) {
        view->no_key_light = true;
        return true;
    }
    float *direction = view->light_direction;
    double azimuth = 0.0, elevation = 0.0;
    int used = 0;
    if (sscanf(text, "%lf,%lf%n", &azimuth, &elevation, &used) != 2 || text[used] != '\0' ||
        !isfinite(azimuth) || !(elevation >= -90.0 && elevation <= 90.0)) {
        return bvc_usage_error(p, "%s: '%s' is not AZIMUTH,ELEVATION in degrees "
                                  "(elevation from -90 to 90), or none", option->name, text);
    }
    double az = azimuth * DEG_TO_RAD, el = elevation * DEG_TO_RAD;
    direction[0] = (float)(cos(el) * sin(az));
    direction[1] = (float)sin(el);
    direction[2] = (float)(cos(el) * cos(az));
    return true;
}

/* Three finite numbers separated by commas, the whole text. */
static bool three_numbers(const char *text, double out[3])
{
    int used = 0;
    return sscanf(text, "%lf,%lf,%lf%n", &out[0], &out[1], &out[2], &used) == 3 &&
           text[used] == '\0' && isfinite(out[0]) && isfinite(out[1]) && isfinite(out[2]);
}

/* --target X,Y,Z: the orbit's centre in world units. */
static bool target_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    bv_camera *camera = field;
    double t[3];
    if (!three_numbers(text, t)) {
        return bvc_usage_error(p, "%s: '%s' is not X,Y,Z in world units", option->name, text);
    }
    camera->has_target = true;
    for (int i = 0; i < 3; i++) {
        camera->target[i] = (float)t[i];
    }
    return true;
}

/* --orbit THETA,PHI,RADIUS: model-viewer's spherical orbit, degrees; phi from +Y (0: from above,
 * 90: level). */
static bool orbit_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    bv_camera *camera = field;
    double o[3];
    if (!three_numbers(text, o) || !(o[1] >= 0.0 && o[1] <= 180.0) || !(o[2] > 0.0)) {
        return bvc_usage_error(p, "%s: '%s' is not THETA,PHI,RADIUS (degrees, phi from 0 to 180, "
                                  "radius positive)", option->name, text);
    }
    camera->yaw_deg = (float)o[0];
    camera->pitch_deg = (float)(90.0 - o[1]);
    camera->distance = (float)o[2];
    return true;
}

/* --background R,G,B: sRGB channels from 0 to 1. */
static bool background_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    bv_view_desc *view = field;
    if (strcmp(text, "transparent") == 0) {
        view->transparent_background = true;
        return true;
    }
    if (strcmp(text, "environment") == 0 || strcmp(text, "blurred") == 0) {
        return bv_sky_from_name(text, &view->sky);
    }
    double c[3];
    int used = 0;
    if (sscanf(text, "%lf,%lf,%lf%n", &c[0], &c[1], &c[2], &used) != 3 || text[used] != '\0' ||
        !(c[0] >= 0.0 && c[0] <= 1.0 && c[1] >= 0.0 && c[1] <= 1.0 && c[2] >= 0.0 && c[2] <= 1.0)) {
        return bvc_usage_error(p, "%s: '%s' is not R,G,B with each from 0 to 1, transparent, environment "
                                  "or blurred",
                               option->name, text);
    }
    view->custom_background = true;
    for (int i = 0; i < 3; i++) {
        view->background[i] = (float)c[i];
    }
    return true;
}

/* The API's names of its enums (bv_X_name) as bvc_name_fn, for bvc_not_one_of to iterate. */
static const char *platform_name(int value)
{
    return bv_platform_name((bv_platform)value);
}

const char *bvc_format_name(int value)
{
    return bv_normal_format_name((bv_normal_format)value);
}

static const char *shading_name(int value)
{
    return bv_shading_name((bv_shading)value);
}

static const char *debug_view_name(int value)
{
    return bv_debug_view_name((bv_debug_view)value);
}

bool bvc_platform_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    return bv_platform_from_name(text, field) ||
           bvc_not_one_of(p, option->name, text, platform_name, BV_PLATFORM_COUNT, -1, NULL);
}

/* "none" is normal mapping off, no storage format: named after the formats, as the help does. */
static bool format_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    return bv_normal_format_from_name(text, field) ||
           bvc_not_one_of(p, option->name, text, bvc_format_name, BV_NORMAL_FORMAT_COUNT,
                          BV_NORMAL_FORMAT_NONE, bv_normal_format_name(BV_NORMAL_FORMAT_NONE));
}

static bool shading_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    return bv_shading_from_name(text, field) ||
           bvc_not_one_of(p, option->name, text, shading_name, BV_SHADING_COUNT, -1, NULL);
}

static const char *tone_map_name(int value)
{
    return bv_tone_map_name((bv_tone_map)value);
}

static bool tone_map_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    return bv_tone_map_from_name(text, field) ||
           bvc_not_one_of(p, option->name, text, tone_map_name, BV_TONE_MAP_COUNT, -1, NULL);
}

/* --environment-rotation DEG: any finite angle. */
static bool rotation_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    char *end = NULL;
    double value = strtod(text, &end);
    if (end == text || *end != '\0' || !isfinite(value)) {
        return bvc_usage_error(p, "%s: '%s' is not an angle in degrees", option->name, text);
    }
    *(float *)field = (float)value;
    return true;
}

/* --exposure EV: any finite number of stops up to 64 either way. */
static bool exposure_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    float *exposure = field;
    char *end = NULL;
    double value = strtod(text, &end);
    if (end == text || *end != '\0' || !(fabs(value) <= 64.0)) {
        return bvc_usage_error(p, "%s: '%s' is not a number of stops from -64 to 64", option->name,
                               text);
    }
    *exposure = (float)value;
    return true;
}

static bool debug_view_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    return bv_debug_view_from_name(text, field) ||
           bvc_not_one_of(p, option->name, text, debug_view_name, BV_VIEW_COUNT, -1, NULL);
}

/* --tangents: not an enum of the API but two of its switches, one in the scene (MikkTSpace
 * everywhere), one in the view (per-pixel derivatives). */
enum { TANGENTS_FILE, TANGENTS_GENERATE, TANGENTS_DERIVATIVE, TANGENT_SOURCE_COUNT };
static const char *const tangent_sources[TANGENT_SOURCE_COUNT] = {"file", "generate", "derivative"};

static const char *tangent_source_name(int value)
{
    return value >= 0 && value < TANGENT_SOURCE_COUNT ? tangent_sources[value] : NULL;
}

static bool tangents_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    bvc_shot_options *out = field;
    int source = 0;
    while (source < TANGENT_SOURCE_COUNT && strcmp(text, tangent_sources[source]) != 0) {
        source++;
    }
    out->scene.generate_tangents = source == TANGENTS_GENERATE;
    out->view.derivative_tangents = source == TANGENTS_DERIVATIVE;
    return source < TANGENT_SOURCE_COUNT ||
           bvc_not_one_of(p, option->name, text, tangent_source_name, TANGENT_SOURCE_COUNT, -1, NULL);
}

static bool camera_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    int *file_camera = field;
    if (!bvc_store_int(p, option, text, file_camera)) {
        return false;
    }
    ++*file_camera; /* the API counts from 1; 0 is the orbit */
    return true;
}

static bool scene_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    bv_scene_desc *scene = field;
    scene->override_scene = true;
    return bvc_store_int(p, option, text, &scene->scene);
}

static bool buffer_size_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    int mib = 0;
    bool ok = bvc_store_int(p, option, text, &mib);
    *(uint64_t *)field = (uint64_t)mib << 20;
    return ok;
}

static bool image_size_value(bvc_parser *p, const bvc_option *option, const char *text, void *field)
{
    int side = 0;
    bool ok = bvc_store_int(p, option, text, &side);
    *(uint32_t *)field = (uint32_t)side;
    return ok;
}

bool bvc_take_input(bvc_parser *p, const char *arg, void *target)
{
    const char **input = target;
    if (*input) {
        return bvc_usage_error(p, "more than one input file ('%s' and '%s')", *input, arg);
    }
    *input = arg;
    return true;
}

int bvc_parse_output_command(const bvc_command_line *line, int argc, char **argv,
                             const char *const *output)
{
    int code = bvc_parse_arguments(line, argc, argv, bvc_usage_text);
    if (code != BVC_PARSED) {
        return code;
    }
    if (!*output) {
        return bvc_usage_failure("--output PATH is required", bvc_usage_text);
    }
    if (!**output) {
        return bvc_usage_failure("--output: the path is empty", bvc_usage_text);
    }
    return BVC_PARSED;
}

/* ---- the tables ------------------------------------------------------------------------------ */

#define SHOT(field) offsetof(bvc_shot_options, field)

const bvc_option bvc_shot_option_table[] = {
    {.name = "--output", .short_name = 'o', .value = "PATH", .parse = bvc_store_string,
     .offset = SHOT(output),
     .help = "image to write; the format follows the extension (.png, .jpg, .tif, .exr, ...); "
             "written whole or not at all"},
    {.name = "--size", .value = "WxH", .parse = bvc_size_value, .offset = SHOT(target),
     .help = "image size in pixels (default 640x480)"},
    {.name = "--samples", .value = "N", .parse = bvc_store_int, .offset = SHOT(target.samples),
     .min = 1, .max = 64,
     .help = "MSAA samples (default 4; 1 = off)"},
    {.name = "--full-textures", .offset = SHOT(full_textures),
     .help = "upload every mip level (by default only the levels this view at this size can "
             "sample: the same pixels, less time)"},
    {.name = "--egl-platform", .value = "P", .parse = bvc_platform_value, .offset = SHOT(platform),
     .help = "auto (default), device or surfaceless; also BV_EGL_PLATFORM"},
    {.name = "--timings", .offset = SHOT(timings),
     .help = "print the time of each phase and the peak memory (stderr)"},
    {.name = "--verbose", .short_name = 'v', .offset = SHOT(verbose),
     .help = "print the EGL platform, OpenGL version, renderer, scene"},
};
const int bvc_shot_option_count = BVC_COUNT_OF(bvc_shot_option_table);

static bool time_value(bvc_parser *p, const bvc_option *option, const char *value, void *field)
{
    bvc_pose_options *pose = field;
    pose->timed = true;
    return bvc_parse_float(p, option->name, value, &pose->desc.time);
}

static bool animation_value(bvc_parser *p, const bvc_option *option, const char *value, void *field)
{
    (void)p, (void)option;
    bvc_pose_options *pose = field;
    pose->timed = true;
    pose->desc.animation = value;
    return true;
}

#define POSE(field) offsetof(bvc_pose_options, field)

const bvc_option bvc_pose_option_table[] = {
    {.name = "--time", .value = "SECONDS", .parse = time_value, .offset = 0,
     .help = "pose the scene's animations at this time (clamped to their keys); without it the "
             "scene is drawn as authored: static node transforms, default morph weights, skins "
             "at their joints' static transforms"},
    {.name = "--animation", .value = "all|N|NAME", .parse = animation_value, .offset = 0,
     .help = "which animations --time plays: all of them at once (default), the N-th (from 0) "
             "or the one of that name; alone it poses at time 0"},
};
const int bvc_pose_option_count = BVC_COUNT_OF(bvc_pose_option_table);

const bvc_option bvc_drawing_options[] = {
    {.name = "--yaw", .value = "DEG", .parse = bvc_store_float, .offset = SHOT(view.camera.yaw_deg),
     .help = "orbit the camera about the scene's vertical axis (default 0: from +Z)"},
    {.name = "--pitch", .value = "DEG", .parse = bvc_store_float,
     .offset = SHOT(view.camera.pitch_deg),
     .help = "orbit the camera up (or down, negative; default 0)"},
    {.name = "--distance", .value = "D", .parse = bvc_store_float,
     .offset = SHOT(view.camera.distance), .limit = "must be positive",
     .help = "camera distance (default: framed on the scene)"},
    {.name = "--orbit", .value = "THETA,PHI,R", .parse = orbit_value, .offset = SHOT(view.camera),
     .help = "model-viewer's orbit in degrees: camera at target + R * (sin phi sin theta, cos phi, "
             "sin phi cos theta); the same as --yaw THETA --pitch 90-PHI --distance R"},
    {.name = "--target", .value = "X,Y,Z", .parse = target_value, .offset = SHOT(view.camera),
     .help = "the point the orbit turns about, in world units (default: the centre of the "
             "scene's bounds)"},
    {.name = "--fov", .value = "DEG", .parse = bvc_store_float, .offset = SHOT(view.camera.fov_deg),
     .max = 180, .limit = "must be between 0 and 180 degrees",
     .help = "vertical field of view (default 45)"},
    {.name = "--ortho", .offset = SHOT(view.camera.orthographic),
     .help = "orthographic orbit camera, framed on the scene"},
    {.name = "--camera", .value = "N", .parse = camera_value,
     .offset = SHOT(view.camera.file_camera), .max = 1 << 20,
     .help = "the file's camera N (as placed in the drawn scene)"},
    {.name = "--light", .value = "AZ,EL", .parse = light_value, .offset = SHOT(view),
     .help = "key light direction in degrees: azimuth about +Y from +Z toward +X, elevation above "
             "the horizon (default about -33,34), or none: no key light"},
    {.name = "--background", .value = "R,G,B", .parse = background_value, .offset = SHOT(view),
     .help = "clear colour, sRGB from 0 to 1 (default 0.21,0.22,0.25); transparent: an RGBA "
             "image whose alpha is the scene's coverage; environment or blurred: the environment "
             "drawn behind the scene, sharp or as a rough reflection shows it"},
    {.name = "--environment", .value = "ENV", .parse = bvc_store_string,
     .offset = SHOT(environment),
     .help = "image-based lighting (PBR): an equirectangular .hdr or .exr file, neutral (a built-in "
             "soft studio, default) or none (a uniform ambient of 0.25, the lighting before "
             "environments)"},
    {.name = "--environment-intensity", .value = "K", .parse = bvc_store_float,
     .offset = SHOT(view.environment_intensity), .limit = "must be positive",
     .help = "scale the environment's radiance (default 1)"},
    {.name = "--environment-rotation", .value = "DEG", .parse = rotation_value,
     .offset = SHOT(view.environment_rotation_deg),
     .help = "turn the environment about +Y, as the Sample Viewer's environment rotation "
             "(default 0)"},
    {.name = "--normal-format", .value = "F", .parse = format_value,
     .offset = SHOT(view.normal_format),
     .help = "how normal maps are stored on the GPU: rgb8 (as stored, default), rg8 (z rebuilt), "
             "bc5 (our BC5 encoder), bc5-driver (the driver encodes), oct8 (hemi-octahedral), "
             "rgb16f (float reference) or none (normal mapping off)"},
    {.name = "--toksvig", .offset = SHOT(view.toksvig),
     .help = "lower the specular exponent where minified normals spread"},
    {.name = "--shading", .value = "S", .parse = shading_value, .offset = SHOT(view.shading),
     .help = "pbr (glTF metallic-roughness, default) or phong (the lecture's Blinn-Phong with the "
             "key light)"},
    {.name = "--tonemap", .value = "TM", .parse = tone_map_value, .offset = SHOT(view.tone_map),
     .help = "PBR's tone mapping: pbr-neutral (Khronos PBR Neutral, default), aces (ACES filmic, "
             "Hill's fit), agx (AgX, base look) or none (clamped)"},
    {.name = "--exposure", .value = "EV", .parse = exposure_value, .offset = SHOT(view.exposure_ev),
     .help = "scale PBR's colour by 2^EV before tone mapping (default 0)"},
    {.name = "--shininess", .value = "EXP", .parse = bvc_store_float, .offset = SHOT(view.shininess),
     .limit = "must be positive",
     .help = "Blinn-Phong exponent (default 16; phong shading)"},
    {.name = "--view", .value = "V", .parse = debug_view_value, .offset = SHOT(view.view),
     .help = "lit (default), normal, tangent, bitangent, uv0, normal-texel, tangent-normal, "
             "error (angle to the float reference) or anisotropy (the anisotropy direction)"},
    {.name = "--error-scale", .value = "DEG", .parse = bvc_store_float,
     .offset = SHOT(view.error_scale_deg), .limit = "must be positive",
     .help = "the error view's white point (default 2 degrees)"},
    {.name = "--flip-green", .offset = SHOT(view.flip_green),
     .help = "flip the normal map's green channel (the other convention)"},
    {.name = "--tangents", .value = "T", .parse = tangents_value,
     .help = "file: the file's TANGENT where present, else MikkTSpace (default); generate: "
             "MikkTSpace always; derivative: per pixel from screen-space derivatives (for "
             "comparison)"},
    {.name = "--generate-tangents", .offset = SHOT(scene.generate_tangents),
     .help = "the same as --tangents generate"},
    {.name = "--ignore-tangents", .offset = SHOT(view.ignore_tangents),
     .help = "draw with a constant tangent instead of the vertex tangents"},
};
const int bvc_drawing_option_count = BVC_COUNT_OF(bvc_drawing_options);

const bvc_option bvc_loading_options[] = {
    {.name = "--scene", .value = "N", .parse = scene_value, .max = 1 << 30,
     .help = "draw scene N instead of the file's default scene"},
    {.name = "--allow-outside-uris", .offset = offsetof(bv_scene_desc, allow_outside_uris),
     .help = "let URIs reach files outside the asset's folder (refused by default, symbolic links "
             "included)"},
    {.name = "--max-buffer-size", .value = "MIB", .parse = buffer_size_value,
     .offset = offsetof(bv_scene_desc, max_buffer_bytes), .min = 1, .max = 1 << 20,
     .help = "largest buffer, data: URI or image file read (default 1024)"},
    {.name = "--max-image-size", .value = "PIXELS", .parse = image_size_value,
     .offset = offsetof(bv_scene_desc, max_image_side), .min = 1, .max = 1 << 20,
     .help = "largest image side decoded (default 16384)"},
    {.name = "--variant", .value = "NAME|INDEX", .parse = bvc_store_string,
     .offset = offsetof(bv_scene_desc, variant),
     .help = "KHR_materials_variants: draw the variant's materials (by name, else index; "
             "'bumpview inspect' lists them) instead of each primitive's default"},
};
const int bvc_loading_option_count = BVC_COUNT_OF(bvc_loading_options);

/* The threshold is read at float precision, as it always was: the same verdicts. */
const bvc_option bvc_comparison_options[] = {
    {.name = "--reference", .value = "REF", .parse = bvc_store_string,
     .offset = offsetof(bvc_compare_options, reference),
     .help = "compare the render with REF; exit 1 when it differs"},
    {.name = "--threshold", .value = "DB", .parse = bvc_store_float_as_double,
     .offset = offsetof(bvc_compare_options, threshold_db), .limit = "must be positive (decibels)",
     .help = "YIQ PSNR below which images differ (default 40)"},
    {.name = "--diff", .value = "PATH", .parse = bvc_store_string,
     .offset = offsetof(bvc_compare_options, diff_output),
     .help = "write a heat-map diff image"},
};
const int bvc_comparison_option_count = BVC_COUNT_OF(bvc_comparison_options);
