/* Command-line parsing for the bumpview command. */
#ifndef BV_CLI_OPTIONS_H
#define BV_CLI_OPTIONS_H

#include "arg_parser.h"
#include "bumpview.h"
#include "compare.h"

#include <stdbool.h>

typedef struct shot_options {
    const char *input;  /* NULL: the built-in sample */
    const char *output;
    bv_scene_desc scene; /* path filled from input */
    bv_target_desc target;
    bv_view_desc view;
    bv_platform platform;
    bvc_compare_options compare;
    bool verbose;
    bool timings;
    bool full_textures; /* upload every mip level, not only those the shot can sample */
} shot_options;

/* One option (or the input file) of those after "shot", `arg` taken from the parser already;
 * false on a usage error. The view command reads the same options. */
bool parse_shot_option(bvc_parser *p, const char *arg, shot_options *out);
/* Parses the arguments after "shot". On a usage error returns false with a message in `error`. */
bool parse_shot_options(int argc, char **argv, shot_options *out, char *error, size_t error_size);

#endif
