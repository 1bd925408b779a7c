/* bc5_count's image reader: stb_image from Debian's libstb-dev (bc5_count_image.c). */
#ifndef BV_BENCH_BC5_COUNT_IMAGE_H
#define BV_BENCH_BC5_COUNT_IMAGE_H

#include <stdbool.h>
#include <stdint.h>

/* The first two channels of the image at path (one channel: twice), interleaved, in *rg (free it);
 * false, with the reason on stderr, where it does not read. */
bool bench_read_rg(const char *path, uint32_t *width, uint32_t *height, uint8_t **rg);

#endif
