/* The BC4 endpoint search of bc5_search.h built for AVX2 (this file alone is compiled with -mavx2;
 * bc5.c calls it only where the processor has AVX2). */
#include "bc5.h"

#ifdef __AVX2__
#include "bc5_search.h"

void bvi_bc4_encode_block_avx2(const uint8_t values[16], uint8_t out[8]) { encode_bc4_block(values, out); }
#endif
