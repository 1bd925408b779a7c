#include "normal_upload.h"

#include "util/clock.h"
#include "util/error.h"
#include "util/large_alloc.h"
#include "texture_upload.h"


static bvi_gl_layout layout_of(bv_normal_format format)
{
    switch (format) {
    case BV_NORMAL_FORMAT_RGB8: return (bvi_gl_layout){GL_RGB8, GL_RGB, GL_UNSIGNED_BYTE};
    case BV_NORMAL_FORMAT_RG8:
    case BV_NORMAL_FORMAT_OCT8: return (bvi_gl_layout){GL_RG8, GL_RG, GL_UNSIGNED_BYTE};
    case BV_NORMAL_FORMAT_BC5: return (bvi_gl_layout){GL_COMPRESSED_RG_RGTC2, 0, 0};
    /* Uncompressed RG into a compressed internal format: the driver's encoder runs. */
    case BV_NORMAL_FORMAT_BC5_DRIVER: return (bvi_gl_layout){GL_COMPRESSED_RG_RGTC2, GL_RG, GL_UNSIGNED_BYTE};
    case BV_NORMAL_FORMAT_RGB16F: return (bvi_gl_layout){GL_RGB16F, GL_RGB, GL_HALF_FLOAT};
    default: return (bvi_gl_layout){0, 0, 0};
    }
}

bv_result bvi_normal_map_upload(const bvi_encoded_map *map, bool immutable, GLuint *out_texture,
                                double *out_ms)
{
    bvi_gl_layout layout = layout_of(map->format);
    if (!layout.internal || map->level_count < 1) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "normal map upload: no levels in format %d",
                        (int)map->format);
    }
    double started = bvi_now_ms();
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    /* The driver's own BC5 encoder runs on glTexImage2D; into immutable storage Mesa would take
     * another path, and that format is there to measure the driver's. */
    bvi_texture_store_levels(&layout, immutable && map->format != BV_NORMAL_FORMAT_BC5_DRIVER,
                             map->levels, map->first_level, map->level_count);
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
                        bv_normal_format_name(map->format), error);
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

bv_result bvi_toksvig_upload(const bvi_encoded_map *lengths, bool immutable, GLuint *out_texture)
{
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    bvi_texture_store_levels(&(bvi_gl_layout){GL_R8, GL_RED, GL_UNSIGNED_BYTE}, immutable,
                             lengths->levels, lengths->first_level, lengths->level_count);
    glBindTexture(GL_TEXTURE_2D, 0);
    GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        glDeleteTextures(1, &texture);
        return bvi_fail(BV_ERROR_GL, "upload of the Toksvig map failed (GL error 0x%x)", error);
    }
    *out_texture = texture;
    return BV_SUCCESS;
}
