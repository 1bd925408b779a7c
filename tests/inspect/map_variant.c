/* Broken variants of a normal map for the inspect tests, made through the public API:
 *
 *     map_variant flip-green IN OUT   green inverted (a map made for the other convention)
 *     map_variant grey IN OUT         one channel, the luminance of IN (a height map)
 *     map_variant grey-rgb IN OUT     that luminance in all three channels
 *
 * Pure Python cannot unfilter a 2048x2048 PNG in reasonable time; OpenImageIO can. */
#include "bumpview.h"

#include <stdbool.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
    bool grey = argc == 4 && strncmp(argv[1], "grey", 4) == 0;
    if (argc != 4 || (strcmp(argv[1], "flip-green") != 0 && strcmp(argv[1], "grey") != 0 &&
                      strcmp(argv[1], "grey-rgb") != 0)) {
        fprintf(stderr, "usage: map_variant flip-green|grey|grey-rgb IN OUT\n");
        return 2;
    }
    bv_image in = {0};
    if (bv_image_read(argv[2], &in) != BV_SUCCESS) {
        fprintf(stderr, "map_variant: %s\n", bv_last_error());
        return 1;
    }
    size_t texels = (size_t)in.width * (size_t)in.height;
    int c = in.channels;
    bv_image out = in;
    if (!grey) {
        for (size_t i = 0; c >= 2 && i < texels; i++) {
            in.pixels[i * (size_t)c + 1] = (uint8_t)(255 - in.pixels[i * (size_t)c + 1]);
        }
    } else {
        bool rgb = strcmp(argv[1], "grey-rgb") == 0 && c >= 3;
        /* In place, front to back: texel i's output (at i or 3i) never passes its input (at ci). */
        for (size_t i = 0; i < texels; i++) {
            const uint8_t *t = &in.pixels[i * (size_t)c];
            uint8_t l = c >= 3 ? (uint8_t)((299 * t[0] + 587 * t[1] + 114 * t[2] + 500) / 1000) : t[0];
            memset(&in.pixels[i * (rgb ? 3 : 1)], l, rgb ? 3 : 1);
        }
        out.channels = rgb ? 3 : 1;
    }
    bv_result result = bv_image_write(&out, argv[3]);
    if (result != BV_SUCCESS) {
        fprintf(stderr, "map_variant: %s\n", bv_last_error());
    }
    bv_image_free(&in);
    return result == BV_SUCCESS ? 0 : 1;
}
