/* Headless OpenGL through EGL: the device platform on hardware (NVIDIA), Mesa's surfaceless
 * platform (llvmpipe) otherwise. */
#include "context.h"
#include "util/error.h"
#include "programs.h"

#include <EGL/eglext.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SOFTWARE_RENDERING_HINT                                                                   \
    "for software rendering install Mesa's EGL and OpenGL drivers (Debian packages libegl-mesa0 " \
    "and libgl1-mesa-dri)"

typedef struct egl_entry_points {
    PFNEGLQUERYDEVICESEXTPROC query_devices;
    PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string;
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display;
} egl_entry_points;

static bool has_extension(const char *list, const char *name)
{
    size_t length = strlen(name);
    for (const char *at = list; at && (at = strstr(at, name)) != NULL; at += length) {
        bool starts = (at == list) || at[-1] == ' ';
        bool ends = at[length] == ' ' || at[length] == '\0';
        if (starts && ends) {
            return true;
        }
    }
    return false;
}

static bv_result platform_from_environment(bv_platform *platform)
{
    const char *value = getenv("BV_EGL_PLATFORM");
    if (*platform != BV_PLATFORM_AUTO || !value || !*value || strcmp(value, "auto") == 0) {
        return BV_SUCCESS;
    }
    if (!bv_platform_from_name(value, platform)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "BV_EGL_PLATFORM=%s: expected auto, device or surfaceless", value);
    }
    return BV_SUCCESS;
}

/* A device that is not Mesa's software rasterizer; NVIDIA's (EGL_NV_device_cuda) first. */
static EGLDeviceEXT find_hardware_device(const egl_entry_points *egl, EGLDeviceEXT *devices,
                                         EGLint count)
{
    EGLDeviceEXT found = EGL_NO_DEVICE_EXT;
    for (EGLint i = 0; i < count; i++) {
        const char *extensions = egl->query_device_string(devices[i], EGL_EXTENSIONS);
        if (has_extension(extensions, "EGL_MESA_device_software")) {
            continue;
        }
        if (has_extension(extensions, "EGL_NV_device_cuda")) {
            return devices[i];
        }
        if (found == EGL_NO_DEVICE_EXT) {
            found = devices[i];
        }
    }
    return found;
}

static bv_result get_display(bv_platform requested, bv_platform *chosen, EGLDisplay *out)
{
    const char *client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client_extensions) {
        return bvi_fail(BV_ERROR_NO_DISPLAY,
                        "no EGL display: EGL reports no platforms (is an EGL vendor library "
                        "installed?); " SOFTWARE_RENDERING_HINT);
    }
    egl_entry_points egl = {
        .query_devices = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT"),
        .query_device_string =
            (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT"),
        .get_platform_display =
            (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT"),
    };
    bool device_platform = has_extension(client_extensions, "EGL_EXT_platform_device") &&
                           egl.query_devices && egl.query_device_string && egl.get_platform_display;
    bool surfaceless_platform =
        has_extension(client_extensions, "EGL_MESA_platform_surfaceless") && egl.get_platform_display;

    EGLDeviceEXT devices[16];
    EGLint device_count = 0;
    if (device_platform && !egl.query_devices(16, devices, &device_count)) {
        device_count = 0;
    }
    EGLDeviceEXT hardware = find_hardware_device(&egl, devices, device_count);

    bv_platform platform = requested;
    if (platform == BV_PLATFORM_AUTO) {
        platform = (hardware != EGL_NO_DEVICE_EXT || !surfaceless_platform) ? BV_PLATFORM_DEVICE
                                                                           : BV_PLATFORM_SURFACELESS;
    }
    EGLDisplay display = EGL_NO_DISPLAY;
    if (platform == BV_PLATFORM_DEVICE) {
        if (device_count == 0) {
            return bvi_fail(BV_ERROR_NO_DISPLAY,
                            "no EGL display: the EGL device platform has no device; " SOFTWARE_RENDERING_HINT);
        }
        EGLDeviceEXT device = (hardware != EGL_NO_DEVICE_EXT) ? hardware : devices[0];
        display = egl.get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, NULL);
    } else {
        if (!surfaceless_platform) {
            return bvi_fail(BV_ERROR_NO_DISPLAY,
                            "no EGL display: EGL has no surfaceless platform "
                            "(EGL_MESA_platform_surfaceless); " SOFTWARE_RENDERING_HINT);
        }
        display = egl.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    }
    if (display == EGL_NO_DISPLAY) {
        return bvi_fail(BV_ERROR_NO_DISPLAY, "no EGL display: eglGetPlatformDisplay failed (0x%x); %s",
                        (unsigned)eglGetError(), SOFTWARE_RENDERING_HINT);
    }
    *chosen = platform;
    *out = display;
    return BV_SUCCESS;
}

