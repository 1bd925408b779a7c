/* Internal: what an image file says about its colour space. glTF ignores it (normal maps are
 * linear whatever they say), but image editors and other engines may act on it, so
 * bv_inspect_file reports it for normal maps. Callable from the C++ glue. */
#ifndef BV_IMAGE_TAGS_H
#define BV_IMAGE_TAGS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum bvi_color_tag {
    BVI_TAG_SRGB = 1u << 0,  /* PNG sRGB chunk */
    BVI_TAG_GAMMA = 1u << 1, /* PNG gAMA chunk with a gamma other than 1 */
    BVI_TAG_ICC = 1u << 2,   /* PNG iCCP chunk, or a JPEG APP2 ICC_PROFILE segment */
} bvi_color_tag;

typedef struct bvi_image_tags {
    const char *format;     /* "PNG" or "JPEG" by the bytes, "" for neither (static strings) */
    uint32_t color_tags;    /* bvi_color_tag bits */
    uint32_t gamma_100000;  /* PNG gAMA's value (100000 / gamma), with BVI_TAG_GAMMA */
    char icc_name[80];      /* PNG iCCP's profile name (at most 79 bytes), "" if none */
} bvi_image_tags;

/* Reads the tags from a PNG's chunks before its image data, or a JPEG's markers before its
 * first scan; nothing is decoded. Damaged files give what was found before the damage. */
void bvi_image_read_tags(const uint8_t *bytes, size_t size, bvi_image_tags *out);

#ifdef __cplusplus
}
#endif

#endif
