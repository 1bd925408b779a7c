/* Internal: IEEE 754 binary16 (OpenGL's GL_HALF_FLOAT), stored little-endian as OpenGL reads it
 * on the machines we build for. */
#ifndef BV_HALF_FLOAT_H
#define BV_HALF_FLOAT_H

#include <stdint.h>

/* Rounds to nearest, ties to even; out-of-range values become infinities, NaN stays NaN. */
uint16_t bvi_half_from_float(float value);
float bvi_half_to_float(uint16_t half);

static inline void bvi_half_store(float value, uint8_t *out)
{
    uint16_t h = bvi_half_from_float(value);
    out[0] = (uint8_t)(h & 0xffu);
    out[1] = (uint8_t)(h >> 8);
}

static inline float bvi_half_load(const uint8_t *in)
{
    return bvi_half_to_float((uint16_t)(in[0] | (in[1] << 8)));
}

#endif
