/* The OpenImageIO module's C face, shared by the module (oiio_module.cpp, C++) and the core that
 * loads it (oiio_loader.c). The module is a shared object embedded in the binary and loaded on
 * first use, so that a run that never needs OpenImageIO never pays for loading it (0.5 s and
 * 130 MiB for its 260 shared libraries, measured here). It links against nothing of the core:
 * memory comes from the caller's allocator and errors are returned as text. */
#ifndef BV_OIIO_MODULE_H
#define BV_OIIO_MODULE_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BVI_OIIO_MODULE_VERSION 2

typedef struct bvi_oiio_module {
    int version; /* BVI_OIIO_MODULE_VERSION */
    /* Reads the first subimage of an image file as 8 bits per channel, alpha as stored (never
     * premultiplied), into `alloc(size)`. Returns 0, or -1 with `error` filled. */
    int (*read)(const char *path, void *(*alloc)(size_t), int *width, int *height, int *channels,
                uint8_t **pixels, char *error, size_t error_size);
    /* Writes an 8-bit image into `temp_path` in the format that `path`'s extension names. */
    int (*write)(const char *path, const char *temp_path, int width, int height, int channels,
                 const uint8_t *pixels, char *error, size_t error_size);
    /* Reads the first subimage as float RGB (a one- or two-channel image's first channel
     * repeated, alpha dropped), rows top first, into `alloc(size)`. Returns 0; -1 with `error`
     * filled; -2 with `width` and `height` filled and nothing read when a side is over
     * `max_side` (the caller words that error as every image decoder does). */
    int (*read_float)(const char *path, uint32_t max_side, void *(*alloc)(size_t), int *width,
                      int *height, float **pixels, char *error, size_t error_size);
} bvi_oiio_module;

/* The module's one exported symbol. */
const bvi_oiio_module *bvi_oiio_module_get(void);

#ifdef __cplusplus
}
#endif

#endif
