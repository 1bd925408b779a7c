/* Reading a framebuffer back as top-down RGB. Mesa reads GL_RGB out of an RGBA8 buffer through
 * its converting path (8-10 ms at 1280x720 on llvmpipe), and GL_RGBA as a copy (under 2 ms). So
 * the rows are read as RGBA, a strip at a time, into a buffer small enough to stay in cache, and
 * each row goes straight to its flipped place in the image with its alpha dropped: the image is
 * written once, and no second image-sized buffer is touched (fresh memory costs more than the
 * copy on the machines this runs on). */
#include "target.h"

#include "error.h"
#include "large_alloc.h"

#include <stdlib.h>
#include <string.h>

/* Per glReadPixels call: a few dozen calls for a 1280-wide image, each a copy of 64 KiB. */
#define STRIP_BYTES ((size_t)64 * 1024)

/* Drops the fourth byte of each of `count` pixels. Four pixels go as three 32-bit words where the
 * bytes' order allows, else byte by byte; either way the same bytes. */
static void copy_rgba_to_rgb(uint8_t *restrict rgb, const uint8_t *restrict rgba, int count)
{
    int i = 0;
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
    for (; i + 4 <= count; i += 4) {
        uint32_t p[4], out[3];
        memcpy(p, rgba + (size_t)i * 4, sizeof p);
        out[0] = (p[0] & 0xffffffu) | p[1] << 24;
        out[1] = (p[1] >> 8 & 0xffffu) | p[2] << 16;
        out[2] = (p[2] >> 16 & 0xffu) | p[3] << 8;
        memcpy(rgb + (size_t)i * 3, out, sizeof out);
    }
#endif
    for (; i < count; i++) {
        rgb[(size_t)i * 3 + 0] = rgba[(size_t)i * 4 + 0];
        rgb[(size_t)i * 3 + 1] = rgba[(size_t)i * 4 + 1];
        rgb[(size_t)i * 3 + 2] = rgba[(size_t)i * 4 + 2];
    }
}

bv_result bvi_read_framebuffer(int width, int height, const char *what, bv_image *out_image)
{
    size_t row_bytes = (size_t)width * 3, rgba_row_bytes = (size_t)width * 4;
    size_t strip_rows = STRIP_BYTES / rgba_row_bytes;
    strip_rows = strip_rows < 1 ? 1 : strip_rows > (size_t)height ? (size_t)height : strip_rows;
    uint8_t *pixels = bvi_large_alloc(row_bytes * (size_t)height);
    uint8_t *strip = malloc(rgba_row_bytes * strip_rows);
    if (!pixels || !strip) {
        bvi_large_free(pixels);
        free(strip);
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
            copy_rgba_to_rgb(pixels + (size_t)(height - 1 - first - r) * row_bytes,
                             strip + (size_t)r * rgba_row_bytes, width);
        }
    }
    free(strip);
    if (error != GL_NO_ERROR) {
        bvi_large_free(pixels);
        return bvi_fail(BV_ERROR_GL, "%s of %dx%d pixels failed (GL error 0x%x)", what, width,
                        height, error);
    }
    *out_image = (bv_image){.width = width, .height = height, .channels = 3, .pixels = pixels};
    return BV_SUCCESS;
}
