/* Internal: one animation sampler's value at a time (glTF 2.0 section 3.11, Appendix C). */
#ifndef BV_SAMPLER_H
#define BV_SAMPLER_H

#include "model/scene_data.h"

/* Writes sampler->components floats to `out`: the value at `time`, clamped to the first key
 * before it and the last key after it. `rotation`: the values are quaternions (xyzw), taken by
 * the shortest path and returned unit length. */
void bvi_sampler_evaluate(const bvi_animation_sampler *sampler, float time, bool rotation, float *out);

#endif
