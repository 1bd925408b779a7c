/* `bumpview shot [FILE] --output PATH`: one view rendered headless (EGL) and written, compared
 * with a reference when asked. */
#include "options.h"

#include <stdio.h>
#include <string.h>
#include <sys/resource.h>

static const char shot_usage[] =
    "usage: bumpview shot [FILE] --output PATH [options] [--reference REF.png [--threshold DB]\n"
    "                     [--diff DIFF.png]]\n";

static const char shot_about[] =
    "bumpview shot: render headless (EGL) and write an image. FILE is a .gltf or .glb file;\n"
    "without it, the built-in sample (a brick panel and a bumpy sphere).\n";

/* ---- --timings ------------------------------------------------------------------------------- */

typedef struct phase_clock {
    bool enabled;
    double started;
} phase_clock;

/* The parts of a phase, indented under it. */
static void print_part(const char *part, double ms)
{
    fprintf(stderr, "timing:   %-24s %9.3f ms\n", part, ms);
}

/* Where the scene's load went (bv_load_report). */
static void print_load_parts(const phase_clock *clock, const bv_scene *scene)
{
    bv_scene_info info;
    if (!clock->enabled) {
        return;
    }
    bv_scene_get_info(scene, &info);
    print_part("parse", info.load.parse_ms);
    print_part("convert", info.load.convert_ms);
    print_part("image-decode", info.load.image_decode_ms);
    print_part("tangents", info.load.tangents_ms);
}

/* Where the render went (bv_render_stats). */
static void print_render_stats(const phase_clock *clock, const bv_target *target)
{
    bv_render_stats s;
    if (!clock->enabled || bv_target_get_render_stats(target, &s) != BV_SUCCESS) {
        return;
    }
    print_part("texture-prepare", s.texture_prepare_ms);
    print_part("texture-upload", s.texture_upload_ms);
    print_part("geometry-upload", s.geometry_upload_ms);
    print_part("programs", s.program_ms);
    print_part("draw", s.draw_ms);
    fprintf(stderr, "timing:   texture levels %u uploaded, %u left out\n",
            s.texture_levels_uploaded, s.texture_levels_left_out);
}

static void print_context_start(const phase_clock *clock, const bvc_context_start *start)
{
    if (!clock->enabled) {
        return;
    }
    fprintf(stderr, "timing:   %-24s %9.3f ms (its own thread, during the scene)\n", "context",
            start->ms);
    fprintf(stderr, "timing:   %-24s %9.3f ms (its own thread, after the context)\n", "target",
            start->target_ms);
}

/* Prints the time since the previous phase ended, and the peak memory so far: where it grew. */
static void phase_done(phase_clock *clock, const char *phase)
{
    double now = bv_now_ms();
    if (clock->enabled) {
        struct rusage usage;
        getrusage(RUSAGE_SELF, &usage);
        fprintf(stderr, "timing: %-10s %9.3f ms   peak %7.1f MiB\n", phase, now - clock->started,
                (double)usage.ru_maxrss / 1024.0);
    }
    clock->started = now;
}

static void print_total(const phase_clock *clock, double start)
{
    struct rusage usage;
    if (!clock->enabled) {
        return;
    }
    getrusage(RUSAGE_SELF, &usage);
    fprintf(stderr, "timing: %-10s %9.3f ms\n", "total", bv_now_ms() - start);
    fprintf(stderr, "memory: peak %ld KiB\n", usage.ru_maxrss);
}

/* ---- the shot -------------------------------------------------------------------------------- */

bv_result bvc_load_scene(bvc_shot_options *options, bv_scene **scene)
{
    options->scene.path = options->input;
    options->scene.log = bvc_print_log;
    options->scene.log_user_data = &options->verbose;
    bv_result result = bv_scene_create(&options->scene, scene);
    if (result == BV_SUCCESS && options->pose.timed) {
        result = bv_scene_pose(*scene, &options->pose.desc);
    }
    if (result == BV_SUCCESS && options->verbose) {
        bvc_print_scene(*scene, options->input);
    }
    return result;
}

