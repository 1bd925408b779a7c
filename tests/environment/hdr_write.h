/* Writing small Radiance .hdr files (flat RGBE scanlines, top row first) for the environment
 * tests, so that they go through the same OpenImageIO read as a user's file. */
#ifndef BV_TEST_HDR_WRITE_H
#define BV_TEST_HDR_WRITE_H

#include <math.h>
#include <stdbool.h>
#include <stdio.h>

static bool hdr_write(const char *path, int width, int height, const float *rgb)
{
    FILE *file = fopen(path, "wb");
    if (!file) {
        return false;
    }
    fprintf(file, "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n", height, width);
    for (long i = 0; i < (long)width * height; i++) {
        const float *p = rgb + i * 3;
        float v = p[0] > p[1] ? p[0] : p[1];
        v = v > p[2] ? v : p[2];
        unsigned char rgbe[4] = {0, 0, 0, 0};
        if (v > 1e-32f) {
            int e;
            float scale = frexpf(v, &e) * 256.0f / v;
            rgbe[0] = (unsigned char)(p[0] * scale);
            rgbe[1] = (unsigned char)(p[1] * scale);
            rgbe[2] = (unsigned char)(p[2] * scale);
            rgbe[3] = (unsigned char)(e + 128);
        }
        fwrite(rgbe, 4, 1, file);
    }
    return fclose(file) == 0;
}

#endif
