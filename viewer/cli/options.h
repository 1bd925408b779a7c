/* The options that several commands share, as tables for the argument parser: shot's own (which
 * export takes too and view refuses), how a view is drawn (shot, view, export), how a file is
 * loaded (shot, view, export, inspect) and the comparison (shot). */
#ifndef BV_CLI_OPTIONS_H
#define BV_CLI_OPTIONS_H

#include "arg_parser.h"
#include "bumpview.h"
#include "cli.h"

#include <stdbool.h>

typedef struct bvc_shot_options {
    const char *input;  /* NULL: the built-in sample */
    const char *output;
    bv_scene_desc scene; /* path filled from input */
    bv_target_desc target;
    bv_view_desc view;
    /* --environment: a file, "neutral" or "none"; NULL: "neutral". Loaded into view.environment
     * by bvc_load_environment. */
    const char *environment;
    bv_platform platform;
    bvc_compare_options compare;
    bool verbose;
    bool timings;
    bool full_textures; /* upload every mip level, not only those the shot can sample */
} bvc_shot_options;

/* Into a bvc_shot_options: -o, --size, --samples, --full-textures, --egl-platform, --timings,
 * -v. */
extern const bvc_option bvc_shot_option_table[];
extern const int bvc_shot_option_count;
/* Into a bvc_shot_options: the camera, the light, the formats, debug views and tangents. */
extern const bvc_option bvc_drawing_options[];
extern const int bvc_drawing_option_count;
/* Into a bv_scene_desc: --scene, --allow-outside-uris, --max-buffer-size, --max-image-size. */
extern const bvc_option bvc_loading_options[];
extern const int bvc_loading_option_count;
/* Into a bvc_compare_options: --reference, --threshold, --diff. */
extern const bvc_option bvc_comparison_options[];
extern const int bvc_comparison_option_count;

/* bv_normal_format_name as a bvc_name_fn. */
bvc_name_fn bvc_format_name;
/* --size WxH into a bv_target_desc. */
bvc_option_fn bvc_size_value;
/* --egl-platform into a bv_platform. */
bvc_option_fn bvc_platform_value;
/* The one input FILE, into a const char * (NULL until given). */
bvc_positional_fn bvc_take_input;

/* Parses the arguments of a command that writes --output PATH (shot, export): BVC_PARSED, or the
 * exit code when there is nothing to run: a usage error printed (with bvc_usage_text), or the
 * help. */
int bvc_parse_output_command(const bvc_command_line *line, int argc, char **argv,
                             const char *const *output);

/* Loads the input (or the sample), printing what was loaded with --verbose (shot_command.c). */
bv_result bvc_load_scene(bvc_shot_options *options, bv_scene **scene);
/* Loads --environment into options->view.environment (NULL for none; shading other than PBR
 * needs none, so none is loaded); destroy it after the last render. */
bv_result bvc_load_environment(bvc_shot_options *options, bv_environment **environment);

#endif
