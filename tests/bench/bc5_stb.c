/* The stb_dxt baseline: Debian's libstb-dev header compiled here (its implementation is not in
 * Debian's libstb), nothing of it copied into the repository. Its warnings are not ours to fix:
 * tests/bench/CMakeLists.txt silences them for this file. */
#include "bc5_stb.h"

#define STB_DXT_IMPLEMENTATION
#include <stb_dxt.h>

void bench_stb_bc5_image(const uint8_t *pixels, uint32_t width, uint32_t height, uint32_t channels,
                         uint8_t *blocks)
{
    uint32_t across = (width + 3) / 4, down = (height + 3) / 4;
    for (uint32_t by = 0; by < down; by++) {
        for (uint32_t bx = 0; bx < across; bx++) {
            unsigned char rg[32];
            for (uint32_t y = 0; y < 4; y++) {
                uint32_t sy = by * 4 + y < height ? by * 4 + y : height - 1;
                for (uint32_t x = 0; x < 4; x++) {
                    uint32_t sx = bx * 4 + x < width ? bx * 4 + x : width - 1;
                    const uint8_t *texel = pixels + ((size_t)sy * width + sx) * channels;
                    rg[2 * (4 * y + x)] = texel[0];
                    rg[2 * (4 * y + x) + 1] = texel[1];
                }
            }
            stb_compress_bc5_block(blocks + ((size_t)by * across + bx) * 16, rg);
        }
    }
}
