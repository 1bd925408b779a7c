/* The bumpview command: a client of the thin C API (bumpview.h) and nothing else. */
#include "bumpview.h"
#include "cli.h"
#include "compare.h"
#include "context_start.h"
#include "encode_command.h"
#include "huge_pages.h"
#include "inspect_command.h"
#include "options.h"
#include "view_command.h"

#include <stdio.h>
#include <string.h>
#include <sys/resource.h>

static const char usage_text[] =
    "usage: bumpview shot [FILE] --output PATH [options] [--reference REF.png [--threshold DB]\n"
    "                     [--diff DIFF.png]]\n"
    "       bumpview diff A.png B.png [--diff DIFF.png] [--threshold DB]\n"
    "       bumpview batch JOBS.json [--summary SUMMARY.json] [--output-dir DIR] [-v]\n"
    "       bumpview export FILE --output OUT.glb [--generate-tangents] [loading options]\n"
    "       bumpview encode IMAGE --format F [--output OUT.dds] [--json] [--threads N]\n"
    "       bumpview inspect FILE [--json] [--strict] [loading options]\n"
    "       bumpview view [FILE] [options]   (or bumpview FILE): an interactive window\n"
    "       bumpview --help | --version\n";

static const char help_text[] =
    "bumpview " BV_VERSION_STRING ": a glTF 2.0 viewer for normal mapping\n"
    "\n"
    "commands:\n"
    "  shot [FILE] --output PATH   render headless (EGL) and write an image; without FILE,\n"
    "                              the built-in sample (a brick panel and a bumpy sphere)\n"
    "  export FILE --output OUT.glb  write the drawn scene back as binary glTF with TANGENTs:\n"
    "                              the file's where present, MikkTSpace's elsewhere (all of them\n"
    "                              MikkTSpace's with --generate-tangents)\n"
    "  view [FILE]                 open a window: orbit, pan, zoom, switch formats, shading,\n"
    "                              debug views and tangents with keys, reload on save; see\n"
    "                              'bumpview view --help' (bumpview FILE does the same)\n"
    "  encode IMAGE --format F     encode a normal map in a storage format, measure its error\n"
    "                              against the float mip chain and its GPU cost; see\n"
    "                              'bumpview encode --help'\n"
    "  inspect FILE                what is in a glTF file and what is wrong with it: counts,\n"
    "                              GPU memory, UVs, normals, tangents, normal maps, extensions;\n"
    "                              see 'bumpview inspect --help'\n"
    "\n";

/* C guarantees string literals of 4095 characters only: the help is in parts. */
static const char help_text_shot[] =
    "shot options:\n"
    "  -o, --output PATH           image to write; the format follows the extension (.png, .jpg,\n"
    "                              .tif, .exr, ...); written whole or not at all\n"
    "  --size WxH                  image size in pixels (default 640x480)\n"
    "  --samples N                 MSAA samples (default 4; 1 = off)\n"
    "  --yaw DEG --pitch DEG       orbit the camera about the scene (default 0, 0: from +Z)\n"
    "  --distance D --fov DEG      camera distance (default: framed on the scene), vertical FOV (45)\n"
    "  --light AZ,EL               key light direction in degrees: azimuth about +Y from +Z toward\n"
    "                              +X, elevation above the horizon (default about -33,34)\n"
    "  --normal-format F           how normal maps are stored on the GPU: rgb8 (as stored,\n"
    "                              default), rg8 (z rebuilt), bc5 (our BC5 encoder), bc5-driver\n"
    "                              (the driver encodes), oct8 (hemi-octahedral), rgb16f (float\n"
    "                              reference) or none (normal mapping off)\n"
    "  --toksvig                   lower the specular exponent where minified normals spread\n"
    "  --full-textures             upload every mip level (by default only the levels this view\n"
    "                              at this size can sample: the same pixels, less time)\n"
    "  --shading S                 pbr (glTF metallic-roughness, default) or phong (the\n"
    "                              lecture's Blinn-Phong with the key light)\n"
    "  --view V                    lit (default), normal, tangent, bitangent, uv0, normal-texel,\n"
    "                              tangent-normal or error (angle to the float reference)\n"
    "  --error-scale DEG           the error view's white point (default 2 degrees)\n"
    "  --flip-green                flip the normal map's green channel (the other convention)\n"
    "  --ignore-tangents           draw with a constant tangent instead of the vertex tangents\n"
    "  --ortho                     orthographic orbit camera, framed on the scene\n"
    "  --camera N                  the file's camera N (as placed in the drawn scene)\n"
    "  --background R,G,B          clear colour, sRGB from 0 to 1 (default 0.21,0.22,0.25)\n"
    "  --tangents T                file: the file's TANGENT where present, else MikkTSpace\n"
    "                              (default); generate: MikkTSpace always; derivative: per\n"
    "                              pixel from screen-space derivatives (for comparison)\n"
    "  --shininess S               Blinn-Phong exponent (default 16; phong shading)\n"
    "  --scene N                   draw scene N instead of the file's default scene\n"
    "  --allow-outside-uris        let URIs reach files outside the asset's folder (refused by\n"
    "                              default, symbolic links included)\n"
    "  --max-buffer-size MIB       largest buffer, data: URI or image file read (default 1024)\n"
    "  --max-image-size PIXELS     largest image side decoded (default 16384)\n"
    "  --egl-platform P            auto (default), device or surfaceless; also BV_EGL_PLATFORM\n"
    "  --timings                   print the time of each phase and the peak memory (stderr)\n"
    "  -v, --verbose               print the EGL platform, OpenGL version, renderer, scene\n"
    "\n"
    "";

