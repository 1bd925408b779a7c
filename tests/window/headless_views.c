/* The references of window.script: the built-in sample rendered headless (EGL) in the views the
 * script's keys should reach, each set directly in the view descriptor, all in one process.
 * usage: headless_views OUT_DIR WIDTHxHEIGHT   (writes OUT_DIR/NAME.png for each view below) */
#include "bumpview.h"

#include <stdio.h>

typedef struct named_view {
    const char *name;
    bv_view_desc view;
    bool generate_tangents;
} named_view;

static const named_view views[] = {
    {.name = "base"},
    {.name = "flip", .view = {.flip_green = true}},
    {.name = "off", .view = {.normal_format = BV_NORMAL_FORMAT_NONE}},
    {.name = "rg8", .view = {.normal_format = BV_NORMAL_FORMAT_RG8}},
    {.name = "phong", .view = {.shading = BV_SHADING_PHONG}},
    {.name = "normal", .view = {.view = BV_VIEW_NORMAL}},
    {.name = "generate", .generate_tangents = true},
    {.name = "derivative", .view = {.derivative_tangents = true}},
    {.name = "ignored", .view = {.ignore_tangents = true}},
};

int main(int argc, char **argv)
{
    int width = 0, height = 0;
    if (argc != 3 || sscanf(argv[2], "%dx%d", &width, &height) != 2) {
        fprintf(stderr, "usage: %s OUT_DIR WIDTHxHEIGHT\n", argv[0]);
        return 2;
    }
    bv_context *context = NULL;
    bv_scene *scenes[2] = {NULL, NULL}; /* the file's tangents, MikkTSpace's */
    bv_target *target = NULL;
    bv_environment *neutral = NULL; /* the viewer's default lighting, as `bumpview view` loads it */
    bv_result result = bv_environment_load(&(bv_environment_desc){0}, &neutral);
    if (result == BV_SUCCESS) {
        result = bv_context_create(&(bv_context_desc){0}, &context);
    }
    for (int i = 0; i < 2 && result == BV_SUCCESS; i++) {
        result = bv_scene_create(&(bv_scene_desc){.generate_tangents = i == 1}, &scenes[i]);
    }
    if (result == BV_SUCCESS) {
        result = bv_target_create(context, &(bv_target_desc){.width = width, .height = height}, &target);
    }
    for (size_t i = 0; result == BV_SUCCESS && i < sizeof views / sizeof views[0]; i++) {
        char path[4096];
        bv_image image = {0};
        snprintf(path, sizeof path, "%s/%s.png", argv[1], views[i].name);
        bv_view_desc view = views[i].view;
        view.environment = neutral;
        result = bv_render(target, scenes[views[i].generate_tangents], &view);
        if (result == BV_SUCCESS) {
            result = bv_target_read_image(target, &image);
        }
        if (result == BV_SUCCESS) {
            result = bv_image_write(&image, path);
        }
        bv_image_free(&image);
    }
    if (result != BV_SUCCESS) {
        fprintf(stderr, "headless_views: %s\n", bv_last_error());
    }
    bv_target_destroy(target);
    bv_scene_destroy(scenes[0]);
    bv_scene_destroy(scenes[1]);
    bv_context_destroy(context);
    bv_environment_destroy(neutral);
    return result == BV_SUCCESS ? 0 : 1;
}
