#include "color_layout.h"

#include "util/error.h"
#include "util/large_alloc.h"

static const GLenum linear_formats[4] = {GL_R8, GL_RG8, GL_RGB8, GL_RGBA8};
static const GLenum pixel_formats[4] = {GL_RED, GL_RG, GL_RGB, GL_RGBA};

/* The image's channels stored as they are, read as stored. */
static bvi_color_layout as_stored(int channels, GLenum internal)
{
    bvi_color_layout layout = {.channels = channels, .internal = internal,
                               .format = pixel_formats[channels - 1],
                               .swizzle = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA}};
    for (int c = 0; c < 4; c++) {
        layout.source[c] = c < channels ? c : 0;
    }
    return layout;
}

/* Grey (and grey + alpha) as sRGB colour: OpenGL has sRGB formats for RGB and RGBA only, so
 * L becomes (L, L, L). */
static bvi_color_layout srgb_layout(int channels)
{
    if (channels >= 3) {
        return as_stored(channels, channels == 3 ? GL_SRGB8 : GL_SRGB8_ALPHA8);
    }
    bvi_color_layout layout = as_stored(channels + 2, channels == 1 ? GL_SRGB8 : GL_SRGB8_ALPHA8);
    layout.source[0] = layout.source[1] = layout.source[2] = 0;
    layout.source[3] = 1;
    layout.copy = true;
    return layout;
}

static bvi_color_layout linear_layout(const bvi_image *image)
{
    int channels = image->channels;
    bool occlusion = image->uses & BVI_USE_OCCLUSION;
    bool metallic_roughness = image->uses & BVI_USE_METALLIC_ROUGHNESS;
    bool alpha = image->uses & BVI_USE_ALPHA;
    /* Grey + alpha read as alpha (a layer's factor in A): L and A kept, read as (L, L, L, A). */
    if (channels == 2 && alpha) {
        bvi_color_layout layout = as_stored(2, GL_RG8);
        layout.swizzle[1] = layout.swizzle[2] = GL_RED;
        layout.swizzle[3] = GL_GREEN;
        return layout;
    }
    /* Grey: L kept once and read as (L, L, L); the other linear uses never read alpha. */
    if (channels <= 2) {
        bvi_color_layout layout = as_stored(1, GL_R8);
        layout.copy = channels == 2;
        layout.swizzle[1] = layout.swizzle[2] = GL_RED;
        layout.swizzle[3] = GL_ONE;
        return layout;
    }
    if (alpha || (image->uses & BVI_USE_RGB)) { /* a layer's texture reads channels as stored */
        return as_stored(channels, linear_formats[channels - 1]);
    }
    if (occlusion && !metallic_roughness) {
        bvi_color_layout layout = as_stored(1, GL_R8);
        layout.copy = true;
        return layout;
    }
    if (metallic_roughness && !occlusion) {
        bvi_color_layout layout = as_stored(2, GL_RG8);
        layout.source[0] = 1;
        layout.source[1] = 2;
        layout.copy = true;
        layout.swizzle[0] = GL_ZERO; /* red is not read */
        layout.swizzle[1] = GL_RED;
        layout.swizzle[2] = GL_GREEN;
        layout.swizzle[3] = GL_ONE;
        return layout;
    }
    return as_stored(channels, linear_formats[channels - 1]); /* both, or a use we do not know */
}

bool bvi_color_layout_choose(const bvi_image *image, bvi_color_space space, bvi_color_layout *out)
{
    if (image->channels < 1 || image->channels > 4) {
        return false;
    }
    *out = space == BVI_SRGB ? srgb_layout(image->channels) : linear_layout(image);
    return true;
}

bv_result bvi_color_layout_extract(const bvi_image *image, const bvi_color_layout *layout,
                                   bvi_image *out)
{
    size_t texels = (size_t)image->width * (size_t)image->height;
    int channels = layout->channels, from = image->channels;
    *out = (bvi_image){.width = image->width, .height = image->height, .channels = channels,
                       .uses = image->uses};
    out->pixels = bvi_large_alloc(texels * (size_t)channels);
    if (!out->pixels) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "texture of %dx%d: out of memory", image->width,
                        image->height);
    }
    const uint8_t *in = image->pixels;
    uint8_t *to = out->pixels;
    const int *source = layout->source;
    /* A constant count per case, so that the compiler unrolls the channels. */
#define EXTRACT(N)                                                                                  \
    for (size_t t = 0; t < texels; t++, in += from, to += (N)) {                                    \
        for (int c = 0; c < (N); c++) {                                                             \
            to[c] = in[source[c]];                                                                  \
        }                                                                                           \
    }
    switch (channels) {
    case 1: EXTRACT(1) break;
    case 2: EXTRACT(2) break;
    case 3: EXTRACT(3) break;
    default: EXTRACT(4) break;
    }
#undef EXTRACT
    return BV_SUCCESS;
}

const char *bvi_color_layout_name(const bvi_color_layout *layout)
{
    switch (layout->internal) {
    case GL_R8: return "r8";
    case GL_RG8: return "rg8";
    case GL_RGB8: return "rgb8";
    case GL_RGBA8: return "rgba8";
    case GL_SRGB8: return "srgb8";
    case GL_SRGB8_ALPHA8: return "srgb8-alpha8";
    default: return "?";
    }
}