static const char help_text_comparison[] =
    "comparison (shot --reference, diff):\n"
    "  --reference REF             compare the render with REF; exit 1 when it differs\n"
    "  --threshold DB              YIQ PSNR below which images differ (default 40)\n"
    "  --diff PATH                 write a heat-map diff image\n"
    "\n"
    "exit codes:\n"
    "  0  success (and within the threshold)\n"
    "  1  the images differ beyond the threshold\n"
    "  2  usage error\n"
    "  3  bad input file\n"
    "  4  rendering or system error (no EGL/OpenGL, output not writable, ...)\n";

typedef struct phase_clock {
    bool enabled;
    double started;
} phase_clock;

/* The parts of a phase, indented under it. */
static void print_part(const char *part, double ms)
{
    fprintf(stderr, "timing:   %-24s %9.3f ms\n", part, ms);
}

/* With --timings, where the scene's load went (bv_load_report). */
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

/* With --timings, where the render went (bv_render_stats). */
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

/* Prints the time since the previous phase ended, and the peak memory so far: where it grew. */
static void phase_done(phase_clock *clock, const char *phase)
{
    double now = bvc_now_ms();
    if (clock->enabled) {
        struct rusage usage;
        getrusage(RUSAGE_SELF, &usage);
        fprintf(stderr, "timing: %-10s %9.3f ms   peak %7.1f MiB\n", phase, now - clock->started,
                (double)usage.ru_maxrss / 1024.0);
    }
    clock->started = now;
}

static void print_log(bv_log_level level, const char *message, void *user_data)
{
    bool verbose = *(const bool *)user_data;
    if (level == BV_LOG_WARNING) {
        fprintf(stderr, "bumpview: warning: %s\n", message);
    } else if (verbose) {
        fprintf(stderr, "bumpview: %s\n", message);
    }
}

static void print_context(const bv_context *context)
{
    bv_context_info info;
    bv_context_get_info(context, &info);
    fprintf(stderr, "bumpview: EGL platform: %s (%s)\n", info.platform, info.egl_vendor);
    fprintf(stderr, "bumpview: OpenGL %d.%d: %s\n", info.gl_major, info.gl_minor, info.gl_version);
    fprintf(stderr, "bumpview: renderer: %s\n", info.gl_renderer);
}

static void print_counts(const char *what, const bv_load_counts *counts)
{
    fprintf(stderr, "bumpview:   %-10s %6u loaded (%.1f KiB), %6u skipped (%.1f KiB)\n", what,
            counts->loaded, (double)counts->loaded_bytes / 1024.0, counts->skipped,
            (double)counts->skipped_bytes / 1024.0);
}

static void print_scene(const bv_scene *scene, const char *input)
{
    bv_scene_info info;
    bv_scene_get_info(scene, &info);
    fprintf(stderr,
            "bumpview: scene %s: %u draws, %u primitives, %u triangles, %u materials, %u images, "
            "%u cameras, %u lights; bounds (%g %g %g) to (%g %g %g)\n",
            input ? input : "(built-in sample)", info.draw_count, info.primitive_count,
            info.triangle_count, info.material_count, info.image_count, info.camera_count,
            info.light_count, (double)info.bounds_min[0], (double)info.bounds_min[1],
            (double)info.bounds_min[2], (double)info.bounds_max[0], (double)info.bounds_max[1],
            (double)info.bounds_max[2]);
    if (input) {
        const bv_load_report *load = &info.load;
        print_counts("nodes", &load->nodes);
        print_counts("primitives", &load->primitives);
        print_counts("accessors", &load->accessors);
        print_counts("images", &load->images);
        print_counts("buffers", &load->buffers);
        fprintf(stderr,
                "bumpview:   parse %.1f ms, convert %.1f ms (Draco %.1f ms, %u primitives), "
                "image decode %.1f ms (%d threads), "
                "tangents %.1f ms (%u primitives, %u corners without a defined tangent), "
                "%u warnings\n",
                load->parse_ms, load->convert_ms, load->draco_ms, load->draco_primitives,
                load->image_decode_ms, load->image_threads,
                load->tangents_ms, load->tangent_primitives, load->tangent_fallback_corners,
                load->warnings);
    }
}

