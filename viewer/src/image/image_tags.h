/* Internal: reading what an image file says about its colour space (bvi_image_tags, in
 * model/image_data.h). Callable from the C++ glue. */
#ifndef BV_IMAGE_TAGS_H
#define BV_IMAGE_TAGS_H

#include "model/image_data.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Reads the tags from a PNG's chunks before its image data, or a JPEG's markers before its
 * first scan; nothing is decoded. Damaged files give what was found before the damage. */
void bvi_image_read_tags(const uint8_t *bytes, size_t size, bvi_image_tags *out);

#ifdef __cplusplus
}
#endif

#endif
