#include "sampler.h"

#include <math.h>
#include <string.h>

/* The key interval [k, k + 1] holding `time` (times[0] <= time < times[key_count - 1]). */
static uint32_t find_key(const float *times, uint32_t key_count, float time)
{
    uint32_t low = 0, high = key_count - 1;
    while (high - low > 1) {
        uint32_t mid = low + (high - low) / 2;
        if (times[mid] <= time) {
            low = mid;
        } else {
            high = mid;
        }
    }
    return low;
}

/* The key's value: in CUBICSPLINE the middle of its (in-tangent, value, out-tangent). */
static const float *key_value(const bvi_animation_sampler *s, uint32_t key)
{
    uint32_t n = s->components;
    return s->interpolation == BVI_INTERPOLATION_CUBICSPLINE ? &s->values[(3 * key + 1) * n] : &s->values[key * n];
}

static void normalize(float *q, uint32_t n)
{
    double sum = 0.0;
    for (uint32_t i = 0; i < n; i++) {
        sum += (double)q[i] * q[i];
    }
    if (sum > 0.0) {
        float scale = (float)(1.0 / sqrt(sum));
        for (uint32_t i = 0; i < n; i++) {
            q[i] *= scale;
        }
    }
}

/* Appendix C: slerp along the shorter arc (b negated when the dot product is negative), a
 * normalized lerp where the quaternions are too close for the angle to be computed well. */
static void slerp(const float *a, const float *b, float u, float *out)
{
    double dot = 0.0;
    for (int i = 0; i < 4; i++) {
        dot += (double)a[i] * b[i];
    }
    double sign = dot < 0.0 ? -1.0 : 1.0;
    dot = fabs(dot);
    double wa = 1.0 - u, wb = u;
    if (dot < 0.9995) {
        double angle = acos(dot), s = sin(angle);
        wa = sin((1.0 - u) * angle) / s;
        wb = sin(u * angle) / s;
    }
    for (int i = 0; i < 4; i++) {
        out[i] = (float)(wa * a[i] + wb * sign * b[i]);
    }
    normalize(out, 4);
}

/* Appendix C: the cubic Hermite spline with tangents scaled by the key interval. */
static void cubic(const bvi_animation_sampler *s, uint32_t k, float u, float interval, float *out)
{
    uint32_t n = s->components;
    const float *p0 = &s->values[(3 * k + 1) * n], *b0 = &s->values[(3 * k + 2) * n];
    const float *a1 = &s->values[(3 * (k + 1)) * n], *p1 = &s->values[(3 * (k + 1) + 1) * n];
    double u2 = (double)u * u, u3 = u2 * u;
    double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    for (uint32_t i = 0; i < n; i++) {
        out[i] = (float)(h00 * p0[i] + h10 * interval * b0[i] + h01 * p1[i] + h11 * interval * a1[i]);
    }
}

void bvi_sampler_evaluate(const bvi_animation_sampler *s, float time, bool rotation, float *out)
{
    uint32_t n = s->components, last = s->key_count - 1;
    if (s->key_count == 1 || !(time > s->times[0]) || time >= s->times[last]) {
        memcpy(out, key_value(s, time >= s->times[last] ? last : 0), n * sizeof(float));
        return;
    }
    uint32_t k = find_key(s->times, s->key_count, time);
    float interval = s->times[k + 1] - s->times[k];
    float u = (time - s->times[k]) / interval;
    if (s->interpolation == BVI_INTERPOLATION_STEP) {
        memcpy(out, key_value(s, k), n * sizeof(float));
    } else if (s->interpolation == BVI_INTERPOLATION_CUBICSPLINE) {
        cubic(s, k, u, interval, out);
        if (rotation) {
            normalize(out, 4);
        }
    } else if (rotation) {
        slerp(key_value(s, k), key_value(s, k + 1), u, out);
    } else {
        const float *a = key_value(s, k), *b = key_value(s, k + 1);
        for (uint32_t i = 0; i < n; i++) {
            out[i] = a[i] + u * (b[i] - a[i]);
        }
    }
}
