/* Internal: how a colour texture stores an image. glTF reads .rgb of a grey image as (L, L, L),
 * and each use reads only some channels (occlusion R; metallic-roughness G and B). Drivers store
 * RGB as four bytes a texel, so a texture that keeps only the channels its uses read takes a
 * quarter (R) or half (RG) of the memory and upload time, and samples the same values: each
 * channel is filtered alone. The shader's .rgba comes back through the texture's swizzle. */
#ifndef BV_COLOR_LAYOUT_H
#define BV_COLOR_LAYOUT_H

#include "bumpview.h"
#include "gl.h"
#include "model/scene_data.h"

typedef struct bvi_color_layout {
    int channels;  /* stored, 1 to 4 */
    int source[4]; /* stored channel i is the image's channel source[i] */
    bool copy;     /* the stored texels are not the image's bytes as they are */
    GLenum internal, format;
    GLint swizzle[4]; /* what the shader's r, g, b, a read */
} bvi_color_layout;

/* The layout of `image` (1 to 4 channels) for a use in `space`, the image's uses (bvi_image_use)
 * deciding which channels a linear texture keeps. False for a channel count OpenGL cannot take. */
bool bvi_color_layout_choose(const bvi_image *image, bvi_color_space space, bvi_color_layout *out);
/* The stored channels of `image` as an image of their own (`out` owns its pixels). */
bv_result bvi_color_layout_extract(const bvi_image *image, const bvi_color_layout *layout,
                                   bvi_image *out);
/* The GL name of the layout ("r8", "rg8", "srgb8", ...) for messages. */
const char *bvi_color_layout_name(const bvi_color_layout *layout);

#endif