/* With a reference, *compare_code gets the comparison's exit code. */
static bv_result render_and_write(const shot_options *options, bv_target *target, bv_scene *scene,
                                  phase_clock *clock, int *compare_code)
{
    bv_image image = {0};
    bv_result result = bv_render(target, scene, &options->view);
    if (result == BV_SUCCESS) {
        phase_done(clock, "render");
        print_render_stats(clock, target);
        result = bv_target_read_image(target, &image);
    }
    if (result == BV_SUCCESS) {
        phase_done(clock, "read-back");
        result = bv_image_write(&image, options->output);
    }
    if (result == BV_SUCCESS) {
        phase_done(clock, "encode");
    }
    if (result == BV_SUCCESS && options->compare.reference) {
        *compare_code = bvc_compare_with_reference(&image, options->output, &options->compare);
        phase_done(clock, "compare");
    }
    bv_image_free(&image);
    return result;
}

/* Parses the options after a command; false (after printing the usage) on a usage error. */
static bool parse_options(int argc, char **argv, shot_options *options)
{
    char error[512];
    if (!parse_shot_options(argc, argv, options, error, sizeof error)) {
        fprintf(stderr, "bumpview: %s\n%s", error, usage_text);
        return false;
    }
    return true;
}

/* Loads the input (or the sample), printing what was loaded with --verbose. */
static bv_result load_scene(shot_options *options, bv_scene **scene)
{
    options->scene.path = options->input;
    options->scene.log = print_log;
    options->scene.log_user_data = &options->verbose;
    bv_result result = bv_scene_create(&options->scene, scene);
    if (result == BV_SUCCESS && options->verbose) {
        print_scene(*scene, options->input);
    }
    return result;
}

static int run_shot(int argc, char **argv)
{
    shot_options options;
    if (!parse_options(argc, argv, &options)) {
        return EXIT_USAGE;
    }
    phase_clock clock = {.enabled = options.timings, .started = bvc_now_ms()};
    double start = clock.started;

    int compare_code = EXIT_OK;
    /* The context and target are made on another thread while this one loads the scene. A bad
     * input file is still reported first, and alone. */
    bvc_context_start context_start;
    bv_context_desc context_desc = {
        .platform = options.platform, .log = print_log, .log_user_data = &options.verbose};
    bvc_context_start_begin(&context_start, &context_desc, &options.target);
    bv_scene *scene = NULL;
    options.scene.drop_decoded_images = true; /* one render: each image is needed once */
    bv_result result = load_scene(&options, &scene);
    bv_context *context = NULL;
    bv_target *target = NULL;
    bv_result context_result = bvc_context_start_finish(&context_start, &context, &target);
    if (result != BV_SUCCESS) {
        bv_scene_destroy(scene);
        bv_target_destroy(target);
        bv_context_destroy(context);
        return bvc_fail(result);
    }
    phase_done(&clock, "scene");
    print_load_parts(&clock, scene);
    if (context_result != BV_SUCCESS) {
        fprintf(stderr, "bumpview: error: %s\n", context_start.error);
        bv_scene_destroy(scene);
        return bvc_exit_code_for(context_result);
    }
    if (options.timings) {
        fprintf(stderr, "timing:   %-24s %9.3f ms (its own thread, during the scene)\n",
                "context", context_start.ms);
        fprintf(stderr, "timing:   %-24s %9.3f ms (its own thread, after the context)\n",
                "target", context_start.target_ms);
    }
    if (options.verbose) {
        print_context(context);
    }
    result = render_and_write(&options, target, scene, &clock, &compare_code);
    bv_target_destroy(target);
    int code = (result == BV_SUCCESS) ? compare_code : bvc_fail(result);
    bv_scene_destroy(scene);
    bv_context_destroy(context);
    phase_done(&clock, "teardown");
    if (options.timings && (code == EXIT_OK || code == EXIT_DIFFERENT)) {
        struct rusage usage;
        getrusage(RUSAGE_SELF, &usage);
        fprintf(stderr, "timing: %-10s %9.3f ms\n", "total", bvc_now_ms() - start);
        fprintf(stderr, "memory: peak %ld KiB\n", usage.ru_maxrss);
    }
    return code;
}

