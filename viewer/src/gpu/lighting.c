#include "lighting.h"

#include "util/error.h"
#include "environment/environment_data.h"
#include "programs.h"

static bv_result check_gl(const char *what)
{
    GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        return bvi_fail(error == GL_OUT_OF_MEMORY ? BV_ERROR_OUT_OF_MEMORY : BV_ERROR_GL,
                        "uploading %s: OpenGL error 0x%x", what, (unsigned)error);
    }
    return BV_SUCCESS;
}

bv_result bvi_lighting_bind_lut(bvi_lighting_cache *cache)
{
    if (!cache->brdf_lut) {
        const bvi_brdf_lut *lut = bvi_brdf_lut_get();
        glActiveTexture(GL_TEXTURE0 + BVI_UNIT_UPLOAD);
        glGenTextures(1, &cache->brdf_lut);
        glBindTexture(GL_TEXTURE_2D, cache->brdf_lut);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB16F, lut->size, lut->size, 0, GL_RGB, GL_HALF_FLOAT,
                     lut->texels);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindTexture(GL_TEXTURE_2D, 0);
        bv_result result = check_gl("the BRDF lookup table");
        if (result != BV_SUCCESS) {
            return result;
        }
    }
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_BRDF_LUT);
    glBindTexture(GL_TEXTURE_2D, cache->brdf_lut);
    return BV_SUCCESS;
}

/* A cube chain as one texture: every level's six faces, trilinear between levels, and seamless
 * across faces (GL_TEXTURE_CUBE_MAP_SEAMLESS, enabled by the renderer) so that rough levels of a
 * few texels show no edges. */
static GLuint upload_chain(const bvi_cube_chain *chain, size_t *bytes)
{
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_CUBE_MAP, texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2);
    for (int level = 0; level < chain->levels; level++) {
        int edge = chain->edge >> level > 0 ? chain->edge >> level : 1;
        size_t face_halves = (size_t)edge * (size_t)edge * 3;
        for (int face = 0; face < 6; face++) {
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)face, level, GL_RGB16F, edge, edge,
                         0, GL_RGB, GL_HALF_FLOAT, chain->level[level] + face_halves * (size_t)face);
        }
        *bytes += 6 * face_halves * 2;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAX_LEVEL, chain->levels - 1);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    return texture;
}

static void release_environment(bvi_lighting_cache *cache)
{
    glDeleteTextures(1, &cache->specular);
    glDeleteTextures(1, &cache->sheen);
    cache->specular = cache->sheen = 0;
    cache->environment_id = 0;
    cache->environment_bytes = 0;
}

bv_result bvi_lighting_bind_environment(bvi_lighting_cache *cache, const bv_environment *environment)
{
    if (cache->environment_id != environment->id) {
        release_environment(cache);
        glActiveTexture(GL_TEXTURE0 + BVI_UNIT_UPLOAD);
        cache->specular = upload_chain(&environment->specular, &cache->environment_bytes);
        cache->sheen = upload_chain(&environment->sheen, &cache->environment_bytes);
        cache->specular_levels = environment->specular.levels;
        cache->sheen_levels = environment->sheen.levels;
        bv_result result = check_gl(environment->name);
        if (result != BV_SUCCESS) {
            release_environment(cache);
            return result;
        }
        cache->environment_id = environment->id;
    }
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_ENVIRONMENT_SPECULAR);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cache->specular);
    glActiveTexture(GL_TEXTURE0 + BVI_UNIT_ENVIRONMENT_SHEEN);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cache->sheen);
    return BV_SUCCESS;
}

void bvi_lighting_cache_release(bvi_lighting_cache *cache)
{
    release_environment(cache);
    glDeleteTextures(1, &cache->brdf_lut);
    for (int i = 0; i < BV_TONE_MAP_COUNT; i++) {
        glDeleteProgram(cache->sky_programs[i]);
    }
    glDeleteVertexArrays(1, &cache->sky_vertex_array);
    *cache = (bvi_lighting_cache){0};
}
