/* Internal: an equirectangular panorama in float RGB, how its pixels map to world directions
 * (the Khronos Sample Viewer's convention, panorama.c), reading one through OpenImageIO
 * (panorama_read.c) and the built-in neutral studio (neutral_studio.c). */
#ifndef BV_PANORAMA_H
#define BV_PANORAMA_H

#include "bumpview.h"

#include "util/log.h"

#include <stdint.h>

typedef struct bvi_panorama {
    int width, height;
    float *rgb; /* width * height * 3, the top row (the zenith) first */
} bvi_panorama;

/* Where world direction `d` (glTF's: +Y up, +Z toward the default camera; need not be unit)
 * lands in the panorama: u across (0 the left edge, 1 the right), v down (0 the top row's top
 * edge, 1 the bottom's bottom). */
void bvi_panorama_uv(const float d[3], float *u, float *v);
/* The inverse: the unit world direction at (u, v). */
void bvi_panorama_direction(float u, float v, float out[3]);

/* Bilinear radiance at (u, v), wrapping across u and clamping v. */
void bvi_panorama_sample(const bvi_panorama *panorama, float u, float v, float out[3]);

/* Reads an .hdr or .exr as float RGB (OpenImageIO), sides at most `max_side`; errors name the
 * file. A panorama that is not 2:1 is read with a warning to `sink`. */
bv_result bvi_panorama_read(const char *path, uint32_t max_side, const bvi_log_sink *sink,
                            bvi_panorama *out);
void bvi_panorama_free(bvi_panorama *panorama);

/* The built-in soft studio, drawn by our own code into a `width` x width/2 panorama whose mean
 * radiance over the sphere is 1. */
bv_result bvi_panorama_neutral_studio(int width, bvi_panorama *out);

#endif