bv_result bvc_load_environment(bvc_shot_options *options, bv_environment **environment)
{
    *environment = NULL;
    const char *name = options->environment ? options->environment : "neutral";
    if (strcmp(name, "none") == 0 || options->view.shading != BV_SHADING_PBR) {
        options->view.environment = NULL;
        return BV_SUCCESS;
    }
    bv_environment_desc desc = {.path = strcmp(name, "neutral") == 0 ? NULL : name,
                                .log = bvc_print_log, .log_user_data = &options->verbose};
    bv_result result = bv_environment_load(&desc, environment);
    options->view.environment = *environment;
    return result;
}

/* A render's failure is about the file drawn: its name goes in front where the library's
 * message lacks it (a GL failure, say). */
static int render_failure(const bvc_shot_options *options, bv_result result)
{
    return bvc_fail_about(result, options->input ? options->input : "the built-in sample");
}

/* Renders, writes and compares; returns the exit code. */
static int render_and_write(const bvc_shot_options *options, bv_target *target, bv_scene *scene,
                            phase_clock *clock)
{
    bv_image image = {0};
    bv_result result = bv_render(target, scene, &options->view);
    if (result != BV_SUCCESS) {
        return render_failure(options, result);
    }
    phase_done(clock, "render");
    print_render_stats(clock, target);
    result = bv_target_read_image(target, &image);
    if (result == BV_SUCCESS) {
        phase_done(clock, "read-back");
        result = bv_image_write(&image, options->output);
    }
    int code = result == BV_SUCCESS ? EXIT_OK : bvc_fail(result);
    if (result == BV_SUCCESS) {
        phase_done(clock, "encode");
    }
    if (result == BV_SUCCESS && options->compare.reference) {
        code = bvc_compare_with_reference(&image, options->output, &options->compare);
        phase_done(clock, "compare");
    }
    bv_image_free(&image);
    return code;
}

/* --frames: the sequence posed frame by frame into numbered files, the camera held where the
 * first frame puts it. Without --frames, the one shot. */
static int render_frames(bvc_shot_options *options, bv_target *target, bv_scene *scene, phase_clock *clock)
{
    bvc_frames frames;
    if (!options->pose.frames) {
        return render_and_write(options, target, scene, clock);
    }
    bvc_parse_frames(options->pose.frames, &frames); /* checked by parse_shot */
    double started = bv_now_ms();
    for (uint32_t i = 0; i < frames.count; i++) {
        options->pose.desc.time = frames.start + (float)i * frames.step;
        bv_result result = bv_scene_pose(scene, &options->pose.desc);
        if (result != BV_SUCCESS) {
            return bvc_fail(result);
        }
        if (i == 0) {
            bvc_hold_camera(&options->view, &options->target, scene);
        }
        char path[4096];
        bvc_frame_path(options->output, i, path, sizeof path); /* checked by parse_shot */
        bvc_shot_options frame = *options;
        frame.output = path;
        int code = render_and_write(&frame, target, scene, clock);
        if (code != EXIT_OK) {
            return code;
        }
    }
    if (options->timings || options->verbose) {
        double ms = bv_now_ms() - started;
        fprintf(stderr, "frames: %u in %.1f ms, %.2f ms per frame\n", frames.count, ms, ms / frames.count);
    }
    return EXIT_OK;
}

/* The context and target are made on another thread while this one loads the scene. A bad input
 * file is still reported first, and alone. Returns the exit code. */
