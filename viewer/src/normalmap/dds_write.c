/* DDS writer. Layout per Microsoft's "DDS" programming guide: the magic "DDS ", DDS_HEADER (124
 * bytes), DDS_HEADER_DXT10 (20 bytes), then each mip level, largest first, rows top first, all
 * little-endian. */
#include "dds_write.h"

#include "util/error.h"
#include "util/output_file.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

enum {
    DXGI_FORMAT_R16G16B16A16_FLOAT = 10,
    DXGI_FORMAT_R8G8B8A8_UNORM = 28,
    DXGI_FORMAT_R8G8_UNORM = 49,
    DXGI_FORMAT_BC5_UNORM = 83,
};

enum {
    DDSD_CAPS = 0x1, DDSD_HEIGHT = 0x2, DDSD_WIDTH = 0x4, DDSD_PITCH = 0x8,
    DDSD_PIXELFORMAT = 0x1000, DDSD_MIPMAPCOUNT = 0x20000, DDSD_LINEARSIZE = 0x80000,
    DDPF_FOURCC = 0x4,
    DDSCAPS_COMPLEX = 0x8, DDSCAPS_TEXTURE = 0x1000, DDSCAPS_MIPMAP = 0x400000,
    DDS_DIMENSION_TEXTURE2D = 3,
    DDS_ALPHA_MODE_UNKNOWN = 0, DDS_ALPHA_MODE_OPAQUE = 3,
};

#define DDS_FILE_HEADER_BYTES (4 + 124 + 20)

uint32_t bvi_dds_dxgi_format(bv_normal_format format)
{
    switch (format) {
    case BV_NORMAL_FORMAT_RGB8: return DXGI_FORMAT_R8G8B8A8_UNORM;
    case BV_NORMAL_FORMAT_RG8:
    case BV_NORMAL_FORMAT_OCT8: return DXGI_FORMAT_R8G8_UNORM;
    case BV_NORMAL_FORMAT_BC5: return DXGI_FORMAT_BC5_UNORM;
    case BV_NORMAL_FORMAT_RGB16F: return DXGI_FORMAT_R16G16B16A16_FLOAT;
    default: return 0;
    }
}

/* Bytes of one level as the encoder packs it (bvi_encoded_level) and as the file stores it. */
static size_t packed_bytes(bv_normal_format format, int width, int height)
{
    size_t texels = (size_t)width * (size_t)height;
    switch (format) {
    case BV_NORMAL_FORMAT_RGB8: return 3 * texels;
    case BV_NORMAL_FORMAT_RG8:
    case BV_NORMAL_FORMAT_OCT8: return 2 * texels;
    case BV_NORMAL_FORMAT_BC5: return 16 * (size_t)((width + 3) / 4) * (size_t)((height + 3) / 4);
    case BV_NORMAL_FORMAT_RGB16F: return 6 * texels;
    default: return 0;
    }
}

static size_t file_bytes(bv_normal_format format, int width, int height)
{
    size_t texels = (size_t)width * (size_t)height;
    switch (format) {
    case BV_NORMAL_FORMAT_RGB8: return 4 * texels;
    case BV_NORMAL_FORMAT_RGB16F: return 8 * texels;
    default: return packed_bytes(format, width, height);
    }
}

static void put_u32(uint8_t *at, uint32_t value)
{
    at[0] = (uint8_t)value;
    at[1] = (uint8_t)(value >> 8);
    at[2] = (uint8_t)(value >> 16);
    at[3] = (uint8_t)(value >> 24);
}

static void build_header(const bvi_encoded_map *map, uint8_t header[DDS_FILE_HEADER_BYTES])
{
    const bvi_encoded_level *top = &map->levels[0];
    bool compressed = map->format == BV_NORMAL_FORMAT_BC5;
    bool opaque = map->format == BV_NORMAL_FORMAT_RGB8 || map->format == BV_NORMAL_FORMAT_RGB16F;
    memset(header, 0, DDS_FILE_HEADER_BYTES);
    memcpy(header, "DDS ", 4);
    uint8_t *h = header + 4; /* DDS_HEADER: offsets below are the structure's own */
    put_u32(h + 0, 124);
    put_u32(h + 4, DDSD_CAPS | DDSD_HEIGHT | DDSD_WIDTH | DDSD_PIXELFORMAT | DDSD_MIPMAPCOUNT |
                       (compressed ? DDSD_LINEARSIZE : DDSD_PITCH));
    put_u32(h + 8, (uint32_t)top->height);
    put_u32(h + 12, (uint32_t)top->width);
    /* Pitch: bytes of one row of level 0; linear size: bytes of the whole of level 0. */
    put_u32(h + 16, compressed ? (uint32_t)file_bytes(map->format, top->width, top->height)
                               : (uint32_t)file_bytes(map->format, top->width, 1));
    put_u32(h + 24, (uint32_t)map->level_count);
    /* DDS_PIXELFORMAT at 72: only the FourCC "DX10", which sends readers to the DXT10 header. */
    put_u32(h + 72, 32);
    put_u32(h + 76, DDPF_FOURCC);
    memcpy(h + 80, "DX10", 4);
    put_u32(h + 104, DDSCAPS_TEXTURE | (map->level_count > 1 ? DDSCAPS_COMPLEX | DDSCAPS_MIPMAP : 0));
    uint8_t *x = h + 124; /* DDS_HEADER_DXT10 */
    put_u32(x + 0, bvi_dds_dxgi_format(map->format));
    put_u32(x + 4, DDS_DIMENSION_TEXTURE2D);
    put_u32(x + 8, 0);  /* misc flags: not a cube map */
    put_u32(x + 12, 1); /* array size */
    put_u32(x + 16, opaque ? DDS_ALPHA_MODE_OPAQUE : DDS_ALPHA_MODE_UNKNOWN);
}

