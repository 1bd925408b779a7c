#include "normal_upload.h"

#include "clock.h"
#include "error.h"
#include "large_alloc.h"

#include <time.h>

/* How each format's bytes are handed to OpenGL: the internal format, and for uncompressed data
 * its layout (format 0: the bytes are compressed blocks already). */
typedef struct gl_layout {
    GLenum internal, format, type;
} gl_layout;

static gl_layout layout_of(bv_normal_format format)
{
    switch (format) {
    case BV_NORMAL_FORMAT_RGB8: return (gl_layout){GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE};
    case BV_NORMAL_FORMAT_RG8:
    case BV_NORMAL_FORMAT_OCT8: return (gl_layout){GL_RG8, GL_RG, GL_UNSIGNED_BYTE};
    case BV_NORMAL_FORMAT_BC5: return (gl_layout){GL_COMPRESSED_RG_RGTC2, 0, 0};
    /* Uncompressed RG into a compressed internal format: the driver's encoder runs. */
    case BV_NORMAL_FORMAT_BC5_DRIVER: return (gl_layout){GL_COMPRESSED_RG_RGTC2, GL_RG, GL_UNSIGNED_BYTE};
    case BV_NORMAL_FORMAT_RGB16F: return (gl_layout){GL_RGB16F, GL_RGB, GL_HALF_FLOAT};
    default: return (gl_layout){0, 0, 0};
    }
}

bv_result bvi_normal_map_upload(const bvi_encoded_map *map, GLuint *out_texture, double *out_ms)
{
    gl_layout layout = layout_of(map->format);
    if (!layout.internal || map->level_count < 1) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "normal map upload: no levels in format %d",
                        (int)map->format);
    }
    double started = bvi_now_ms();
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    /* Levels above the first stay unspecified; lambda is measured from the base level's size. */
    for (int i = map->first_level; i < map->level_count; i++) {
        const bvi_encoded_level *level = &map->levels[i];
        if (layout.format) {
            glTexImage2D(GL_TEXTURE_2D, i, (GLint)layout.internal, level->width, level->height, 0,
                         layout.format, layout.type, level->data);
        } else {
            glCompressedTexImage2D(GL_TEXTURE_2D, i, layout.internal, level->width,
                                   level->height, 0, (GLsizei)level->bytes, level->data);
        }
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, map->first_level);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, map->level_count - 1);
    if (out_ms) {
        glFinish();
        *out_ms = bvi_now_ms() - started;
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        glDeleteTextures(1, &texture);
        return bvi_fail(BV_ERROR_GL, "upload of a %dx%d %s normal map failed (GL error 0x%x)",
                        map->levels[0].width, map->levels[0].height,
                        bvi_normal_format_name(map->format), error);
    }
    *out_texture = texture;
    return BV_SUCCESS;
}

bv_result bvi_normal_map_read_back_bc5(GLuint texture, const bvi_encoded_map *uploaded,
                                       bvi_encoded_map *out)
{
    *out = (bvi_encoded_map){.format = BV_NORMAL_FORMAT_BC5, .level_count = uploaded->level_count};
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    bv_result result = BV_SUCCESS;
    for (int i = 0; i < uploaded->level_count && result == BV_SUCCESS; i++) {
        bvi_encoded_level *level = &out->levels[i];
        level->width = uploaded->levels[i].width;
        level->height = uploaded->levels[i].height;
        level->bytes = bvi_normal_level_gpu_bytes(BV_NORMAL_FORMAT_BC5, level->width, level->height);
        GLint stored = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_2D, i, GL_TEXTURE_COMPRESSED_IMAGE_SIZE, &stored);
        if ((size_t)stored != level->bytes) {
            result = bvi_fail(BV_ERROR_GL, "the driver stored level %d as %d bytes, not %zu of RGTC2",
                              i, stored, level->bytes);
            break;
        }
        level->data = bvi_large_alloc(level->bytes);
        if (!level->data) {
            result = bvi_fail(BV_ERROR_OUT_OF_MEMORY, "normal map read-back: out of memory");
            break;
        }
        glGetCompressedTexImage(GL_TEXTURE_2D, i, level->data);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    GLenum error = glGetError();
    if (result == BV_SUCCESS && error != GL_NO_ERROR) {
        result = bvi_fail(BV_ERROR_GL, "normal map read-back failed (GL error 0x%x)", error);
    }
    if (result != BV_SUCCESS) {
        bvi_encoded_map_free(out);
    }
    return result;
}

bv_result bvi_toksvig_upload(const bvi_normal_chain *chain, int first_level, GLuint *out_texture)
{
    const bvi_normal_level *top = &chain->levels[0];
    uint8_t *bytes = bvi_large_alloc((size_t)top->width * (size_t)top->height);
    if (!bytes) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "Toksvig map: out of memory");
    }
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int i = first_level; i < chain->level_count; i++) {
        const bvi_normal_level *level = &chain->levels[i];
        size_t texels = (size_t)level->width * (size_t)level->height;
        for (size_t t = 0; t < texels; t++) {
            float length = !level->lengths ? 1.0f : level->lengths[t] < 1.0f ? level->lengths[t] : 1.0f;
            bytes[t] = (uint8_t)(length * 255.0f + 0.5f);
        }
        glTexImage2D(GL_TEXTURE_2D, i, GL_R8, level->width, level->height, 0, GL_RED,
                     GL_UNSIGNED_BYTE, bytes);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, first_level);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, chain->level_count - 1);
    glBindTexture(GL_TEXTURE_2D, 0);
    bvi_large_free(bytes);
    GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        glDeleteTextures(1, &texture);
        return bvi_fail(BV_ERROR_GL, "upload of the Toksvig map failed (GL error 0x%x)", error);
    }
    *out_texture = texture;
    return BV_SUCCESS;
}
