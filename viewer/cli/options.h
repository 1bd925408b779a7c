/* The options that several commands share, as tables for the argument parser: shot's own (which
 * export takes too and view refuses), how a view is drawn (shot, view, export), how a file is
 * loaded (shot, view, export, inspect) and the comparison (shot). */
#ifndef BV_CLI_OPTIONS_H
#define BV_CLI_OPTIONS_H

#include "arg_parser.h"
#include "bumpview.h"
#include "cli.h"

#include <stdbool.h>

/* --time, --animation, --frames, --bake-pose. */
typedef struct bvc_pose_options {
    bool timed;         /* --time or --animation given: pose desc, else the scene as authored */
    bv_pose_desc desc;
    const char *frames; /* shot --frames START:END:STEP */
    bool bake;          /* export --bake-pose */
} bvc_pose_options;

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
    bvc_pose_options pose;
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
/* Into a bvc_pose_options: --time, --animation (shot, export, view). */
extern const bvc_option bvc_pose_option_table[];
extern const int bvc_pose_option_count;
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
/* shot --frames (shot_frames.c): START:END:STEP, `count` frames from START by STEP up to END
 * (included when a whole number of steps reaches it); false when it is not that. */
typedef struct bvc_frames {
    float start, end, step;
    uint32_t count;
} bvc_frames;
bool bvc_parse_frames(const char *text, bvc_frames *out);
/* Frame `index`'s file: `output` with a printf %d conversion (%04d, ...) formats it; without one
 * the number goes before the extension as _NNNN ("shot.png" -> "shot_0003.png"). false: `output`
 * has another conversion, or the path is too long. */
bool bvc_frame_path(const char *output, uint32_t index, char *out, size_t size);
/* Fixes the orbit's target and distance where they are left to framing (from the scene as
 * posed now), so that a sequence's camera stays still while the scene moves. */
void bvc_hold_camera(bv_view_desc *view, const bv_target_desc *target, const bv_scene *scene);

/* Loads --environment into options->view.environment (NULL for none; shading other than PBR
 * needs none, so none is loaded); destroy it after the last render. */
bv_result bvc_load_environment(bvc_shot_options *options, bv_environment **environment);

#endif