/* One row of RGB8 or RGB16F widened to four channels; other formats are written as they are. */
static void widen_row(bv_normal_format format, const uint8_t *in, int width, uint8_t *out)
{
    for (int x = 0; x < width; x++) {
        if (format == BV_NORMAL_FORMAT_RGB8) {
            memcpy(out + 4 * x, in + 3 * x, 3);
            out[4 * x + 3] = 255;
        } else {
            memcpy(out + 8 * x, in + 6 * x, 6);
            out[8 * x + 6] = 0x00; /* half 1.0 = 0x3c00, little-endian */
            out[8 * x + 7] = 0x3c;
        }
    }
}

static bool write_level(FILE *file, bv_normal_format format, const bvi_encoded_level *level)
{
    if (format != BV_NORMAL_FORMAT_RGB8 && format != BV_NORMAL_FORMAT_RGB16F) {
        return fwrite(level->data, 1, level->bytes, file) == level->bytes;
    }
    size_t in_row = level->bytes / (size_t)level->height;
    uint8_t row[8 * 1024];
    /* Rows are widened in runs of texels that fit the buffer, so that no side is too wide. */
    int run = (int)(sizeof row / 8);
    for (int y = 0; y < level->height; y++) {
        const uint8_t *in = level->data + (size_t)y * in_row;
        for (int x = 0; x < level->width; x += run) {
            int count = level->width - x < run ? level->width - x : run;
            size_t in_texel = format == BV_NORMAL_FORMAT_RGB8 ? 3 : 6;
            size_t out_texel = format == BV_NORMAL_FORMAT_RGB8 ? 4 : 8;
            widen_row(format, in + (size_t)x * in_texel, count, row);
            if (fwrite(row, out_texel, (size_t)count, file) != (size_t)count) {
                return false;
            }
        }
    }
    return true;
}

static bv_result check_map(const char *path, const bvi_encoded_map *map)
{
    if (!bvi_dds_dxgi_format(map->format)) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "%s: no DDS format for %s data (bc5-driver is written from the blocks "
                        "read back from the driver)", path,
                        bv_normal_format_name(map->format) ? bv_normal_format_name(map->format)
                                                            : "unknown");
    }
    if (map->level_count < 1 || map->level_count > BVI_MAX_MIP_LEVELS) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "%s: %d mip levels", path, map->level_count);
    }
    for (int i = 0; i < map->level_count; i++) {
        const bvi_encoded_level *level = &map->levels[i];
        if (level->width < 1 || level->height < 1 || !level->data ||
            level->bytes != packed_bytes(map->format, level->width, level->height)) {
            return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                            "%s: mip level %d (%dx%d, %zu bytes) is not a %s level", path, i,
                            level->width, level->height, level->bytes,
                            bv_normal_format_name(map->format));
        }
    }
    return BV_SUCCESS;
}

bv_result bvi_dds_write(const char *path, const bvi_encoded_map *map, uint64_t *out_bytes)
{
    bv_result result = check_map(path, map);
    if (result != BV_SUCCESS) {
        return result;
    }
    char temp_path[4096];
    result = bvi_output_begin(path, temp_path, sizeof temp_path);
    if (result != BV_SUCCESS) {
        return result;
    }
    FILE *file = fopen(temp_path, "wb");
    if (!file) {
        result = bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path, strerror(errno));
        bvi_output_discard(temp_path);
        return result;
    }
    uint8_t header[DDS_FILE_HEADER_BYTES];
    build_header(map, header);
    bool ok = fwrite(header, 1, sizeof header, file) == sizeof header;
    uint64_t bytes = sizeof header;
    for (int i = 0; ok && i < map->level_count; i++) {
        ok = write_level(file, map->format, &map->levels[i]);
        bytes += file_bytes(map->format, map->levels[i].width, map->levels[i].height);
    }
    int write_error = ok ? 0 : errno;
    /* fclose flushes: a full disk may only show here. */
    if (fclose(file) != 0 && ok) {
        ok = false;
        write_error = errno;
    }
    if (!ok) {
        bvi_output_discard(temp_path);
        return bvi_fail(BV_ERROR_IO, "%s: cannot write: %s", path,
                        write_error ? strerror(write_error) : "write failed");
    }
    result = bvi_output_commit(temp_path, path);
    if (result == BV_SUCCESS && out_bytes) {
        *out_bytes = bytes;
    }
    return result;
}
