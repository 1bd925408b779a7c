/* Internal: computing the split-sum lookup table that bvi_brdf_lut_get returns (made at build
 * time by viewer/bake/environment_bake.c and embedded). */
#ifndef BV_BRDF_LUT_H
#define BV_BRDF_LUT_H

#include "environment_data.h"

#define BVI_BRDF_LUT_SIZE 128

/* size * size * 3 halves in environment_data.h's layout. */
void bvi_brdf_lut_compute(int size, uint16_t *out);
/* One texel's values in float, at N.V = n_dot_v and perceptual roughness r. */
void bvi_brdf_lut_texel(double n_dot_v, double roughness, float out[3]);

#endif
