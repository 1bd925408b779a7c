/* The headless backend of a context (context.h): OpenGL through EGL, on the device platform on
 * hardware (NVIDIA), on Mesa's surfaceless platform (llvmpipe) otherwise. */
#include "context.h"
#include "util/error.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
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

typedef struct egl_state {
    EGLDisplay display;
    EGLContext context;
} egl_state;

static bv_result egl_make_current(void *state)
{
    egl_state *egl = state;
    if (eglGetCurrentContext() == egl->context) {
        return BV_SUCCESS;
    }
    if (!eglMakeCurrent(egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl->context)) {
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

static void egl_detach(void *state)
{
    egl_state *egl = state;
    if (eglGetCurrentContext() == egl->context) {
        eglMakeCurrent(egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
}

/* The display is not terminated: EGL displays are shared by the whole process, so eglTerminate
 * would also end any other user's (the host application's, another bv_context's), and
 * initializing it again later is a no-op. */
static void egl_destroy(void *state)
{
    egl_state *egl = state;
    if (egl->context != EGL_NO_CONTEXT) {
        eglMakeCurrent(egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(egl->display, egl->context);
    }
    free(egl);
}

static const bvi_context_backend egl_backend = {
    .make_current = egl_make_current,
    .detach = egl_detach,
    .destroy = egl_destroy,
};

/* An OpenGL context on the display, current on this thread without a surface. */
static bv_result start_context(egl_state *egl)
{
    EGLint major = 0, minor = 0;
    if (!eglInitialize(egl->display, &major, &minor)) {
        return bvi_fail(BV_ERROR_NO_DISPLAY, "no EGL display: eglInitialize failed (0x%x); %s",
                        (unsigned)eglGetError(), SOFTWARE_RENDERING_HINT);
    }
    if (!eglBindAPI(EGL_OPENGL_API) ||
        (egl->context = create_gl_context(egl->display)) == EGL_NO_CONTEXT) {
        return bvi_fail(BV_ERROR_NO_DISPLAY,
                        "no OpenGL context: the EGL driver (%s) offers no OpenGL 3.3+ core "
                        "profile (0x%x); %s",
                        eglQueryString(egl->display, EGL_VENDOR), (unsigned)eglGetError(),
                        SOFTWARE_RENDERING_HINT);
    }
    if (!eglMakeCurrent(egl->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl->context)) {
        return bvi_fail(BV_ERROR_NO_DISPLAY,
                        "no OpenGL context: eglMakeCurrent without a surface failed (0x%x); "
                        "the driver lacks EGL_KHR_surfaceless_context",
                        (unsigned)eglGetError());
    }
    return BV_SUCCESS;
}

bv_result bv_context_create(const bv_context_desc *desc, bv_context **out_context)
{
    if (!desc || !out_context) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_context_create: NULL argument");
    }
    *out_context = NULL;
    bv_platform platform = desc->platform;
    bv_result result = platform_from_environment(&platform);
    if (result != BV_SUCCESS) {
        return result;
    }
    egl_state *egl = calloc(1, sizeof *egl);
    if (!egl) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "bv_context_create: out of memory");
    }
    egl->context = EGL_NO_CONTEXT;
    result = get_display(platform, &platform, &egl->display);
    if (result == BV_SUCCESS) {
        result = start_context(egl);
    }
    if (result != BV_SUCCESS) {
        egl_destroy(egl);
        return result;
    }
    bvi_context_desc context_desc = {
        .backend = &egl_backend,
        .state = egl,
        .platform = bv_platform_name(platform),
        .vendor = eglQueryString(egl->display, EGL_VENDOR),
        .log = {desc->log, desc->log_user_data},
    };
    return bvi_context_create(&context_desc, out_context);
}
