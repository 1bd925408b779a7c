#include "cube_map.h"

#include "util/error.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void bvi_cube_direction(int face, float s, float t, float out[3])
{
    float a = 2.0f * s - 1.0f, b = 2.0f * t - 1.0f;
    float d[3];
    switch (face) {
    case 0: d[0] = 1.0f; d[1] = -b; d[2] = -a; break;
    case 1: d[0] = -1.0f; d[1] = -b; d[2] = a; break;
    case 2: d[0] = a; d[1] = 1.0f; d[2] = b; break;
    case 3: d[0] = a; d[1] = -1.0f; d[2] = -b; break;
    case 4: d[0] = a; d[1] = -b; d[2] = 1.0f; break;
    default: d[0] = -a; d[1] = -b; d[2] = -1.0f; break;
    }
    float inverse = 1.0f / sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    out[0] = d[0] * inverse;
    out[1] = d[1] * inverse;
    out[2] = d[2] * inverse;
}

/* OpenGL 4.6, table 8.19: the major axis picks the face, sc and tc the position in it. */
void bvi_cube_locate(const float d[3], int *face, float *s, float *t)
{
    float ax = fabsf(d[0]), ay = fabsf(d[1]), az = fabsf(d[2]);
    float sc, tc, ma;
    if (ax >= ay && ax >= az) {
        *face = d[0] >= 0.0f ? 0 : 1;
        sc = d[0] >= 0.0f ? -d[2] : d[2];
        tc = -d[1];
        ma = ax;
    } else if (ay >= az) {
        *face = d[1] >= 0.0f ? 2 : 3;
        sc = d[0];
        tc = d[1] >= 0.0f ? d[2] : -d[2];
        ma = ay;
    } else {
        *face = d[2] >= 0.0f ? 4 : 5;
        sc = d[2] >= 0.0f ? d[0] : -d[0];
        tc = -d[1];
        ma = az;
    }
    float half_inverse = 0.5f / ma;
    *s = sc * half_inverse + 0.5f;
    *t = tc * half_inverse + 0.5f;
}

static double corner_area(double x, double y)
{
    return atan2(x * y, sqrt(x * x + y * y + 1.0));
}

double bvi_cube_texel_solid_angle(int edge, int i, int j)
{
    double x0 = 2.0 * i / edge - 1.0, x1 = 2.0 * (i + 1) / edge - 1.0;
    double y0 = 2.0 * j / edge - 1.0, y1 = 2.0 * (j + 1) / edge - 1.0;
    return fabs(corner_area(x0, y0) - corner_area(x0, y1) - corner_area(x1, y0) + corner_area(x1, y1));
}

bv_result bvi_cube_float_alloc(int edge, int levels, bvi_cube_float *out)
{
    memset(out, 0, sizeof *out);
    out->edge = edge;
    out->levels = levels;
    for (int i = 0; i < levels; i++) {
        size_t e = (size_t)bvi_cube_level_edge(edge, i);
        out->level[i] = malloc(6 * e * e * 3 * sizeof(float));
        if (!out->level[i]) {
            bvi_cube_float_free(out);
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "environment: out of memory for a cube map");
        }
    }
    return BV_SUCCESS;
}

void bvi_cube_float_free(bvi_cube_float *cube)
{
    for (int i = 0; i < BVI_ENVIRONMENT_MAX_LEVELS; i++) {
        free(cube->level[i]);
        cube->level[i] = NULL;
    }
}

