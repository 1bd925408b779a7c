/* GPU skinning uploads the rest mesh once: over a sequence of poses each render after the first
 * makes no vertex buffer (bv_render_stats.primitives_uploaded), while the CPU path
 * (BV_POSE_ON_CPU=1) makes the moved primitives' buffers again every pose; and the time per
 * frame of pose + render on both paths, for the note.
 * usage: test_gpu_pose FILE... (a file that does not load is skipped) */
#include "bumpview.h"

#include <stdio.h>
#include <stdlib.h>

static int failures;

#define CHECK(condition, ...)                                                                      \
    do {                                                                                           \
        if (!(condition)) {                                                                        \
            fprintf(stderr, "FAIL: " __VA_ARGS__);                                                 \
            fputc('\n', stderr);                                                                   \
            failures++;                                                                            \
        }                                                                                          \
    } while (0)

enum { FRAMES = 30 };

/* Renders FRAMES poses over the animations; returns the uploads after the first frame. */
static uint32_t play(bv_context *context, const char *path, double *ms_per_frame)
{
    bv_scene *scene = NULL;
    bv_target *target = NULL;
    if (bv_scene_create(&(bv_scene_desc){.path = path}, &scene) != BV_SUCCESS ||
        bv_target_create(context, &(bv_target_desc){.width = 128, .height = 128, .samples = 1}, &target) != BV_SUCCESS) {
        fprintf(stderr, "SKIP: %s: %s\n", path, bv_last_error());
        bv_scene_destroy(scene);
        return 0;
    }
    bv_scene_info info;
    bv_scene_get_info(scene, &info);
    bv_view_desc view = {.view = BV_VIEW_NORMAL};
    CHECK(bv_render(target, scene, &view) == BV_SUCCESS, "%s: first render: %s", path, bv_last_error());
    uint32_t uploads = 0;
    double started = bv_now_ms();
    for (int f = 1; f <= FRAMES; f++) {
        float t = info.animation_start + (info.animation_end - info.animation_start) * f / FRAMES;
        CHECK(bv_scene_pose(scene, &(bv_pose_desc){.time = t}) == BV_SUCCESS, "%s: pose", path);
        CHECK(bv_render(target, scene, &view) == BV_SUCCESS, "%s: render: %s", path, bv_last_error());
        bv_render_stats stats;
        bv_target_get_render_stats(target, &stats);
        uploads += stats.primitives_uploaded;
    }
    *ms_per_frame = (bv_now_ms() - started) / FRAMES;
    bv_target_destroy(target);
    bv_scene_destroy(scene);
    return uploads;
}

int main(int argc, char **argv)
{
    bv_context *context = NULL;
    if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS) {
        fprintf(stderr, "no context: %s\n", bv_last_error());
        return 1;
    }
    for (int i = 1; i < argc; i++) {
        double gpu_ms = 0.0, cpu_ms = 0.0;
        unsetenv("BV_POSE_ON_CPU");
        uint32_t gpu_uploads = play(context, argv[i], &gpu_ms);
        setenv("BV_POSE_ON_CPU", "1", 1);
        uint32_t cpu_uploads = play(context, argv[i], &cpu_ms);
        printf("%s: pose + render per frame %.2f ms skinned on the GPU (%u uploads in %d frames), %.2f ms on the "
               "CPU (%u uploads)\n", argv[i], gpu_ms, gpu_uploads, FRAMES, cpu_ms, cpu_uploads);
        CHECK(gpu_uploads == 0, "%s: the GPU path uploaded %u vertex buffers after the first frame", argv[i], gpu_uploads);
        CHECK(cpu_uploads >= FRAMES || gpu_ms == 0.0, "%s: the CPU path uploaded %u in %d frames: the poses moved nothing?",
              argv[i], cpu_uploads, FRAMES);
    }
    bv_context_destroy(context);
    return failures ? 1 : 0;
}
