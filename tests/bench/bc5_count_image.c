/* stb_image's header from Debian's libstb-dev compiled here (its implementation is not in
 * Debian's libstb), nothing of it copied into the repository; its warnings are silenced for this
 * file in tests/bench/CMakeLists.txt. */
#include "bc5_count_image.h"

#include <stdio.h>
#include <stdlib.h>

#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

bool bench_read_rg(const char *path, uint32_t *width, uint32_t *height, uint8_t **rg)
{
    int w, h, channels;
    unsigned char *pixels = stbi_load(path, &w, &h, &channels, 0);
    if (!pixels) {
        fprintf(stderr, "bc5_count: %s: %s\n", path, stbi_failure_reason());
        return false;
    }
    size_t texels = (size_t)w * (size_t)h;
    *rg = malloc(texels * 2);
    if (!*rg) {
        stbi_image_free(pixels);
        fprintf(stderr, "bc5_count: out of memory\n");
        return false;
    }
    for (size_t i = 0; i < texels; i++) {
        (*rg)[2 * i] = pixels[i * (size_t)channels];
        (*rg)[2 * i + 1] = pixels[i * (size_t)channels + (channels > 1 ? 1 : 0)];
    }
    stbi_image_free(pixels);
    *width = (uint32_t)w, *height = (uint32_t)h;
    return true;
}