void bvi_cube_float_box_mips(bvi_cube_float *cube)
{
    for (int l = 1; l < cube->levels; l++) {
        int e = bvi_cube_level_edge(cube->edge, l), up = bvi_cube_level_edge(cube->edge, l - 1);
        int step = up > e ? 2 : 1;
        const float *src = cube->level[l - 1];
        float *dst = cube->level[l];
        for (int f = 0; f < 6; f++) {
            for (int j = 0; j < e; j++) {
                for (int i = 0; i < e; i++) {
                    const float *a = src + (((size_t)f * up + (size_t)(j * step)) * up + (size_t)(i * step)) * 3;
                    const float *b = a + (step - 1) * 3;
                    const float *c = a + (size_t)(step - 1) * up * 3;
                    const float *d = c + (step - 1) * 3;
                    float *o = dst + (((size_t)f * e + j) * e + i) * 3;
                    for (int k = 0; k < 3; k++) {
                        o[k] = 0.25f * (a[k] + b[k] + c[k] + d[k]);
                    }
                }
            }
        }
    }
}

static void bilinear(const float *face, int e, float s, float t, float w, float out[3])
{
    float x = s * (float)e - 0.5f, y = t * (float)e - 0.5f;
    x = x < 0.0f ? 0.0f : x > (float)(e - 1) ? (float)(e - 1) : x;
    y = y < 0.0f ? 0.0f : y > (float)(e - 1) ? (float)(e - 1) : y;
    int x0 = (int)x, y0 = (int)y;
    int x1 = x0 + 1 < e ? x0 + 1 : x0, y1 = y0 + 1 < e ? y0 + 1 : y0;
    float ax = x - (float)x0, ay = y - (float)y0;
    const float *p00 = face + ((size_t)y0 * e + x0) * 3, *p10 = face + ((size_t)y0 * e + x1) * 3;
    const float *p01 = face + ((size_t)y1 * e + x0) * 3, *p11 = face + ((size_t)y1 * e + x1) * 3;
    float w00 = (1.0f - ax) * (1.0f - ay) * w, w10 = ax * (1.0f - ay) * w;
    float w01 = (1.0f - ax) * ay * w, w11 = ax * ay * w;
    for (int k = 0; k < 3; k++) {
        out[k] += p00[k] * w00 + p10[k] * w10 + p01[k] * w01 + p11[k] * w11;
    }
}

void bvi_cube_float_sample(const bvi_cube_float *cube, const float d[3], float lod, float out[3])
{
    int face;
    float s, t;
    bvi_cube_locate(d, &face, &s, &t);
    float top = (float)(cube->levels - 1);
    lod = lod < 0.0f ? 0.0f : lod > top ? top : lod;
    int l0 = (int)lod;
    float f = lod - (float)l0;
    out[0] = out[1] = out[2] = 0.0f;
    int e0 = bvi_cube_level_edge(cube->edge, l0);
    bilinear(cube->level[l0] + (size_t)face * e0 * e0 * 3, e0, s, t, 1.0f - f, out);
    if (f > 0.0f) {
        int e1 = bvi_cube_level_edge(cube->edge, l0 + 1);
        bilinear(cube->level[l0 + 1] + (size_t)face * e1 * e1 * 3, e1, s, t, f, out);
    }
}

size_t bvi_cube_level_bytes(int edge, int level)
{
    size_t e = (size_t)bvi_cube_level_edge(edge, level);
    return 6 * e * e * 3 * sizeof(uint16_t);
}

bv_result bvi_cube_chain_alloc(int edge, int levels, bvi_cube_chain *out)
{
    memset(out, 0, sizeof *out);
    out->edge = edge;
    out->levels = levels;
    for (int i = 0; i < levels; i++) {
        out->level[i] = malloc(bvi_cube_level_bytes(edge, i));
        if (!out->level[i]) {
            bvi_cube_chain_free(out);
            return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "environment: out of memory for a cube map");
        }
    }
    return BV_SUCCESS;
}

void bvi_cube_chain_free(bvi_cube_chain *chain)
{
    for (int i = 0; i < BVI_ENVIRONMENT_MAX_LEVELS; i++) {
        free(chain->level[i]);
        chain->level[i] = NULL;
    }
}

size_t bvi_cube_chain_bytes(const bvi_cube_chain *chain)
{
    size_t bytes = 0;
    for (int i = 0; i < chain->levels; i++) {
        bytes += bvi_cube_level_bytes(chain->edge, i);
    }
    return bytes;
}
