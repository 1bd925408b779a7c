/* Internal: image files read and written (image_file.c). Pixels are 8-bit, top row first. */
#ifndef BV_IMAGE_FILE_H
#define BV_IMAGE_FILE_H

#include "bumpview.h"
#include "model/image_data.h"

bv_result bvi_image_read_file(const char *path, bvi_image *out);
/* The format follows the extension: .png through libpng, anything else through OpenImageIO. */
bv_result bvi_image_write_file(const char *path, int width, int height, int channels,
                               const uint8_t *pixels);

#endif
