/* Command-line parsing shared by the bumpview commands: options as `--name value` or
 * `--name=value`, numbers checked, errors as one message for the usage line. */
#ifndef BV_CLI_ARG_PARSER_H
#define BV_CLI_ARG_PARSER_H

#include "bumpview.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct bvc_parser {
    int argc;
    char **argv;
    int next;
    char *error;
    size_t error_size;
} bvc_parser;

/* Formats the message into the parser's error and returns false. */
bool bvc_usage_error(bvc_parser *p, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* Whether `arg` is `name` or `name=...`. */
bool bvc_is_option(const char *arg, const char *name);
/* The value of `--name value` or `--name=value`; `arg` is the option as given. */
bool bvc_take_value(bvc_parser *p, const char *arg, const char *name, const char **value);
bool bvc_parse_float(bvc_parser *p, const char *name, const char *text, float *out);
bool bvc_parse_int(bvc_parser *p, const char *name, const char *text, int min, int max, int *out);
/* The options of how a file is loaded (--scene, --allow-outside-uris, --max-buffer-size,
 * --max-image-size), into `scene`: true when `arg` is one of them, with *ok false on a usage
 * error. */
bool bvc_parse_loading_option(bvc_parser *p, const char *arg, bv_scene_desc *scene, bool *ok);
/* --egl-platform: auto, device or surfaceless. */
bool bvc_parse_platform(bvc_parser *p, const char *text, bv_platform *out);

#endif
