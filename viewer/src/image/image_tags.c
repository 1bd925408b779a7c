#include "image_tags.h"

#include "image_codec.h"

#include <string.h>

static uint32_t read_u32be(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | (uint32_t)p[3];
}

/* PNG 1.2, 4.2.2: sRGB, gAMA (100000 / gamma; 100000 is linear and claims nothing) and iCCP (a
 * profile name of 1 to 79 bytes, a NUL, then the compressed profile) all come before IDAT. */
static void read_png_tags(const uint8_t *bytes, size_t size, bvi_image_tags *out)
{
    size_t at = 8;
    while (size >= at && size - at >= 12) {
        uint32_t length = read_u32be(bytes + at);
        const uint8_t *type = bytes + at + 4, *data = bytes + at + 8;
        if (length > size - at - 12 || memcmp(type, "IDAT", 4) == 0 || memcmp(type, "IEND", 4) == 0) {
            return;
        }
        if (memcmp(type, "sRGB", 4) == 0) {
            out->color_tags |= BVI_TAG_SRGB;
        } else if (memcmp(type, "gAMA", 4) == 0 && length == 4 && read_u32be(data) != 100000) {
            out->color_tags |= BVI_TAG_GAMMA;
            out->gamma_100000 = read_u32be(data);
        } else if (memcmp(type, "iCCP", 4) == 0) {
            out->color_tags |= BVI_TAG_ICC;
            size_t name = 0;
            while (name < length && name + 1 < sizeof out->icc_name && data[name] != 0) {
                name++;
            }
            memcpy(out->icc_name, data, name);
            out->icc_name[name] = '\0';
        }
        at += 12 + (size_t)length;
    }
}

/* A JPEG's ICC profile travels in APP2 segments that start "ICC_PROFILE\0" (ICC.1, B.4). */
static void read_jpeg_tags(const uint8_t *bytes, size_t size, bvi_image_tags *out)
{
    static const char icc[] = "ICC_PROFILE"; /* and its NUL */
    size_t at = 2;
    while (at + 4 <= size && bytes[at] == 0xff && bytes[at + 1] != 0xda) {
        size_t length = (size_t)bytes[at + 2] << 8 | bytes[at + 3];
        if (bytes[at + 1] == 0xe2 && length >= 2 + sizeof icc && at + 2 + length <= size &&
            memcmp(bytes + at + 4, icc, sizeof icc) == 0) {
            out->color_tags |= BVI_TAG_ICC;
        }
        at += 2 + length;
    }
}

void bvi_image_read_tags(const uint8_t *bytes, size_t size, bvi_image_tags *out)
{
    memset(out, 0, sizeof *out);
    bvi_codec codec = bvi_codec_sniff(bytes, size);
    out->format = codec == BVI_CODEC_PNG ? "PNG" : codec == BVI_CODEC_JPEG ? "JPEG" : "";
    if (codec == BVI_CODEC_PNG) {
        read_png_tags(bytes, size, out);
    } else if (codec == BVI_CODEC_JPEG) {
        read_jpeg_tags(bytes, size, out);
    }
}
