#include "sample_textures.h"

#include "util/error.h"
#include "util/large_alloc.h"
#include "util/srgb.h"

#include <math.h>
#include <stdlib.h>

#define PI 3.14159265358979f

void bvi_normal_map_from_height(const float *height, int width, int rows, bool wrap_rows,
                                uint8_t *rgb)
{
    for (int y = 0; y < rows; y++) {
        int up = wrap_rows ? (y + rows - 1) % rows : (y > 0 ? y - 1 : y);
        int down = wrap_rows ? (y + 1) % rows : (y + 1 < rows ? y + 1 : y);
        float row_span = (float)(down - up);
        for (int x = 0; x < width; x++) {
            int left = (x + width - 1) % width, right = (x + 1) % width;
            float dh_dx = (height[y * width + right] - height[y * width + left]) * 0.5f;
            float dh_drow = (height[down * width + x] - height[up * width + x]) / row_span;
            /* The surface z = h has normal (-dh/dx, -dh/dy_up, 1), and up the image is -row. */
            float n[3] = {-dh_dx, dh_drow, 1.0f};
            float length = sqrtf(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
            for (int c = 0; c < 3; c++) {
                rgb[3 * (y * width + x) + c] = (uint8_t)lrintf((n[c] / length * 0.5f + 0.5f) * 255.0f);
            }
        }
    }
}

/* A repeatable pseudo-random value in [0, 1) per integer lattice point. */
static float hash2(int x, int y)
{
    uint32_t h = (uint32_t)x * 374761393u + (uint32_t)y * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return (float)((h ^ (h >> 16)) & 0xffffff) / 16777216.0f;
}

/* Smooth value noise with `period` lattice cells across `size` texels, tiling at the edge. */
static float value_noise(float x, float y, int period)
{
    int x0 = (int)floorf(x), y0 = (int)floorf(y);
    float fx = x - (float)x0, fy = y - (float)y0;
    fx = fx * fx * (3.0f - 2.0f * fx);
    fy = fy * fy * (3.0f - 2.0f * fy);
    int x1 = (x0 + 1) % period, y1 = (y0 + 1) % period;
    x0 %= period;
    y0 %= period;
    float top = hash2(x0, y0) + (hash2(x1, y0) - hash2(x0, y0)) * fx;
    float bottom = hash2(x0, y1) + (hash2(x1, y1) - hash2(x0, y1)) * fx;
    return top + (bottom - top) * fy;
}

static bv_result allocate_image(int width, int height, bvi_image *out)
{
    *out = (bvi_image){.width = width, .height = height, .channels = 3};
    out->pixels = bvi_large_alloc((size_t)width * (size_t)height * 3);
    return out->pixels ? BV_SUCCESS
                       : bvi_fail(BV_ERROR_OUT_OF_MEMORY, "sample textures: out of memory");
}

/* Running bond: rows of two bricks, every other row shifted by half a brick. */
bv_result bvi_sample_brick_textures(int size, bvi_image *out_normal, bvi_image *out_albedo)
{
    const int rows = 4, bricks_per_row = 2;
    const float brick_h = (float)size / rows, brick_w = (float)size / bricks_per_row;
    const float mortar = size / 64.0f, bevel = size / 36.0f, relief = size / 40.0f;
    float *height = malloc((size_t)size * (size_t)size * sizeof(float));
    if (!height || allocate_image(size, size, out_normal) != BV_SUCCESS ||
        allocate_image(size, size, out_albedo) != BV_SUCCESS) {
        free(height);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "sample textures: out of memory");
    }
    for (int y = 0; y < size; y++) {
        int row = (int)(y / brick_h);
        float shift = (row % 2) ? brick_w * 0.5f : 0.0f;
        for (int x = 0; x < size; x++) {
            float bx = fmodf((float)x + shift, (float)size);
            int column = (int)(bx / brick_w);
            float edge_x = fminf(bx - column * brick_w, (column + 1) * brick_w - bx);
            float edge_y = fminf(y - row * brick_h, (row + 1) * brick_h - y);
            float inside = fminf(edge_x, edge_y) - mortar * 0.5f; /* < 0 in the mortar */
            float rise = fminf(fmaxf(inside / bevel, 0.0f), 1.0f);
            rise = rise * rise * (3.0f - 2.0f * rise);
            float grain = value_noise(x * 32.0f / size, y * 32.0f / size, 32);
            height[y * size + x] = relief * (rise + 0.12f * grain * (0.3f + rise));

            float tint = hash2(column + 7 * row, row);
            float linear[3] = {0.42f + 0.2f * tint, 0.12f + 0.05f * tint, 0.07f + 0.03f * tint};
            if (inside < 0.0f) {
                linear[0] = linear[1] = linear[2] = 0.40f;
            }
            for (int c = 0; c < 3; c++) {
                out_albedo->pixels[3 * (y * size + x) + c] =
                    bvi_linear_to_srgb8(linear[c] * (0.85f + 0.3f * grain));
            }
        }
    }
    bvi_normal_map_from_height(height, size, size, true, out_normal->pixels);
    free(height);
    return BV_SUCCESS;
}

/* Rounded domes on a regular grid, for the sphere's equirectangular UVs. */
bv_result bvi_sample_bump_texture(int width, int height_texels, bvi_image *out_normal)
{
    const int cells_x = 24, cells_y = 12;
    const float cell_w = (float)width / cells_x, cell_h = (float)height_texels / cells_y;
    const float relief = width / 64.0f;
    float *height = malloc((size_t)width * (size_t)height_texels * sizeof(float));
    if (!height || allocate_image(width, height_texels, out_normal) != BV_SUCCESS) {
        free(height);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "sample textures: out of memory");
    }
    for (int y = 0; y < height_texels; y++) {
        for (int x = 0; x < width; x++) {
            float u = fmodf((float)x + 0.5f, cell_w) / cell_w - 0.5f;
            float v = fmodf((float)y + 0.5f, cell_h) / cell_h - 0.5f;
            float d = sqrtf(u * u + v * v) / 0.4f;
            float dome = d < 1.0f ? cosf(d * PI * 0.5f) : 0.0f;
            height[y * width + x] = relief * dome * dome;
        }
    }
    bvi_normal_map_from_height(height, width, height_texels, false, out_normal->pixels);
    free(height);
    return BV_SUCCESS;
}
