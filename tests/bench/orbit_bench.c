/* The headless baseline of tests/bench/view_bench.sh: the same orbit as its window script (4
 * degrees of yaw a frame, back and forth), rendered into an EGL target, and the median wall time
 * of bv_render (it ends in glFinish) over FRAMES frames after 5 warm-up renders.
 * usage: orbit_bench [FILE|-] FRAMES WIDTHxHEIGHT   (- : the built-in sample) */
#include "bench_util.h"
#include "bumpview.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define WARM_UP 5

int main(int argc, char **argv)
{
    int width = 0, height = 0, frames = argc > 2 ? atoi(argv[2]) : 0;
    if (argc != 4 || frames < 1 || sscanf(argv[3], "%dx%d", &width, &height) != 2) {
        fprintf(stderr, "usage: %s FILE|- FRAMES WIDTHxHEIGHT\n", argv[0]);
        return 2;
    }
    bv_context *context = NULL;
    bv_scene *scene = NULL;
    bv_target *target = NULL;
    double *times = calloc((size_t)frames, sizeof *times);
    const char *path = strcmp(argv[1], "-") == 0 ? NULL : argv[1];
    bv_result result = times ? bv_context_create(&(bv_context_desc){0}, &context) : BV_ERROR_OUT_OF_MEMORY;
    if (result == BV_SUCCESS) {
        result = bv_scene_create(&(bv_scene_desc){.path = path}, &scene);
    }
    if (result == BV_SUCCESS) {
        result = bv_target_create(context, &(bv_target_desc){.width = width, .height = height}, &target);
    }
    /* The window's camera: framed once at yaw 0, then orbited at that distance. */
    bv_view_desc view = {0};
    view.camera.distance = scene ? bv_camera_framing_distance(scene, &view.camera, (float)width / (float)height) : 1.0f;
    for (int i = 0; result == BV_SUCCESS && i < frames + WARM_UP; i++) {
        int step = i % 20;
        view.camera.yaw_deg = -4.0f * (float)(step < 10 ? step + 1 : 20 - step - 1);
        double started = now_ms();
        result = bv_render(target, scene, &view);
        if (i >= WARM_UP) {
            times[i - WARM_UP] = now_ms() - started;
        }
    }
    if (result == BV_SUCCESS) {
        qsort(times, (size_t)frames, sizeof *times, compare_doubles);
        double median = frames % 2 ? times[frames / 2] : 0.5 * (times[frames / 2 - 1] + times[frames / 2]);
        printf("%.3f\n", median);
    } else {
        fprintf(stderr, "orbit_bench: %s\n", bv_last_error());
    }
    free(times);
    bv_target_destroy(target);
    bv_scene_destroy(scene);
    bv_context_destroy(context);
    return result == BV_SUCCESS ? 0 : 1;
}
