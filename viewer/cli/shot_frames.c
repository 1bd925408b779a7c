/* `shot --frames START:END:STEP`: the times of an image sequence, each frame's file name, and the
 * camera held still over the sequence. */
#include "options.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* A sequence long enough for minutes of animation at 60 frames per second, short enough that a
 * typo (a step of 0.00001) is caught. */
#define MAX_FRAMES 100000u

bool bvc_parse_frames(const char *text, bvc_frames *out)
{
    char rest = 0;
    if (!text || sscanf(text, "%f:%f:%f%c", &out->start, &out->end, &out->step, &rest) != 3 ||
        !isfinite(out->start) || !isfinite(out->end) || !(out->step > 0.0f) || out->end < out->start) {
        return false;
    }
    /* The end is in the sequence when a whole number of steps (to within rounding) reaches it. */
    double count = floor((double)(out->end - out->start) / out->step + 1e-4) + 1.0;
    if (count > MAX_FRAMES) {
        return false;
    }
    out->count = (uint32_t)count;
    return true;
}

/* One printf conversion of an int (%d, %4d, %04d) and otherwise only %%: the pattern form. */
static int conversions(const char *pattern)
{
    int found = 0;
    for (const char *c = pattern; *c; c++) {
        if (*c != '%') {
            continue;
        }
        if (c[1] == '%') {
            c++;
            continue;
        }
        c++;
        while (*c >= '0' && *c <= '9') {
            c++;
        }
        if (*c != 'd') {
            return -1;
        }
        found++;
    }
    return found;
}

bool bvc_frame_path(const char *output, uint32_t index, char *out, size_t size)
{
    int found = conversions(output);
    int written = 0;
    if (found == 1) {
        written = snprintf(out, size, output, (int)index);
    } else if (found == 0) {
        /* No pattern: the number goes before the extension, "shot.png" -> "shot_0007.png". */
        const char *slash = strrchr(output, '/');
        const char *dot = strrchr(output, '.');
        size_t stem = dot && (!slash || dot > slash) ? (size_t)(dot - output) : strlen(output);
        written = snprintf(out, size, "%.*s_%04u%s", (int)stem, output, index, output + stem);
    } else {
        return false;
    }
    return written > 0 && (size_t)written < size;
}

void bvc_hold_camera(bv_view_desc *view, const bv_target_desc *target, const bv_scene *scene)
{
    bv_camera *camera = &view->camera;
    if (camera->file_camera) {
        return;
    }
    int width = target->width ? target->width : 640, height = target->height ? target->height : 480;
    if (!camera->has_target) {
        bv_scene_info info;
        bv_scene_get_info(scene, &info);
        for (int axis = 0; axis < 3; axis++) {
            camera->target[axis] = 0.5f * (info.bounds_min[axis] + info.bounds_max[axis]) + camera->center_offset[axis];
            camera->center_offset[axis] = 0.0f;
        }
        camera->has_target = true;
    }
    if (camera->distance == 0.0f) {
        camera->distance = bv_camera_framing_distance(scene, camera, (float)width / (float)height);
    }
}
