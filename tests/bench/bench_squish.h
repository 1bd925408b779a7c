/* The libsquish baseline of tests/bench/bc5_bench (bench_squish.cpp), linked only into the
 * benchmark: Debian's libsquish-dev, as packaged. */
#ifndef BV_BENCH_SQUISH_H
#define BV_BENCH_SQUISH_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* BC5 blocks (red BC4 block then green, row-major) of RGBA pixels, by squish::CompressImage. */
void bv_bench_squish_bc5(const uint8_t *rgba, uint32_t width, uint32_t height, uint8_t *blocks);

#ifdef __cplusplus
}
#endif

#endif
