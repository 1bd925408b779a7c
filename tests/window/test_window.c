/* The window API under a display (run by with_xvfb.sh): a window's context renders like any, and
 * bv_window_present puts exactly the target's pixels into the window; bv_viewer_run fails before
 * a window for bad input and reports what a script did.
 * usage: test_window WORK_DIR */
#include "bumpview.h"
#include "check.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

static void test_present(void)
{
    bv_window *window = NULL;
    bv_result result = bv_window_create(&(bv_window_desc){.width = 200, .height = 150, .hidden = true}, &window);
    CHECK(result == BV_SUCCESS, "window: %s", bv_last_error());
    if (result != BV_SUCCESS) {
        return;
    }
    bv_context *context = bv_window_get_context(window);
    bv_context_info info;
    bv_context_get_info(context, &info);
    CHECK(strcmp(info.platform, "window") == 0, "platform '%s'", info.platform);
    CHECK(info.gl_major * 10 + info.gl_minor >= 33, "OpenGL %d.%d", info.gl_major, info.gl_minor);
    printf("window context: OpenGL %d.%d, %s, %s\n", info.gl_major, info.gl_minor, info.gl_renderer, info.egl_vendor);
    int width = 0, height = 0;
    bv_window_get_framebuffer_size(window, &width, &height);
    CHECK(width == 200 && height == 150, "framebuffer %dx%d", width, height);

    bv_scene *scene = NULL;
    bv_target *target = NULL, *small = NULL;
    CHECK(bv_scene_create(&(bv_scene_desc){0}, &scene) == BV_SUCCESS, "sample: %s", bv_last_error());
    CHECK(bv_target_create(context, &(bv_target_desc){.width = 200, .height = 150}, &target) == BV_SUCCESS,
          "target: %s", bv_last_error());
    CHECK(bv_target_create(context, &(bv_target_desc){.width = 100, .height = 75}, &small) == BV_SUCCESS,
          "small target: %s", bv_last_error());
    bv_image rendered = {0}, shown = {0}, scaled = {0};
    if (scene && target && small) {
        CHECK(bv_render(target, scene, &(bv_view_desc){0}) == BV_SUCCESS, "render: %s", bv_last_error());
        CHECK(bv_target_read_image(target, &rendered) == BV_SUCCESS, "read: %s", bv_last_error());
        CHECK(bv_window_present(window, target, &shown) == BV_SUCCESS, "present: %s", bv_last_error());
        bv_compare_report report = {0};
        CHECK(bv_image_compare(&rendered, &shown, &report, NULL) == BV_SUCCESS, "compare: %s", bv_last_error());
        CHECK(report.differing_pixels == 0 && report.max_difference == 0.0,
              "the window holds the target's pixels: %llu differ, largest %g",
              (unsigned long long)report.differing_pixels, report.max_difference);
        /* A target of another size is scaled to the window. */
        CHECK(bv_render(small, scene, &(bv_view_desc){0}) == BV_SUCCESS, "small render: %s", bv_last_error());
        CHECK(bv_window_present(window, small, &scaled) == BV_SUCCESS, "present small: %s", bv_last_error());
        CHECK(scaled.width == 200 && scaled.height == 150, "scaled to %dx%d", scaled.width, scaled.height);
        CHECK(bv_window_present(window, NULL, NULL) == BV_ERROR_INVALID_ARGUMENT, "no target");
    }
    bv_image_free(&rendered);
    bv_image_free(&shown);
    bv_image_free(&scaled);
    bv_target_destroy(small);
    bv_target_destroy(target);
    bv_scene_destroy(scene);
    bv_window_destroy(window);
}

static void quiet(bv_log_level level, const char *message, void *user_data)
{
    (void)level, (void)message;
    (*(int *)user_data)++;
}

static void test_viewer_run(const char *work)
{
    int messages = 0;
    bv_viewer_report report;
    bv_result result = bv_viewer_run(&(bv_viewer_desc){.scene = {.path = "/nonexistent/model.glb"}}, &report);
    CHECK(result == BV_ERROR_INVALID_FILE && strstr(bv_last_error(), "/nonexistent/model.glb"),
          "missing scene: %d %s", result, bv_last_error());
    CHECK(report.frames == 0, "no frame drawn");
    char script[4096], shot[4096];
    snprintf(script, sizeof script, "%s/api_script.txt", work);
    snprintf(shot, sizeof shot, "%s/api_shot.png", work);
    FILE *f = fopen(script, "w");
    CHECK(f != NULL, "write %s", script);
    if (!f) {
        return;
    }
    fprintf(f, "key g\nshot %s\nkey q\nkey g\n", shot);
    fclose(f);
    bv_viewer_desc desc = {.window = {.width = 64, .height = 48, .hidden = true}, .script_path = script,
                           .log = quiet, .log_user_data = &messages};
    result = bv_viewer_run(&desc, &report);
    CHECK(result == BV_SUCCESS, "scripted run: %s", bv_last_error());
    CHECK(report.screenshots == 1 && report.frames >= 1, "%u screenshots, %u frames", report.screenshots,
          report.frames);
    CHECK(messages >= 1, "the saved screenshot was logged");
    struct stat info;
    CHECK(stat(shot, &info) == 0 && info.st_size > 0, "%s written", shot);
    bv_image image = {0};
    CHECK(bv_image_read(shot, &image) == BV_SUCCESS && image.width == 64 && image.height == 48,
          "shot is %dx%d", image.width, image.height);
    bv_image_free(&image);
    f = fopen(script, "w");
    if (f) {
        fprintf(f, "key g\nfly away\n");
        fclose(f);
    }
    result = bv_viewer_run(&desc, &report);
    CHECK(result == BV_ERROR_INVALID_FILE && strstr(bv_last_error(), "api_script.txt:2:"),
          "bad script: %d %s", result, bv_last_error());
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s WORK_DIR\n", argv[0]);
        return 2;
    }
    mkdir(argv[1], 0777);
    test_present();
    test_viewer_run(argv[1]);
    return check_exit_code();
}
