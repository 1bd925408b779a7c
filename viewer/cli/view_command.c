/* `bumpview view [FILE] [options]` (and `bumpview FILE`): the interactive window. Shot's drawing
 * options set the first view, a few more the window; the viewer itself is the C API's
 * (bv_viewer_run). */
#include "options.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

static const char view_usage[] =
    "usage: bumpview view [FILE] [shot's view and loading options] [--size WxH] [--script FILE]\n"
    "                     [--screenshot-dir DIR] [--poll-ms N] [--no-vsync] [--timings] [-v]\n"
    "       bumpview FILE [the same options]\n";

static const char view_about[] =
    "Opens a window on FILE (without FILE, the built-in sample). The drawing options set the first\n"
    "view; keys and the mouse change it from there. The scene reloads when its files change on\n"
    "disk.\n";

typedef struct view_options {
    bvc_shot_options shot;
    bv_viewer_desc viewer;
} view_options;

#define VIEW(field) offsetof(view_options, field)

static const bvc_option view_option_table[] = {
    {.name = "--size", .value = "WxH", .parse = bvc_size_value, .offset = VIEW(shot.target),
     .help = "window size (default 960x720)"},
    {.name = "--samples", .value = "N", .parse = bvc_store_int, .offset = VIEW(shot.target.samples),
     .min = 1, .max = 64,
     .help = "MSAA samples of each frame (default 4; 1 = off)"},
    {.name = "--script", .value = "FILE", .parse = bvc_store_string,
     .offset = VIEW(viewer.script_path),
     .help = "run the input steps in FILE, then close (README, \"Viewing\")"},
    {.name = "--screenshot-dir", .value = "DIR", .parse = bvc_store_string,
     .offset = VIEW(viewer.screenshot_dir),
     .help = "where the s key saves bumpview-NNN.png (default .)"},
    {.name = "--poll-ms", .value = "N", .parse = bvc_store_int, .offset = VIEW(viewer.poll_ms),
     .min = 1, .max = 60000,
     .help = "how often the files are checked for changes (default 250)"},
    {.name = "--no-vsync", .offset = VIEW(viewer.window.no_vsync),
     .help = "swap without waiting for the display"},
    {.name = "--timings", .offset = VIEW(viewer.print_frame_times),
     .help = "print each frame's render and present times"},
    {.name = "--verbose", .short_name = 'v', .offset = VIEW(shot.verbose),
     .help = "print what was loaded and the frame count at the end"},
};

static void print_view_log(bv_log_level level, const char *message, void *user_data)
{
    (void)user_data;
    if (level == BV_LOG_INFO) {
        printf("%s\n", message);
        fflush(stdout);
    } else {
        fprintf(stderr, "bumpview: %s\n", message);
    }
}

bool bvc_is_view_shortcut(const char *arg)
{
    if (arg[0] == '-') {
        return false;
    }
    size_t length = strlen(arg);
    struct stat info;
    return stat(arg, &info) == 0 || (length > 5 && strcasecmp(arg + length - 5, ".gltf") == 0) ||
           (length > 4 && strcasecmp(arg + length - 4, ".glb") == 0);
}

/* Shot's options that have no meaning in a window are parsed, to be refused by name. */
static int parse_view(int argc, char **argv, view_options *out)
{
    static const char refusal[] = "view: %s is for shot (the window saves screenshots with s)";
    const bvc_option_group groups[] = {
        {.title = "options:", .options = view_option_table,
         .count = BVC_COUNT_OF(view_option_table), .target = out},
        {.title = "drawing options, the first view (see 'bumpview shot --help'):",
         .options = bvc_drawing_options, .count = bvc_drawing_option_count, .target = &out->shot,
         .style = BVC_BRIEF},
        {.title = "loading options (see 'bumpview shot --help'):", .options = bvc_loading_options,
         .count = bvc_loading_option_count, .target = &out->shot.scene, .style = BVC_BRIEF},
        {.options = bvc_shot_option_table, .count = bvc_shot_option_count, .style = BVC_REFUSED,
         .note = refusal},
        {.options = bvc_comparison_options, .count = bvc_comparison_option_count,
         .style = BVC_REFUSED, .note = refusal},
    };
    const bvc_command_line line = {
        .usage = view_usage, .about = view_about, .epilog = bv_viewer_help_text(),
        .groups = groups, .group_count = BVC_COUNT_OF(groups),
        .positional = bvc_take_input, .positional_target = &out->shot.input};
    int code = bvc_parse_arguments(&line, argc, argv, view_usage);
    if (code != BVC_PARSED) {
        return code;
    }
    return BVC_PARSED;
}

static int run_view(int argc, char **argv)
{
    view_options options = {0};
    int code = parse_view(argc, argv, &options);
    if (code != BVC_PARSED) {
        return code;
    }
    bv_environment *environment = NULL;
    bv_result loaded = bvc_load_environment(&options.shot, &environment);
    if (loaded != BV_SUCCESS) {
        return bvc_fail(loaded);
    }
    bv_viewer_desc desc = options.viewer;
    desc.scene = options.shot.scene;
    desc.scene.path = options.shot.input;
    desc.view = options.shot.view;
    desc.window.width = options.shot.target.width;
    desc.window.height = options.shot.target.height;
    desc.samples = options.shot.target.samples;
    desc.log = print_view_log;
    bv_viewer_report report;
    bv_result result = bv_viewer_run(&desc, &report);
    bv_environment_destroy(environment);
    if (options.shot.verbose) {
        fprintf(stderr, "bumpview: %u frames, %u reloads (%u failed), %u screenshots, last frame "
                        "%.1f ms\n", report.frames, report.reloads, report.failed_reloads,
                report.screenshots, report.last_frame_ms);
    }
    return result == BV_SUCCESS ? EXIT_OK : bvc_fail(result);
}

const bvc_command bvc_view_command = {
    .name = "view",
    .summary = "open a window on a file: orbit, zoom, switch formats and views with keys",
    .run = run_view,
};
