/* The three tangent sources on NormalTangentMirrorTest (its file has MikkTSpace TANGENTs from
 * its authoring tool): ours must render like the file's, the per-pixel derivative frame close to
 * them, and all of them far from normal mapping switched off.
 * usage: test_tangent_modes ASSETS_DIR */
#include "bumpview.h"
#include "check.h"

#include <stdio.h>
#include <stdlib.h>

#define SIZE 256

static bv_image render(bv_context *context, const char *path, bool generate, bool derivative,
                       bv_normal_format format)
{
    bv_scene *scene = NULL;
    bv_target *target = NULL;
    bv_image image = {0};
    bv_result result = bv_scene_create(&(bv_scene_desc){.path = path, .generate_tangents = generate}, &scene);
    if (result == BV_SUCCESS) {
        result = bv_target_create(context, &(bv_target_desc){.width = SIZE, .height = SIZE}, &target);
    }
    if (result == BV_SUCCESS) {
        result = bv_render(target, scene, &(bv_view_desc){.derivative_tangents = derivative, .normal_format = format});
    }
    if (result == BV_SUCCESS) {
        result = bv_target_read_image(target, &image);
    }
    CHECK(result == BV_SUCCESS, "%s", bv_last_error());
    bv_target_destroy(target);
    bv_scene_destroy(scene);
    return image;
}

static double mean_difference(const bv_image *a, const bv_image *b)
{
    if (!a->pixels || !b->pixels) {
        return 1e9;
    }
    double sum = 0;
    for (int i = 0; i < SIZE * SIZE * 3; i++) {
        sum += abs((int)a->pixels[i] - (int)b->pixels[i]);
    }
    return sum / (SIZE * SIZE * 3);
}

int main(int argc, char **argv)
{
    char path[2048];
    snprintf(path, sizeof path, "%s/NormalTangentMirrorTest/glTF-Binary/NormalTangentMirrorTest.glb",
             argc > 1 ? argv[1] : ".");
    FILE *probe = fopen(path, "rb");
    if (!probe) {
        printf("shared assets not found (%s); skipping\n", path);
        return 77;
    }
    fclose(probe);
    bv_context *context = NULL;
    if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS) {
        fprintf(stderr, "%s\n", bv_last_error());
        return 1;
    }
    bv_image file = render(context, path, false, false, BV_NORMAL_FORMAT_RGB8);
    bv_image generated = render(context, path, true, false, BV_NORMAL_FORMAT_RGB8);
    bv_image derivative = render(context, path, false, true, BV_NORMAL_FORMAT_RGB8);
    bv_image flat = render(context, path, false, false, BV_NORMAL_FORMAT_NONE);
    double d_generated = mean_difference(&file, &generated);
    double d_derivative = mean_difference(&file, &derivative);
    double d_flat = mean_difference(&file, &flat);
    printf("mean |difference| per channel from the file's tangents: generated %.3f, derivative %.3f, "
           "normal map off %.3f\n", d_generated, d_derivative, d_flat);
    /* Bounds from measurement (see the printed figures): the file's tangents and ours differ by
     * at most 0.003 degrees (tests/tangents/oracle.cjs), so by rounding only; the derivative
     * frame is smooth per pixel rather than per vertex, a visible but small change; switching
     * the map off changes every bump. */
    CHECK(d_generated < 0.05, "generated tangents render %.3f levels from the file's", d_generated);
    CHECK(d_derivative < 0.5 * d_flat, "derivative frame %.3f levels off, map off %.3f", d_derivative, d_flat);
    CHECK(d_flat > 1.0, "the normal map changes the image by %.3f levels only", d_flat);
    bv_image_free(&file);
    bv_image_free(&generated);
    bv_image_free(&derivative);
    bv_image_free(&flat);
    bv_context_destroy(context);
    return check_exit_code();
}
