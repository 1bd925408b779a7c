/* The view command: the shot options set the first view, a few more the window; the viewer itself
 * is the C API's (bv_viewer_run). */
#include "view_command.h"

#include "arg_parser.h"
#include "cli.h"
#include "options.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

static const char view_usage[] =
    "usage: bumpview view [FILE] [shot's view and loading options] [--size WxH] [--script FILE]\n"
    "                     [--screenshot-dir DIR] [--poll-ms N] [--no-vsync] [--timings] [-v]\n"
    "       bumpview FILE [the same options]\n";

static const char view_help[] =
    "\n"
    "Opens a window on FILE (without FILE, the built-in sample). The shot options (--normal-format,\n"
    "--shading, --view, --flip-green, --tangents, --yaw, --light, ...) set the first view; keys and\n"
    "the mouse change it from there. The scene reloads when its files change on disk.\n"
    "\n"
    "  --size WxH            window size (default 960x720)\n"
    "  --script FILE         run the input steps in FILE, then close (README, \"Viewing\")\n"
    "  --screenshot-dir DIR  where the s key saves bumpview-NNN.png (default .)\n"
    "  --poll-ms N           how often the files are checked for changes (default 250)\n"
    "  --no-vsync            swap without waiting for the display\n"
    "  --timings             print each frame's render and present times\n"
    "  -v, --verbose         print what was loaded and the frame count at the end\n"
    "\n";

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

bool is_view_shortcut(const char *arg)
{
    if (arg[0] == '-') {
        return false;
    }
    size_t length = strlen(arg);
    struct stat info;
    return stat(arg, &info) == 0 || (length > 5 && strcasecmp(arg + length - 5, ".gltf") == 0) ||
           (length > 4 && strcasecmp(arg + length - 4, ".glb") == 0);
}

typedef struct view_options {
    shot_options shot;
    bv_viewer_desc viewer;
    bool help;
} view_options;

static bool parse_view_option(bvc_parser *p, const char *arg, view_options *out)
{
    const char *value = NULL;
    bv_viewer_desc *viewer = &out->viewer;
    if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
        out->help = true;
        return true;
    }
    if (bvc_is_option(arg, "--script")) {
        return bvc_take_value(p, arg, "--script", &viewer->script_path);
    }
    if (bvc_is_option(arg, "--screenshot-dir")) {
        return bvc_take_value(p, arg, "--screenshot-dir", &viewer->screenshot_dir);
    }
    if (bvc_is_option(arg, "--poll-ms")) {
        return bvc_take_value(p, arg, "--poll-ms", &value) &&
               bvc_parse_int(p, "--poll-ms", value, 1, 60000, &viewer->poll_ms);
    }
    if (strcmp(arg, "--no-vsync") == 0) {
        viewer->window.no_vsync = true;
        return true;
    }
    if (strcmp(arg, "--timings") == 0) {
        viewer->print_frame_times = true;
        return true;
    }
    return parse_shot_option(p, arg, &out->shot);
}

/* The shot options that have no meaning in a window. */
static bool refuse_shot_only(bvc_parser *p, const shot_options *shot)
{
    const char *option = shot->output                     ? "--output"
                         : shot->compare.reference        ? "--reference"
                         : shot->compare.diff_output      ? "--diff"
                         : shot->compare.threshold_db > 0 ? "--threshold"
                         : shot->platform != BV_PLATFORM_AUTO ? "--egl-platform"
                                                          : NULL;
    return !option || bvc_usage_error(p, "view: %s is for shot (the window saves screenshots with s)", option);
}

int run_view(int argc, char **argv)
{
    char error[512];
    bvc_parser p = {.argc = argc, .argv = argv, .error = error, .error_size = sizeof error};
    view_options options = {0};
    bool ok = true;
    while (ok && p.next < argc) {
        ok = parse_view_option(&p, argv[p.next++], &options);
    }
    ok = ok && refuse_shot_only(&p, &options.shot);
    if (!ok) {
        fprintf(stderr, "bumpview: %s\n%s", error, view_usage);
        return EXIT_USAGE;
    }
    if (options.help) {
        printf("%s%s%s", view_usage, view_help, bv_viewer_help_text());
        return EXIT_OK;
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
    if (options.shot.verbose) {
        fprintf(stderr, "bumpview: %u frames, %u reloads (%u failed), %u screenshots, last frame %.1f ms\n",
                report.frames, report.reloads, report.failed_reloads, report.screenshots,
                report.last_frame_ms);
    }
    return result == BV_SUCCESS ? EXIT_OK : bvc_fail(result);
}
