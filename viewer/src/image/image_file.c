/* Image files: PNG and JPEG through our codecs (image_codec.h), any other format through the
 * OpenImageIO module, loaded only then. Outputs appear whole or not at all (output_file.h). */
#include "image_file.h"

#include "util/error.h"
#include "image_codec.h"
#include "util/large_alloc.h"
#include "oiio_loader.h"
#include "util/output_file.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

/* Reads a whole file; NULL with the error recorded (and its code in `failure`) when it cannot. */
static uint8_t *read_whole_file(const char *path, size_t *size, bv_result *failure)
{
    FILE *file = fopen(path, "rb");
    struct stat info;
    if (!file || fstat(fileno(file), &info) != 0 || !S_ISREG(info.st_mode)) {
        int error = file ? EISDIR : errno;
        if (file) {
            fclose(file);
        }
        /* A missing or unreadable input is bad input (as for a scene file), not a system error. */
        *failure = bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read image: %s", path,
                            error == ENOENT ? "no such file" : strerror(error));
        return NULL;
    }
    *size = (size_t)info.st_size;
    uint8_t *bytes = malloc(*size ? *size : 1);
    if (!bytes || fread(bytes, 1, *size, file) != *size) {
        *failure = bvi_fail(bytes ? BV_ERROR_INVALID_FILE : BV_ERROR_OUT_OF_MEMORY,
                            "%s: cannot read image", path);
        free(bytes);
        bytes = NULL;
    }
    fclose(file);
    return bytes;
}

static bv_result read_through_oiio(const char *path, bvi_image *out)
{
    const bvi_oiio_module *oiio;
    bv_result result = bvi_oiio_get(path, &oiio);
    if (result != BV_SUCCESS) {
        return result;
    }
    char error[512];
    uint8_t *pixels = NULL;
    int width = 0, height = 0, channels = 0;
    if (oiio->read(path, bvi_large_alloc, &width, &height, &channels, &pixels, error,
                   sizeof error) != 0) {
        bvi_large_free(pixels);
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read image: %s", path, error);
    }
    *out = (bvi_image){.width = width, .height = height, .channels = channels, .pixels = pixels};
    return BV_SUCCESS;
}

bv_result bvi_image_read_file(const char *path, bvi_image *out)
{
    size_t size = 0;
    bv_result failure = BV_ERROR_INVALID_FILE;
    uint8_t *bytes = read_whole_file(path, &size, &failure);
    if (!bytes) {
        return failure;
    }
    bv_result result = BV_ERROR_UNSUPPORTED;
    if (bvi_codec_sniff(bytes, size) != BVI_CODEC_UNKNOWN) {
        result = bvi_image_decode(path, bytes, size, UINT32_MAX, out);
    }
    free(bytes);
    /* Unknown formats, and the rare PNG/JPEG kinds our codecs leave (CMYK JPEG). */
    return result == BV_ERROR_UNSUPPORTED ? read_through_oiio(path, out) : result;
}

static bool ends_with_png(const char *path)
{
    size_t length = strlen(path);
    return length >= 4 && strcasecmp(path + length - 4, ".png") == 0;
}

static bool write_to_file(void *user, const uint8_t *bytes, size_t size)
{
    return fwrite(bytes, 1, size, (FILE *)user) == size;
}

static bv_result write_png(const char *path, const char *temp_path, int width, int height,
                           int channels, const uint8_t *pixels)
{
    FILE *file = fopen(temp_path, "wb");
    if (!file) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, strerror(errno));
    }
    bv_result result = bvi_png_encode(width, height, channels, pixels, write_to_file, file);
    if (fclose(file) != 0 && result == BV_SUCCESS) {
        result = BV_ERROR_IO;
    }
    if (result == BV_SUCCESS) {
        return BV_SUCCESS;
    }
    char why[256]; /* bvi_fail writes into the buffer that bv_last_error() returns */
    snprintf(why, sizeof why, "%s", bv_last_error());
    return bvi_fail(result, "%s: cannot write: %s", path, why);
}

static bv_result write_through_oiio(const char *path, const char *temp_path, int width,
                                    int height, int channels, const uint8_t *pixels)
{
    const bvi_oiio_module *oiio;
    bv_result result = bvi_oiio_get(path, &oiio);
    if (result != BV_SUCCESS) {
        return result;
    }
    char error[512];
    if (oiio->write(path, temp_path, width, height, channels, pixels, error, sizeof error) != 0) {
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, error);
    }
    return BV_SUCCESS;
}

bv_result bvi_image_write_file(const char *path, int width, int height, int channels,
                               const uint8_t *pixels)
{
    char temp_path[PATH_MAX + 16];
    bv_result result = bvi_output_begin(path, temp_path, sizeof temp_path);
    if (result != BV_SUCCESS) {
        return result;
    }
    result = ends_with_png(path) ? write_png(path, temp_path, width, height, channels, pixels)
                                 : write_through_oiio(path, temp_path, width, height, channels,
                                                      pixels);
    if (result != BV_SUCCESS) {
        bvi_output_discard(temp_path);
        return result;
    }
    return bvi_output_commit(temp_path, path);
}
