#include "arg_parser.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool bvc_usage_error(bvc_parser *p, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(p->error, p->error_size, format, args);
    va_end(args);
    return false;
}

bool bvc_take_value(bvc_parser *p, const char *arg, const char *name, const char **value)
{
    size_t length = strlen(name);
    if (arg[length] == '=') {
        *value = arg + length + 1;
        return true;
    }
    if (p->next >= p->argc) {
        return bvc_usage_error(p, "%s needs a value", name);
    }
    *value = p->argv[p->next++];
    return true;
}

bool bvc_parse_float(bvc_parser *p, const char *name, const char *text, float *out)
{
    char *end = NULL;
    errno = 0;
    double value = strtod(text, &end);
    if (end == text || *end != '\0' || errno != 0 || !isfinite(value)) {
        return bvc_usage_error(p, "%s: '%s' is not a number", name, text);
    }
    *out = (float)value;
    return true;
}

bool bvc_parse_int(bvc_parser *p, const char *name, const char *text, int min, int max, int *out)
{
    char *end = NULL;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno != 0 || value < min || value > max) {
        return bvc_usage_error(p, "%s: '%s' is not a whole number from %d to %d", name, text, min, max);
    }
    *out = (int)value;
    return true;
}

bool bvc_parse_platform(bvc_parser *p, const char *text, bv_platform *out)
{
    if (strcmp(text, "auto") == 0) {
        *out = BV_PLATFORM_AUTO;
    } else if (strcmp(text, "device") == 0) {
        *out = BV_PLATFORM_DEVICE;
    } else if (strcmp(text, "surfaceless") == 0) {
        *out = BV_PLATFORM_SURFACELESS;
    } else {
        return bvc_usage_error(p, "--egl-platform: '%s' is not one of auto, device, surfaceless", text);
    }
    return true;
}

bool bvc_is_option(const char *arg, const char *name)
{
    size_t length = strlen(name);
    return strncmp(arg, name, length) == 0 && (arg[length] == '\0' || arg[length] == '=');
}

bool bvc_parse_loading_option(bvc_parser *p, const char *arg, bv_scene_desc *scene, bool *ok)
{
    const char *value = NULL;
    int number = 0;
    if (bvc_is_option(arg, "--scene")) {
        scene->override_scene = true;
        *ok = bvc_take_value(p, arg, "--scene", &value) &&
              bvc_parse_int(p, "--scene", value, 0, 1 << 30, &scene->scene);
    } else if (strcmp(arg, "--allow-outside-uris") == 0) {
        scene->allow_outside_uris = true;
    } else if (bvc_is_option(arg, "--max-buffer-size")) {
        *ok = bvc_take_value(p, arg, "--max-buffer-size", &value) &&
              bvc_parse_int(p, "--max-buffer-size", value, 1, 1 << 20, &number);
        scene->max_buffer_bytes = (uint64_t)number << 20;
    } else if (bvc_is_option(arg, "--max-image-size")) {
        *ok = bvc_take_value(p, arg, "--max-image-size", &value) &&
              bvc_parse_int(p, "--max-image-size", value, 1, 1 << 20, &number);
        scene->max_image_side = (uint32_t)number;
    } else {
        return false;
    }
    return true;
}