/* OpenGL 4.5 core when the driver has it, else the newest down to 3.3. */
static EGLContext create_gl_context(EGLDisplay display)
{
    static const EGLint versions[][2] = {{4, 6}, {4, 5}, {4, 3}, {4, 1}, {3, 3}};
    const char *extensions = eglQueryString(display, EGL_EXTENSIONS);
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
        const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                            EGL_OPENGL_BIT, EGL_NONE};
        EGLint config_count = 0;
        if (!eglChooseConfig(display, config_attributes, &config, 1, &config_count) ||
            config_count < 1) {
            return EGL_NO_CONTEXT;
        }
    }
    for (size_t i = 0; i < sizeof versions / sizeof versions[0]; i++) {
        const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, versions[i][0],
                                     EGL_CONTEXT_MINOR_VERSION, versions[i][1],
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
        if (context != EGL_NO_CONTEXT) {
            return context;
        }
    }
    return EGL_NO_CONTEXT;
}

static void copy_string(char *destination, size_t size, const char *source)
{
    snprintf(destination, size, "%s", source ? source : "(unknown)");
}

bv_result bvi_context_read_gl_info(bv_context *context)
{
    copy_string(context->gl_version, sizeof context->gl_version,
                (const char *)glGetString(GL_VERSION));
    copy_string(context->gl_renderer, sizeof context->gl_renderer,
                (const char *)glGetString(GL_RENDERER));
    glGetIntegerv(GL_MAJOR_VERSION, &context->gl_major);
    glGetIntegerv(GL_MINOR_VERSION, &context->gl_minor);
    glGetIntegerv(GL_MAX_SAMPLES, &context->max_samples);
    if (context->gl_major * 10 + context->gl_minor < 33) {
        return bvi_fail(BV_ERROR_NO_DISPLAY, "OpenGL %d.%d (%s): bumpview needs OpenGL 3.3 core",
                        context->gl_major, context->gl_minor, context->gl_renderer);
    }
    context->texture_storage = context->gl_major * 10 + context->gl_minor >= 42;
    context->glsl_version_line = (context->gl_major * 10 + context->gl_minor >= 45)
                                     ? "#version 450 core\n"
                                     : "#version 330 core\n";
    return BV_SUCCESS;
}

