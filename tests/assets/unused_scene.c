/* The generated scene of unused_scene.h, with a minimal PNG encoder of its own: the test must not
 * depend on the image library whose work it checks, and glTF takes only PNG or JPEG. */
#include "unused_scene.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- a growable byte buffer ----------------------------------------------------------------- */

typedef struct bytes {
    uint8_t *data;
    size_t size, capacity;
    bool failed; /* out of memory: every later append is a no-op and the writer reports it */
} bytes;

static void append(bytes *b, const void *data, size_t size)
{
    if (b->failed || size == 0) { /* memcpy may not take NULL, even for no bytes (IEND has none) */
        return;
    }
    if (b->size + size > b->capacity) {
        size_t capacity = b->capacity ? b->capacity : 4096;
        while (capacity < b->size + size) {
            capacity *= 2;
        }
        uint8_t *grown = realloc(b->data, capacity);
        if (!grown) {
            b->failed = true;
            return;
        }
        b->data = grown;
        b->capacity = capacity;
    }
    memcpy(b->data + b->size, data, size);
    b->size += size;
}

static void append_byte(bytes *b, uint8_t value) { append(b, &value, 1); }

static void append_u16_le(bytes *b, uint16_t v)
{
    uint8_t p[2] = {(uint8_t)v, (uint8_t)(v >> 8)};
    append(b, p, 2);
}

static void append_u32_le(bytes *b, uint32_t v)
{
    uint8_t p[4] = {(uint8_t)v, (uint8_t)(v >> 8), (uint8_t)(v >> 16), (uint8_t)(v >> 24)};
    append(b, p, 4);
}

static void append_u32_be(bytes *b, uint32_t v)
{
    uint8_t p[4] = {(uint8_t)(v >> 24), (uint8_t)(v >> 16), (uint8_t)(v >> 8), (uint8_t)v};
    append(b, p, 4);
}

/* glTF buffers are little-endian whatever the host is. */
static void append_f32_le(bytes *b, float value)
{
    uint32_t bits;
    memcpy(&bits, &value, sizeof bits);
    append_u32_le(b, bits);
}

/* bufferView offsets must suit the widest component (4 bytes here). */
static void align4(bytes *b)
{
    while (b->size % 4) {
        append_byte(b, 0);
    }
}

/* ---- PNG: stored (uncompressed) deflate blocks in a zlib stream ------------------------------ */

static uint32_t crc32_update(uint32_t crc, const uint8_t *data, size_t size)
{
    static uint32_t table[256];
    static bool ready = false;
    if (!ready) { /* PNG's CRC-32: polynomial 0xEDB88320, reflected */
        for (uint32_t n = 0; n < 256; n++) {
            uint32_t c = n;
            for (int k = 0; k < 8; k++) {
                c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            }
            table[n] = c;
        }
        ready = true;
    }
    for (size_t i = 0; i < size; i++) {
        crc = table[(crc ^ data[i]) & 0xff] ^ (crc >> 8);
    }
    return crc;
}

static uint32_t adler32(const uint8_t *data, size_t size)
{
    uint32_t a = 1, b = 0;
    for (size_t i = 0; i < size; i++) {
        a = (a + data[i]) % 65521u;
        b = (b + a) % 65521u;
    }
    return b << 16 | a;
}

static void png_chunk(bytes *out, const char type[4], const uint8_t *data, size_t size)
{
    append_u32_be(out, (uint32_t)size);
    append(out, type, 4);
    append(out, data, size);
    uint32_t crc = crc32_update(0xffffffffu, (const uint8_t *)type, 4);
    crc = crc32_update(crc, data, size) ^ 0xffffffffu;
    append_u32_be(out, crc);
}

void bvt_pattern_pixel(int x, int y, int side, uint8_t rgb[3])
{
    rgb[0] = (uint8_t)(x * 255 / (side - 1));
    rgb[1] = (uint8_t)(y * 255 / (side - 1));
    rgb[2] = (uint8_t)((x ^ y) & 0xff);
}

