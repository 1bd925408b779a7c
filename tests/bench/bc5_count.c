/* One BC5 encoding of an image by one encoder, alone in count_encoding, for instruction counts
 * that do not move with the load of a shared machine (not a pass/fail test):
 *   valgrind --tool=callgrind --toggle-collect=count_encoding bc5_count ENCODER NAME=IMAGE
 * ENCODER: ours (the fastest path the processor has), sse2 (the baseline path) or stb_dxt.
 * tests/bench/bc5_bench.sh BUILD RUNS ASSETS count runs it over the shared normal maps. Linked
 * without the core library (whose image decoding pulls in code that valgrind cannot run): the
 * image is read by stb_image (bc5_count_image.c), which may decode a JPEG's texels a little
 * differently from the bench's reader; the counts hardly depend on that. */
#include "normalmap/bc5.h"
#include "bc5_count_image.h"
#include "bc5_stb.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef enum counted { OURS, OURS_SSE2, STB } counted;

__attribute__((noinline)) void count_encoding(counted which, const uint8_t *rg, uint32_t width, uint32_t height,
                                              uint8_t *blocks)
{
    switch (which) {
    case OURS: bvi_bc5_encode_image(rg, width, height, 2, blocks, 1); break;
    case OURS_SSE2:
        bvi_bc5_select_path(BVI_BC5_PATH_BASELINE);
        bvi_bc5_encode_image(rg, width, height, 2, blocks, 1);
        bvi_bc5_select_path(BVI_BC5_PATH_BEST);
        break;
    case STB: bench_stb_bc5_image(rg, width, height, 2, blocks); break;
    }
}

int main(int argc, char **argv)
{
    static const char *names[] = {"ours", "sse2", "stb_dxt"};
    int which = -1;
    for (int i = 0; argc == 3 && i < 3; i++) {
        which = strcmp(argv[1], names[i]) == 0 ? i : which;
    }
    if (which < 0) {
        fprintf(stderr, "usage: bc5_count ours|sse2|stb_dxt NAME=IMAGE\n");
        return 2;
    }
    const char *equals = strchr(argv[2], '='), *path = equals ? equals + 1 : argv[2];
    uint32_t width, height;
    uint8_t *rg;
    if (!bench_read_rg(path, &width, &height, &rg)) {
        return 1;
    }
    uint8_t *blocks = malloc((size_t)((width + 3) / 4) * ((height + 3) / 4) * 16);
    if (!blocks) {
        fprintf(stderr, "bc5_count: out of memory\n");
        free(rg);
        return 1;
    }
    count_encoding((counted)which, rg, width, height, blocks);
    printf("%.*s: %s encoded %ux%u once\n", equals ? (int)(equals - argv[2]) : (int)strlen(argv[2]), argv[2],
           names[which], width, height);
    free(blocks), free(rg);
    return 0;
}
