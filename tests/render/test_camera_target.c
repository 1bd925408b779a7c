/* The orbit camera's target (bv_camera.has_target, target): a target at the centre of the drawn
 * scene's bounds draws exactly the default view, and a target moved along the view's right axis
 * moves the scene across the image the other way by the amount the projection predicts. The
 * built-in sample is drawn, so the test needs no asset.
 * usage: test_camera_target OUT_DIR */
#include "check.h"
#include "render_util.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define WIDTH 320
#define HEIGHT 240
#define DISTANCE 12.0f /* far enough that the scene's depth barely changes its scale */

static const uint8_t key[3] = {255, 0, 255};

/* The mean x and y of the pixels that are not the key colour. */
static bool foreground_centroid(const bv_image *image, double *out_x, double *out_y)
{
    double sx = 0.0, sy = 0.0;
    long count = 0;
    for (int y = 0; y < image->height; y++) {
        for (int x = 0; x < image->width; x++) {
            if (!rt_is_key(image, x, y, key, 24)) {
                sx += x + 0.5, sy += y + 0.5, count++;
            }
        }
    }
    *out_x = count ? sx / (double)count : 0.0;
    *out_y = count ? sy / (double)count : 0.0;
    return count > 0;
}

static bool same_pixels(const bv_image *a, const bv_image *b)
{
    return a->width == b->width && a->height == b->height && a->channels == b->channels &&
           memcmp(a->pixels, b->pixels, (size_t)a->width * a->height * a->channels) == 0;
}

int main(int argc, char **argv)
{
    const char *out_dir = argc > 1 ? argv[1] : ".";
    rt_session session;
    bv_scene *scene = NULL;
    if (!rt_session_open(&session, WIDTH, HEIGHT) ||
        bv_scene_create(&(bv_scene_desc){0}, &scene) != BV_SUCCESS) {
        fprintf(stderr, "set-up: %s\n", bv_last_error());
        return 1;
    }
    bv_scene_info info;
    bv_scene_get_info(scene, &info);
    bv_view_desc view = {.custom_background = true, .background = {1.0f, 0.0f, 1.0f}};
    view.camera.distance = DISTANCE;
    bv_image centred = {0}, targeted = {0}, moved = {0};
    bool ok = rt_render(&session, scene, &view, &centred);

    /* The bounds' centre as the renderer takes it: the same bytes. */
    view.camera.has_target = true;
    for (int axis = 0; axis < 3; axis++) {
        view.camera.target[axis] = 0.5f * (info.bounds_min[axis] + info.bounds_max[axis]);
    }
    ok = ok && rt_render(&session, scene, &view, &targeted);
    CHECK(ok && same_pixels(&centred, &targeted),
          "a target at the bounds' centre should draw the default view");

    /* From +Z (yaw 0, pitch 0) the view's right is +X: a target moved by d there moves the scene
     * left by d / (distance * tan(fov / 2)) half-heights of the image. */
    const float shift = 0.5f;
    view.camera.target[0] += shift;
    ok = ok && rt_render(&session, scene, &view, &moved);
    double cx0 = 0, cy0 = 0, cx1 = 0, cy1 = 0;
    ok = ok && foreground_centroid(&centred, &cx0, &cy0) && foreground_centroid(&moved, &cx1, &cy1);
    double expected = shift / (DISTANCE * tan(0.5 * BV_DEFAULT_FOV_DEG * M_PI / 180.0)) * (HEIGHT / 2.0);
    CHECK(ok && fabs((cx0 - cx1) - expected) < 0.05 * expected,
          "the scene moved %.2f pixels left, expected %.2f", cx0 - cx1, expected);
    CHECK(ok && fabs(cy1 - cy0) < 0.5, "the scene moved %.2f pixels vertically, expected 0", cy1 - cy0);

    char path[1024];
    snprintf(path, sizeof path, "%s/camera_target_moved.png", out_dir);
    if (ok) {
        bv_image_write(&moved, path);
    }
    CHECK(ok, "rendering failed: %s", bv_last_error());
    bv_image_free(&centred);
    bv_image_free(&targeted);
    bv_image_free(&moved);
    bv_scene_destroy(scene);
    rt_session_close(&session);
    return check_exit_code();
}