/* The filtered scanlines: a filter byte (0, none) before each row of RGB. */
static void png_raw_rows(int side, bytes *raw)
{
    for (int y = 0; y < side; y++) {
        append_byte(raw, 0);
        for (int x = 0; x < side; x++) {
            uint8_t rgb[3];
            bvt_pattern_pixel(x, y, side, rgb);
            append(raw, rgb, 3);
        }
    }
}

/* RFC 1950/1951: zlib header, stored blocks of at most 65535 bytes, Adler-32 of the data. */
static void zlib_stored(const bytes *raw, bytes *out)
{
    append_byte(out, 0x78);
    append_byte(out, 0x01); /* (0x78 * 256 + 0x01) % 31 == 0, no dictionary */
    size_t at = 0;
    do {
        size_t n = raw->size - at < 65535 ? raw->size - at : 65535;
        append_byte(out, at + n == raw->size ? 1 : 0); /* BFINAL, BTYPE 00 */
        append_u16_le(out, (uint16_t)n);
        append_u16_le(out, (uint16_t)~n);
        append(out, raw->data + at, n);
        at += n;
    } while (at < raw->size);
    append_u32_be(out, adler32(raw->data, raw->size));
}

/* An 8-bit RGB PNG of the pattern, appended to `out`. */
static void png_encode(int side, bytes *out)
{
    static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    append(out, signature, sizeof signature);
    bytes header = {0};
    append_u32_be(&header, (uint32_t)side);
    append_u32_be(&header, (uint32_t)side);
    const uint8_t rest[5] = {8, 2, 0, 0, 0}; /* depth 8, truecolour, deflate, no filter, no interlace */
    append(&header, rest, sizeof rest);
    bytes raw = {0}, idat = {0};
    png_raw_rows(side, &raw);
    zlib_stored(&raw, &idat);
    out->failed |= header.failed || raw.failed || idat.failed;
    if (!out->failed) {
        png_chunk(out, "IHDR", header.data, header.size);
        png_chunk(out, "IDAT", idat.data, idat.size);
        png_chunk(out, "IEND", NULL, 0);
    }
    free(header.data);
    free(raw.data);
    free(idat.data);
}

/* ---- the buffer ------------------------------------------------------------------------------ */

enum { VIEW_TRI_POS, VIEW_TRI_NRM, VIEW_TRI_UV, VIEW_TRI_IDX, VIEW_SMALL_PNG,
       VIEW_BIG_POS, VIEW_BIG_NRM, VIEW_BIG_IDX, VIEW_BIG_PNG, VIEW_COUNT };

typedef struct view {
    size_t offset, length;
} view;

/* A bufferView is what is appended between begin_view and end_view. */
static void begin_view(bytes *b, view *v)
{
    align4(b);
    v->offset = b->size;
}

static void end_view(const bytes *b, view *v) { v->length = b->size - v->offset; }

static void append_normals_z(bytes *b, int count)
{
    for (int i = 0; i < count; i++) {
        append_f32_le(b, 0.0f);
        append_f32_le(b, 0.0f);
        append_f32_le(b, 1.0f);
    }
}

static void write_triangle(bytes *b, view *views)
{
    static const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    static const float uv[6] = {0, 1, 1, 1, 0, 0};
    begin_view(b, &views[VIEW_TRI_POS]);
    for (int i = 0; i < 9; i++) {
        append_f32_le(b, positions[i]);
    }
    end_view(b, &views[VIEW_TRI_POS]);
    begin_view(b, &views[VIEW_TRI_NRM]);
    append_normals_z(b, 3);
    end_view(b, &views[VIEW_TRI_NRM]);
    begin_view(b, &views[VIEW_TRI_UV]);
    for (int i = 0; i < 6; i++) {
        append_f32_le(b, uv[i]);
    }
    end_view(b, &views[VIEW_TRI_UV]);
    begin_view(b, &views[VIEW_TRI_IDX]);
    for (uint16_t i = 0; i < 3; i++) {
        append_u16_le(b, i);
    }
    end_view(b, &views[VIEW_TRI_IDX]);
    begin_view(b, &views[VIEW_SMALL_PNG]);
    png_encode(BVT_SMALL_IMAGE_SIDE, b);
    end_view(b, &views[VIEW_SMALL_PNG]);
}

