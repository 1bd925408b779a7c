/* bv_target_read_image gives the bytes of the read-back bumpview had before it was made cheaper
 * (issue 7): that read-back is kept here as the reference. It blitted the multisampled target
 * into a single-sampled sRGB renderbuffer with GL_FRAMEBUFFER_SRGB on (as bv_render leaves it),
 * read that as GL_RGB and flipped the rows. Every debug view of the sample and two assets (lit
 * and normal of two more), both shading models, multisampled and not, at sizes whose rows split
 * unevenly into the read-back's strips, must match it byte for byte; so must a second read of
 * the same frame, a read with GL_FRAMEBUFFER_SRGB off, one through the fallback blit, and the
 * frame rendered again after the reads (the resolve must leave the renderer's state as it was).
 * Where the comparison could pass by accident it is made to show that it can fail: the image must
 * not be blank, a resolve that averages without decoding sRGB must be told apart from the real
 * one at the edges, and on llvmpipe multisampled targets must take the shader resolve.
 * usage: test_readback ASSETS_DIR OUT_DIR   (exits 77, skipped, when some asset is absent, after
 * the cases it can run have passed) */
#include "check.h"
#include "render_util.h"
#include "render/target.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct target_size {
    int width, height, samples; /* samples 0: the default (4) */
} target_size;

/* 161 wide: 101 rows to a strip, so 121 rows end on a short one; 1280x720: 60 strips of 12;
 * 333x999: rows of an odd byte count, 20 strips and a short one. */
static const target_size small_sizes[] = {{161, 121, 0}, {161, 121, 1}};
static const target_size large_sizes[] = {{1280, 720, 0}, {1280, 720, 1}, {7, 3, 0}, {333, 999, 1}};

typedef struct scene_case {
    const char *model, *variant, *extension; /* model NULL: the built-in sample */
    /* Every debug view, else lit and normal only: the scenes of many materials would need more
     * shader variants than a context keeps. */
    bool every_view;
} scene_case;

static const scene_case scenes[] = {
    {NULL, NULL, NULL, true},
    {"DamagedHelmet", "glTF-Binary", "glb", true},
    {"NormalTangentMirrorTest", "glTF-Binary", "glb", true},
    {"TextureTransformMultiTest", "glTF", "gltf", false},
    {"ClearCoatTest", "glTF", "gltf", false}, /* alpha blending */
};

/* The old read-back. `decode`: GL_FRAMEBUFFER_SRGB on during the blit, as it always was; off
 * gives the negative control, a resolve that averages the encoded bytes. */
