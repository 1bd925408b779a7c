/* A glTF file rendered headless to a PNG with bumpview's public API and nothing else:
 *
 *     render_to_png FILE OUT.png [WIDTH HEIGHT [SAMPLES]]
 *
 * Every call returns a bv_result; bv_last_error() says what went wrong and names the file. */
#include "bumpview.h"

#include <stdio.h>
#include <stdlib.h>

static int fail(const char *what)
{
    fprintf(stderr, "render_to_png: %s: %s\n", what, bv_last_error());
    return 1;
}

int main(int argc, char **argv)
{
    if (argc != 3 && argc != 5 && argc != 6) {
        fprintf(stderr, "usage: render_to_png FILE OUT.png [WIDTH HEIGHT [SAMPLES]]\n");
        return 2;
    }
    /* Zero-initialised descriptors are complete: zero means the default everywhere. */
    bv_target_desc target_desc = {0};
    if (argc >= 5) {
        target_desc.width = atoi(argv[3]);
        target_desc.height = atoi(argv[4]);
    }
    if (argc == 6) {
        target_desc.samples = atoi(argv[5]); /* MSAA samples; 1: none */
    }
    bv_scene *scene = NULL;
    if (bv_scene_create(&(bv_scene_desc){.path = argv[1]}, &scene) != BV_SUCCESS) {
        return fail("loading");
    }
    bv_context *context = NULL;
    bv_target *target = NULL;
    bv_environment *studio = NULL; /* lit as `bumpview shot` lights by default */
    bv_image image = {0};
    int code = 0;
    if (bv_environment_load(&(bv_environment_desc){0}, &studio) != BV_SUCCESS) {
        code = fail("the neutral environment");
    } else if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS) {
        code = fail("OpenGL context");
    } else if (bv_target_create(context, &target_desc, &target) != BV_SUCCESS) {
        code = fail("render target");
    } else if (bv_render(target, scene, &(bv_view_desc){.environment = studio}) != BV_SUCCESS) {
        code = fail("rendering");
    } else if (bv_target_read_image(target, &image) != BV_SUCCESS) {
        code = fail("reading the image back");
    } else if (bv_image_write(&image, argv[2]) != BV_SUCCESS) {
        code = fail("writing");
    }
    bv_image_free(&image);
    /* Targets and scenes go before their context. */
    bv_target_destroy(target);
    bv_scene_destroy(scene);
    bv_context_destroy(context);
    bv_environment_destroy(studio);
    return code;
}
