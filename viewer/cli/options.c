#include "options.h"

#include "arg_parser.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEG_TO_RAD 0.017453292519943295






static bool parse_size(bvc_parser *p, const char *text, bv_target_desc *target)
{
    int width = 0, height = 0, used = 0;
    if (sscanf(text, "%dx%d%n", &width, &height, &used) != 2 || text[used] != '\0' || width < 1 ||
        height < 1 || width > 16384 || height > 16384) {
        return bvc_usage_error(p, "--size: '%s' is not WIDTHxHEIGHT with sides from 1 to 16384", text);
    }
    target->width = width;
    target->height = height;
    return true;
}

/* --light AZ,EL in degrees: azimuth about +Y from +Z toward +X, elevation above the horizon. */
static bool parse_light(bvc_parser *p, const char *text, float direction[3])
{
    double azimuth = 0.0, elevation = 0.0;
    int used = 0;
    if (sscanf(text, "%lf,%lf%n", &azimuth, &elevation, &used) != 2 || text[used] != '\0' ||
        !isfinite(azimuth) || !(elevation >= -90.0 && elevation <= 90.0)) {
        return bvc_usage_error(p, "--light: '%s' is not AZIMUTH,ELEVATION in degrees "
                              "(elevation from -90 to 90)", text);
    }
    double az = azimuth * DEG_TO_RAD, el = elevation * DEG_TO_RAD;
    direction[0] = (float)(cos(el) * sin(az));
    direction[1] = (float)sin(el);
    direction[2] = (float)(cos(el) * cos(az));
    return true;
}

static bool parse_normal_format(bvc_parser *p, const char *text, bv_normal_format *out)
{
    for (int f = 0; f < BV_NORMAL_FORMAT_COUNT; f++) {
        if (strcmp(text, bv_normal_format_name((bv_normal_format)f)) == 0) {
            *out = (bv_normal_format)f;
            return true;
        }
    }
    return bvc_usage_error(p, "--normal-format: '%s' is not one of rgb8, rg8, bc5, bc5-driver, oct8, "
                          "rgb16f, none", text);
}

/* --background R,G,B: sRGB channels from 0 to 1. */
static bool parse_background(bvc_parser *p, const char *text, bv_view_desc *view)
{
    double c[3];
    int used = 0;
    if (sscanf(text, "%lf,%lf,%lf%n", &c[0], &c[1], &c[2], &used) != 3 || text[used] != '\0' ||
        !(c[0] >= 0.0 && c[0] <= 1.0 && c[1] >= 0.0 && c[1] <= 1.0 && c[2] >= 0.0 && c[2] <= 1.0)) {
        return bvc_usage_error(p, "--background: '%s' is not R,G,B with each from 0 to 1", text);
    }
    view->custom_background = true;
    for (int i = 0; i < 3; i++) {
        view->background[i] = (float)c[i];
    }
    return true;
}

static bool parse_view(bvc_parser *p, const char *text, bv_debug_view *out)
{
    for (int v = 0; v < BV_VIEW_COUNT; v++) {
        if (strcmp(text, bv_debug_view_name((bv_debug_view)v)) == 0) {
            *out = (bv_debug_view)v;
            return true;
        }
    }
    return bvc_usage_error(p, "--view: '%s' is not one of lit, normal, tangent, bitangent, uv0, "
                          "normal-texel, tangent-normal, error", text);
}



