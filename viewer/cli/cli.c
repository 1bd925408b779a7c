/* What the commands share: exit codes, error messages, huge pages, and what the
 * commands say on stderr as they go. */
#include "cli.h"

#include "arg_parser.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int bvc_exit_code_for(bv_result result)
{
    switch (result) {
    case BV_SUCCESS: return EXIT_OK;
    case BV_ERROR_INVALID_ARGUMENT: return EXIT_USAGE;
    case BV_ERROR_INVALID_FILE:
    case BV_ERROR_UNSUPPORTED: return EXIT_BAD_INPUT;
    case BV_ERROR_IO:
    case BV_ERROR_NO_DISPLAY:
    case BV_ERROR_GL:
    case BV_ERROR_OUT_OF_MEMORY: break;
    }
    return EXIT_SYSTEM;
}

int bvc_fail(bv_result result)
{
    fprintf(stderr, "bumpview: error: %s\n", bv_last_error());
    return bvc_exit_code_for(result);
}

int bvc_fail_about(bv_result result, const char *file)
{
    const char *message = bv_last_error();
    if (!file || strstr(message, file)) {
        return bvc_fail(result);
    }
    fprintf(stderr, "bumpview: error: %s: %s\n", file, message);
    return bvc_exit_code_for(result);
}

/* ---- huge pages ------------------------------------------------------------------------------ */

/* Memory in transparent huge pages for the whole process, the GL driver's included.
 *
 * On the machines we measure on, faulting in a fresh 4 KiB page costs about 16 us (4 ms per MiB
 * against 0.065 ms per MiB in huge pages: tests/bench/page_bench), and Mesa's llvmpipe allocates
 * and clears every texture level and framebuffer through malloc: on DamagedHelmet that is most
 * of a screenshot's time. glibc gives its large (mmap'd) blocks huge pages when its tunable
 * glibc.malloc.hugetlb=1 is set, and reads tunables only when a process starts, so the command
 * starts itself again once with it set (a few milliseconds). */
#define HUGE_PAGES_TUNABLE "glibc.malloc.hugetlb=1"

void bvc_use_huge_pages(char **argv)
{
    const char *tunables = getenv("GLIBC_TUNABLES");
    if (tunables && strstr(tunables, "glibc.malloc.hugetlb")) {
        return; /* set already: by us before this start, or by the caller, whose choice stands */
    }
    char value[1024];
    int length = tunables && *tunables
                     ? snprintf(value, sizeof value, "%s:%s", tunables, HUGE_PAGES_TUNABLE)
                     : snprintf(value, sizeof value, "%s", HUGE_PAGES_TUNABLE);
    if (length < 0 || (size_t)length >= sizeof value || setenv("GLIBC_TUNABLES", value, 1) != 0) {
        return;
    }
    execv("/proc/self/exe", argv);
    /* No exec (no /proc): go on with 4 KiB pages, slower but the same. Leave no trace in the
     * environment that would stop a later attempt. */
    if (tunables) {
        setenv("GLIBC_TUNABLES", tunables, 1);
    } else {
        unsetenv("GLIBC_TUNABLES");
    }
}

/* ---- what the commands say on stderr as they go ---------------------------------------------- */

void bvc_print_log(bv_log_level level, const char *message, void *user_data)
{
    bool verbose = *(const bool *)user_data;
    if (level == BV_LOG_WARNING) {
        fprintf(stderr, "bumpview: warning: %s\n", message);
    } else if (verbose) {
        fprintf(stderr, "bumpview: %s\n", message);
    }
}

void bvc_print_context(const bv_context *context)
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

static void print_load(const bv_load_report *load)
{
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

void bvc_print_scene(const bv_scene *scene, const char *input)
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
        print_load(&info.load);
    }
}

int bvc_parse_arguments(const bvc_command_line *line, int argc, char **argv, const char *usage)
{
    char error[512];
    bool help = false;
    if (!bvc_parse_command_line(line, argc, argv, error, sizeof error, &help)) {
        return bvc_usage_failure(error, usage);
    }
    if (help) {
        bvc_print_command_help(line);
        return EXIT_OK;
    }
    return BVC_PARSED;
}