static int run_export(int argc, char **argv)
{
    shot_options options;
    if (!parse_options(argc, argv, &options)) {
        return EXIT_USAGE;
    }
    if (!options.input) {
        fprintf(stderr, "bumpview: export needs an input FILE\n%s", usage_text);
        return EXIT_USAGE;
    }
    bv_scene *scene = NULL;
    bv_result result = load_scene(&options, &scene);
    if (result == BV_SUCCESS) {
        result = bv_scene_write_glb(scene, options.output, &(bv_export_desc){.generated_tangents = true});
    }
    bv_scene_destroy(scene);
    return result == BV_SUCCESS ? EXIT_OK : bvc_fail(result);
}

/* `bumpview batch JOBS.json [--summary OUT.json] [-v]`: exit 0 when every job passed, 1 when
 * some differ from their references, 3 when some failed (or the jobs file is bad). */
static int run_batch(int argc, char **argv)
{
    const char *jobs = NULL, *summary = NULL, *output_dir = NULL;
    bool verbose = false;
    for (int i = 0; i < argc; i++) {
        if (strcmp(argv[i], "--summary") == 0 && i + 1 < argc) {
            summary = argv[++i];
        } else if (strcmp(argv[i], "--output-dir") == 0 && i + 1 < argc) {
            output_dir = argv[++i];
        } else if (strcmp(argv[i], "-v") == 0 || strcmp(argv[i], "--verbose") == 0) {
            verbose = true;
        } else if (argv[i][0] != '-' && !jobs) {
            jobs = argv[i];
        } else {
            fprintf(stderr, "bumpview: batch: unexpected argument '%s'\n%s", argv[i], usage_text);
            return EXIT_USAGE;
        }
    }
    if (!jobs) {
        fprintf(stderr, "bumpview: batch needs a jobs file\n%s", usage_text);
        return EXIT_USAGE;
    }
    bv_context *context = NULL;
    bv_result result = bv_context_create(&(bv_context_desc){.log = print_log, .log_user_data = &verbose}, &context);
    bv_batch_report report = {0};
    if (result == BV_SUCCESS) {
        bv_batch_desc desc = {.jobs_path = jobs, .summary_path = summary, .output_dir = output_dir,
                              .context = context,
                              .log = print_log, .log_user_data = &verbose};
        result = bv_batch_run(&desc, &report);
    }
    bv_context_destroy(context);
    if (result != BV_SUCCESS) {
        return bvc_fail(result);
    }
    printf("batch %s: %u jobs, %u ok, %u different, %u failed, %.0f ms\n", jobs, report.jobs,
           report.passed, report.different, report.failed, report.total_ms);
    return report.failed ? EXIT_BAD_INPUT : report.different ? EXIT_DIFFERENT : EXIT_OK;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "%s", usage_text);
        return EXIT_USAGE;
    }
    const char *command = argv[1];
    if (strcmp(command, "--help") == 0 || strcmp(command, "-h") == 0 || strcmp(command, "help") == 0) {
        printf("%s%s%s", help_text, help_text_shot, help_text_comparison);
        return EXIT_OK;
    }
    if (strcmp(command, "--version") == 0) {
        printf("bumpview %s\n", BV_VERSION_STRING);
        return EXIT_OK;
    }
    bvc_use_huge_pages(argv);
    if (strcmp(command, "batch") == 0) {
        return run_batch(argc - 2, argv + 2);
    }
    if (strcmp(command, "diff") == 0) {
        return bvc_run_diff(argc - 2, argv + 2);
    }
    if (strcmp(command, "shot") == 0) {
        return run_shot(argc - 2, argv + 2);
    }
    if (strcmp(command, "export") == 0) {
        return run_export(argc - 2, argv + 2);
    }
    if (strcmp(command, "encode") == 0) {
        return run_encode(argc - 2, argv + 2);
    }
    if (strcmp(command, "inspect") == 0) {
        return run_inspect(argc - 2, argv + 2);
    }
    if (strcmp(command, "view") == 0) {
        return run_view(argc - 2, argv + 2);
    }
    if (is_view_shortcut(command)) {
        return run_view(argc - 1, argv + 1);
    }
    fprintf(stderr, "bumpview: unknown command '%s'\n%s", command, usage_text);
    return EXIT_USAGE;
}
