/* Internal: the limits every image decoder holds an image to before it decodes a pixel, in one
 * place so that the codecs (png_codec.c, jpeg_codec.c) and their dispatcher (image_codec.c) need
 * not call each other both ways. */
#ifndef BV_IMAGE_LIMITS_H
#define BV_IMAGE_LIMITS_H

#include "bumpview.h"

#include <stdint.h>

/* BV_ERROR_INVALID_FILE, naming `name`, for an image without pixels or wider or taller than
 * `max_side`. */
bv_result bvi_image_check_side(const char *name, uint32_t width, uint32_t height,
                               uint32_t max_side);

#endif
