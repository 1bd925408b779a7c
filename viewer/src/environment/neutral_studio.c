/* The built-in neutral studio: grey and soft, so that materials read as authored. A gradient
 * from a dim floor to a brighter ceiling, a broad soft key area overhead and a little toward
 * the default camera, a softer fill from the front left and a rim from behind on the right,
 * all colourless; scaled so that the mean radiance over the sphere is 1. */
#include "panorama.h"

#include "util/error.h"
#include "util/large_alloc.h"

#include <math.h>

#define PI 3.14159265358979323846

typedef struct soft_light {
    double direction[3]; /* need not be unit */
    double inner_deg, outer_deg, radiance;
} soft_light;

static const soft_light lights[] = {
    {{0.0, 1.0, 0.35}, 18.0, 42.0, 5.0},   /* key, overhead */
    {{-1.0, 0.35, 0.6}, 10.0, 35.0, 1.6},  /* fill, front left */
    {{0.8, 0.45, -0.9}, 6.0, 22.0, 1.8},   /* rim, behind right */
};

static double smoothstep(double edge0, double edge1, double x)
{
    double t = (x - edge0) / (edge1 - edge0);
    t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
    return t * t * (3.0 - 2.0 * t);
}

static double studio_radiance(const float d[3])
{
    double up = d[1];
    /* Floor 0.25 at the nadir to 0.4 at the horizon, walls 0.6 to a 0.85 ceiling, blended
     * over 6 degrees around the horizon so that it has no hard line. */
    double floor_value = 0.25 + 0.15 * (1.0 + up);
    double wall_value = 0.6 + 0.25 * up;
    double value = floor_value + (wall_value - floor_value) * smoothstep(-0.05, 0.05, up);
    for (size_t i = 0; i < sizeof lights / sizeof lights[0]; i++) {
        const double *l = lights[i].direction;
        double length = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
        double c = (l[0] * d[0] + l[1] * d[1] + l[2] * d[2]) / length;
        value += lights[i].radiance * smoothstep(cos(lights[i].outer_deg * PI / 180.0),
                                                 cos(lights[i].inner_deg * PI / 180.0), c);
    }
    return value;
}

bv_result bvi_panorama_neutral_studio(int width, bvi_panorama *out)
{
    int height = width / 2;
    out->width = width;
    out->height = height;
    out->rgb = bvi_large_alloc((size_t)width * (size_t)height * 3 * sizeof(float));
    if (!out->rgb) {
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "neutral environment: out of memory");
    }
    double sum = 0.0, weight = 0.0;
    for (int y = 0; y < height; y++) {
        double row_weight = sin(((double)y + 0.5) / height * PI); /* a row's solid angle */
        for (int x = 0; x < width; x++) {
            float d[3];
            bvi_panorama_direction(((float)x + 0.5f) / (float)width, ((float)y + 0.5f) / (float)height, d);
            double value = studio_radiance(d);
            out->rgb[((size_t)y * width + x) * 3] = (float)value;
            sum += value * row_weight;
            weight += row_weight;
        }
    }
    float scale = (float)(weight / sum);
    for (size_t i = 0; i < (size_t)width * height; i++) {
        float v = out->rgb[i * 3] * scale;
        out->rgb[i * 3] = out->rgb[i * 3 + 1] = out->rgb[i * 3 + 2] = v;
    }
    return BV_SUCCESS;
}
