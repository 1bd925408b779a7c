/* Frame time of the renderer: the median over N frames of bv_target_get_frame_time (the GPU time
 * of the draws, a GL_TIME_ELAPSED query) after warm-up renders, per model, shading model and
 * normal-map storage format, then each debug view's cost as a ratio to the lit view.
 *
 * Usage: frame_bench ASSETS_DIR [FRAMES] [WIDTHxHEIGHT]   (tests/bench/frame_bench.sh runs it) */
#include "bench_util.h"
#include "bumpview.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* Uploads, shader variants and the driver's first-use costs happen in the first renders of a
 * configuration; these are not measured. */
#define WARM_UP_FRAMES 5

static const char *const models[] = {"DamagedHelmet", "NormalTangentTest"};
#define MODEL_COUNT (int)(sizeof models / sizeof models[0])

static const bv_normal_format formats[] = {
    BV_NORMAL_FORMAT_RGB8, BV_NORMAL_FORMAT_RG8,    BV_NORMAL_FORMAT_BC5,  BV_NORMAL_FORMAT_BC5_DRIVER,
    BV_NORMAL_FORMAT_OCT8, BV_NORMAL_FORMAT_RGB16F, BV_NORMAL_FORMAT_NONE,
};
#define FORMAT_COUNT (int)(sizeof formats / sizeof formats[0])

static double median(double *values, int n)
{
    qsort(values, (size_t)n, sizeof *values, compare_doubles);
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

typedef struct frame_time {
    double query_ms, wall_ms; /* medians; negative when rendering failed */
} frame_time;

static frame_time median_frame_time(bv_target *target, bv_scene *scene, const bv_view_desc *view, int frames)
{
    double *query = malloc(sizeof(double) * (size_t)frames), *wall = malloc(sizeof(double) * (size_t)frames);
    frame_time result = {-1.0, -1.0};
    int i = 0;
    for (; i < WARM_UP_FRAMES + frames; i++) {
        double ms = 0.0, start = now_ms();
        if (bv_render(target, scene, view) != BV_SUCCESS ||
            bv_target_get_frame_time(target, &ms) != BV_SUCCESS) {
            fprintf(stderr, "frame_bench: %s\n", bv_last_error());
            break;
        }
        if (i >= WARM_UP_FRAMES) {
            wall[i - WARM_UP_FRAMES] = now_ms() - start;
            query[i - WARM_UP_FRAMES] = ms;
        }
    }
    if (i == WARM_UP_FRAMES + frames) {
        result = (frame_time){median(query, frames), median(wall, frames)};
    }
    free(query);
    free(wall);
    return result;
}

static void bench_formats(bv_target *target, bv_scene *scene, const char *model, int frames)
{
    static const bv_shading shadings[2] = {BV_SHADING_PBR, BV_SHADING_PHONG};
    static const char *const shading_names[2] = {"pbr", "phong"};
    for (int s = 0; s < 2; s++) {
        printf("| %-17s | %-5s |", model, shading_names[s]);
        for (int f = 0; f < FORMAT_COUNT; f++) {
            bv_view_desc view = {.shading = shadings[s], .normal_format = formats[f]};
            frame_time t = median_frame_time(target, scene, &view, frames);
            printf(" %5.2f / %6.1f |", t.query_ms, t.wall_ms);
            fflush(stdout);
        }
        printf("\n");
    }
}

/* Each debug view against the lit view, PBR and rgb8 (the defaults). */
static void bench_views(bv_target *target, bv_scene *scene, const char *model, int frames)
{
    frame_time lit = median_frame_time(target, scene, &(bv_view_desc){0}, frames);
    printf("| %-17s | %5.2f / %6.1f |", model, lit.query_ms, lit.wall_ms);
    for (int v = 1; v < BV_VIEW_COUNT; v++) {
        frame_time t = median_frame_time(target, scene, &(bv_view_desc){.view = (bv_debug_view)v}, frames);
        printf(" %5.2f / %4.2f |", lit.query_ms > 0 ? t.query_ms / lit.query_ms : 0.0,
               lit.wall_ms > 0 ? t.wall_ms / lit.wall_ms : 0.0);
        fflush(stdout);
    }
    printf("\n");
}

static void print_format_header(void)
{
    printf("| %-17s | %-5s |", "model", "shade");
    for (int f = 0; f < FORMAT_COUNT; f++) {
        printf(" %14s |", bv_normal_format_name(formats[f]));
    }
    printf("\n|-------------------|-------|");
    for (int f = 0; f < FORMAT_COUNT; f++) {
        printf("----------------|");
    }
    printf("\n");
}

static void print_view_header(void)
{
    printf("| %-17s | lit, ms (query / wall) |", "model");
    for (int v = 1; v < BV_VIEW_COUNT; v++) {
        printf(" %s |", bv_debug_view_name((bv_debug_view)v));
    }
    printf("\n|-------------------|----------------|");
    for (int v = 1; v < BV_VIEW_COUNT; v++) {
        printf("------|");
    }
    printf("\n");
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: %s ASSETS_DIR [FRAMES] [WIDTHxHEIGHT]\n", argv[0]);
        return 2;
    }
    int frames = argc > 2 ? atoi(argv[2]) : 100, width = 1280, height = 720;
    if (argc > 3 && sscanf(argv[3], "%dx%d", &width, &height) != 2) {
        fprintf(stderr, "bad size %s\n", argv[3]);
        return 2;
    }
    if (frames < 1) {
        frames = 1;
    }
    bv_context *context = NULL;
    bv_target *target = NULL;
    bv_scene *scenes[MODEL_COUNT] = {0};
    int status = 1;
    if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS ||
        bv_target_create(context, &(bv_target_desc){.width = width, .height = height}, &target) != BV_SUCCESS) {
        fprintf(stderr, "frame_bench: %s\n", bv_last_error());
        goto done;
    }
    for (int m = 0; m < MODEL_COUNT; m++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s/glTF-Binary/%s.glb", argv[1], models[m], models[m]);
        if (bv_scene_create(&(bv_scene_desc){.path = path}, &scenes[m]) != BV_SUCCESS) {
            fprintf(stderr, "frame_bench: %s\n", bv_last_error());
            goto done;
        }
    }
    bv_context_info info;
    bv_context_get_info(context, &info);
    printf("frame time: GPU time of the draws (GL_TIME_ELAPSED) and wall time of bv_render (it "
           "ends with glFinish), median of %d frames after %d "
           "warm-up renders, %dx%d, 4x MSAA (clamped to %d), default orbit view; %s\n\n", frames,
           WARM_UP_FRAMES, width, height, info.max_samples, info.gl_renderer);
    printf("Milliseconds per frame, per normal-map format (query / wall time of bv_render):\n\n");
    print_format_header();
    for (int m = 0; m < MODEL_COUNT; m++) {
        bench_formats(target, scenes[m], models[m], frames);
    }
    printf("\nDebug views (PBR, rgb8): lit frame time and each view's time as a ratio to it "
           "(query / wall):\n\n");
    print_view_header();
    for (int m = 0; m < MODEL_COUNT; m++) {
        bench_views(target, scenes[m], models[m], frames);
    }
    status = 0;
done:
    for (int m = 0; m < MODEL_COUNT; m++) {
        bv_scene_destroy(scenes[m]);
    }
    bv_target_destroy(target);
    bv_context_destroy(context);
    return status;
}
