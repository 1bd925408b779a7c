// libsquish's BC5 for tests/bench/bc5_bench: squish::CompressImage with kBc5, which fits the red
// and green channels of RGBA pixels each as a DXT5 alpha block (both of its modes tried, with
// its iterative endpoint fit). C++ only because squish.h is; nothing here may throw.
#include "bench_squish.h"

#include <squish.h>

void bv_bench_squish_bc5(const uint8_t *rgba, uint32_t width, uint32_t height, uint8_t *blocks)
{
    squish::CompressImage(rgba, static_cast<int>(width), static_cast<int>(height), blocks, squish::kBc5);
}
