/* Uploading only the mip levels a view can sample (bv_view_desc.visible_texture_detail), and
 * dropping decoded images after their upload (bv_scene_desc.drop_decoded_images), change no pixel: each case is rendered from a freshly loaded scene with every level and with only the
 * visible ones, and the two images must be byte-identical. The test also requires that levels
 * were in fact left out (else it would prove nothing), and that a scene drawn small first (its
 * textures cut short) and then large uploads the finer levels again and matches too.
 * usage: test_texture_detail ASSETS_DIR      (exits 77, skipped, when the assets are absent) */
#include "check.h"
#include "render_util.h"
#include "render/scene_gpu.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct detail_case {
    const char *model, *variant, *extension;
    int width, height;
    float yaw, pitch;
    bool ortho;
    bv_normal_format format;
    bv_shading shading;
} detail_case;

static const detail_case cases[] = {
    {"DamagedHelmet", "glTF-Binary", "glb", 160, 120, 0, 0, false, BV_NORMAL_FORMAT_RGB8, BV_SHADING_PBR},
    {"DamagedHelmet", "glTF-Binary", "glb", 640, 480, 40, 15, false, BV_NORMAL_FORMAT_BC5, BV_SHADING_PBR},
    {"DamagedHelmet", "glTF-Binary", "glb", 320, 240, -70, -20, true, BV_NORMAL_FORMAT_OCT8, BV_SHADING_PHONG},
    {"NormalTangentMirrorTest", "glTF-Binary", "glb", 320, 240, 0, 0, false, BV_NORMAL_FORMAT_RGB8, BV_SHADING_PBR},
    {"Avocado", "glTF-Draco", "gltf", 160, 120, 30, 10, false, BV_NORMAL_FORMAT_RG8, BV_SHADING_PBR},
    {"TextureTransformTest", "glTF", "gltf", 320, 240, 0, 0, false, BV_NORMAL_FORMAT_RGB8, BV_SHADING_PBR},
    {"CesiumMilkTruck", "glTF-Binary", "glb", 320, 240, 120, 25, false, BV_NORMAL_FORMAT_RGB8, BV_SHADING_PBR},
};

/* Levels left out over all of a scene's textures, from the scene's GPU state. */
static int levels_left_out(const bv_scene *scene)
{
    int total = 0;
    for (uint32_t i = 0; scene->gpu && i < scene->gpu->image_count; i++) {
        const bvi_gpu_image *gpu = &scene->gpu->images[i];
        for (int s = 0; s < 2; s++) {
            total += gpu->color[s] ? gpu->color_first[s] : 0;
        }
        for (int f = 0; f < BV_NORMAL_FORMAT_COUNT; f++) {
            total += gpu->normal[f] ? gpu->normal_first[f] : 0;
        }
    }
    return total;
}

static bool render_once(const char *path, const detail_case *c, bool visible, bv_image *out,
                        int *left_out)
{
    rt_session session;
    if (!rt_session_open(&session, c->width, c->height)) {
        return false;
    }
    bv_scene *scene = rt_scene_load(path);
    bv_view_desc view = {
        .camera = {.yaw_deg = c->yaw, .pitch_deg = c->pitch, .orthographic = c->ortho},
        .normal_format = c->format,
        .shading = c->shading,
        .visible_texture_detail = visible,
    };
    bool ok = scene && rt_render(&session, scene, &view, out);
    if (ok && left_out) {
        *left_out = levels_left_out(scene);
    }
    bv_scene_destroy(scene);
    rt_session_close(&session);
    return ok;
}

static bool same_pixels(const bv_image *a, const bv_image *b, size_t *differing)
{
    *differing = 0;
    if (a->width != b->width || a->height != b->height || a->channels != b->channels) {
        return false;
    }
    size_t count = (size_t)a->width * a->height * a->channels;
    for (size_t i = 0; i < count; i++) {
        *differing += a->pixels[i] != b->pixels[i];
    }
    return *differing == 0;
}

/* Decoded bytes the scene holds, and images whose file bytes it keeps. */
static size_t decoded_bytes(const bv_scene *scene, int *kept_encoded)
{
    size_t total = 0;
    *kept_encoded = 0;
    for (uint32_t i = 0; i < scene->data.image_count; i++) {
        const bvi_image *image = &scene->data.images[i];
        total += image->pixels ? (size_t)image->width * image->height * image->channels : 0;
        *kept_encoded += image->encoded != NULL;
    }
    return total;
}

/* A scene that drops its decoded images after each upload (the shot command's): the same pixels
 * as one that keeps them, no decoded image held after a render, and drawn small then large, the
 * images decoded again for the finer levels, still the same pixels as `reference` (large, full
 * detail, images kept). */