static void append_grid_indices(bytes *b)
{
    for (uint32_t j = 0; j + 1 < BVT_GRID_Y; j++) {
        for (uint32_t i = 0; i + 1 < BVT_GRID_X; i++) {
            uint32_t v = j * BVT_GRID_X + i;
            uint32_t corners[6] = {v, v + 1, v + BVT_GRID_X, v + 1, v + BVT_GRID_X + 1, v + BVT_GRID_X};
            for (int k = 0; k < 6; k++) {
                append_u32_le(b, corners[k]);
            }
        }
    }
}

/* A flat grid in x [0, 1], y [0, 0.8], facing +Z, two triangles a cell. */
static void write_big_mesh(bytes *b, view *views)
{
    begin_view(b, &views[VIEW_BIG_POS]);
    for (int j = 0; j < BVT_GRID_Y; j++) {
        for (int i = 0; i < BVT_GRID_X; i++) {
            append_f32_le(b, (float)i / (BVT_GRID_X - 1));
            append_f32_le(b, 0.8f * (float)j / (BVT_GRID_Y - 1));
            append_f32_le(b, 0.0f);
        }
    }
    end_view(b, &views[VIEW_BIG_POS]);
    begin_view(b, &views[VIEW_BIG_NRM]);
    append_normals_z(b, BVT_GRID_X * BVT_GRID_Y);
    end_view(b, &views[VIEW_BIG_NRM]);
    begin_view(b, &views[VIEW_BIG_IDX]);
    append_grid_indices(b);
    end_view(b, &views[VIEW_BIG_IDX]);
    begin_view(b, &views[VIEW_BIG_PNG]);
    png_encode(BVT_BIG_IMAGE_SIDE, b);
    end_view(b, &views[VIEW_BIG_PNG]);
}

/* ---- the JSON -------------------------------------------------------------------------------- */

static void write_views(FILE *f, const view *views, int count)
{
    fprintf(f, "  \"bufferViews\": [\n");
    for (int i = 0; i < count; i++) {
        fprintf(f, "    {\"buffer\": 0, \"byteOffset\": %zu, \"byteLength\": %zu}%s\n", views[i].offset,
                views[i].length, i + 1 < count ? "," : "");
    }
    fprintf(f, "  ],\n");
}

