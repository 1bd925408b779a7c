#include "encode_options.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FORMAT_LIST "rgb8, rg8, bc5, bc5-driver, oct8, rgb16f, all"

typedef struct parser {
    int argc;
    char **argv;
    int next;
    char *error;
    size_t error_size;
} parser;

static bool usage_error(parser *p, const char *format, ...)
{
    va_list args;
    va_start(args, format);
    vsnprintf(p->error, p->error_size, format, args);
    va_end(args);
    return false;
}

static bool is_option(const char *arg, const char *name)
{
    size_t length = strlen(name);
    return strncmp(arg, name, length) == 0 && (arg[length] == '\0' || arg[length] == '=');
}

/* The value of `--name value` or `--name=value`; `arg` is the option as given. */
static bool take_value(parser *p, const char *arg, const char *name, const char **value)
{
    size_t length = strlen(name);
    if (arg[length] == '=') {
        *value = arg + length + 1;
        return true;
    }
    if (p->next >= p->argc) {
        return usage_error(p, "%s needs a value", name);
    }
    *value = p->argv[p->next++];
    return true;
}

static bool parse_format(parser *p, const char *text, encode_options *out)
{
    if (strcmp(text, "all") == 0) {
        out->all_formats = true;
        return true;
    }
    bv_normal_format format = BV_NORMAL_FORMAT_RGB8;
    if (!bv_normal_format_from_name(text, &format) || format == BV_NORMAL_FORMAT_NONE) {
        return usage_error(p, "--format: '%s' is not one of " FORMAT_LIST, text);
    }
    out->format = format;
    return true;
}

static bool parse_threads(parser *p, const char *text, int *out)
{
    char *end = NULL;
    errno = 0;
    long value = strtol(text, &end, 10);
    if (end == text || *end != '\0' || errno != 0 || value < 0 || value > 256) {
        return usage_error(p, "--threads: '%s' is not a whole number from 0 to 256", text);
    }
    *out = (int)value;
    return true;
}

static bool parse_platform(parser *p, const char *text, bv_platform *out)
{
    if (strcmp(text, "auto") == 0) {
        *out = BV_PLATFORM_AUTO;
    } else if (strcmp(text, "device") == 0) {
        *out = BV_PLATFORM_DEVICE;
    } else if (strcmp(text, "surfaceless") == 0) {
        *out = BV_PLATFORM_SURFACELESS;
    } else {
        return usage_error(p, "--egl-platform: '%s' is not one of auto, device, surfaceless", text);
    }
    return true;
}

static bool parse_one(parser *p, const char *arg, encode_options *out, bool *format_given)
{
    const char *value = NULL;
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
        out->help = true;
        return true;
    }
    if (strcmp(arg, "--json") == 0) {
        out->json = true;
        return true;
    }
    if (strcmp(arg, "--no-gpu") == 0) {
        out->no_gpu = true;
        return true;
    }
    if (is_option(arg, "--format") || strcmp(arg, "-f") == 0) {
        *format_given = true;
        return take_value(p, arg, arg[1] == 'f' ? "-f" : "--format", &value) &&
               parse_format(p, value, out);
    }
    if (is_option(arg, "--output") || strcmp(arg, "-o") == 0) {
        return take_value(p, arg, arg[1] == 'o' ? "-o" : "--output", &out->output);
    }
    if (is_option(arg, "--threads")) {
        return take_value(p, arg, "--threads", &value) && parse_threads(p, value, &out->threads);
    }
    if (is_option(arg, "--egl-platform")) {
        return take_value(p, arg, "--egl-platform", &value) && parse_platform(p, value, &out->platform);
    }
    if (arg[0] == '-' && arg[1] != '\0') {
        return usage_error(p, "unknown option '%s'", arg);
    }
    if (out->input) {
        return usage_error(p, "more than one input image ('%s' and '%s')", out->input, arg);
    }
    out->input = arg;
    return true;
}

bool parse_encode_options(int argc, char **argv, encode_options *out, char *error,
                          size_t error_size)
{
    parser p = {.argc = argc, .argv = argv, .error = error, .error_size = error_size};
    *out = (encode_options){0};
    bool format_given = false;
    while (p.next < argc) {
        if (!parse_one(&p, argv[p.next++], out, &format_given)) {
            return false;
        }
    }
    if (out->help) {
        return true;
    }
    if (!out->input) {
        return usage_error(&p, "encode needs an input IMAGE");
    }
    if (!format_given) {
        return usage_error(&p, "--format F is required (" FORMAT_LIST ")");
    }
    if (out->output && !*out->output) {
        return usage_error(&p, "--output: the path is empty");
    }
    if (out->all_formats && out->output) {
        return usage_error(&p, "--format all measures only: it takes no --output");
    }
    if (out->no_gpu && !out->all_formats && out->format == BV_NORMAL_FORMAT_BC5_DRIVER) {
        return usage_error(&p, "--format bc5-driver needs the GPU: the driver encodes (drop --no-gpu)");
    }
    return true;
}
