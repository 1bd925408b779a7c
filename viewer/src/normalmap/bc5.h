/* Internal: our BC5 (RGTC2) encoder, two BC4 (RGTC1) blocks per 4x4 texels, for normal maps. */
#ifndef BV_BC5_H
#define BV_BC5_H

#include <stdbool.h>
#include <stdint.h>

/* One BC4 block (8 bytes) from 16 values in row-major 4x4 order. Near-optimal: both the 8-value
 * mode (e0 > e1) and the 6-value mode with explicit 0 and 255 (e0 <= e1) are tried, with an endpoint search
 * (bc5_search.h), on the fastest path the processor has. */
void bvi_bc4_encode_block(const uint8_t values[16], uint8_t out[8]);
/* The encoder's builds of the same search: every path encodes every block alike, bit for bit. The baseline is SSE2
 * on x86-64 (plain C elsewhere, or built with BV_BC5_SCALAR); AVX2 where built and where the processor has it. */
typedef enum bvi_bc5_path { BVI_BC5_PATH_BEST, BVI_BC5_PATH_BASELINE, BVI_BC5_PATH_AVX2 } bvi_bc5_path;
/* For tests and benchmarks, before encoding (not thread-safe): the path that bvi_bc4_encode_block and
 * bvi_bc5_encode_image use from now on; false (nothing changed) where that path is not available here. */
bool bvi_bc5_select_path(bvi_bc5_path path);
/* The AVX2 build (bc5_avx2.c); call only through bvi_bc4_encode_block. */
void bvi_bc4_encode_block_avx2(const uint8_t values[16], uint8_t out[8]);
/* The baseline used in tests: min/max endpoints, 8-value mode, nearest index (what stb_dxt does). */
void bvi_bc4_encode_block_minmax(const uint8_t values[16], uint8_t out[8]);
/* Exhaustive optimum: all 65,536 endpoint pairs, each pixel taking its nearest palette entry (for tests/bench only). */
void bvi_bc4_encode_block_exhaustive(const uint8_t values[16], uint8_t out[8]);
/* Decoding per the Khronos Data Format Specification (BC4 unsigned): palette entries as exact fractions of the endpoints, returned as floats in [0, 1]. */
void bvi_bc4_decode_block(const uint8_t block[8], float out[16]);
/* A whole image's R and G channels (channel 0 and 1 of `channels` interleaved 8-bit channels, rows `width*channels` bytes apart)
 * into ceil(w/4)*ceil(h/4) BC5 blocks of 16 bytes (red BC4 block then green), row-major; edge blocks replicate the last
 * row/column. threads: 0 = one per core (use bvi_parallel_for from viewer/src/parallel.h), deterministic output.
 * (With channels = 1 both blocks encode channel 0.) */
void bvi_bc5_encode_image(const uint8_t *pixels, uint32_t width, uint32_t height, uint32_t channels,
                          uint8_t *blocks, int threads);
/* The inverse, for error measurement: RG floats in [0,1], 2 per texel, width*height*2. */
void bvi_bc5_decode_image(const uint8_t *blocks, uint32_t width, uint32_t height, float *rg);

#endif
