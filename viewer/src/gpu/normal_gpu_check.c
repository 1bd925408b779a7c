#include "normal_gpu_check.h"

#include "normalmap/angle_stats.h"
#include "context.h"
#include "util/error.h"
#include "gl_state.h"
#include "util/large_alloc.h"
#include "shader_sources.h"

#include <stdlib.h>

/* Compiled for each check rather than cached in the context: a check is a measurement, run once
 * per map, and the renderer's cache is keyed on its own features. */
static bv_result build_program(const bv_context *context, bv_normal_format format, GLuint *out)
{
    const char *version = bvi_context_caps(context)->glsl_version_line;
    const char *vertex_parts[] = {version, bvi_shader_normal_check_vert};
    const char *fragment_parts[] = {version, bvi_normal_format_define(format),
                                    bvi_shader_normal_decode_glsl, bvi_shader_normal_check_frag};
    return bvi_program_build(vertex_parts, 2, fragment_parts, 4, "normal_check", out);
}

/* Renders one level's decoded normals into an RGBA32F texture of the level's size and reads them
 * back as RGBA floats. */
static bv_result decode_level_on_gpu(GLuint program, GLuint framebuffer, GLuint map, int level,
                                     const bvi_encoded_level *encoded, float *out_rgba)
{
    GLuint color = 0;
    glGenTextures(1, &color);
    glBindTexture(GL_TEXTURE_2D, color);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, encoded->width, encoded->height, 0, GL_RGBA,
                 GL_FLOAT, NULL);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
    bv_result result = BV_SUCCESS;
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        result = bvi_fail(BV_ERROR_GL, "decode check: the %dx%d RGBA32F framebuffer of level %d "
                                       "is incomplete (0x%x)",
                          encoded->width, encoded->height, level, status);
    } else {
        /* The map goes back on unit 0 only now: making the colour texture bound it there. */
        glBindTexture(GL_TEXTURE_2D, map);
        glViewport(0, 0, encoded->width, encoded->height);
        glUniform1i(glGetUniformLocation(program, "u_level"), level);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glReadPixels(0, 0, encoded->width, encoded->height, GL_RGBA, GL_FLOAT, out_rgba);
    }
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
    glDeleteTextures(1, &color);
    return result;
}

/* Scratch for the largest level, reused by every level. */
typedef struct check_buffers {
    float *gpu_rgba; /* as read back, 4 floats per texel */
    float *gpu;      /* the same, 3 floats per texel */
    float *cpu;      /* bvi_normal_level_decode's, 3 floats per texel */
    float *angles;   /* degrees, 1 per texel */
} check_buffers;

static double compare_level(bv_normal_format format, const bvi_encoded_level *level,
                            const check_buffers *b, int threads)
{
    size_t texels = (size_t)level->width * (size_t)level->height;
    bvi_normal_level_decode(format, level, b->cpu);
    for (size_t i = 0; i < texels; i++) {
        b->gpu[3 * i + 0] = b->gpu_rgba[4 * i + 0];
        b->gpu[3 * i + 1] = b->gpu_rgba[4 * i + 1];
        b->gpu[3 * i + 2] = b->gpu_rgba[4 * i + 2];
    }
    bvi_angles_deg(b->gpu, b->cpu, texels, threads, b->angles);
    double max_deg = 0.0;
    for (size_t i = 0; i < texels; i++) {
        /* A NaN (a decode the GPU got badly wrong) must not hide behind a comparison. */
        double a = b->angles[i] == b->angles[i] ? b->angles[i] : 180.0;
        max_deg = a > max_deg ? a : max_deg;
    }
    return max_deg;
}

bv_result bvi_normal_gpu_check(bv_context *context, GLuint texture, const bvi_encoded_map *map,
                               int threads, double *out_max_deg)
{
    *out_max_deg = 0.0;
    size_t top = (size_t)map->levels[0].width * (size_t)map->levels[0].height;
    float *scratch = bvi_large_alloc(top * (4 + 3 + 3 + 1) * sizeof(float));
    if (!scratch) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "decode check of a %dx%d map: out of memory",
                        map->levels[0].width, map->levels[0].height);
    }
    check_buffers buffers = {scratch, scratch + 4 * top, scratch + 7 * top, scratch + 10 * top};
    /* Errors left by earlier calls are not the check's; GL keeps at most one per kind. */
    for (int i = 0; i < 8 && glGetError() != GL_NO_ERROR; i++) {
    }

    bvi_gl_state saved = bvi_gl_state_save(GL_TEXTURE_2D);
    GLuint program = 0, framebuffer = 0, vertex_array = 0;
    bv_result result = build_program(context, map->format, &program);
    if (result == BV_SUCCESS) {
        glGenFramebuffers(1, &framebuffer);
        glGenVertexArrays(1, &vertex_array); /* core profile draws need one, even empty */
        glBindVertexArray(vertex_array);
        glUseProgram(program);
        glUniform1i(glGetUniformLocation(program, "u_map"), 0);
        glActiveTexture(GL_TEXTURE0);
        glDisable(GL_BLEND);
        glDisable(GL_SCISSOR_TEST);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
    }
    double max_deg = 0.0;
    for (int i = 0; result == BV_SUCCESS && i < map->level_count; i++) {
        result = decode_level_on_gpu(program, framebuffer, texture, i, &map->levels[i],
                                     buffers.gpu_rgba);
        if (result == BV_SUCCESS) {
            double level_max = compare_level(map->format, &map->levels[i], &buffers, threads);
            max_deg = level_max > max_deg ? level_max : max_deg;
        }
    }
    GLenum error = glGetError();
    if (result == BV_SUCCESS && error != GL_NO_ERROR) {
        result = bvi_fail(BV_ERROR_GL, "normal-map decode check failed (GL error 0x%x)", error);
    }
    bvi_gl_state_restore(&saved);
    glDeleteVertexArrays(1, &vertex_array);
    glDeleteFramebuffers(1, &framebuffer);
    glDeleteProgram(program);
    bvi_large_free(scratch);
    if (result == BV_SUCCESS) {
        *out_max_deg = max_deg;
    }
    return result;
}
