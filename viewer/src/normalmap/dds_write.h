/* Internal: DDS files of encoded normal maps, with the DX10 header extension and every mip level,
 * in the DXGI format that stores each storage format's bytes unchanged (RGB8 gains an opaque
 * alpha and RGB16F a w of 1, as DXGI has no three-channel 8-bit or half formats). */
#ifndef BV_DDS_WRITE_H
#define BV_DDS_WRITE_H

#include "normal_formats.h"

#include <stdint.h>

/* The DXGI_FORMAT a map of `format` is written as; 0 for formats that have no bytes of their own
 * (none, and bc5-driver before its blocks are read back from the driver). */
uint32_t bvi_dds_dxgi_format(bv_normal_format format);

/* Writes `map` to `path` through a temporary renamed into place (output_file.h): the file appears
 * whole or not at all. `out_bytes` (may be NULL) receives the file's size. */
bv_result bvi_dds_write(const char *path, const bvi_encoded_map *map, uint64_t *out_bytes);

#endif
