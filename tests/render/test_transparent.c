/* A transparent background (bv_view_desc.transparent_background): the image is RGBA, alpha 0
 * where nothing is drawn and 255 inside the scene, fractional along MSAA edges; and composited
 * "over" the default background in linear space it gives the default render's pixels, edges
 * included, which holds only if the edges' premultiplied colour was divided by the right
 * coverage. The built-in sample at 4x MSAA and DamagedHelmet (if the assets are there) are drawn.
 * usage: test_transparent [ASSETS_DIR] */
#include "check.h"

#include "render_util.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define WIDTH 320
#define HEIGHT 240

static const float background[3] = {0.21f, 0.22f, 0.25f}; /* the default, given explicitly */

static void check_scene(bv_target *target, const char *path, const char *name)
{
    bv_scene *scene = NULL;
    if (bv_scene_create(&(bv_scene_desc){.path = path}, &scene) != BV_SUCCESS) {
        CHECK(false, "%s: %s", name, bv_last_error());
        return;
    }
    bv_view_desc opaque = {.camera.yaw_deg = 25.0f, .custom_background = true,
                           .background = {background[0], background[1], background[2]}};
    bv_view_desc clear = opaque;
    clear.transparent_background = true;
    bv_image d = {0}, t = {0};
    bool ok = bv_render(target, scene, &opaque) == BV_SUCCESS && bv_target_read_image(target, &d) == BV_SUCCESS &&
              bv_render(target, scene, &clear) == BV_SUCCESS && bv_target_read_image(target, &t) == BV_SUCCESS;
    CHECK(ok && d.channels == 3 && t.channels == 4, "%s: %s; %d and %d channels", name, bv_last_error(),
          d.channels, t.channels);
    if (ok && t.channels == 4) {
        long edges = 0, inside = 0;
        double worst = 0.0;
        for (size_t i = 0; i < (size_t)WIDTH * HEIGHT; i++) {
            const uint8_t *px = &t.pixels[4 * i];
            double a = px[3] / 255.0;
            edges += px[3] > 0 && px[3] < 255;
            inside += px[3] == 255;
            for (int c = 0; c < 3; c++) {
                double over = rt_srgb_to_linear(px[c] / 255.0) * a + rt_srgb_to_linear(background[c]) * (1.0 - a);
                worst = fmax(worst, fabs(255.0 * rt_linear_to_srgb(over) - d.pixels[3 * i + c]));
            }
        }
        const uint8_t *corner = &t.pixels[0];
        printf("%s: %ld covered, %ld edge pixels; over the background: %.2f levels at most\n", name,
               inside, edges, worst);
        CHECK(corner[3] == 0, "%s: the corner's alpha is %d, not 0", name, corner[3]);
        CHECK(inside > WIDTH * HEIGHT / 20 && edges > 50, "%s: %ld covered and %ld edge pixels", name,
              inside, edges);
        CHECK(worst <= 2.0, "%s: composited over the background, %.2f levels from the opaque render",
              name, worst);
    }
    bv_image_free(&d);
    bv_image_free(&t);
    bv_scene_destroy(scene);
}

int main(int argc, char **argv)
{
    bv_context *context = NULL;
    bv_target *target = NULL;
    if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS ||
        bv_target_create(context, &(bv_target_desc){.width = WIDTH, .height = HEIGHT}, &target) != BV_SUCCESS) {
        fprintf(stderr, "set-up: %s\n", bv_last_error());
        return 1;
    }
    check_scene(target, NULL, "the built-in sample");
    if (argc > 1) {
        char path[1024];
        snprintf(path, sizeof path, "%s/DamagedHelmet/glTF-Binary/DamagedHelmet.glb", argv[1]);
        check_scene(target, path, "DamagedHelmet");
    }
    bv_target_destroy(target);
    bv_context_destroy(context);
    return check_exit_code();
}
