#include "layer_scene.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define SPHERE_COLUMNS 96
#define SPHERE_ROWS 48

typedef struct mesh {
    int vertex_count, index_count;
    float *position, *normal, *tangent, *uv; /* 3, 3, 4, 2 per vertex */
    uint32_t *index;
} mesh;

static bool mesh_alloc(mesh *m, int vertices, int indices)
{
    m->vertex_count = vertices;
    m->index_count = indices;
    m->position = calloc((size_t)vertices * 3, sizeof(float));
    m->normal = calloc((size_t)vertices * 3, sizeof(float));
    m->tangent = calloc((size_t)vertices * 4, sizeof(float));
    m->uv = calloc((size_t)vertices * 2, sizeof(float));
    m->index = calloc((size_t)indices, sizeof(uint32_t));
    return m->position && m->normal && m->tangent && m->uv && m->index;
}

static void mesh_free(mesh *m)
{
    free(m->position);
    free(m->normal);
    free(m->tangent);
    free(m->uv);
    free(m->index);
}

static bool make_quad(mesh *m)
{
    if (!mesh_alloc(m, 4, 6)) {
        return false;
    }
    static const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int v = 0; v < 4; v++) {
        m->position[3 * v] = corners[v][0];
        m->position[3 * v + 1] = corners[v][1];
        m->normal[3 * v + 2] = 1.0f;
        m->tangent[4 * v] = 1.0f;
        m->tangent[4 * v + 3] = 1.0f;
        m->uv[2 * v] = 0.5f * (corners[v][0] + 1.0f);
        m->uv[2 * v + 1] = 0.5f * (1.0f - corners[v][1]);
    }
    static const uint32_t indices[6] = {0, 1, 2, 0, 2, 3};
    memcpy(m->index, indices, sizeof indices);
    return true;
}

/* Longitude phi around +Y from +Z toward +X, latitude from the north pole: the tangent
 * d/dphi points east (+X at the front), the bitangent cross(n, t) south-to-north... as glTF
 * wants it: bitangent = cross(normal, tangent.xyz) * w, with w = 1. */
static bool make_sphere(mesh *m)
{
    int columns = SPHERE_COLUMNS + 1, rows = SPHERE_ROWS + 1;
    if (!mesh_alloc(m, columns * rows, SPHERE_COLUMNS * SPHERE_ROWS * 6)) {
        return false;
    }
    const double pi = 3.14159265358979;
    for (int r = 0; r < rows; r++) {
        double theta = pi * r / SPHERE_ROWS;
        for (int c = 0; c < columns; c++) {
            double phi = 2.0 * pi * c / SPHERE_COLUMNS;
            int v = r * columns + c;
            double n[3] = {sin(theta) * sin(phi), cos(theta), sin(theta) * cos(phi)};
            for (int a = 0; a < 3; a++) {
                m->position[3 * v + a] = m->normal[3 * v + a] = (float)n[a];
            }
            m->tangent[4 * v] = (float)cos(phi);
            m->tangent[4 * v + 2] = (float)-sin(phi);
            m->tangent[4 * v + 3] = 1.0f;
            m->uv[2 * v] = (float)c / SPHERE_COLUMNS;
            m->uv[2 * v + 1] = (float)r / SPHERE_ROWS;
        }
    }
    int i = 0;
    for (int r = 0; r < SPHERE_ROWS; r++) {
        for (int c = 0; c < SPHERE_COLUMNS; c++) {
            uint32_t a = (uint32_t)(r * columns + c), b = a + 1, d = a + (uint32_t)columns, e = d + 1;
            uint32_t quad[6] = {a, d, b, b, d, e};
            memcpy(&m->index[i], quad, sizeof quad);
            i += 6;
        }
    }
    return true;
}

static void base64(FILE *out, const unsigned char *bytes, size_t size)
{
    static const char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (size_t i = 0; i < size; i += 3) {
        uint32_t word = (uint32_t)bytes[i] << 16;
        word |= i + 1 < size ? (uint32_t)bytes[i + 1] << 8 : 0;
        word |= i + 2 < size ? bytes[i + 2] : 0;
        fputc(alphabet[(word >> 18) & 63], out);
        fputc(alphabet[(word >> 12) & 63], out);
        fputc(i + 1 < size ? alphabet[(word >> 6) & 63] : '=', out);
        fputc(i + 2 < size ? alphabet[word & 63] : '=', out);
    }
}

