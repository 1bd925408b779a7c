#include "texture_upload.h"

#include "util/large_alloc.h"

void bvi_texture_store_levels(const bvi_gl_layout *layout, bool immutable,
                              const bvi_encoded_level *levels, int first, int count)
{
    /* The driver allocates the texture now, at the render's largest: blocks kept for reuse that
     * this texture's preparation did not take go back first, so that they add nothing to it. */
    bvi_large_trim();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (immutable) {
        glTexStorage2D(GL_TEXTURE_2D, count - first, layout->internal, levels[first].width,
                       levels[first].height);
    }
    for (int i = first; i < count; i++) {
        const bvi_encoded_level *level = &levels[i];
        int target_level = immutable ? i - first : i;
        if (!layout->format && immutable) {
            glCompressedTexSubImage2D(GL_TEXTURE_2D, target_level, 0, 0, level->width,
                                      level->height, layout->internal, (GLsizei)level->bytes,
                                      level->data);
        } else if (!layout->format) {
            glCompressedTexImage2D(GL_TEXTURE_2D, target_level, layout->internal, level->width,
                                   level->height, 0, (GLsizei)level->bytes, level->data);
        } else if (immutable) {
            glTexSubImage2D(GL_TEXTURE_2D, target_level, 0, 0, level->width, level->height,
                            layout->format, layout->type, level->data);
        } else {
            glTexImage2D(GL_TEXTURE_2D, target_level, (GLint)layout->internal, level->width,
                         level->height, 0, layout->format, layout->type, level->data);
        }
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, immutable ? 0 : first);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, immutable ? count - first - 1 : count - 1);
}