static int load_render_and_write(bvc_shot_options *options, phase_clock *clock)
{
    bvc_context_start start;
    bv_context_desc context_desc = {
        .platform = options->platform, .log = bvc_print_log, .log_user_data = &options->verbose};
    bvc_context_start_begin(&start, &context_desc, &options->target);
    bv_scene *scene = NULL;
    options->scene.drop_decoded_images = true; /* one render: each image is needed once */
    bv_result result = bvc_load_scene(options, &scene);
    bv_environment *environment = NULL;
    if (result == BV_SUCCESS) {
        result = bvc_load_environment(options, &environment);
    }
    bv_context *context = NULL;
    bv_target *target = NULL;
    bv_result context_result = bvc_context_start_finish(&start, &context, &target);
    int code = EXIT_OK;
    bool rendered = false;
    if (result != BV_SUCCESS) {
        code = bvc_fail(result);
    } else {
        phase_done(clock, "scene");
        print_load_parts(clock, scene);
        if (context_result != BV_SUCCESS) {
            fprintf(stderr, "bumpview: error: %s\n", start.error);
            code = bvc_exit_code_for(context_result);
        }
    }
    if (code == EXIT_OK) {
        print_context_start(clock, &start);
        if (options->verbose) {
            bvc_print_context(context);
        }
        code = render_frames(options, target, scene, clock);
        rendered = true;
    }
    bv_target_destroy(target);
    bv_scene_destroy(scene);
    bv_context_destroy(context);
    bv_environment_destroy(environment);
    if (rendered) {
        phase_done(clock, "teardown");
    }
    return code;
}

static const bvc_option frame_options[] = {
    {.name = "--frames", .value = "START:END:STEP", .parse = bvc_store_string,
     .offset = offsetof(bvc_pose_options, frames),
     .help = "an image sequence in one process: the animations posed at START, START+STEP, ... up "
             "to END (seconds), frame i written to the output path with its %d conversion (such "
             "as shot_%04d.png) filled with i, or else with _NNNN before the extension; the "
             "camera stays where the first frame frames it"},
};

/* Parses the arguments after "shot"; BVC_PARSED, or the exit code when there is nothing to run
 * (a usage error, or the help printed). */
static int parse_shot(int argc, char **argv, bvc_shot_options *out)
{
    const bvc_option_group groups[] = {
        {.title = "options:", .options = bvc_shot_option_table, .count = bvc_shot_option_count,
         .target = out},
        {.title = "camera and drawing options:", .options = bvc_drawing_options,
         .count = bvc_drawing_option_count, .target = out},
        {.title = "animation:", .options = bvc_pose_option_table, .count = bvc_pose_option_count,
         .target = &out->pose},
        {.title = "image sequence:", .options = frame_options, .count = BVC_COUNT_OF(frame_options),
         .target = &out->pose},
        {.title = "loading options:", .options = bvc_loading_options,
         .count = bvc_loading_option_count, .target = &out->scene},
        {.title = "comparison:", .options = bvc_comparison_options,
         .count = bvc_comparison_option_count, .target = &out->compare},
    };
    const bvc_command_line line = {
        .usage = shot_usage, .about = shot_about, .epilog = bvc_exit_codes_text,
        .groups = groups, .group_count = BVC_COUNT_OF(groups),
        .positional = bvc_take_input, .positional_target = &out->input};
    int code = bvc_parse_output_command(&line, argc, argv, &out->output);
    if (code == BVC_PARSED && out->pose.frames) {
        bvc_frames frames;
        char path[4096];
        if (!bvc_parse_frames(out->pose.frames, &frames)) {
            return bvc_usage_failure("--frames takes START:END:STEP, seconds with END >= START and STEP > 0 "
                                     "(at most 100000 frames)", bvc_usage_text);
        }
        if (!bvc_frame_path(out->output, 0, path, sizeof path)) {
            return bvc_usage_failure("--frames: the output path may hold one %d conversion (such as %04d) and "
                                     "no other", bvc_usage_text);
        }
        out->pose.timed = true;
    }
    /* One view at one size: only the texture levels it can sample are uploaded. */
    out->view.visible_texture_detail = !out->full_textures;
    return code;
}

static int run_shot(int argc, char **argv)
{
    bvc_shot_options options = {0};
    int code = parse_shot(argc, argv, &options);
    if (code != BVC_PARSED) {
        return code;
    }
    phase_clock clock = {.enabled = options.timings, .started = bv_now_ms()};
    double start = clock.started;
    code = load_render_and_write(&options, &clock);
    if (code == EXIT_OK || code == EXIT_DIFFERENT) {
        print_total(&clock, start);
    }
    return code;
}

const bvc_command bvc_shot_command = {
    .name = "shot",
    .summary = "render a file (or the built-in sample) headless and write an image",
    .run = run_shot,
};