static bool read_reference(const bv_target *target, bool decode, bv_image *out)
{
    int w = target->width, h = target->height;
    size_t row_bytes = (size_t)w * 3;
    uint8_t *pixels = malloc(row_bytes * (size_t)h);
    uint8_t *swap = malloc(row_bytes);
    if (!pixels || !swap) {
        free(pixels);
        free(swap);
        return false;
    }
    GLuint renderbuffer = 0, framebuffer = 0;
    glGenRenderbuffers(1, &renderbuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_SRGB8_ALPHA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glGenFramebuffers(1, &framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer);
    GLboolean srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    if (decode) {
        glEnable(GL_FRAMEBUFFER_SRGB);
    } else {
        glDisable(GL_FRAMEBUFFER_SRGB);
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target->draw_framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    GLenum error = glGetError();
    for (int top = 0, bottom = h - 1; top < bottom; top++, bottom--) {
        memcpy(swap, pixels + (size_t)top * row_bytes, row_bytes);
        memcpy(pixels + (size_t)top * row_bytes, pixels + (size_t)bottom * row_bytes, row_bytes);
        memcpy(pixels + (size_t)bottom * row_bytes, swap, row_bytes);
    }
    free(swap);
    if (srgb) {
        glEnable(GL_FRAMEBUFFER_SRGB);
    } else {
        glDisable(GL_FRAMEBUFFER_SRGB);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteRenderbuffers(1, &renderbuffer);
    if (error != GL_NO_ERROR) {
        fprintf(stderr, "reference read-back: GL error 0x%x\n", error);
        free(pixels);
        return false;
    }
    *out = (bv_image){.width = w, .height = h, .channels = 3, .pixels = pixels};
    return true;
}

/* Bytes that differ between two images of the same size (all of them if the sizes differ). */
static size_t count_differences(const bv_image *a, const bv_image *b, int *max_step)
{
    *max_step = 0;
    if (a->width != b->width || a->height != b->height || a->channels != b->channels ||
        !a->pixels || !b->pixels) {
        return (size_t)-1;
    }
    size_t count = 0, bytes = (size_t)a->width * (size_t)a->height * 3;
    for (size_t i = 0; i < bytes; i++) {
        int step = abs((int)a->pixels[i] - (int)b->pixels[i]);
        count += step != 0;
        *max_step = step > *max_step ? step : *max_step;
    }
    return count;
}

/* Pixels unlike the first one (the corner is background in every case here). */
static size_t count_foreground(const bv_image *image)
{
    size_t count = 0, pixels = (size_t)image->width * (size_t)image->height;
    for (size_t i = 1; i < pixels; i++) {
        count += memcmp(image->pixels + 3 * i, image->pixels, 3) != 0;
    }
    return count;
}

typedef struct totals {
    int compared, negative_controls_told_apart;
} totals;

static void compare_with_reference(const bv_target *target, const bv_image *image,
                                   const char *label, const char *out_dir, totals *t)
{
    bv_image reference = {0};
    CHECK(read_reference(target, true, &reference), "%s: reference read-back failed", label);
    int max_step = 0;
    size_t differences = count_differences(image, &reference, &max_step);
    CHECK(differences == 0, "%s: %zu bytes differ from the old read-back (by up to %d)", label,
          differences, max_step);
    if (differences != 0) {
        char name[256];
        snprintf(name, sizeof name, "readback-%s-new.png", label);
        rt_save(image, out_dir, name);
        snprintf(name, sizeof name, "readback-%s-old.png", label);
        rt_save(&reference, out_dir, name);
    }
    t->compared++;
    free(reference.pixels);
}

static void run_view(bv_target *target, bv_scene *scene, const bv_view_desc *view,
                     const char *label, const char *out_dir, totals *t)
{
    bv_image image = {0};
    if (bv_render(target, scene, view) != BV_SUCCESS ||
        bv_target_read_image(target, &image) != BV_SUCCESS) {
        CHECK(false, "%s: %s", label, bv_last_error());
        return;
    }
    CHECK(image.width == target->width && image.height == target->height && image.channels == 3,
          "%s: a %dx%dx%d image", label, image.width, image.height, image.channels);
    size_t pixels = (size_t)image.width * (size_t)image.height;
    CHECK(pixels < 100 || count_foreground(&image) * 50 > pixels,
          "%s: under 2%% of the pixels differ from the corner: nothing drawn?", label);
    compare_with_reference(target, &image, label, out_dir, t);

    /* A resolve that skips the sRGB decode differs only where samples differ, at anti-aliased
     * edges: the comparison has to see that. A tiny target may have too few edges to tell. */
    if (target->samples > 1 && pixels >= 161 * 121 && view->view == BV_VIEW_LIT) {
        bv_image raw = {0};
        int max_step = 0;
        CHECK(read_reference(target, false, &raw), "%s: raw reference failed", label);
        size_t differences = count_differences(&image, &raw, &max_step);
        CHECK(differences > 0 && differences != (size_t)-1,
              "%s: a resolve without the sRGB decode gave the same bytes", label);
        t->negative_controls_told_apart += differences > 0 && differences != (size_t)-1;
        free(raw.pixels);
    }
    bv_image_free(&image);
}

/* A second read of the same frame, one with GL_FRAMEBUFFER_SRGB left off (the window's present
 * turns it off), one through the blit the shader resolve falls back on, and the frame drawn
 * again after the reads: all the same bytes. */
static void run_repeats(bv_target *target, bv_scene *scene, const bv_view_desc *view,
                        const char *label)
{
    bv_image first = {0}, again = {0}, srgb_off = {0}, redrawn = {0}, blitted = {0};
    bool ok = bv_render(target, scene, view) == BV_SUCCESS &&
              bv_target_read_image(target, &first) == BV_SUCCESS &&
              bv_target_read_image(target, &again) == BV_SUCCESS;
    glDisable(GL_FRAMEBUFFER_SRGB);
    ok = ok && bv_target_read_image(target, &srgb_off) == BV_SUCCESS;
    /* The blit that the shader resolve falls back on, from the same multisample texture. */
    bool in_shader = target->resolve_in_shader;
    target->resolve_in_shader = false;
    ok = ok && (!in_shader || bv_target_read_image(target, &blitted) == BV_SUCCESS);
    target->resolve_in_shader = in_shader;
    ok = ok && bv_render(target, scene, view) == BV_SUCCESS &&
         bv_target_read_image(target, &redrawn) == BV_SUCCESS;
    CHECK(ok, "%s repeats: %s", label, bv_last_error());
    if (ok) {
        int max_step = 0;
        CHECK(count_differences(&first, &again, &max_step) == 0, "%s: a second read differs",
              label);
        CHECK(count_differences(&first, &srgb_off, &max_step) == 0,
              "%s: a read with GL_FRAMEBUFFER_SRGB off differs (by up to %d)", label, max_step);
        CHECK(count_differences(&first, &redrawn, &max_step) == 0,
              "%s: the frame drawn again after the reads differs (by up to %d)", label, max_step);
        CHECK(!in_shader || count_differences(&first, &blitted, &max_step) == 0,
              "%s: the fallback blit differs (by up to %d)", label, max_step);
    }
    bv_image_free(&first);
    bv_image_free(&again);
    bv_image_free(&srgb_off);
    bv_image_free(&redrawn);
    bv_image_free(&blitted);
}

static void run_size(bv_context *context, bv_scene *scene, const char *scene_name,
                     const target_size *size, bool every_view, const char *out_dir, totals *t)
{
    bv_target *target = NULL;
    bv_target_desc desc = {.width = size->width, .height = size->height, .samples = size->samples};
    if (bv_target_create(context, &desc, &target) != BV_SUCCESS) {
        CHECK(false, "%s: target %dx%d: %s", scene_name, size->width, size->height,
              bv_last_error());
        return;
    }
    bv_context_info info;
    bv_context_get_info(context, &info);
    if (strstr(info.gl_renderer, "llvmpipe")) {
        CHECK(target->resolve_in_shader == (target->samples > 1),
              "%s: on llvmpipe a %d-sample target should %s", scene_name, target->samples,
              target->samples > 1 ? "resolve in the shader" : "need no resolve");
    }
    int views = every_view ? BV_VIEW_COUNT : 2; /* lit and normal */
    for (int shading = 0; shading < 2; shading++) {
        for (int v = 0; v < views; v++) {
            if (shading == BV_SHADING_PHONG && v != BV_VIEW_LIT) {
                continue; /* the debug views show the same under either model */
            }
            bv_view_desc view = {.shading = (bv_shading)shading, .view = (bv_debug_view)v,
                                 .camera = {.yaw_deg = 25.0f, .pitch_deg = 10.0f}};
            char label[200];
            snprintf(label, sizeof label, "%s-%dx%d-%ds-%s-%s", scene_name, size->width,
                     size->height, target->samples, shading ? "phong" : "pbr",
                     bv_debug_view_name((bv_debug_view)v));
            run_view(target, scene, &view, label, out_dir, t);
        }
    }
    char label[200];
    snprintf(label, sizeof label, "%s-%dx%d-%ds", scene_name, size->width, size->height,
             target->samples);
    run_repeats(target, scene, &(bv_view_desc){.camera = {.yaw_deg = -30.0f}}, label);
    bv_target_destroy(target);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: test_readback ASSETS_DIR OUT_DIR\n");
        return 2;
    }
    const char *assets = argv[1], *out_dir = argv[2];
    totals t = {0};
    int missing = 0;
    for (size_t s = 0; s < sizeof scenes / sizeof scenes[0]; s++) {
        const scene_case *c = &scenes[s];
        char path[1024];
        const char *name = c->model ? c->model : "sample";
        if (c->model) {
            rt_model_path(path, sizeof path, assets, c->model, c->variant, c->extension);
            if (!rt_require_file(path)) {
                missing++;
                continue;
            }
        }
        /* A context per scene: each keeps at most 64 shader variants. */
        bv_context *context = NULL;
        bv_scene *scene = NULL;
        bv_scene_desc scene_desc = {.path = c->model ? path : NULL};
        if (bv_context_create(&(bv_context_desc){0}, &context) != BV_SUCCESS ||
            bv_scene_create(&scene_desc, &scene) != BV_SUCCESS) {
            CHECK(false, "%s: %s", name, bv_last_error());
            bv_context_destroy(context);
            continue;
        }
        if (s == 0) {
            bv_context_info info;
            bv_context_get_info(context, &info);
            printf("renderer: %s\n", info.gl_renderer);
        }
        for (size_t i = 0; i < sizeof small_sizes / sizeof small_sizes[0]; i++) {
            run_size(context, scene, name, &small_sizes[i], c->every_view, out_dir, &t);
        }
        if (s < 2) { /* the sample and DamagedHelmet at the other sizes */
            for (size_t i = 0; i < sizeof large_sizes / sizeof large_sizes[0]; i++) {
                run_size(context, scene, name, &large_sizes[i], false, out_dir, &t);
            }
        }
        bv_scene_destroy(scene);
        bv_context_destroy(context);
    }
    printf("%d images compared with the old read-back, %d negative controls told apart\n",
           t.compared, t.negative_controls_told_apart);
    CHECK(t.compared > 0, "nothing was compared");
    if (missing > 0 && check_failures == 0) {
        printf("SKIPPED: %d of the models were missing (the sample passed)\n", missing);
        return RT_SKIP;
    }
    return check_exit_code();
}
