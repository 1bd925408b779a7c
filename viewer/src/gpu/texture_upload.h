/* Internal: a mip chain, or its tail, into the bound GL_TEXTURE_2D, the one way for colour and
 * normal textures alike. */
#ifndef BV_TEXTURE_UPLOAD_H
#define BV_TEXTURE_UPLOAD_H

#include "gl.h"
#include "normalmap/normal_formats.h"

#include <stdbool.h>

/* How the bytes are handed to OpenGL: the internal format, and for uncompressed data their
 * layout (format 0: the bytes are compressed blocks already). */
typedef struct bvi_gl_layout {
    GLenum internal, format, type;
} bvi_gl_layout;

/* Levels [first, count) of `levels` into the bound texture. Levels above `first` are left out:
 * OpenGL measures lambda from the base level's size, so a texture whose base is level `first`
 * samples from there exactly as the whole chain does. With `immutable` (OpenGL 4.2's
 * glTexStorage2D) the driver allocates the chain once, and the texture's levels are numbered
 * from `first`; level by level, Mesa allocates each and then copies them all into one chain when
 * first drawn. */
void bvi_texture_store_levels(const bvi_gl_layout *layout, bool immutable,
                              const bvi_encoded_level *levels, int first, int count);

#endif