/* The mesh's one buffer: positions, normals, tangents, uvs, indices, back to back. */
static void write_buffer(FILE *out, const mesh *m)
{
    size_t v = (size_t)m->vertex_count;
    size_t sizes[5] = {v * 12, v * 12, v * 16, v * 8, (size_t)m->index_count * 4};
    const void *parts[5] = {m->position, m->normal, m->tangent, m->uv, m->index};
    size_t total = 0;
    for (int p = 0; p < 5; p++) {
        total += sizes[p];
    }
    unsigned char *bytes = malloc(total);
    size_t at = 0;
    for (int p = 0; bytes && p < 5; p++) {
        memcpy(bytes + at, parts[p], sizes[p]);
        at += sizes[p];
    }
    fprintf(out, "{\"byteLength\": %zu, \"uri\": \"data:application/octet-stream;base64,", total);
    if (bytes) {
        base64(out, bytes, total);
    }
    fprintf(out, "\"}");
    free(bytes);
}

static void bounds(const mesh *m, float lo[3], float hi[3])
{
    for (int a = 0; a < 3; a++) {
        lo[a] = 1e30f;
        hi[a] = -1e30f;
    }
    for (int v = 0; v < m->vertex_count; v++) {
        for (int a = 0; a < 3; a++) {
            lo[a] = fminf(lo[a], m->position[3 * v + a]);
            hi[a] = fmaxf(hi[a], m->position[3 * v + a]);
        }
    }
}

/* Buffer views and accessors of mesh i (five of each, numbered from 5 i). */
static void write_views(FILE *out, int i, const mesh *m, bool views)
{
    size_t v = (size_t)m->vertex_count, offset = 0;
    size_t sizes[5] = {v * 12, v * 12, v * 16, v * 8, (size_t)m->index_count * 4};
    static const char *const types[5] = {"VEC3", "VEC3", "VEC4", "VEC2", "SCALAR"};
    for (int p = 0; p < 5; p++) {
        fprintf(out, "%s", i + p == 0 ? "" : ", ");
        if (views) {
            fprintf(out, "{\"buffer\": %d, \"byteOffset\": %zu, \"byteLength\": %zu%s}", i / 5, offset,
                    sizes[p], p == 4 ? ", \"target\": 34963" : ", \"target\": 34962");
        } else if (p == 0) {
            float lo[3], hi[3];
            bounds(m, lo, hi);
            fprintf(out, "{\"bufferView\": %d, \"componentType\": 5126, \"count\": %zu, \"type\": \"VEC3\", "
                    "\"min\": [%g, %g, %g], \"max\": [%g, %g, %g]}", i + p, v, lo[0], lo[1], lo[2], hi[0],
                    hi[1], hi[2]);
        } else {
            fprintf(out, "{\"bufferView\": %d, \"componentType\": %d, \"count\": %zu, \"type\": \"%s\"}", i + p,
                    p == 4 ? 5125 : 5126, p == 4 ? (size_t)m->index_count : v, types[p]);
        }
        offset += sizes[p];
    }
}

static void write_nodes(FILE *out, const ls_scene *s)
{
    fprintf(out, "\"nodes\": [");
    for (int i = 0; i < s->object_count; i++) {
        const ls_object *o = &s->objects[i];
        bool scaled = o->scale[0] != 0.0f || o->scale[1] != 0.0f || o->scale[2] != 0.0f;
        bool rotated = o->rotation[0] != 0.0f || o->rotation[1] != 0.0f || o->rotation[2] != 0.0f ||
                       o->rotation[3] != 0.0f;
        fprintf(out, "%s{\"mesh\": %d, \"translation\": [%g, %g, %g]", i ? ", " : "", i, o->translation[0],
                o->translation[1], o->translation[2]);
        if (scaled) {
            fprintf(out, ", \"scale\": [%g, %g, %g]", o->scale[0], o->scale[1], o->scale[2]);
        }
        if (rotated) {
            fprintf(out, ", \"rotation\": [%g, %g, %g, %g]", o->rotation[0], o->rotation[1], o->rotation[2],
                    o->rotation[3]);
        }
        fprintf(out, "}");
    }
    if (s->camera) {
        fprintf(out, "%s{\"camera\": 0, \"translation\": [%g, %g, %g]}", s->object_count ? ", " : "",
                s->camera_position[0], s->camera_position[1], s->camera_position[2]);
    }
    fprintf(out, "], \"scenes\": [{\"nodes\": [");
    for (int i = 0; i < s->object_count + (s->camera ? 1 : 0); i++) {
        fprintf(out, "%s%d", i ? ", " : "", i);
    }
    fprintf(out, "]}], \"scene\": 0");
    if (s->camera) {
        fprintf(out, ", \"cameras\": [{\"type\": \"perspective\", \"perspective\": {\"yfov\": %g, \"znear\": 0.05, "
                "\"zfar\": 100}}]", s->camera_yfov);
    }
}