/* `glb`: the buffer is the GLB's BIN chunk (no URI). */
static void write_json(FILE *f, const char *name, bool with_unused, bool glb, const view *views, size_t bin_size)
{
    int vertices = BVT_GRID_X * BVT_GRID_Y, indices = (BVT_GRID_X - 1) * (BVT_GRID_Y - 1) * 6;
    fprintf(f, "{\n  \"asset\": {\"version\": \"2.0\", \"generator\": \"bumpview tests/assets\"},\n");
    fprintf(f, "  \"scene\": 0,\n  \"scenes\": [{\"nodes\": [0]}, {\"nodes\": [%s]}],\n",
            with_unused ? "0, 1" : "0");
    fprintf(f, "  \"nodes\": [{\"mesh\": 0}%s],\n",
            with_unused ? ", {\"mesh\": 1, \"translation\": [1.5, 0, 0]}" : "");
    fprintf(f, "  \"meshes\": [\n    {\"primitives\": [{\"attributes\": {\"POSITION\": 0, \"NORMAL\": 1, "
               "\"TEXCOORD_0\": 2}, \"indices\": 3, \"material\": 0}]}");
    if (with_unused) {
        fprintf(f, ",\n    {\"primitives\": [{\"attributes\": {\"POSITION\": 4, \"NORMAL\": 5}, "
                   "\"indices\": 6, \"material\": 1}]}");
    }
    fprintf(f, "\n  ],\n  \"materials\": [{\"pbrMetallicRoughness\": {\"baseColorTexture\": {\"index\": 0}}}");
    if (with_unused) {
        fprintf(f, ",\n    {\"pbrMetallicRoughness\": {\"baseColorTexture\": {\"index\": 1}}, "
                   "\"emissiveTexture\": {\"index\": 2}, \"emissiveFactor\": [1, 1, 1]}");
    }
    fprintf(f, "],\n  \"textures\": [{\"source\": 0}%s],\n",
            with_unused ? ", {\"source\": 1}, {\"source\": 2}" : "");
    fprintf(f, "  \"images\": [{\"bufferView\": %d, \"mimeType\": \"image/png\"}", VIEW_SMALL_PNG);
    if (with_unused) {
        fprintf(f, ", {\"bufferView\": %d, \"mimeType\": \"image/png\"}, {\"uri\": \"%s_unused.png\"}",
                VIEW_BIG_PNG, name);
    }
    fprintf(f, "],\n  \"accessors\": [\n");
    fprintf(f, "    {\"bufferView\": %d, \"componentType\": 5126, \"count\": 3, \"type\": \"VEC3\", "
               "\"min\": [0, 0, 0], \"max\": [1, 1, 0]},\n", VIEW_TRI_POS);
    fprintf(f, "    {\"bufferView\": %d, \"componentType\": 5126, \"count\": 3, \"type\": \"VEC3\"},\n", VIEW_TRI_NRM);
    fprintf(f, "    {\"bufferView\": %d, \"componentType\": 5126, \"count\": 3, \"type\": \"VEC2\"},\n", VIEW_TRI_UV);
    fprintf(f, "    {\"bufferView\": %d, \"componentType\": 5123, \"count\": 3, \"type\": \"SCALAR\"}%s\n",
            VIEW_TRI_IDX, with_unused ? "," : "");
    if (with_unused) {
        fprintf(f, "    {\"bufferView\": %d, \"componentType\": 5126, \"count\": %d, \"type\": \"VEC3\", "
                   "\"min\": [0, 0, 0], \"max\": [1, 0.8, 0]},\n", VIEW_BIG_POS, vertices);
        fprintf(f, "    {\"bufferView\": %d, \"componentType\": 5126, \"count\": %d, \"type\": \"VEC3\"},\n",
                VIEW_BIG_NRM, vertices);
        fprintf(f, "    {\"bufferView\": %d, \"componentType\": 5125, \"count\": %d, \"type\": \"SCALAR\"}\n",
                VIEW_BIG_IDX, indices);
    }
    fprintf(f, "  ],\n");
    write_views(f, views, with_unused ? VIEW_COUNT : VIEW_BIG_POS);
    if (glb) {
        fprintf(f, "  \"buffers\": [{\"byteLength\": %zu}]\n}\n", bin_size);
    } else {
        fprintf(f, "  \"buffers\": [{\"uri\": \"%s.bin\", \"byteLength\": %zu}]\n}\n", name, bin_size);
    }
}

/* ---- files ----------------------------------------------------------------------------------- */

static bool write_file(const char *path, const void *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    bool ok = f && fwrite(data, 1, size, f) == size;
    ok = f && fclose(f) == 0 && ok;
    if (!ok) {
        fprintf(stderr, "cannot write %s\n", path);
    }
    return ok;
}

static bool write_json_file(const char *path, const char *name, bool with_unused, const view *views,
                            size_t bin_size)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "cannot write %s\n", path);
        return false;
    }
    write_json(f, name, with_unused, false, views, bin_size);
    bool ok = !ferror(f);
    ok = fclose(f) == 0 && ok;
    if (!ok) {
        fprintf(stderr, "cannot write %s\n", path);
    }
    return ok;
}

/* glTF 2.0 section 4.4: a 12-byte header, the JSON chunk (space-padded to 4 bytes), the BIN
 * chunk (zero-padded). */
