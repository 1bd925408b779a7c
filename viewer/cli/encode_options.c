#include "encode_options.h"

#include "arg_parser.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define FORMAT_LIST "rgb8, rg8, bc5, bc5-driver, oct8, rgb16f, all"





static bool parse_format(bvc_parser *p, const char *text, encode_options *out)
{
    if (strcmp(text, "all") == 0) {
        out->all_formats = true;
        return true;
    }
    bv_normal_format format = BV_NORMAL_FORMAT_RGB8;
    if (!bv_normal_format_from_name(text, &format) || format == BV_NORMAL_FORMAT_NONE) {
        return bvc_usage_error(p, "--format: '%s' is not one of " FORMAT_LIST, text);
    }
    out->format = format;
    return true;
}



static bool parse_one(bvc_parser *p, const char *arg, encode_options *out, bool *format_given)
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
    if (bvc_is_option(arg, "--format") || strcmp(arg, "-f") == 0) {
        *format_given = true;
        return bvc_take_value(p, arg, arg[1] == 'f' ? "-f" : "--format", &value) &&
               parse_format(p, value, out);
    }
    if (bvc_is_option(arg, "--output") || strcmp(arg, "-o") == 0) {
        return bvc_take_value(p, arg, arg[1] == 'o' ? "-o" : "--output", &out->output);
    }
    if (bvc_is_option(arg, "--threads")) {
        return bvc_take_value(p, arg, "--threads", &value) && bvc_parse_int(p, "--threads", value, 0, 256, &out->threads);
    }
    if (bvc_is_option(arg, "--egl-platform")) {
        return bvc_take_value(p, arg, "--egl-platform", &value) && bvc_parse_platform(p, value, &out->platform);
    }
    if (arg[0] == '-' && arg[1] != '\0') {
        return bvc_usage_error(p, "unknown option '%s'", arg);
    }
    if (out->input) {
        return bvc_usage_error(p, "more than one input image ('%s' and '%s')", out->input, arg);
    }
    out->input = arg;
    return true;
}

bool parse_encode_options(int argc, char **argv, encode_options *out, char *error,
                          size_t error_size)
{
    bvc_parser p = {.argc = argc, .argv = argv, .error = error, .error_size = error_size};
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
        return bvc_usage_error(&p, "encode needs an input IMAGE");
    }
    if (!format_given) {
        return bvc_usage_error(&p, "--format F is required (" FORMAT_LIST ")");
    }
    if (out->output && !*out->output) {
        return bvc_usage_error(&p, "--output: the path is empty");
    }
    if (out->all_formats && out->output) {
        return bvc_usage_error(&p, "--format all measures only: it takes no --output");
    }
    if (out->no_gpu && !out->all_formats && out->format == BV_NORMAL_FORMAT_BC5_DRIVER) {
        return bvc_usage_error(&p, "--format bc5-driver needs the GPU: the driver encodes (drop --no-gpu)");
    }
    return true;
}