bool parse_shot_option(bvc_parser *p, const char *arg, shot_options *out)
{
    const char *value = NULL;
    bv_camera *camera = &out->view.camera;
    if (strcmp(arg, "--verbose") == 0 || strcmp(arg, "-v") == 0) {
        out->verbose = true;
        return true;
    }
    if (strcmp(arg, "--timings") == 0) {
        out->timings = true;
        return true;
    }
    if (bvc_is_option(arg, "--output") || strcmp(arg, "-o") == 0) {
        return bvc_take_value(p, arg, arg[1] == 'o' ? "-o" : "--output", &out->output);
    }
    if (bvc_is_option(arg, "--size")) {
        return bvc_take_value(p, arg, "--size", &value) && parse_size(p, value, &out->target);
    }
    if (bvc_is_option(arg, "--samples")) {
        return bvc_take_value(p, arg, "--samples", &value) &&
               bvc_parse_int(p, "--samples", value, 1, 64, &out->target.samples);
    }
    if (bvc_is_option(arg, "--light")) {
        return bvc_take_value(p, arg, "--light", &value) && parse_light(p, value, out->view.light_direction);
    }
    if (bvc_is_option(arg, "--yaw")) {
        return bvc_take_value(p, arg, "--yaw", &value) && bvc_parse_float(p, "--yaw", value, &camera->yaw_deg);
    }
    if (bvc_is_option(arg, "--pitch")) {
        return bvc_take_value(p, arg, "--pitch", &value) &&
               bvc_parse_float(p, "--pitch", value, &camera->pitch_deg);
    }
    if (bvc_is_option(arg, "--distance")) {
        return bvc_take_value(p, arg, "--distance", &value) &&
               bvc_parse_float(p, "--distance", value, &camera->distance) &&
               (camera->distance > 0.0f || bvc_usage_error(p, "--distance: must be positive"));
    }
    if (bvc_is_option(arg, "--fov")) {
        return bvc_take_value(p, arg, "--fov", &value) && bvc_parse_float(p, "--fov", value, &camera->fov_deg) &&
               ((camera->fov_deg > 0.0f && camera->fov_deg < 180.0f) ||
                bvc_usage_error(p, "--fov: must be between 0 and 180 degrees"));
    }
    if (bvc_is_option(arg, "--shininess")) {
        return bvc_take_value(p, arg, "--shininess", &value) &&
               bvc_parse_float(p, "--shininess", value, &out->view.shininess) &&
               (out->view.shininess > 0.0f || bvc_usage_error(p, "--shininess: must be positive"));
    }
    if (bvc_is_option(arg, "--normal-format")) {
        return bvc_take_value(p, arg, "--normal-format", &value) &&
               parse_normal_format(p, value, &out->view.normal_format);
    }
    if (bvc_is_option(arg, "--tangents")) {
        if (!bvc_take_value(p, arg, "--tangents", &value)) {
            return false;
        }
        out->scene.generate_tangents = strcmp(value, "generate") == 0;
        out->view.derivative_tangents = strcmp(value, "derivative") == 0;
        return strcmp(value, "file") == 0 || out->scene.generate_tangents ||
               out->view.derivative_tangents ||
               bvc_usage_error(p, "--tangents: '%s' is not one of file, generate, derivative", value);
    }
    if (bvc_is_option(arg, "--shading")) {
        if (!bvc_take_value(p, arg, "--shading", &value)) {
            return false;
        }
        out->view.shading = strcmp(value, "phong") == 0 ? BV_SHADING_PHONG : BV_SHADING_PBR;
        return strcmp(value, "pbr") == 0 || strcmp(value, "phong") == 0 ||
               bvc_usage_error(p, "--shading: '%s' is not one of pbr, phong", value);
    }
    if (bvc_is_option(arg, "--view")) {
        return bvc_take_value(p, arg, "--view", &value) && parse_view(p, value, &out->view.view);
    }
    if (bvc_is_option(arg, "--error-scale")) {
        return bvc_take_value(p, arg, "--error-scale", &value) &&
               bvc_parse_float(p, "--error-scale", value, &out->view.error_scale_deg) &&
               (out->view.error_scale_deg > 0.0f || bvc_usage_error(p, "--error-scale: must be positive"));
    }
    if (bvc_is_option(arg, "--background")) {
        return bvc_take_value(p, arg, "--background", &value) && parse_background(p, value, &out->view);
    }
    if (bvc_is_option(arg, "--camera")) {
        if (!bvc_take_value(p, arg, "--camera", &value) ||
            !bvc_parse_int(p, "--camera", value, 0, 1 << 20, &out->view.camera.file_camera)) {
            return false;
        }
        out->view.camera.file_camera++; /* the API counts from 1; 0 is the orbit */
        return true;
    }
    if (bvc_is_option(arg, "--reference")) {
        return bvc_take_value(p, arg, "--reference", &out->compare.reference);
    }
    if (bvc_is_option(arg, "--diff")) {
        return bvc_take_value(p, arg, "--diff", &out->compare.diff_output);
    }
    if (bvc_is_option(arg, "--threshold")) {
        float threshold = 0.0f;
        if (!bvc_take_value(p, arg, "--threshold", &value) ||
            !bvc_parse_float(p, "--threshold", value, &threshold)) {
            return false;
        }
        out->compare.threshold_db = threshold;
        return threshold > 0.0f || bvc_usage_error(p, "--threshold: must be positive (decibels)");
    }
    if (strcmp(arg, "--flip-green") == 0) {
        out->view.flip_green = true;
        return true;
    }
    if (strcmp(arg, "--ignore-tangents") == 0) {
        out->view.ignore_tangents = true;
        return true;
    }
    if (strcmp(arg, "--ortho") == 0) {
        out->view.camera.orthographic = true;
        return true;
    }
    if (strcmp(arg, "--toksvig") == 0) {
        out->view.toksvig = true;
        return true;
    }
    if (strcmp(arg, "--full-textures") == 0) {
        out->full_textures = true;
        return true;
    }
    if (strcmp(arg, "--generate-tangents") == 0) {
        out->scene.generate_tangents = true;
        return true;
    }
    if (bvc_is_option(arg, "--egl-platform")) {
        return bvc_take_value(p, arg, "--egl-platform", &value) && bvc_parse_platform(p, value, &out->platform);
    }
    bool ok = true;
    if (bvc_parse_loading_option(p, arg, &out->scene, &ok)) {
        return ok;
    }
    if (arg[0] == '-' && arg[1] != '\0') {
        return bvc_usage_error(p, "unknown option '%s'", arg);
    }
    if (out->input) {
        return bvc_usage_error(p, "more than one input file ('%s' and '%s')", out->input, arg);
    }
    out->input = arg;
    return true;
}

bool parse_shot_options(int argc, char **argv, shot_options *out, char *error, size_t error_size)
{
    bvc_parser p = {.argc = argc, .argv = argv, .error = error, .error_size = error_size};
    *out = (shot_options){0};
    while (p.next < argc) {
        const char *arg = argv[p.next++];
        if (!parse_shot_option(&p, arg, out)) {
            return false;
        }
    }
    if (!out->output) {
        return bvc_usage_error(&p, "--output PATH is required");
    }
    /* One view at one size: only the texture levels it can sample are uploaded. */
    out->view.visible_texture_detail = !out->full_textures;
    if (!*out->output) {
        return bvc_usage_error(&p, "--output: the path is empty");
    }
    return true;
}
