/* stb_dxt's BC5 for tests/bench/bc5_bench (bc5_stb.c). */
#ifndef BV_BENCH_BC5_STB_H
#define BV_BENCH_BC5_STB_H

#include <stdint.h>

/* BC5 blocks of channels 0 and 1 of interleaved 8-bit pixels, block by block with
 * stb_compress_bc5_block, edges replicating the last row and column as ours do. */
void bench_stb_bc5_image(const uint8_t *pixels, uint32_t width, uint32_t height, uint32_t channels,
                         uint8_t *blocks);

#endif
