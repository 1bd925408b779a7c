/* Internal: normal maps onto the GPU in their storage format, whole mip chain, and back. */
#ifndef BV_NORMAL_UPLOAD_H
#define BV_NORMAL_UPLOAD_H

#include "gl.h"
#include "normalmap/normal_formats.h"

/* Creates a 2D texture holding the levels of `map` from its first (in the current context; in
 * immutable storage with `immutable`, see texture_upload.h); waits for the upload to finish
 * when `out_ms` asks for its time. */
bv_result bvi_normal_map_upload(const bvi_encoded_map *map, bool immutable, GLuint *out_texture,
                                double *out_ms);

/* An R8 texture of the mean lengths (bvi_normal_encoded's toksvig), for Toksvig's factor. */
bv_result bvi_toksvig_upload(const bvi_encoded_map *lengths, bool immutable, GLuint *out_texture);

/* What the driver stored for a BV_NORMAL_FORMAT_BC5_DRIVER texture: its RGTC2 blocks, read back
 * level by level into `out` (format BV_NORMAL_FORMAT_BC5), freed with bvi_encoded_map_free. */
bv_result bvi_normal_map_read_back_bc5(GLuint texture, const bvi_encoded_map *uploaded,
                                       bvi_encoded_map *out);

#endif
