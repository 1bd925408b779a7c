/* Internal: angles between two sets of unit vectors, and their mean, 99th percentile and maximum,
 * for measuring what a normal-map format loses. */
#ifndef BV_ANGLE_STATS_H
#define BV_ANGLE_STATS_H

#include "bumpview.h"

#include <stddef.h>

/* The angle in degrees between a and b (3 floats each, unit length or near it), through
 * atan2(|a x b|, a . b) in double: acos of the dot product loses every angle under about 0.02
 * degrees to float rounding, and the rgb16f and GPU-check figures live there. */
double bvi_angle_deg(const float *a, const float *b);

/* out_deg[i] = the angle between texel i of a and of b, over `count` texels, on up to `threads`
 * threads (0: one per core). */
void bvi_angles_deg(const float *a, const float *b, size_t count, int threads, float *out_deg);

/* Mean, 99th percentile (nearest rank) and maximum of `count` angles; reorders them. */
bv_angle_error bvi_angle_summary(float *angles_deg, size_t count);

#endif
