/* The context whatever its backend: its capabilities, its programs, and the calls of the API
 * that every kind of context answers the same way. */
#include "context.h"

#include "util/error.h"

#include <stdio.h>
#include <stdlib.h>

struct bv_context {
    const bvi_context_backend *backend;
    void *state;
    const char *platform;
    char vendor[128];
    bvi_log_sink log;
    bvi_gl_caps caps;
    bvi_program_cache programs;
    bvi_lighting_cache lighting;
};

static void copy_string(char *destination, size_t size, const char *source)
{
    snprintf(destination, size, "%s", source ? source : "(unknown)");
}

static bv_result read_caps(bvi_gl_caps *caps)
{
    copy_string(caps->gl_version, sizeof caps->gl_version, (const char *)glGetString(GL_VERSION));
    copy_string(caps->gl_renderer, sizeof caps->gl_renderer,
                (const char *)glGetString(GL_RENDERER));
    glGetIntegerv(GL_MAJOR_VERSION, &caps->gl_major);
    glGetIntegerv(GL_MINOR_VERSION, &caps->gl_minor);
    glGetIntegerv(GL_MAX_SAMPLES, &caps->max_samples);
    int version = caps->gl_major * 10 + caps->gl_minor;
    if (version < 33) {
        return bvi_fail(BV_ERROR_NO_DISPLAY, "OpenGL %d.%d (%s): bumpview needs OpenGL 3.3 core",
                        caps->gl_major, caps->gl_minor, caps->gl_renderer);
    }
    caps->texture_storage = version >= 42;
    caps->glsl_version_line = version >= 45 ? "#version 450 core\n" : "#version 330 core\n";
    return BV_SUCCESS;
}

bv_result bvi_context_create(const bvi_context_desc *desc, bv_context **out_context)
{
    *out_context = NULL;
    bv_context *context = calloc(1, sizeof *context);
    if (!context) {
        desc->backend->destroy(desc->state);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "bv_context_create: out of memory");
    }
    *context = (bv_context){.backend = desc->backend, .state = desc->state,
                            .platform = desc->platform, .log = desc->log};
    copy_string(context->vendor, sizeof context->vendor, desc->vendor);
    bv_result result = read_caps(&context->caps);
    if (result != BV_SUCCESS) {
        bv_context_destroy(context);
        return result;
    }
    context->programs = (bvi_program_cache){
        .glsl_version_line = context->caps.glsl_version_line, .log = context->log};
    *out_context = context;
    return BV_SUCCESS;
}

void bv_context_destroy(bv_context *context)
{
    if (!context) {
        return;
    }
    if (bvi_context_make_current(context) == BV_SUCCESS) {
        bvi_program_cache_release(&context->programs);
        bvi_lighting_cache_release(&context->lighting);
    }
    context->backend->destroy(context->state);
    free(context);
}

void bv_context_get_info(const bv_context *context, bv_context_info *out_info)
{
    *out_info = (bv_context_info){
        .platform = context->platform,
        .egl_vendor = context->vendor,
        .gl_version = context->caps.gl_version,
        .gl_renderer = context->caps.gl_renderer,
        .gl_major = context->caps.gl_major,
        .gl_minor = context->caps.gl_minor,
        .max_samples = context->caps.max_samples,
    };
}

void bv_context_detach(bv_context *context)
{
    if (context) {
        context->backend->detach(context->state);
    }
}

bv_result bvi_context_make_current(bv_context *context)
{
    return context->backend->make_current(context->state);
}

const bvi_gl_caps *bvi_context_caps(const bv_context *context)
{
    return &context->caps;
}

const bvi_log_sink *bvi_context_log(const bv_context *context)
{
    return &context->log;
}

bvi_program_cache *bvi_context_programs(bv_context *context)
{
    return &context->programs;
}

bvi_lighting_cache *bvi_context_lighting(bv_context *context)
{
    return &context->lighting;
}
