/* Internal: PNG and JPEG, glTF's two image formats, decoded and encoded in C through libpng and
 * libjpeg-turbo. OpenImageIO (oiio_module.h) takes every other file format; it is not linked
 * into the binary because loading its 260 shared libraries costs 0.5 s and 130 MiB at start-up
 * (measured: an empty program linked to it), more than a whole screenshot should take.
 * Callable from the C++ glue. */
#ifndef BV_IMAGE_CODEC_H
#define BV_IMAGE_CODEC_H

#include "bumpview.h"
#include "model/image_data.h"

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum bvi_codec {
    BVI_CODEC_UNKNOWN = 0,
    BVI_CODEC_PNG,
    BVI_CODEC_JPEG,
} bvi_codec;

/* The format from the first bytes: the bytes decide, not a file name's or mimeType's claim. */
bvi_codec bvi_codec_sniff(const uint8_t *bytes, size_t size);

/* Decodes PNG or JPEG bytes into 8 bits per channel, channels as stored (palette expanded,
 * transparency as alpha, 16 bits rounded to 8, alpha never premultiplied). Images wider or
 * taller than `max_side` are refused before any pixel is decoded. `name` prefixes every message.
 * BV_ERROR_UNSUPPORTED (and nothing decoded) for the rare kinds left to OpenImageIO: CMYK JPEG. */
bv_result bvi_image_decode(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                           bvi_image *out);

/* The size and channel count bvi_image_decode would give, from the headers alone (no pixel is
 * decoded; `out->pixels` stays NULL). */
bv_result bvi_image_probe(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                          bvi_image *out);

/* A PNG, made for speed (zlib level 1, Paeth filter: see png_codec.c). The encoded bytes go to
 * `write(user, bytes, size)`, which returns false to stop with an I/O error. */
typedef bool (*bvi_byte_sink)(void *user, const uint8_t *bytes, size_t size);
bv_result bvi_png_encode(int width, int height, int channels, const uint8_t *pixels,
                         bvi_byte_sink write, void *user);

/* The pixels of an image whose pixels were dropped, decoded again from its kept bytes into
 * *out_pixels (the caller's, bvi_large_free); an error if they no longer match its size. */
bv_result bvi_image_decode_again(const bvi_image *image, uint32_t max_side, uint8_t **out_pixels);

/* Internal to the codecs. */
bv_result bvi_png_decode(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                         bool header_only, bvi_image *out);
bv_result bvi_jpeg_decode(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                          bool header_only, bvi_image *out);

#ifdef __cplusplus
}
#endif

#endif