static void check_dropped_images(const char *path, const detail_case *large, const bv_image *reference)
{
    rt_session session;
    bv_scene *scene = NULL;
    bv_target *small_target = NULL;
    bv_image small = {0}, small_kept = {0}, second = {0};
    bv_view_desc view = {.visible_texture_detail = true};
    bool ok = bv_scene_create(&(bv_scene_desc){.path = path, .drop_decoded_images = true}, &scene) == BV_SUCCESS &&
              rt_session_open(&session, large->width, large->height);
    int kept_encoded = 0;
    size_t held_before = ok ? decoded_bytes(scene, &kept_encoded) : 0;
    ok = ok && bv_target_create(session.context,
                                &(bv_target_desc){.width = cases[0].width, .height = cases[0].height},
                                &small_target) == BV_SUCCESS;
    ok = ok && bv_render(small_target, scene, &view) == BV_SUCCESS &&
         bv_target_read_image(small_target, &small) == BV_SUCCESS;
    int kept_after = 0;
    size_t held_after = ok ? decoded_bytes(scene, &kept_after) : 0;
    ok = ok && rt_render(&session, scene, &view, &second);
    CHECK(ok, "dropped images: %s", bv_last_error());
    CHECK(!ok || (held_before > 0 && kept_encoded == (int)scene->data.image_count),
          "before the render: %zu decoded bytes, %d of %u images with their file bytes", held_before,
          kept_encoded, scene->data.image_count);
    CHECK(!ok || held_after == 0, "after the render %zu decoded bytes are still held", held_after);
    /* Exported after the drop: the images are decoded again for the file, the scene unchanged. */
    char exported[] = "/tmp/bv_dropped_XXXXXX";
    int fd = mkstemp(exported);
    ok = ok && fd >= 0;
    bv_scene *reloaded = NULL;
    bool written = ok && bv_scene_write_glb(scene, exported, NULL) == BV_SUCCESS &&
                   bv_scene_create(&(bv_scene_desc){.path = exported}, &reloaded) == BV_SUCCESS;
    int ignored = 0;
    CHECK(written && reloaded->data.image_count == scene->data.image_count &&
              decoded_bytes(scene, &ignored) == 0,
          "export after dropping the images: %s", bv_last_error());
    bv_scene_destroy(reloaded);
    if (fd >= 0) {
        close(fd);
        unlink(exported);
    }
    ok = ok && render_once(path, &cases[0], true, &small_kept, NULL);
    size_t differing = 0;
    CHECK(ok && same_pixels(&small, &small_kept, &differing),
          "dropping images: %zu bytes differ from a scene that keeps them", differing);
    CHECK(ok && same_pixels(&second, reference, &differing),
          "dropped, then drawn large (decoded again): %zu bytes differ from full detail", differing);
    printf("dropping decoded images: %zu bytes held before the render, %zu after; same pixels, "
           "and the same again drawn large after small\n", held_before, held_after);
    bv_target_destroy(small_target);
    bv_scene_destroy(scene);
    rt_session_close(&session);
    bv_image_free(&small);
    bv_image_free(&small_kept);
    bv_image_free(&second);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: test_texture_detail ASSETS_DIR\n");
        return 2;
    }
    int total_left_out = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        const detail_case *c = &cases[i];
        char path[4096];
        rt_model_path(path, sizeof path, argv[1], c->model, c->variant, c->extension);
        if (!rt_require_file(path)) {
            return RT_SKIP;
        }
        bv_image full = {0}, visible = {0};
        int left_out = 0;
        bool ok = render_once(path, c, false, &full, NULL) &&
                  render_once(path, c, true, &visible, &left_out);
        CHECK(ok, "%s: render failed: %s", c->model, bv_last_error());
        size_t differing = 0;
        CHECK(ok && same_pixels(&full, &visible, &differing),
              "%s %dx%d: %zu bytes differ with only the visible levels", c->model, c->width,
              c->height, differing);
        printf("%-24s %4dx%-4d yaw %5.0f pitch %4.0f %s: identical, %d mip levels left out\n",
               c->model, c->width, c->height, c->yaw, c->pitch, c->ortho ? "ortho" : "persp",
               left_out);
        total_left_out += left_out;
        bv_image_free(&full);
        bv_image_free(&visible);
    }
    CHECK(total_left_out >= 10, "only %d levels left out over all cases: the test shows nothing",
          total_left_out);

    /* Small first, then large from the same scene: the finer levels come back. */
    detail_case large = cases[0];
    large.width = 1280, large.height = 960;
    char path[4096];
    rt_model_path(path, sizeof path, argv[1], large.model, large.variant, large.extension);
    rt_session session;
    bv_target *small_target = NULL;
    bv_scene *scene = rt_scene_load(path);
    bv_view_desc view = {.visible_texture_detail = true};
    bv_image first = {0}, second = {0}, reference = {0};
    int small_left = 0, large_left = 0;
    bool ok = scene && rt_session_open(&session, large.width, large.height);
    ok = ok && bv_target_create(session.context,
                                &(bv_target_desc){.width = cases[0].width, .height = cases[0].height},
                                &small_target) == BV_SUCCESS;
    ok = ok && bv_render(small_target, scene, &view) == BV_SUCCESS &&
         bv_target_read_image(small_target, &first) == BV_SUCCESS;
    small_left = levels_left_out(scene);
    ok = ok && rt_render(&session, scene, &view, &second);
    large_left = levels_left_out(scene);
    ok = ok && render_once(path, &large, false, &reference, NULL);
    CHECK(ok, "re-upload case: %s", bv_last_error());
    size_t differing = 0;
    CHECK(ok && small_left > large_left, "levels left out: %d small, then %d large", small_left,
          large_left);
    CHECK(ok && same_pixels(&second, &reference, &differing),
          "drawn large after small: %zu bytes differ from a full-detail render", differing);
    printf("small then large: %d then %d levels left out, large identical to full detail\n",
           small_left, large_left);
    bv_target_destroy(small_target);
    bv_scene_destroy(scene);
    rt_session_close(&session);
    bv_image_free(&first);
    bv_image_free(&second);

    check_dropped_images(path, &large, &reference);
    bv_image_free(&reference);
    return check_exit_code();
}
