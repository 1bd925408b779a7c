#include "half_float.h"

#include <math.h>
#include <string.h>

uint16_t bvi_half_from_float(float value)
{
    uint32_t bits;
    memcpy(&bits, &value, sizeof bits);
    uint16_t sign = (uint16_t)((bits >> 16) & 0x8000u);
    uint32_t magnitude = bits & 0x7fffffffu;
    if (magnitude >= 0x7f800000u) { /* infinity or NaN (NaN keeps a mantissa bit) */
        return (uint16_t)(sign | 0x7c00u | (magnitude > 0x7f800000u ? 0x200u : 0u));
    }
    if (magnitude >= 0x477ff000u) { /* rounds to 65536 or more */
        return (uint16_t)(sign | 0x7c00u);
    }
    if (magnitude < 0x38800000u) { /* below 2^-14: a subnormal half, or zero */
        /* value / 2^-24 rounded to an integer, ties to even (the FPU rounds so) */
        float scaled = fabsf(value) * 16777216.0f;
        return (uint16_t)(sign | (uint16_t)lrintf(scaled));
    }
    /* Rebias the exponent (127 to 15) and round the 13 dropped mantissa bits to nearest even. */
    uint32_t half = (magnitude - 0x38000000u) >> 13;
    uint32_t dropped = magnitude & 0x1fffu;
    if (dropped > 0x1000u || (dropped == 0x1000u && (half & 1u))) {
        half++;
    }
    return (uint16_t)(sign | half);
}

float bvi_half_to_float(uint16_t half)
{
    float sign = (half & 0x8000u) ? -1.0f : 1.0f;
    int exponent = (half >> 10) & 0x1f;
    int mantissa = half & 0x3ff;
    if (exponent == 0) {
        return sign * ldexpf((float)mantissa, -24);
    }
    if (exponent == 31) {
        return mantissa ? NAN : sign * INFINITY;
    }
    return sign * ldexpf((float)(mantissa | 0x400), exponent - 25);
}
