/* PNG through libpng: decoding from memory into 8-bit texels, encoding screenshots (their image
 * data filtered and compressed here, on both cores). libpng reports errors by longjmp; each call
 * keeps its own jmp_buf and nothing it allocated survives one. */
#include "image_codec.h"
#include "image_limits.h"

#include "util/error.h"
#include "util/large_alloc.h"
#include "util/parallel.h"

#include <png.h>
#include <zlib.h>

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

/* ---- screenshots: filtered and deflated on both cores ---------------------------------------- */

/* The image's rows in `slices` parts, each filtered (Paeth) and deflated on a thread of its own:
 * a raw deflate stream per part, every part but the last ended by a sync flush so that they
 * join into one stream (as pigz does), the zlib header before and the Adler-32 of the whole
 * after. Each part starts without the previous one's window, which costs a few hundred bytes. */
#define PNG_SLICES 2

typedef struct deflate_slice {
    const uint8_t *pixels;
    size_t stride;
    int channels, height, slices;
    uint8_t *out[PNG_SLICES];
    size_t out_size[PNG_SLICES], out_capacity[PNG_SLICES];
    uLong adler[PNG_SLICES], length[PNG_SLICES];
    bool failed[PNG_SLICES];
} deflate_slice;

static uint8_t paeth(int a, int b, int c)
{
    int p = a + b - c, pa = abs(p - a), pb = abs(p - b), pc = abs(p - c);
    return (uint8_t)(pa <= pb && pa <= pc ? a : pb <= pc ? b : c);
}

/* Row y filtered into `out` (its filter byte first). */
static void filter_row(const deflate_slice *job, int y, uint8_t *out)
{
    const uint8_t *row = job->pixels + (size_t)y * job->stride;
    const uint8_t *up = y > 0 ? row - job->stride : NULL;
    size_t bpp = (size_t)job->channels;
    out[0] = 4; /* Paeth */
    for (size_t i = 0; i < job->stride; i++) {
        int a = i >= bpp ? row[i - bpp] : 0, b = up ? up[i] : 0, c = up && i >= bpp ? up[i - bpp] : 0;
        out[1 + i] = (uint8_t)(row[i] - paeth(a, b, c));
    }
}

static void deflate_rows(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)begin, (void)end;
    deflate_slice *job = user;
    int first = job->height * worker / job->slices, last = job->height * (worker + 1) / job->slices;
    bool final = worker == job->slices - 1;
    z_stream z = {0};
    uint8_t *row = malloc(job->stride + 1);
    /* zlib level 1 with the filtered strategy: on a 1280x720 screenshot of DamagedHelmet 47 ms
     * and 405 KB through libpng on one core, against 94 ms and 381 KB for level 3 with libpng's
     * adaptive filter choice and 240 ms and 337 KB for its defaults (best of 3, loaded machine).
     * Screenshots are written far more often than they are kept. */
    if (!row || deflateInit2(&z, 1, Z_DEFLATED, -15, 8, Z_FILTERED) != Z_OK) {
        free(row);
        job->failed[worker] = true;
        return;
    }
    uLong length = (uLong)(last - first) * (uLong)(job->stride + 1);
    job->out_capacity[worker] = deflateBound(&z, length) + 16; /* pages touched only as written */
    job->out[worker] = malloc(job->out_capacity[worker]);
    job->adler[worker] = adler32(0L, Z_NULL, 0);
    job->length[worker] = length;
    z.next_out = job->out[worker];
    z.avail_out = (uInt)job->out_capacity[worker];
    bool ok = job->out[worker] != NULL;
    for (int y = first; y < last && ok; y++) {
        filter_row(job, y, row);
        job->adler[worker] = adler32(job->adler[worker], row, (uInt)(job->stride + 1));
        z.next_in = row;
        z.avail_in = (uInt)(job->stride + 1);
        ok = deflate(&z, y + 1 < last ? Z_NO_FLUSH : final ? Z_FINISH : Z_SYNC_FLUSH) != Z_STREAM_ERROR &&
             z.avail_in == 0;
    }
    if (first == last && ok) { /* an empty part still closes the stream when it is the last */
        ok = deflate(&z, final ? Z_FINISH : Z_SYNC_FLUSH) != Z_STREAM_ERROR;
    }
    job->out_size[worker] = job->out_capacity[worker] - z.avail_out;
    job->failed[worker] = !ok;
    deflateEnd(&z);
    free(row);
}

