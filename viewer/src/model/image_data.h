/* Internal: the plain C types of an image as the scene holds it: its pixels and uses, and what
 * its file says about its colour space. The decoders (image/) fill them; nothing here decodes.
 * Callable from the C++ glue. */
#ifndef BV_IMAGE_DATA_H
#define BV_IMAGE_DATA_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* How a scene's materials use an image, which decides the colour space of its upload and, for
 * linear colour, the channels kept (color_layout.h). */
typedef enum bvi_image_use {
    BVI_USE_SRGB = 1u << 0,   /* base colour, emissive */
    BVI_USE_LINEAR = 1u << 1, /* normal, metallic-roughness, occlusion */
    BVI_USE_NORMAL = 1u << 2, /* as a normal map (with BVI_USE_LINEAR) */
    BVI_USE_OCCLUSION = 1u << 3,          /* reads R (with BVI_USE_LINEAR) */
    BVI_USE_METALLIC_ROUGHNESS = 1u << 4, /* reads G and B (with BVI_USE_LINEAR) */
    BVI_USE_RGB = 1u << 5, /* reads R, G and B (the light-path layers' textures): kept whole */
    BVI_USE_ALPHA = 1u << 6, /* reads A as linear data: specularTexture, sheenRoughnessTexture */
} bvi_image_use;

/* The space a colour texture's texels are in. */
typedef enum bvi_color_space { BVI_LINEAR = 0, BVI_SRGB = 1 } bvi_color_space;

/* An 8-bit image as decoded, top row first (pixels NULL where only its size was read, see
 * bvi_load_options.normal_map_pixels_only, or where they were dropped after an upload). */
typedef struct bvi_image {
    int width, height, channels;
    uint8_t *pixels;
    uint32_t uses; /* bvi_image_use bits */
    /* With bvi_load_options.keep_encoded_images: the file's bytes and the image's name for
     * messages, to decode it again (bvi_image_decode) once its pixels are dropped. */
    uint8_t *encoded;
    size_t encoded_size;
    char *name;
} bvi_image;

/* Frees what the image owns. */
void bvi_image_release(bvi_image *image);

/* What an image file says about its colour space. glTF ignores it (normal maps are linear
 * whatever they say), but image editors and other engines may act on it, so bv_inspect_file
 * reports it for normal maps. */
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

#ifdef __cplusplus
}
#endif

#endif
