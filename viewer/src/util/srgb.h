/* Internal: the sRGB transfer function (IEC 61966-2-1) both ways, for the few places that convert
 * on the CPU what the GPU otherwise converts: the clear colour, the built-in sample's textures,
 * straight alpha after a transparent read-back. */
#ifndef BV_SRGB_H
#define BV_SRGB_H

#include <math.h>
#include <stdint.h>

static inline float bvi_srgb_to_linear(float c)
{
    return c <= 0.04045f ? c / 12.92f : powf((c + 0.055f) / 1.055f, 2.4f);
}

/* Encoded, clamped to [0, 1] and rounded to 8 bits. */
static inline uint8_t bvi_linear_to_srgb8(float linear)
{
    float c = linear <= 0.0031308f ? 12.92f * linear : 1.055f * powf(linear, 1.0f / 2.4f) - 0.055f;
    c = fminf(fmaxf(c, 0.0f), 1.0f);
    return (uint8_t)lrintf(c * 255.0f);
}

#endif
