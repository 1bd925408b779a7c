/* Reading a framebuffer back as top-down RGB (or straight RGBA after a render without a
 * background). Mesa reads GL_RGB out of an RGBA8 buffer through
 * its converting path, GL_RGBA as a copy (0.9 against 0.2 ms at 1280x720 on llvmpipe, into memory
 * already touched). So the rows are read as RGBA, a strip at a time, into a buffer small enough to
 * stay in cache, and each row goes straight to its flipped place in the image with its alpha
 * dropped: the image is written once and no second image-sized buffer is touched.
 * What costs most is the image's memory itself: fresh pages cost 1 to 3 ms per MiB the first time
 * on the machines this runs on, 8 ms for 1280x720. When the resolve before the read is a shader
 * that llvmpipe compiles or loads from its cache on this thread (5 ms or more) while the other
 * core has nothing to do, a second thread touches the image's pages meanwhile. */
#include "target.h"

#include "util/error.h"
#include "util/large_alloc.h"
#include "util/srgb.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

/* Per glReadPixels call: a few dozen calls for a 1280-wide image, each a copy of 64 KiB. */
#define STRIP_BYTES ((size_t)64 * 1024)
#define PAGE_BYTES ((size_t)4096)

/* Drops the fourth byte of each of `count` pixels. The plain loop measured fastest: 0.4 ms for
 * 1280x720 against 1.1 ms for four pixels moved as three 32-bit words (GCC 12, -O2). */
static void copy_rgba_to_rgb(uint8_t *restrict rgb, const uint8_t *restrict rgba, int count)
{
    for (int i = 0; i < count; i++) {
        rgb[(size_t)i * 3 + 0] = rgba[(size_t)i * 4 + 0];
        rgb[(size_t)i * 3 + 1] = rgba[(size_t)i * 4 + 1];
        rgb[(size_t)i * 3 + 2] = rgba[(size_t)i * 4 + 2];
    }
}

/* A transparent background's row as straight RGBA: the resolve averaged premultiplied linear
 * colour (the clear colour has none), so each partly covered pixel's colour is divided by its
 * coverage in linear space; uncovered pixels are black with alpha 0. */
static void copy_rgba_straight(uint8_t *restrict out, const uint8_t *restrict rgba, int count,
                               const float decode[256])
{
    for (int i = 0; i < count; i++) {
        const uint8_t *in = rgba + (size_t)i * 4;
        uint8_t *px = out + (size_t)i * 4;
        uint8_t alpha = in[3];
        if (alpha == 255 || alpha == 0) {
            for (int c = 0; c < 3; c++) {
                px[c] = alpha ? in[c] : 0;
            }
        } else {
            float coverage = alpha / 255.0f;
            for (int c = 0; c < 3; c++) {
                px[c] = bvi_linear_to_srgb8(decode[in[c]] / coverage);
            }
        }
        px[3] = alpha;
    }
}

/* Reads the bound read framebuffer into `pixels` (width * height * channels bytes, owned by the
 * caller until this succeeds, then by the image): RGB, or with 4 channels straight RGBA. */
static bv_result read_into(int width, int height, int channels, const char *what, uint8_t *pixels,
                           bv_image *out_image)
{
    float decode[256];
    for (int v = 0; channels == 4 && v < 256; v++) {
        decode[v] = bvi_srgb_to_linear(v / 255.0f);
    }
    size_t row_bytes = (size_t)width * (size_t)channels, rgba_row_bytes = (size_t)width * 4;
    size_t strip_rows = STRIP_BYTES / rgba_row_bytes;
    strip_rows = strip_rows < 1 ? 1 : strip_rows > (size_t)height ? (size_t)height : strip_rows;
    uint8_t *strip = malloc(rgba_row_bytes * strip_rows);
    if (!strip) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s of %dx%d pixels: out of memory", what, width,
                        height);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    GLenum error = GL_NO_ERROR;
    for (int first = 0; first < height && error == GL_NO_ERROR; first += (int)strip_rows) {
        int rows = height - first < (int)strip_rows ? height - first : (int)strip_rows;
        glReadPixels(0, first, width, rows, GL_RGBA, GL_UNSIGNED_BYTE, strip);
        error = glGetError();
        /* OpenGL's first row is the bottom one; image files start at the top. */
        for (int r = 0; r < rows && error == GL_NO_ERROR; r++) {
            uint8_t *row = pixels + (size_t)(height - 1 - first - r) * row_bytes;
            if (channels == 4) {
                copy_rgba_straight(row, strip + (size_t)r * rgba_row_bytes, width, decode);
            } else {
                copy_rgba_to_rgb(row, strip + (size_t)r * rgba_row_bytes, width);
            }
        }
    }
    free(strip);
    if (error != GL_NO_ERROR) {
        return bvi_fail(BV_ERROR_GL, "%s of %dx%d pixels failed (GL error 0x%x)", what, width,
                        height, error);
    }
    *out_image = (bv_image){.width = width, .height = height, .channels = channels, .pixels = pixels};
    return BV_SUCCESS;
}

bv_result bvi_read_framebuffer(int width, int height, const char *what, bv_image *out_image)
{
    uint8_t *pixels = bvi_large_alloc((size_t)width * 3 * (size_t)height);
    if (!pixels) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s of %dx%d pixels: out of memory", what, width,
                        height);
    }
    bv_result result = read_into(width, height, 3, what, pixels, out_image);
    if (result != BV_SUCCESS) {
        bvi_large_free(pixels);
    }
    return result;
}

typedef struct page_toucher {
    uint8_t *block;
    size_t size;
} page_toucher;

/* Writes a zero into each page; the read overwrites them all after the thread is joined. */
static void *touch_pages(void *user)
{
    const page_toucher *toucher = user;
    volatile uint8_t *block = toucher->block;
    for (size_t at = 0; at < toucher->size; at += PAGE_BYTES) {
        block[at] = 0;
    }
    return NULL;
}

bv_result bvi_target_read(bv_target *target, const char *what, bv_image *out_image)
{
    int width = target->width, height = target->height;
    int channels = target->last_transparent ? 4 : 3;
    page_toucher toucher = {.size = (size_t)width * (size_t)channels * (size_t)height};
    toucher.block = bvi_large_alloc(toucher.size);
    if (!toucher.block) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s of %dx%d pixels: out of memory", what, width,
                        height);
    }
    pthread_t thread;
    /* Without a thread the read touches the pages itself: slower, the same bytes. */
    bool touching = target->resolve_in_shader &&
                    pthread_create(&thread, NULL, touch_pages, &toucher) == 0;
    bvi_target_resolve(target);
    if (touching) {
        glFlush(); /* llvmpipe's threads start on the resolve while this one waits */
        pthread_join(thread, NULL);
    }
    bv_result result = read_into(width, height, channels, what, toucher.block, out_image);
    if (result != BV_SUCCESS) {
        bvi_large_free(toucher.block);
    }
    return result;
}
