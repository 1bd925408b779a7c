/* The MSAA resolve before read-back or display. glBlitFramebuffer is the reference, and what
 * every driver but llvmpipe gets. On llvmpipe a 1280x720 4x resolve blit took 45-55 ms, of which
 * 40-45 were LLVM compiling the blitter's resolve shader, in every process: Mesa's blitter writes
 * its shaders in TGSI and llvmpipe's disk cache keeps only NIR ones. The same resolve in GLSL
 * (shaders/resolve.frag) is compiled once per machine and then loaded from that cache, 5 ms. */
#include "target.h"

#include "gpu/gl_state.h"
#include "gpu/shader_sources.h"

#include <stdio.h>
#include <string.h>

bool bvi_resolve_in_shader_pays(const bv_context *context)
{
    return strstr(bvi_context_caps(context)->gl_renderer, "llvmpipe") != NULL;
}

/* The context's program for `samples`; false (bv_last_error says why) when it cannot be built. */
static bool use_program(bvi_program_cache *cache, int samples)
{
    if (!cache->resolve_program || cache->resolve_samples != samples) {
        glDeleteProgram(cache->resolve_program);
        cache->resolve_program = 0;
        char define[32];
        snprintf(define, sizeof define, "#define SAMPLES %d\n", samples);
        const char *vertex_parts[] = {cache->glsl_version_line, bvi_shader_normal_check_vert};
        const char *fragment_parts[] = {cache->glsl_version_line, define, bvi_shader_resolve_frag};
        if (bvi_program_build(vertex_parts, 2, fragment_parts, 3, "resolve",
                              &cache->resolve_program) != BV_SUCCESS) {
            return false;
        }
        cache->resolve_samples = samples;
        if (!cache->resolve_vertex_array) {
            glGenVertexArrays(1, &cache->resolve_vertex_array);
        }
    }
    glUseProgram(cache->resolve_program);
    glUniform1i(glGetUniformLocation(cache->resolve_program, "u_source"), 0);
    return true;
}

/* One triangle over the resolve framebuffer, each pixel the mean of the draw texture's samples.
 * False, with nothing drawn, when the program cannot be built. */
static bool resolve_with_shader(bv_target *target)
{
    bvi_gl_state saved = bvi_gl_state_save(GL_TEXTURE_2D_MULTISAMPLE);
    bvi_program_cache *cache = bvi_context_programs(target->context);
    bool built = use_program(cache, target->samples);
    if (built) {
        glBindFramebuffer(GL_FRAMEBUFFER, target->resolve_framebuffer);
        glViewport(0, 0, target->width, target->height);
        glDisable(GL_BLEND);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glDisable(GL_SCISSOR_TEST);
        glBindVertexArray(cache->resolve_vertex_array);
        glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, target->draw_color);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    bvi_gl_state_restore(&saved);
    return built;
}

void bvi_target_resolve(bv_target *target)
{
    if (target->samples > 1) {
        /* The draws leave GL_FRAMEBUFFER_SRGB on, and under it both ways decode the samples and
         * encode the mean; set here so that the result never depends on who touched it last. */
        GLboolean srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
        glEnable(GL_FRAMEBUFFER_SRGB);
        bool drawn = false;
        if (target->resolve_in_shader) {
            drawn = resolve_with_shader(target);
            if (!drawn) {
                bvi_log(bvi_context_log(target->context), BV_LOG_WARNING,
                        "resolving in a shader failed, blitting instead: %s", bv_last_error());
            }
        }
        if (!drawn) {
            int w = target->width, h = target->height;
            glBindFramebuffer(GL_READ_FRAMEBUFFER, target->draw_framebuffer);
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target->resolve_framebuffer);
            glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
        bvi_gl_set_enabled(GL_FRAMEBUFFER_SRGB, srgb);
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    /* One sample: the draw framebuffer is read as it is, the copy a blit would make spared. */
    glBindFramebuffer(GL_READ_FRAMEBUFFER,
                      target->samples > 1 ? target->resolve_framebuffer : target->draw_framebuffer);
}
