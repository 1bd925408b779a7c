/* Which codec decodes a file's bytes, and the size limit every codec applies. */
#include "image_codec.h"

#include "util/error.h"
#include "util/large_alloc.h"

#include <string.h>

bvi_codec bvi_codec_sniff(const uint8_t *bytes, size_t size)
{
    static const uint8_t png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size >= 8 && memcmp(bytes, png, 8) == 0) {
        return BVI_CODEC_PNG;
    }
    if (size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) {
        return BVI_CODEC_JPEG;
    }
    return BVI_CODEC_UNKNOWN;
}

static bv_result decode(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                        bool header_only, bvi_image *out)
{
    switch (bvi_codec_sniff(bytes, size)) {
    case BVI_CODEC_PNG: return bvi_png_decode(name, bytes, size, max_side, header_only, out);
    case BVI_CODEC_JPEG: return bvi_jpeg_decode(name, bytes, size, max_side, header_only, out);
    case BVI_CODEC_UNKNOWN: break;
    }
    return bvi_fail(BV_ERROR_UNSUPPORTED, "%s: not a PNG or JPEG image", name);
}

bv_result bvi_image_decode(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                           bvi_image *out)
{
    return decode(name, bytes, size, max_side, false, out);
}

bv_result bvi_image_probe(const char *name, const uint8_t *bytes, size_t size, uint32_t max_side,
                          bvi_image *out)
{
    return decode(name, bytes, size, max_side, true, out);
}

bv_result bvi_image_decode_again(const bvi_image *image, uint32_t max_side, uint8_t **out_pixels)
{
    *out_pixels = NULL;
    if (!image->encoded) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "an image without its file's bytes cannot be "
                        "decoded again");
    }
    bvi_image decoded = {0};
    bv_result result = bvi_image_decode(image->name, image->encoded, image->encoded_size, max_side,
                                        &decoded);
    if (result != BV_SUCCESS) {
        return result;
    }
    if (decoded.width != image->width || decoded.height != image->height ||
        decoded.channels != image->channels) {
        bvi_large_free(decoded.pixels);
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: decoded again as %dx%d, %d channels",
                        image->name, decoded.width, decoded.height, decoded.channels);
    }
    *out_pixels = decoded.pixels;
    return BV_SUCCESS;
}