static void write_json(FILE *out, const ls_scene *s, const mesh *meshes)
{
    fprintf(out, "{\"asset\": {\"version\": \"2.0\"}, \"extensionsUsed\": [%s]",
            s->extensions_used ? s->extensions_used : "");
    if (s->extensions_required) {
        fprintf(out, ", \"extensionsRequired\": [%s]", s->extensions_required);
    }
    fprintf(out, ", \"buffers\": [");
    for (int i = 0; i < s->object_count; i++) {
        fprintf(out, "%s", i ? ", " : "");
        write_buffer(out, &meshes[i]);
    }
    fprintf(out, "], \"bufferViews\": [");
    for (int i = 0; i < s->object_count; i++) {
        write_views(out, 5 * i, &meshes[i], true);
    }
    fprintf(out, "], \"accessors\": [");
    for (int i = 0; i < s->object_count; i++) {
        write_views(out, 5 * i, &meshes[i], false);
    }
    fprintf(out, "], \"meshes\": [");
    for (int i = 0; i < s->object_count; i++) {
        int a = 5 * i;
        fprintf(out, "%s{\"primitives\": [{\"attributes\": {\"POSITION\": %d, \"NORMAL\": %d, \"TANGENT\": %d, "
                "\"TEXCOORD_0\": %d}, \"indices\": %d, \"material\": %d}]}", i ? ", " : "", a, a + 1, a + 2,
                a + 3, a + 4, i);
    }
    fprintf(out, "], \"materials\": [");
    for (int i = 0; i < s->object_count; i++) {
        fprintf(out, "%s%s", i ? ", " : "", s->objects[i].material);
    }
    fprintf(out, "], ");
    write_nodes(out, s);
    fprintf(out, "%s}\n", s->images_and_textures ? s->images_and_textures : "");
}

bool ls_write_gltf(const char *path, const ls_scene *s)
{
    mesh *meshes = calloc((size_t)s->object_count + 1, sizeof *meshes);
    bool ok = meshes != NULL;
    for (int i = 0; ok && i < s->object_count; i++) {
        ok = s->objects[i].shape == LS_QUAD ? make_quad(&meshes[i]) : make_sphere(&meshes[i]);
    }
    FILE *out = ok ? fopen(path, "w") : NULL;
    if (out) {
        write_json(out, s, meshes);
        ok = fclose(out) == 0;
    } else {
        ok = false;
    }
    if (!ok) {
        fprintf(stderr, "cannot write %s\n", path);
    }
    for (int i = 0; meshes && i < s->object_count; i++) {
        mesh_free(&meshes[i]);
    }
    free(meshes);
    return ok;
}

/* A 1x1 RGB PNG: signature, IHDR, one stored (uncompressed) deflate block, IEND, with CRCs. */
static uint32_t crc32_of(const unsigned char *bytes, size_t size, uint32_t crc)
{
    crc = ~crc;
    for (size_t i = 0; i < size; i++) {
        crc ^= bytes[i];
        for (int k = 0; k < 8; k++) {
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
        }
    }
    return ~crc;
}

static uint32_t adler32_of(const unsigned char *bytes, size_t size)
{
    uint32_t a = 1, b = 0;
    for (size_t i = 0; i < size; i++) {
        a = (a + bytes[i]) % 65521u;
        b = (b + a) % 65521u;
    }
    return (b << 16) | a;
}

static size_t put32(unsigned char *at, uint32_t v)
{
    at[0] = (unsigned char)(v >> 24);
    at[1] = (unsigned char)(v >> 16);
    at[2] = (unsigned char)(v >> 8);
    at[3] = (unsigned char)v;
    return 4;
}

static size_t chunk(unsigned char *at, const char *type, const unsigned char *data, uint32_t size)
{
    size_t n = put32(at, size);
    memcpy(at + n, type, 4);
    if (size) {
        memcpy(at + n + 4, data, size);
    }
    n += 4 + size;
    return n + put32(at + n, crc32_of(at + 4, size + 4, 0));
}

const char *ls_png_uri(unsigned char r, unsigned char g, unsigned char b)
{
    static char uri[256];
    unsigned char png[128], *at = png;
    static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    memcpy(at, signature, 8);
    at += 8;
    unsigned char header[13] = {0, 0, 0, 1, 0, 0, 0, 1, 8, 2, 0, 0, 0};
    at += chunk(at, "IHDR", header, 13);
    unsigned char row[4] = {0, r, g, b};
    unsigned char deflate[2 + 5 + 4 + 4] = {0x78, 0x01, 1, 4, 0, 0xfb, 0xff};
    memcpy(deflate + 7, row, 4);
    put32(deflate + 11, adler32_of(row, 4));
    at += chunk(at, "IDAT", deflate, sizeof deflate);
    at += chunk(at, "IEND", NULL, 0);
    FILE *memory = fmemopen(uri, sizeof uri, "w");
    if (memory) {
        fprintf(memory, "data:image/png;base64,");
        base64(memory, png, (size_t)(at - png));
        fclose(memory);
    }
    return uri;
}
