/* Internal: the headless OpenGL context and what the renderer caches in it. */
#ifndef BV_CONTEXT_H
#define BV_CONTEXT_H

#include "bumpview.h"
#include "gl.h"
#include "programs.h"

#include <EGL/egl.h>

#define BVI_MAX_PROGRAMS 64

struct GLFWwindow;

struct bv_context {
    struct GLFWwindow *window; /* a window's context (window.c): no EGL objects then */
    EGLDisplay display;
    EGLContext egl_context;
    bv_platform platform;
    bv_log_fn log;
    void *log_user_data;
    char egl_vendor[128];
    char gl_version[256];
    char gl_renderer[256];
    int gl_major, gl_minor;
    bool texture_storage; /* glTexStorage2D: OpenGL 4.2 */
    int max_samples;
    const char *glsl_version_line; /* "#version 450 core\n" or "#version 330 core\n" */
    bvi_program programs[BVI_MAX_PROGRAMS];
    int program_count;
    /* The MSAA resolve's program for resolve_samples samples (target_resolve.c), built on the
     * first resolve that needs it, and the empty vertex array it draws with. */
    GLuint resolve_program, resolve_vertex_array;
    int resolve_samples;
};

/* Makes the context current on this thread (each call of the API may come from another). */
bv_result bvi_context_make_current(bv_context *context);
/* Reads the version, renderer and limits of the current context into `context`; fails below
 * OpenGL 3.3. egl_vendor is the caller's. */
bv_result bvi_context_read_gl_info(bv_context *context);
/* The window side of a context (window.c). */
bv_result bvi_window_make_current(bv_context *context);
void bvi_window_detach(bv_context *context);
void bvi_log(const bv_context *context, bv_log_level level, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

#endif
