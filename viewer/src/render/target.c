#include "target.h"

#include "util/error.h"

#include <stdlib.h>

#define DEFAULT_WIDTH 640
#define DEFAULT_HEIGHT 480
#define DEFAULT_SAMPLES 4

static GLuint make_renderbuffer(GLenum format, int samples, int width, int height)
{
    GLuint renderbuffer = 0;
    glGenRenderbuffers(1, &renderbuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
    if (samples > 1) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    return renderbuffer;
}

/* A multisample texture for the shader resolve to read. Fixed sample locations, as a framebuffer
 * that mixes it with a renderbuffer requires. */
static GLuint make_multisample_texture(GLenum format, int samples, int width, int height,
                                       int *out_samples)
{
    GLuint texture = 0;
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, format, width, height, GL_TRUE);
    /* The driver may give more samples than asked; the resolve averages those it has. */
    glGetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, out_samples);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    return texture;
}

static void delete_framebuffers(bv_target *target)
{
    GLuint framebuffers[] = {target->draw_framebuffer, target->resolve_framebuffer};
    GLuint renderbuffers[] = {target->draw_depth, target->resolve_color};
    glDeleteFramebuffers(2, framebuffers);
    glDeleteRenderbuffers(2, renderbuffers);
    if (target->resolve_in_shader) {
        glDeleteTextures(1, &target->draw_color);
    } else {
        glDeleteRenderbuffers(1, &target->draw_color);
    }
    target->draw_framebuffer = target->resolve_framebuffer = 0;
    target->draw_color = target->draw_depth = target->resolve_color = 0;
}

/* Colour is stored sRGB-encoded (GL_FRAMEBUFFER_SRGB encodes the shader's linear output), which
 * is what image files expect; the MSAA resolve then averages in linear space. With one sample
 * there is nothing to resolve and no resolve framebuffer. */
static bv_result build_framebuffers(bv_target *target)
{
    int w = target->width, h = target->height;
    glGenFramebuffers(1, &target->draw_framebuffer);
    glBindFramebuffer(GL_FRAMEBUFFER, target->draw_framebuffer);
    if (target->resolve_in_shader) {
        target->draw_color = make_multisample_texture(GL_SRGB8_ALPHA8, target->samples, w, h,
                                                      &target->samples);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                               target->draw_color, 0);
    } else {
        target->draw_color = make_renderbuffer(GL_SRGB8_ALPHA8, target->samples, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  target->draw_color);
    }
    target->draw_depth = make_renderbuffer(GL_DEPTH_COMPONENT24, target->samples, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              target->draw_depth);
    GLenum draw_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);

    GLenum resolve_status = GL_FRAMEBUFFER_COMPLETE;
    if (target->samples > 1) {
        target->resolve_color = make_renderbuffer(GL_SRGB8_ALPHA8, 1, w, h);
        glGenFramebuffers(1, &target->resolve_framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, target->resolve_framebuffer);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  target->resolve_color);
        resolve_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    GLenum error = glGetError();
    if (draw_status != GL_FRAMEBUFFER_COMPLETE || resolve_status != GL_FRAMEBUFFER_COMPLETE ||
        error != GL_NO_ERROR) {
        return bvi_fail(BV_ERROR_GL,
                        "cannot make a %dx%d render target with %d samples (framebuffer status "
                        "0x%x / 0x%x, GL error 0x%x)",
                        w, h, target->samples, draw_status, resolve_status, error);
    }
    return BV_SUCCESS;
}

bv_result bv_target_create(bv_context *context, const bv_target_desc *desc, bv_target **out_target)
{
    if (!context || !desc || !out_target) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_target_create: NULL argument");
    }
    *out_target = NULL;
    bv_result result = bvi_context_make_current(context);
    if (result != BV_SUCCESS) {
        return result;
    }
    int width = desc->width ? desc->width : DEFAULT_WIDTH;
    int height = desc->height ? desc->height : DEFAULT_HEIGHT;
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width < 1 || height < 1 || width > max_size || height > max_size) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "render target size %dx%d: each side must be 1 to %d", width, height,
                        max_size);
    }
    if (desc->samples < 0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "render target samples %d: must be >= 0",
                        desc->samples);
    }
    int samples = desc->samples ? desc->samples : DEFAULT_SAMPLES;
    int max_samples = bvi_context_caps(context)->max_samples;
    if (samples > max_samples) {
        samples = max_samples;
    }

    bv_target *target = calloc(1, sizeof *target);
    if (!target) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "bv_target_create: out of memory");
    }
    *target = (bv_target){.context = context, .width = width, .height = height, .samples = samples,
                          .last_frame_ms = -1.0};
    target->resolve_in_shader = samples > 1 && bvi_resolve_in_shader_pays(context);
    result = build_framebuffers(target);
    if (result != BV_SUCCESS && target->resolve_in_shader) {
        /* A driver whose multisample textures will not go with its renderbuffers: the blit. */
        delete_framebuffers(target);
        target->samples = samples;
        target->resolve_in_shader = false;
        result = build_framebuffers(target);
    }
    if (result != BV_SUCCESS) {
        bv_target_destroy(target);
        return result;
    }
    *out_target = target;
    return BV_SUCCESS;
}

void bv_target_destroy(bv_target *target)
{
    if (!target) {
        return;
    }
    if (bvi_context_make_current(target->context) == BV_SUCCESS) {
        delete_framebuffers(target);
        glDeleteQueries(1, &target->timer_query);
        bvi_transmission_pass_release(&target->transmission);
    }
    free(target);
}

bv_result bv_target_read_image(bv_target *target, bv_image *out_image)
{
    if (!target || !out_image) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_target_read_image: NULL argument");
    }
    *out_image = (bv_image){0};
    bv_result result = bvi_context_make_current(target->context);
    if (result != BV_SUCCESS) {
        return result;
    }
    result = bvi_target_read(target, "read-back", out_image);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return result;
}
