/* PNG through libpng: decoding from memory into 8-bit texels, encoding screenshots. libpng
 * reports errors by longjmp; each call keeps its own jmp_buf and nothing it allocated survives
 * one. */
#include "image_codec.h"

#include "error.h"
#include "large_alloc.h"

#include <png.h>

#include <ctype.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct png_job {
    const char *name;
    char message[256]; /* libpng's own words for what went wrong */
    const uint8_t *bytes;
    size_t size, at;
    bvi_byte_sink write;
    void *user;
    bool write_failed;
} png_job;

static void on_error(png_structp png, png_const_charp message)
{
    png_job *job = png_get_error_ptr(png);
    snprintf(job->message, sizeof job->message, "%s", message);
    png_longjmp(png, 1);
}

static void on_warning(png_structp png, png_const_charp message)
{
    (void)png; /* libpng's warnings (a bad CRC in an ancillary chunk, say) change no pixel */
    (void)message;
}

static void read_bytes(png_structp png, png_bytep out, size_t count)
{
    png_job *job = png_get_io_ptr(png);
    if (count > job->size - job->at) {
        png_error(png, "the data ends early");
    }
    memcpy(out, job->bytes + job->at, count);
    job->at += count;
}

static uint32_t read_u32be(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

/* The chunk layout: the signature, then chunks (length, type, data, CRC) up to IEND, each inside
 * the data. A truncated file, the commonest damage, gets a message that says so and where. */
static bv_result check_chunks(const char *name, const uint8_t *bytes, size_t size)
{
    size_t at = 8;
    while (size >= at && size - at >= 12) {
        uint32_t length = read_u32be(bytes + at);
        bool end = memcmp(bytes + at + 4, "IEND", 4) == 0;
        if (length > size - at - 12) {
            char type[5];
            for (int i = 0; i < 4; i++) {
                type[i] = isalnum(bytes[at + 4 + i]) ? (char)bytes[at + 4 + i] : '?';
            }
            type[4] = 0;
            return bvi_fail(BV_ERROR_INVALID_FILE,
                            "%s: truncated PNG: its %s chunk at byte %zu runs past the end (%zu "
                            "bytes)", name, type, at, size);
        }
        at += 12 + (size_t)length;
        if (end) {
            return BV_SUCCESS;
        }
    }
    return bvi_fail(BV_ERROR_INVALID_FILE,
                    "%s: truncated PNG: it ends after %zu bytes without an IEND chunk", name, size);
}

/* The transforms that give 8-bit texels as stored: palette and low bit depths expanded, tRNS as
 * an alpha channel, 16 bits scaled with rounding (v * 255 / 65535, as OpenImageIO converts). No
 * gamma is applied: glTF's texels are used as stored. */
static int set_transforms(png_structp png, png_infop info)
{
    int color = png_get_color_type(png, info);
    if (color == PNG_COLOR_TYPE_PALETTE) {
        png_set_palette_to_rgb(png);
    }
    if (color == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) {
        png_set_expand_gray_1_2_4_to_8(png);
    }
    if (png_get_valid(png, info, PNG_INFO_tRNS)) {
        png_set_tRNS_to_alpha(png);
    }
    if (png_get_bit_depth(png, info) == 16) {
        png_set_scale_16(png);
    }
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
    return png_get_channels(png, info);
}

bv_result bvi_png_decode(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                         bool header_only, bvi_image *out)
{
    bv_result checked = check_chunks(name, bytes, size);
    if (checked != BV_SUCCESS) {
        return checked;
    }
    png_job job = {.name = name, .bytes = bytes, .size = size};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &job, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_read_struct(&png, NULL, NULL);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", name);
    }
    /* Volatile: they change between setjmp and a longjmp back to it. */
    uint8_t *volatile pixels = NULL;
    png_bytep *volatile rows = NULL;
    volatile bv_result result = BV_ERROR_INVALID_FILE;
    if (setjmp(png_jmpbuf(png))) {
        bvi_fail(result, "%s: cannot decode PNG: %s", name, job.message);
        goto done;
    }
    png_set_read_fn(png, &job, read_bytes);
    /* glTF images can be large; libpng's default limit of a million pixels per side is ours. */
    png_set_user_limits(png, 0x7fffffff, 0x7fffffff);
    png_read_info(png, info);
    uint32_t width = png_get_image_width(png, info), height = png_get_image_height(png, info);
    result = bvi_image_check_side(name, width, height, max_side);
    if (result != BV_SUCCESS) {
        goto done;
    }
    result = BV_ERROR_INVALID_FILE;
    int channels = set_transforms(png, info);
    if (channels < 1 || channels > 4 || png_get_rowbytes(png, info) != (size_t)width * channels) {
        bvi_fail(result, "%s: PNG with an unexpected layout (%d channels)", name, channels);
        goto done;
    }
    if (header_only) {
        *out = (bvi_image){.width = (int)width, .height = (int)height, .channels = channels};
        result = BV_SUCCESS;
        goto done;
    }
    size_t stride = (size_t)width * (size_t)channels;
    pixels = bvi_large_alloc(stride * height);
    rows = malloc(height * sizeof *rows);
    if (!pixels || !rows) {
        result = bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: image of %ux%u: out of memory", name,
                          width, height);
        goto done;
    }
    for (uint32_t y = 0; y < height; y++) {
        rows[y] = pixels + y * stride;
    }
    png_read_image(png, rows);
    png_read_end(png, NULL);
    *out = (bvi_image){.width = (int)width, .height = (int)height, .channels = channels,
                       .pixels = pixels};
    pixels = NULL;
    result = BV_SUCCESS;
done:
    free(rows);
    bvi_large_free(pixels);
    png_destroy_read_struct(&png, &info, NULL);
    return result;
}

static void write_bytes(png_structp png, png_bytep bytes, size_t count)
{
    png_job *job = png_get_io_ptr(png);
    if (!job->write(job->user, bytes, count)) {
        job->write_failed = true;
        png_error(png, "write failed");
    }
}

static void flush_nothing(png_structp png)
{
    (void)png; /* the sink writes whole buffers; there is nothing to flush */
}

bv_result bvi_png_encode(int width, int height, int channels, const uint8_t *pixels,
                         bvi_byte_sink write, void *user)
{
    static const int color_types[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                      PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    if (width < 1 || height < 1 || channels < 1 || channels > 4 || !pixels) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "PNG encode: invalid image");
    }
    png_job job = {.name = "PNG", .write = write, .user = user};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &job, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "PNG encode: out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        return bvi_fail(job.write_failed ? BV_ERROR_IO : BV_ERROR_INVALID_ARGUMENT,
                        "PNG encode: %s", job.message);
    }
    png_set_write_fn(png, &job, write_bytes, flush_nothing);
    /* zlib level 1 and the Paeth filter on every row: on a 1280x720 screenshot of DamagedHelmet
     * 47 ms and 405 KB, against 94 ms and 381 KB for level 3 with libpng's adaptive filter
     * choice and 240 ms and 337 KB for its defaults (best of 3, loaded machine). Screenshots
     * are written far more often than they are kept. */
    png_set_compression_level(png, 1);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_PAETH);
    png_set_IHDR(png, info, (uint32_t)width, (uint32_t)height, 8, color_types[channels - 1],
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    /* Screenshots are sRGB, and say so, as OpenImageIO's writer did. */
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    size_t stride = (size_t)width * (size_t)channels;
    for (int y = 0; y < height; y++) {
        png_write_row(png, pixels + (size_t)y * stride);
    }
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return BV_SUCCESS;
}
