/* Toksvig's factor on a minified bumpy surface: the built-in sample drawn small, with and without
 * it, against the truth: the same view drawn 8 times larger (where the map is not minified) and
 * averaged down in linear light. Mipmapping renormalized normals makes a minified bumpy surface
 * look polished (its highlight too tight and bright); Toksvig's lower exponent must come closer
 * to the supersampled truth. */
#include "bumpview.h"
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define SMALL_W 80
#define SMALL_H 60
#define FACTOR 8
#define SHININESS 32.0f

static float srgb_to_linear(uint8_t c)
{
    float v = c / 255.0f;
    return v <= 0.04045f ? v / 12.92f : powf((v + 0.055f) / 1.055f, 2.4f);
}

static bool draw(bv_context *context, bv_scene *scene, int w, int h, bv_shading shading,
                 bool toksvig, bv_image *out)
{
    bv_target *target = NULL;
    bv_result result = bv_target_create(context, &(bv_target_desc){.width = w, .height = h}, &target);
    CHECK(result == BV_SUCCESS, "target %dx%d: %s", w, h, bv_last_error());
    if (result != BV_SUCCESS) {
        return false;
    }
    bv_view_desc view = {.shading = shading, .shininess = SHININESS, .toksvig = toksvig,
                         .light_direction = {0.2f, 0.3f, 0.93f}};
    result = bv_render(target, scene, &view);
    CHECK(result == BV_SUCCESS, "render: %s", bv_last_error());
    if (result == BV_SUCCESS) {
        result = bv_target_read_image(target, out);
        CHECK(result == BV_SUCCESS, "read-back: %s", bv_last_error());
    }
    bv_target_destroy(target);
    return result == BV_SUCCESS;
}

/* Mean absolute difference in linear light (x1000), against the large image boxed down. */
static double distance_to_truth(const bv_image *small, const bv_image *large)
{
    double sum = 0.0;
    for (int y = 0; y < SMALL_H; y++) {
        for (int x = 0; x < SMALL_W; x++) {
            for (int c = 0; c < 3; c++) {
                double truth = 0.0;
                for (int j = 0; j < FACTOR; j++) {
                    for (int i = 0; i < FACTOR; i++) {
                        size_t at = 3 * ((size_t)(y * FACTOR + j) * (size_t)large->width + (size_t)(x * FACTOR + i));
                        truth += srgb_to_linear(large->pixels[at + (size_t)c]);
                    }
                }
                truth /= FACTOR * FACTOR;
                sum += fabs(srgb_to_linear(small->pixels[3 * (size_t)(y * SMALL_W + x) + (size_t)c]) - truth);
            }
        }
    }
    return 1000.0 * sum / (SMALL_W * SMALL_H * 3);
}

int main(void)
{
    bv_context *context = NULL;
    bv_scene *scene = NULL;
    if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS) {
        fprintf(stderr, "no context: %s\n", bv_last_error());
        return 1;
    }
    CHECK(bv_scene_create(&(bv_scene_desc){0}, &scene) == BV_SUCCESS, "sample: %s", bv_last_error());
    for (int shading = BV_SHADING_PBR; scene && shading <= BV_SHADING_PHONG; shading++) {
        const char *name = shading == BV_SHADING_PBR ? "pbr" : "phong (shininess 32)";
        bv_image truth = {0}, plain = {0}, toksvig = {0};
        if (draw(context, scene, SMALL_W * FACTOR, SMALL_H * FACTOR, shading, false, &truth) &&
            draw(context, scene, SMALL_W, SMALL_H, shading, false, &plain) &&
            draw(context, scene, SMALL_W, SMALL_H, shading, true, &toksvig)) {
            double without = distance_to_truth(&plain, &truth), with = distance_to_truth(&toksvig, &truth);
            printf("%s: minified %dx%d against %dx supersampled truth: mean linear difference "
                   "x1000 without Toksvig %.3f, with %.3f (%.2fx closer)\n",
                   name, SMALL_W, SMALL_H, FACTOR, without, with, without / with);
            CHECK(with < without, "%s: Toksvig (%.3f) should come closer to the truth than without (%.3f)",
                  name, with, without);
        }
        bv_image_free(&truth);
        bv_image_free(&plain);
        bv_image_free(&toksvig);
    }
    bv_scene_destroy(scene);
    bv_context_destroy(context);
    return check_exit_code();
}
