/* The C face of the C++ glue (tinygltf, Draco, OpenImageIO). Only plain C types of the core
 * cross it; every function catches its C++ exceptions and reports through bvi_fail. */
#ifndef BV_GLUE_H
#define BV_GLUE_H

#include "bumpview.h"
#include "scene_data.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Image files through OpenImageIO (image_io.cpp). Pixels are 8-bit, top row first. */
bv_result bvi_glue_image_write(const char *path, int width, int height, int channels,
                               const uint8_t *pixels);
bv_result bvi_glue_image_read(const char *path, bvi_image *out);

/* A scene as binary glTF through tinygltf (gltf_write.cpp); images embedded as PNG. */
bv_result bvi_glue_write_glb(const bvi_scene_data *data, const char *path);

#ifdef __cplusplus
}
#endif

#endif
