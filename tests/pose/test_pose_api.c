/* bv_scene_pose through the public header: poses do not accumulate (a time posed again gives the
 * same bounds to the bit), the scene as authored comes back with a NULL desc, bad animation
 * choices are refused, and the CPU bake time per frame of the files given. */
#include "bumpview.h"

#include <stdio.h>
#include <string.h>

static int failures;

#define CHECK(condition, ...)                                                                      \
    do {                                                                                           \
        if (!(condition)) {                                                                        \
            fprintf(stderr, "FAIL: " __VA_ARGS__);                                                 \
            fputc('\n', stderr);                                                                   \
            failures++;                                                                            \
        }                                                                                          \
    } while (0)

static bool same_bounds(const bv_scene_info *a, const bv_scene_info *b)
{
    return memcmp(a->bounds_min, b->bounds_min, sizeof a->bounds_min) == 0 &&
           memcmp(a->bounds_max, b->bounds_max, sizeof a->bounds_max) == 0;
}

static void check_file(const char *path)
{
    bv_scene *scene = NULL;
    if (bv_scene_create(&(bv_scene_desc){.path = path}, &scene) != BV_SUCCESS) {
        fprintf(stderr, "SKIP: %s: %s\n", path, bv_last_error());
        return;
    }
    bv_scene_info authored, first, other, again;
    bv_scene_get_info(scene, &authored);
    float mid = 0.5f * (authored.animation_start + authored.animation_end);
    CHECK(bv_scene_pose(scene, &(bv_pose_desc){.time = mid}) == BV_SUCCESS, "%s: pose", path);
    bv_scene_get_info(scene, &first);
    bv_scene_pose(scene, &(bv_pose_desc){.time = authored.animation_end});
    bv_scene_get_info(scene, &other);
    bv_scene_pose(scene, &(bv_pose_desc){.time = mid, .animation = "all"});
    bv_scene_get_info(scene, &again);
    CHECK(same_bounds(&first, &again), "%s: posing at %g s twice gives other bounds", path, (double)mid);
    CHECK(!same_bounds(&first, &other), "%s: the pose at %g s and at the end have the same bounds", path, (double)mid);
    bv_scene_pose(scene, NULL);
    bv_scene_get_info(scene, &again);
    CHECK(same_bounds(&authored, &again), "%s: a NULL pose is not the scene as authored again", path);
    CHECK(bv_scene_pose(scene, &(bv_pose_desc){.animation = "999"}) == BV_ERROR_INVALID_ARGUMENT &&
              strstr(bv_last_error(), path), "%s: animation 999 must be refused, naming the file", path);

    enum { FRAMES = 120 };
    double started = bv_now_ms();
    for (int f = 0; f < FRAMES; f++) {
        float t = authored.animation_start + (authored.animation_end - authored.animation_start) * f / (FRAMES - 1);
        bv_scene_pose(scene, &(bv_pose_desc){.time = t});
    }
    double ms = (bv_now_ms() - started) / FRAMES;
    printf("%s: %u primitives, CPU bake %.3f ms per frame (%d frames)\n", path, authored.primitive_count, ms, FRAMES);
    bv_scene_destroy(scene);
}

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        check_file(argv[i]);
    }
    return failures ? 1 : 0;
}
