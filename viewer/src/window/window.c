/* A window with an OpenGL context of its own (GLFW), wrapped as a bv_context (the window backend
 * of gpu/context.h) so that the renderer draws for it unchanged: into a bv_target, which bv_window_present resolves into the
 * window's back buffer. */
#include "util/error.h"
#include "gpu/context.h"
#include "render/target.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define DEFAULT_WIDTH 960
#define DEFAULT_HEIGHT 720

struct bv_window {
    GLFWwindow *glfw;
    bv_context *context;
    bool srgb_framebuffer; /* the window's colour buffer stores sRGB-encoded values */
};

/* GLFW reports errors through a callback, set while a window is made (and the caller's put back
 * after); the last error goes into our messages. */
static char glfw_error[512];

static void record_glfw_error(int code, const char *description)
{
    snprintf(glfw_error, sizeof glfw_error, "%s (GLFW error 0x%x)", description, (unsigned)code);
}

static const char *last_glfw_error(void)
{
    return glfw_error[0] ? glfw_error : "no reason given";
}

/* GLFW stays initialised once it is: like an EGL display it belongs to the whole process (a
 * host application's own windows would die with glfwTerminate), and its X connection keeps
 * Mesa's driver loaded, which a second window then reuses. glfwInit again is a no-op. */
static bv_result init_glfw(void)
{
    if (!glfwInit()) {
        return bvi_fail(BV_ERROR_NO_DISPLAY,
                        "cannot open a window: %s; a window needs a display (an X server: DISPLAY), "
                        "'bumpview shot' renders without one",
                        last_glfw_error());
    }
    return BV_SUCCESS;
}

static GLFWwindow *open_glfw_window(const bv_window_desc *desc)
{
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    /* The scene is drawn (multisampled, with depth) into a target: the window's own buffer only
     * receives the resolved colour, in sRGB as the target holds it. */
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, desc->hidden ? GLFW_FALSE : GLFW_TRUE);
    int width = desc->width > 0 ? desc->width : DEFAULT_WIDTH;
    int height = desc->height > 0 ? desc->height : DEFAULT_HEIGHT;
    return glfwCreateWindow(width, height, desc->title ? desc->title : "bumpview", NULL, NULL);
}

/* The default framebuffer's encoding decides how the blit treats the target's sRGB values (see
 * bv_window_present). */
static bool has_srgb_back_buffer(void)
{
    GLint encoding = GL_LINEAR;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_BACK_LEFT,
                                          GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING, &encoding);
    glGetError(); /* a driver that cannot say: linear, the common case */
    return encoding == GL_SRGB;
}

/* The window's side of its context (gpu/context.h): the GLFW window is the state. */
static bv_result window_make_current(void *state)
{
    GLFWwindow *glfw = state;
    if (glfwGetCurrentContext() != glfw) {
        glfwMakeContextCurrent(glfw);
        if (glfwGetCurrentContext() != glfw) {
            return bvi_fail(BV_ERROR_GL, "cannot make the window's context current");
        }
    }
    return BV_SUCCESS;
}

static void window_detach(void *state)
{
    if (glfwGetCurrentContext() == state) {
        glfwMakeContextCurrent(NULL);
    }
}

/* The window and its GL context are bv_window_destroy's to end. */
static void window_keep(void *state)
{
    (void)state;
}

static const bvi_context_backend window_backend = {
    .make_current = window_make_current,
    .detach = window_detach,
    .destroy = window_keep,
};

static bv_result make_context(bv_window *window, const bv_window_desc *desc)
{
    char vendor[128];
    snprintf(vendor, sizeof vendor, "GLFW %s", glfwGetVersionString());
    glfwMakeContextCurrent(window->glfw);
    glfwSwapInterval(desc->no_vsync ? 0 : 1);
    bvi_context_desc context_desc = {
        .backend = &window_backend,
        .state = window->glfw,
        .platform = "window",
        .vendor = vendor,
        .log = {desc->log, desc->log_user_data},
    };
    bv_result result = bvi_context_create(&context_desc, &window->context);
    if (result == BV_SUCCESS) {
        window->srgb_framebuffer = has_srgb_back_buffer();
    }
    return result;
}