bv_result bv_context_create(const bv_context_desc *desc, bv_context **out_context)
{
    if (!desc || !out_context) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_context_create: NULL argument");
    }
    *out_context = NULL;
    bv_platform requested = desc->platform;
    bv_result result = platform_from_environment(&requested);
    if (result != BV_SUCCESS) {
        return result;
    }
    bv_context *context = calloc(1, sizeof *context);
    if (!context) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "bv_context_create: out of memory");
    }
    context->log = desc->log;
    context->log_user_data = desc->log_user_data;

    result = get_display(requested, &context->platform, &context->display);
    if (result != BV_SUCCESS) {
        free(context);
        return result;
    }
    EGLint major = 0, minor = 0;
    if (!eglInitialize(context->display, &major, &minor)) {
        free(context);
        return bvi_fail(BV_ERROR_NO_DISPLAY, "no EGL display: eglInitialize failed (0x%x); %s",
                        (unsigned)eglGetError(), SOFTWARE_RENDERING_HINT);
    }
    if (!eglBindAPI(EGL_OPENGL_API) ||
        (context->egl_context = create_gl_context(context->display)) == EGL_NO_CONTEXT) {
        result = bvi_fail(BV_ERROR_NO_DISPLAY,
                          "no OpenGL context: the EGL driver (%s) offers no OpenGL 3.3+ core "
                          "profile (0x%x); %s",
                          eglQueryString(context->display, EGL_VENDOR), (unsigned)eglGetError(),
                          SOFTWARE_RENDERING_HINT);
        bv_context_destroy(context);
        return result;
    }
    if (!eglMakeCurrent(context->display, EGL_NO_SURFACE, EGL_NO_SURFACE, context->egl_context)) {
        result = bvi_fail(BV_ERROR_NO_DISPLAY,
                          "no OpenGL context: eglMakeCurrent without a surface failed (0x%x); "
                          "the driver lacks EGL_KHR_surfaceless_context",
                          (unsigned)eglGetError());
        bv_context_destroy(context);
        return result;
    }
    copy_string(context->egl_vendor, sizeof context->egl_vendor,
                eglQueryString(context->display, EGL_VENDOR));
    result = bvi_context_read_gl_info(context);
    if (result != BV_SUCCESS) {
        bv_context_destroy(context);
        return result;
    }
    *out_context = context;
    return BV_SUCCESS;
}

void bv_context_destroy(bv_context *context)
{
    if (!context) {
        return;
    }
    if (context->window) {
        /* The window is its owner's (bv_window_destroy), and so is its context. */
        if (bvi_context_make_current(context) == BV_SUCCESS) {
            bvi_programs_destroy(context);
        }
    } else if (context->egl_context != EGL_NO_CONTEXT) {
        if (bvi_context_make_current(context) == BV_SUCCESS) {
            bvi_programs_destroy(context);
        }
        eglMakeCurrent(context->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(context->display, context->egl_context);
    }
    /* The display is not terminated: EGL displays are shared by the whole process, so
     * eglTerminate would also end any other user's (the host application's, another
     * bv_context's), and initializing it again later is a no-op. */
    free(context);
}

void bv_context_get_info(const bv_context *context, bv_context_info *out_info)
{
    *out_info = (bv_context_info){
        .platform = context->window                          ? "window"
                    : bv_platform_name(context->platform),
        .egl_vendor = context->egl_vendor,
        .gl_version = context->gl_version,
        .gl_renderer = context->gl_renderer,
        .gl_major = context->gl_major,
        .gl_minor = context->gl_minor,
        .max_samples = context->max_samples,
    };
}

void bv_context_detach(bv_context *context)
{
    if (!context) {
        return;
    }
    if (context->window) {
        bvi_window_detach(context);
    } else if (eglGetCurrentContext() == context->egl_context) {
        eglMakeCurrent(context->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
}

bv_result bvi_context_make_current(bv_context *context)
{
    if (context->window) {
        return bvi_window_make_current(context);
    }
    if (eglGetCurrentContext() == context->egl_context) {
        return BV_SUCCESS;
    }
    if (!eglMakeCurrent(context->display, EGL_NO_SURFACE, EGL_NO_SURFACE, context->egl_context)) {
        EGLint error = eglGetError();
        if (error == EGL_BAD_ACCESS) {
            return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                            "the context is current on another thread: call bv_context_detach "
                            "there first (eglMakeCurrent: EGL_BAD_ACCESS)");
        }
        return bvi_fail(BV_ERROR_GL, "eglMakeCurrent failed (0x%x)", (unsigned)error);
    }
    return BV_SUCCESS;
}

void bvi_log(const bv_context *context, bv_log_level level, const char *format, ...)
{
    char message[1024];
    va_list args;
    va_start(args, format);
    vsnprintf(message, sizeof message, format, args);
    va_end(args);
    if (context && context->log) {
        context->log(level, message, context->log_user_data);
    } else if (level == BV_LOG_WARNING) {
        fprintf(stderr, "bumpview: warning: %s\n", message);
    }
}
