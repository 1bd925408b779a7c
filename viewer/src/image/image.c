/* bv_image: screenshots and reference images, read and written (image_file.h). */
#include "util/error.h"
#include "image_file.h"
#include "util/large_alloc.h"

#include <stdlib.h>

static bool image_is_valid(const bv_image *image)
{
    return image && image->pixels && image->width > 0 && image->height > 0 &&
           image->channels >= 1 && image->channels <= 4;
}

bv_result bv_image_write(const bv_image *image, const char *path)
{
    if (!path || !*path) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_image_write: no output path");
    }
    if (!image_is_valid(image)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: bv_image_write: empty or invalid image", path);
    }
    return bvi_image_write_file(path, image->width, image->height, image->channels, image->pixels);
}

bv_result bv_image_read(const char *path, bv_image *out_image)
{
    if (!path || !out_image) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_image_read: NULL argument");
    }
    *out_image = (bv_image){0};
    bvi_image image = {0};
    bv_result result = bvi_image_read_file(path, &image);
    if (result == BV_SUCCESS) {
        *out_image = (bv_image){image.width, image.height, image.channels, image.pixels};
    }
    return result;
}

void bv_image_free(bv_image *image)
{
    if (image) {
        bvi_large_free(image->pixels);
        *image = (bv_image){0};
    }
}
