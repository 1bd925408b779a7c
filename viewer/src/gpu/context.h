/* Internal: an OpenGL context, whatever made it, and what the renderer keeps in it.
 *
 * A context is made by a backend: gpu/egl_context.c (headless EGL, device or surfaceless) or
 * window/window.c (a GLFW window). The backend hands over its state and a table of three
 * functions; this file knows none of them, and they know nothing of each other. The context's
 * fields are this file's own: other files read what they need through the functions below. */
#ifndef BV_CONTEXT_H
#define BV_CONTEXT_H

#include "bumpview.h"
#include "gl.h"
#include "lighting.h"
#include "programs.h"
#include "util/log.h"

/* What the OpenGL context offers, read once when the context is made. */
typedef struct bvi_gl_caps {
    char gl_version[256];
    char gl_renderer[256];
    int gl_major, gl_minor;
    bool texture_storage; /* glTexStorage2D: OpenGL 4.2 */
    int max_samples;
    const char *glsl_version_line; /* "#version 450 core\n" or "#version 330 core\n" */
} bvi_gl_caps;

/* How a kind of context is made current on this thread, let go of, and destroyed. */
typedef struct bvi_context_backend {
    bv_result (*make_current)(void *state);
    void (*detach)(void *state);
    /* Called with the context's own GL objects already deleted. */
    void (*destroy)(void *state);
} bvi_context_backend;

typedef struct bvi_context_desc {
    const bvi_context_backend *backend;
    void *state;          /* the backend's, destroyed with the context (or on failure here) */
    const char *platform; /* bv_context_info.platform: "device", "surfaceless", "window" */
    const char *vendor;   /* bv_context_info.egl_vendor */
    bvi_log_sink log;
} bvi_context_desc;

/* A context from a backend whose OpenGL context is current on this thread: reads its
 * capabilities, and fails below OpenGL 3.3. */
bv_result bvi_context_create(const bvi_context_desc *desc, bv_context **out_context);
/* Makes the context current on this thread (each call of the API may come from another). */
bv_result bvi_context_make_current(bv_context *context);
const bvi_gl_caps *bvi_context_caps(const bv_context *context);
const bvi_log_sink *bvi_context_log(const bv_context *context);
/* The shader programs built in this context (programs.h). */
bvi_program_cache *bvi_context_programs(bv_context *context);
/* Its image-based lighting textures and sky programs (lighting.h). */
bvi_lighting_cache *bvi_context_lighting(bv_context *context);

#endif
