/* JPEG through libjpeg-turbo, from memory into 8-bit texels. libjpeg reports errors through
 * error_exit, which must not return: it longjmps back here. */
#include "image_codec.h"
#include "image_limits.h"

#include "util/error.h"
#include "util/large_alloc.h"

#include <stdio.h> /* before jpeglib.h, which uses FILE without including it */

#include <jpeglib.h>

#include <setjmp.h>

typedef struct jpeg_failure {
    struct jpeg_error_mgr manager;
    jmp_buf jump;
    char message[JMSG_LENGTH_MAX];
} jpeg_failure;

static void on_error(j_common_ptr jpeg)
{
    jpeg_failure *failure = (jpeg_failure *)jpeg->err;
    failure->manager.format_message(jpeg, failure->message);
    longjmp(failure->jump, 1);
}

static void on_message(j_common_ptr jpeg, int level)
{
    (void)jpeg; /* warnings (corrupt data that libjpeg repairs) are not printed on stderr */
    (void)level;
}

bv_result bvi_jpeg_decode(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                          bool header_only, bvi_image *out)
{
    struct jpeg_decompress_struct jpeg;
    jpeg_failure failure;
    jpeg.err = jpeg_std_error(&failure.manager);
    failure.manager.error_exit = on_error;
    failure.manager.emit_message = on_message;
    uint8_t *volatile pixels = NULL;
    volatile bv_result result = BV_ERROR_INVALID_FILE;
    if (setjmp(failure.jump)) {
        bvi_fail(result, "%s: cannot decode JPEG: %s", name, failure.message);
        jpeg_destroy_decompress(&jpeg);
        bvi_large_free(pixels);
        return result;
    }
    jpeg_create_decompress(&jpeg);
    jpeg_mem_src(&jpeg, bytes, (unsigned long)size);
    jpeg_read_header(&jpeg, TRUE);
    /* Grey and colour as stored; CMYK (Adobe's inverted kind) is OpenImageIO's to convert. */
    if (jpeg.jpeg_color_space == JCS_CMYK || jpeg.jpeg_color_space == JCS_YCCK ||
        (jpeg.num_components != 1 && jpeg.num_components != 3)) {
        jpeg_destroy_decompress(&jpeg);
        return BV_ERROR_UNSUPPORTED;
    }
    int channels = jpeg.num_components;
    jpeg.out_color_space = channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
    result = bvi_image_check_side(name, jpeg.image_width, jpeg.image_height, max_side);
    if (result != BV_SUCCESS || header_only) {
        if (header_only && result == BV_SUCCESS) {
            *out = (bvi_image){.width = (int)jpeg.image_width, .height = (int)jpeg.image_height,
                               .channels = channels};
        }
        jpeg_destroy_decompress(&jpeg);
        return result;
    }
    result = BV_ERROR_INVALID_FILE;
    jpeg_start_decompress(&jpeg);
    size_t stride = (size_t)jpeg.output_width * (size_t)channels;
    pixels = bvi_large_alloc(stride * jpeg.output_height);
    if (!pixels) {
        result = bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: image of %ux%u: out of memory", name,
                          jpeg.output_width, jpeg.output_height);
        jpeg_destroy_decompress(&jpeg);
        return result;
    }
    while (jpeg.output_scanline < jpeg.output_height) {
        JSAMPROW rows[16];
        JDIMENSION first = jpeg.output_scanline, count = 0;
        while (count < 16 && first + count < jpeg.output_height) {
            rows[count] = pixels + (size_t)(first + count) * stride;
            count++;
        }
        jpeg_read_scanlines(&jpeg, rows, count);
    }
    jpeg_finish_decompress(&jpeg);
    *out = (bvi_image){.width = (int)jpeg.output_width, .height = (int)jpeg.output_height,
                       .channels = channels, .pixels = pixels};
    jpeg_destroy_decompress(&jpeg);
    return BV_SUCCESS;
}