static void put_be32(uint8_t *out, uLong value)
{
    out[0] = (uint8_t)(value >> 24), out[1] = (uint8_t)(value >> 16);
    out[2] = (uint8_t)(value >> 8), out[3] = (uint8_t)value;
}

/* The zlib stream of the filtered image: header, the parts, the Adler-32 of all. */
static bv_result compress_image(const uint8_t *pixels, int width, int height, int channels,
                                uint8_t **out, size_t *out_size)
{
    deflate_slice job = {.pixels = pixels, .stride = (size_t)width * (size_t)channels,
                         .channels = channels, .height = height,
                         .slices = height >= 64 ? PNG_SLICES : 1};
    bvi_parallel_for((uint32_t)job.slices, job.slices, deflate_rows, &job);
    size_t total = 2 + 4;
    bool failed = false;
    uLong adler = 1;
    for (int i = 0; i < job.slices; i++) {
        failed = failed || job.failed[i];
        total += job.out_size[i];
        adler = i == 0 ? job.adler[0] : adler32_combine(adler, job.adler[i], (z_off_t)job.length[i]);
    }
    uint8_t *stream = failed ? NULL : malloc(total);
    if (stream) {
        stream[0] = 0x78, stream[1] = 0x01; /* deflate, 32 KiB window, fastest level */
        size_t at = 2;
        for (int i = 0; i < job.slices; i++) {
            memcpy(stream + at, job.out[i], job.out_size[i]);
            at += job.out_size[i];
        }
        put_be32(stream + at, adler);
    }
    for (int i = 0; i < job.slices; i++) {
        free(job.out[i]);
    }
    if (!stream) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "PNG encode: compression failed (out of memory)");
    }
    *out = stream;
    *out_size = total;
    return BV_SUCCESS;
}

bv_result bvi_png_encode(int width, int height, int channels, const uint8_t *pixels,
                         bvi_byte_sink write, void *user)
{
    static const int color_types[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                      PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    if (width < 1 || height < 1 || channels < 1 || channels > 4 || !pixels) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "PNG encode: invalid image");
    }
    uint8_t *volatile stream = NULL;
    size_t stream_size = 0;
    bv_result compressed = compress_image(pixels, width, height, channels, (uint8_t **)&stream,
                                          &stream_size);
    if (compressed != BV_SUCCESS) {
        return compressed;
    }
    png_job job = {.name = "PNG", .write = write, .user = user};
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &job, on_error, on_warning);
    png_infop info = png ? png_create_info_struct(png) : NULL;
    if (!info) {
        png_destroy_write_struct(&png, NULL);
        free(stream);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "PNG encode: out of memory");
    }
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        free(stream);
        return bvi_fail(job.write_failed ? BV_ERROR_IO : BV_ERROR_INVALID_ARGUMENT,
                        "PNG encode: %s", job.message);
    }
    png_set_write_fn(png, &job, write_bytes, flush_nothing);
    png_set_IHDR(png, info, (uint32_t)width, (uint32_t)height, 8, color_types[channels - 1],
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    /* Screenshots are sRGB, and say so, as OpenImageIO's writer did. */
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    png_write_info(png, info);
    /* The image data made above, as chunks of libpng's own writing (it checks nothing of them). */
    for (size_t at = 0; at < stream_size;) {
        size_t part = stream_size - at < ((size_t)1 << 30) ? stream_size - at : (size_t)1 << 30;
        png_write_chunk(png, (png_const_bytep) "IDAT", stream + at, part);
        at += part;
    }
    png_write_chunk(png, (png_const_bytep) "IEND", NULL, 0);
    png_destroy_write_struct(&png, &info);
    free(stream);
    return BV_SUCCESS;
}
