/* Internal: what the driver really decodes. Every level of an uploaded normal map is decoded by
 * the GPU, texel for texel, through the shader's own bv_decode_normal, into a float framebuffer,
 * read back and compared with the CPU decode (bvi_normal_level_decode) of the same bytes. */
#ifndef BV_NORMAL_GPU_CHECK_H
#define BV_NORMAL_GPU_CHECK_H

#include "bumpview.h"
#include "gl.h"
#include "normalmap/normal_formats.h"

/* `texture` holds `map` (for bc5-driver: `map` is the RGTC2 blocks read back from it, format
 * BC5); the context must be current. `out_max_deg`: the largest angle between the two decodes
 * of one texel, over all texels of all levels. Leaves the GL state it touches as it found it. */
bv_result bvi_normal_gpu_check(bv_context *context, GLuint texture, const bvi_encoded_map *map,
                               int threads, double *out_max_deg);

#endif