static bool write_glb_file(const char *path, const char *name, const view *views, const bytes *bin)
{
    char *json = NULL;
    size_t json_size = 0;
    FILE *text = open_memstream(&json, &json_size);
    if (!text) {
        fprintf(stderr, "%s: out of memory\n", path);
        return false;
    }
    write_json(text, name, true, true, views, bin->size);
    bool ok = fclose(text) == 0;
    size_t json_padded = (json_size + 3) / 4 * 4, bin_padded = (bin->size + 3) / 4 * 4;
    bytes glb = {0};
    append(&glb, "glTF", 4);
    append_u32_le(&glb, 2);
    append_u32_le(&glb, (uint32_t)(12 + 8 + json_padded + 8 + bin_padded));
    append_u32_le(&glb, (uint32_t)json_padded);
    append(&glb, "JSON", 4);
    append(&glb, json, json_size);
    for (size_t i = json_size; i < json_padded; i++) {
        append_byte(&glb, ' ');
    }
    append_u32_le(&glb, (uint32_t)bin_padded);
    append(&glb, "BIN\0", 4);
    append(&glb, bin->data, bin->size);
    align4(&glb);
    ok = ok && !glb.failed && write_file(path, glb.data, glb.size);
    free(json);
    free(glb.data);
    return ok;
}

static void fill_expectations(bool with_unused, const view *views, size_t bin_size, bvt_unused_scene *out)
{
    out->buffer_bytes = bin_size;
    out->used_buffer_bytes = views[VIEW_SMALL_PNG].offset + views[VIEW_SMALL_PNG].length;
    /* POSITION, NORMAL (3 vec3 floats each), TEXCOORD_0 (3 vec2), 3 unsigned short indices. */
    out->used_accessors = 4;
    out->used_accessor_bytes = 36 + 36 + 24 + 6;
    /* Converted: 3 vertices of 3 + 3 + 2 floats and 3 indices widened to 32 bits. */
    out->used_primitive_bytes = 3 * (3 + 3 + 2) * 4 + 3 * 4;
    out->small_image_pixel_bytes = BVT_SMALL_IMAGE_SIDE * BVT_SMALL_IMAGE_SIDE * 3;
    if (with_unused) {
        uint64_t vertices = (uint64_t)BVT_GRID_X * BVT_GRID_Y;
        uint64_t indices = (uint64_t)(BVT_GRID_X - 1) * (BVT_GRID_Y - 1) * 6;
        out->unused_accessors = 3;
        out->unused_accessor_bytes = vertices * 12 * 2 + indices * 4;
        out->big_image_png_bytes = views[VIEW_BIG_PNG].length;
        out->big_triangles = (uint32_t)(indices / 3);
    }
}

static bool write_scene(const char *directory, const char *name, bool with_unused, bool glb,
                        bvt_unused_scene *out)
{
    memset(out, 0, sizeof *out);
    view views[VIEW_COUNT] = {{0, 0}};
    bytes bin = {0};
    write_triangle(&bin, views);
    if (with_unused) {
        write_big_mesh(&bin, views);
    }
    char bin_path[1024];
    snprintf(out->gltf_path, sizeof out->gltf_path, "%s/%s.%s", directory, name, glb ? "glb" : "gltf");
    snprintf(bin_path, sizeof bin_path, "%s/%s.bin", directory, name);
    bool ok = !bin.failed && (glb ? write_glb_file(out->gltf_path, name, views, &bin)
                                  : write_file(bin_path, bin.data, bin.size) &&
                                        write_json_file(out->gltf_path, name, with_unused, views, bin.size));
    fill_expectations(with_unused, views, bin.size, out);
    free(bin.data);
    if (ok && with_unused) {
        bytes png = {0};
        png_encode(BVT_URI_IMAGE_SIDE, &png);
        snprintf(out->uri_image_path, sizeof out->uri_image_path, "%s/%s_unused.png", directory, name);
        ok = !png.failed && write_file(out->uri_image_path, png.data, png.size);
        out->uri_image_png_bytes = png.size;
        free(png.data);
    }
    if (bin.failed) {
        fprintf(stderr, "%s: out of memory\n", name);
    }
    return ok;
}

bool bvt_write_unused_scene(const char *directory, const char *name, bool with_unused,
                            bvt_unused_scene *out)
{
    return write_scene(directory, name, with_unused, false, out);
}

bool bvt_write_unused_scene_glb(const char *directory, const char *name, bvt_unused_scene *out)
{
    return write_scene(directory, name, true, true, out);
}
