/* Loads the OpenImageIO module (third_party_glue/oiio_module.h) on first use. Its bytes are
 * embedded in the binary, so the binary still runs from anywhere; they are written into an
 * anonymous memory file (memfd), never onto the disk, and opened from there. */
#define _GNU_SOURCE
#include "oiio_loader.h"

#include "util/error.h"

#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

/* From the generated oiio_module_blob.c: the module's file, as bytes. */
extern const unsigned char bvi_oiio_module_bytes[];
extern const unsigned char bvi_oiio_module_bytes_end[];

static pthread_once_t once = PTHREAD_ONCE_INIT;
static const bvi_oiio_module *module;
static char problem[512];

static bool write_all(int fd, const unsigned char *bytes, size_t size)
{
    while (size > 0) {
        ssize_t written = write(fd, bytes, size);
        if (written <= 0) {
            return false;
        }
        bytes += written;
        size -= (size_t)written;
    }
    return true;
}

static void load_module(void)
{
    size_t size = (size_t)(bvi_oiio_module_bytes_end - bvi_oiio_module_bytes);
    int fd = memfd_create("bumpview_oiio", MFD_CLOEXEC);
    if (fd < 0 || !write_all(fd, bvi_oiio_module_bytes, size)) {
        snprintf(problem, sizeof problem, "cannot stage the OpenImageIO module in memory (memfd)");
        if (fd >= 0) {
            close(fd);
        }
        return;
    }
    char path[64];
    snprintf(path, sizeof path, "/proc/self/fd/%d", fd);
    /* The handle is kept for the life of the process: OpenImageIO's plugins stay loaded. */
    void *handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    close(fd);
    if (!handle) {
        snprintf(problem, sizeof problem, "cannot load OpenImageIO (libopenimageio-dev): %s",
                 dlerror());
        return;
    }
    /* ISO C has no cast from dlsym's object pointer to a function pointer; POSIX guarantees
     * the bytes are the same. */
    void *symbol = dlsym(handle, "bvi_oiio_module_get");
    const bvi_oiio_module *(*get)(void) = NULL;
    memcpy(&get, &symbol, sizeof get);
    const bvi_oiio_module *loaded = get ? get() : NULL;
    if (!loaded || loaded->version != BVI_OIIO_MODULE_VERSION) {
        snprintf(problem, sizeof problem, "the embedded OpenImageIO module is not this build's");
        return;
    }
    module = loaded;
}

bv_result bvi_oiio_get(const char *path, const bvi_oiio_module **out)
{
    pthread_once(&once, load_module);
    *out = module;
    return module ? BV_SUCCESS : bvi_fail(BV_ERROR_UNSUPPORTED, "%s: %s", path, problem);
}