bv_result bv_window_create(const bv_window_desc *desc, bv_window **out_window)
{
    if (!desc || !out_window) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_window_create: NULL argument");
    }
    *out_window = NULL;
    if (desc->width < 0 || desc->height < 0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "window size %dx%d: must be positive",
                        desc->width, desc->height);
    }
    bv_window *window = calloc(1, sizeof *window);
    if (!window) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "bv_window_create: out of memory");
    }
    glfw_error[0] = '\0';
    GLFWerrorfun callers_callback = glfwSetErrorCallback(record_glfw_error);
    bv_result result = init_glfw();
    if (result == BV_SUCCESS && !(window->glfw = open_glfw_window(desc))) {
        result = bvi_fail(BV_ERROR_NO_DISPLAY, "cannot open a window with an OpenGL 3.3 core context: %s",
                          last_glfw_error());
    }
    if (result == BV_SUCCESS) {
        result = make_context(window, desc);
    }
    glfwSetErrorCallback(callers_callback);
    if (result != BV_SUCCESS) {
        bv_window_destroy(window);
        return result;
    }
    *out_window = window;
    return BV_SUCCESS;
}

void bv_window_destroy(bv_window *window)
{
    if (!window) {
        return;
    }
    bv_context_destroy(window->context);
    if (window->glfw) {
        if (glfwGetCurrentContext() == window->glfw) {
            glfwMakeContextCurrent(NULL);
        }
        glfwDestroyWindow(window->glfw);
    }
    free(window);
}

bv_context *bv_window_get_context(bv_window *window)
{
    return window ? window->context : NULL;
}

void bv_window_get_framebuffer_size(const bv_window *window, int *out_width, int *out_height)
{
    int width = 0, height = 0;
    if (window) {
        glfwGetFramebufferSize(window->glfw, &width, &height);
    }
    *out_width = width;
    *out_height = height;
}

void *bv_window_get_glfw_window(bv_window *window)
{
    return window ? window->glfw : NULL;
}

/* The target holds sRGB-encoded values. A blit decodes them on the way out when
 * GL_FRAMEBUFFER_SRGB is on (OpenGL 4.4 decodes sRGB sources always; Mesa only then), and encodes
 * on the way in only into an sRGB buffer with it on: for an sRGB window, on gives decode and
 * encode, an identity; for a linear one, off gives Mesa's raw copy. Either way the window gets the
 * bytes bv_target_read_image gives, which tests/window checks. */
bv_result bv_window_present(bv_window *window, bv_target *target, bv_image *out_shown)
{
    if (!window || !target) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_window_present: NULL argument");
    }
    if (out_shown) {
        *out_shown = (bv_image){0};
    }
    if (target->context != window->context) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "bv_window_present: the target was made in another context");
    }
    bv_result result = bvi_context_make_current(window->context);
    if (result != BV_SUCCESS) {
        return result;
    }
    int width = 0, height = 0;
    glfwGetFramebufferSize(window->glfw, &width, &height);
    if (width < 1 || height < 1) {
        return BV_SUCCESS; /* minimised: nothing to show */
    }
    bvi_target_resolve(target);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glDrawBuffer(GL_BACK);
    bool same_size = width == target->width && height == target->height;
    if (window->srgb_framebuffer) {
        glEnable(GL_FRAMEBUFFER_SRGB);
    } else {
        glDisable(GL_FRAMEBUFFER_SRGB);
    }
    glBlitFramebuffer(0, 0, target->width, target->height, 0, 0, width, height,
                      GL_COLOR_BUFFER_BIT, same_size ? GL_NEAREST : GL_LINEAR);
    glDisable(GL_FRAMEBUFFER_SRGB);
    GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return bvi_fail(BV_ERROR_GL, "showing a %dx%d target in a %dx%d window failed (GL error 0x%x)",
                        target->width, target->height, width, height, error);
    }
    if (out_shown) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        result = bvi_read_framebuffer(width, height, "window read-back", out_shown);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (result == BV_SUCCESS) {
        glfwSwapBuffers(window->glfw);
    }
    return result;
}
