/* bv_environment_load: the neutral studio (embedded), or a file served from the cache or read
 * and prefiltered (then cached). */
#include "bumpview.h"

#include "cube_map.h"
#include "embedded.h"
#include "environment_cache.h"
#include "prefilter.h"

#include "util/clock.h"
#include "util/error.h"
#include "util/log.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The decoders' default limit (bv_scene_desc.max_image_side). */
#define MAX_SIDE 16384u

const bvi_brdf_lut *bvi_brdf_lut_get(void)
{
    return &bvi_embedded_brdf_lut;
}

static bv_result copy_chain(int edge, int levels, const uint16_t *const *from, bvi_cube_chain *to)
{
    bv_result result = bvi_cube_chain_alloc(edge, levels, to);
    for (int i = 0; result == BV_SUCCESS && i < levels; i++) {
        memcpy(to->level[i], from[i], bvi_cube_level_bytes(edge, i));
    }
    return result;
}

static bv_result load_neutral(bv_environment *e)
{
    const bvi_embedded_environment *n = &bvi_embedded_neutral;
    bv_result result = copy_chain(n->specular_edge, n->specular_levels, n->specular, &e->specular);
    if (result == BV_SUCCESS) {
        result = copy_chain(n->sheen_edge, n->sheen_levels, n->sheen, &e->sheen);
    }
    memcpy(e->sh, n->sh, sizeof e->sh);
    return result;
}

/* The whole file, for its key (a missing or unreadable file is named here). */
static bv_result read_bytes(const char *path, unsigned char **out, size_t *size)
{
    FILE *file = fopen(path, "rb");
    if (!file) {
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read the environment: %s", path, strerror(errno));
    }
    unsigned char *bytes = NULL;
    size_t used = 0, capacity = 0;
    for (;;) {
        if (used == capacity) {
            capacity = capacity ? capacity * 2 : 1u << 20;
            unsigned char *grown = realloc(bytes, capacity);
            if (!grown) {
                free(bytes);
                fclose(file);
                return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", path);
            }
            bytes = grown;
        }
        size_t got = fread(bytes + used, 1, capacity - used, file);
        used += got;
        if (got == 0) {
            break;
        }
    }
    bool failed = ferror(file) != 0;
    fclose(file);
    if (failed || used == 0) {
        free(bytes);
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read the environment: %s", path,
                        failed ? "read error" : "the file is empty");
    }
    *out = bytes;
    *size = used;
    return BV_SUCCESS;
}

/* Read, prefiltered and (when a cache is on) written to the cache; a cache that cannot be
 * written is a warning, never a failure. */
static bv_result prefilter_file(const char *path, int edge, const char *cache, bvi_hash128 key,
                                const bvi_log_sink *sink, bv_environment *e)
{
    double start = bvi_now_ms();
    bvi_panorama panorama;
    bv_result result = bvi_panorama_read(path, MAX_SIDE, sink, &panorama);
    if (result != BV_SUCCESS) {
        return result;
    }
    e->stats.source_width = panorama.width;
    e->stats.source_height = panorama.height;
    double read = bvi_now_ms();
    e->stats.read_ms += read - start;
    result = bvi_environment_prefilter(&panorama, edge, e);
    bvi_panorama_free(&panorama);
    double filtered = bvi_now_ms();
    e->stats.prefilter_ms = filtered - read;
    if (result == BV_SUCCESS && cache &&
        bvi_environment_cache_write(cache, key, e) != BV_SUCCESS) {
        bvi_log(sink, BV_LOG_WARNING, "%s: the prefiltered environment is not cached: %s", path,
                bv_last_error());
    }
    e->stats.cache_ms += bvi_now_ms() - filtered;
    return result;
}

static bv_result load_file(const char *path, int edge, const char *cache_dir,
                           const bvi_log_sink *sink, bv_environment *e)
{
    double start = bvi_now_ms();
    unsigned char *bytes = NULL;
    size_t size = 0;
    bv_result result = read_bytes(path, &bytes, &size);
    if (result != BV_SUCCESS) {
        return result;
    }
    double read = bvi_now_ms();
    e->stats.read_ms = read - start;
    char dir[4096];
    bool cached = bvi_environment_cache_dir(cache_dir, dir, sizeof dir);
    bvi_hash128 key = bvi_environment_cache_key(bytes, size, edge);
    free(bytes);
    if (cached && bvi_environment_cache_read(dir, key, edge, sink, e) == BVI_CACHE_HIT) {
        e->stats.from_cache = true;
        e->stats.cache_ms = bvi_now_ms() - read;
        return BV_SUCCESS;
    }
    e->stats.cache_ms = bvi_now_ms() - read;
    return prefilter_file(path, edge, cached ? dir : NULL, key, sink, e);
}

static bv_result check_edge(int edge)
{
    if (edge < BVI_SPECULAR_EDGE_MIN || edge > BVI_SPECULAR_EDGE_MAX || (edge & (edge - 1)) != 0) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT,
                        "environment: specular size %d is not a power of two from %d to %d", edge,
                        BVI_SPECULAR_EDGE_MIN, BVI_SPECULAR_EDGE_MAX);
    }
    return BV_SUCCESS;
}

bv_result bv_environment_load(const bv_environment_desc *desc, bv_environment **out_environment)
{
    if (!out_environment) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_environment_load: no out_environment");
    }
    *out_environment = NULL;
    bv_environment_desc none = {0};
    desc = desc ? desc : &none;
    int edge = desc->specular_size ? desc->specular_size : 256;
    bv_result result = desc->path ? check_edge(edge) : BV_SUCCESS;
    if (result != BV_SUCCESS) {
        return result;
    }
    bv_environment *e = calloc(1, sizeof *e);
    const char *name = desc->path ? desc->path : "neutral";
    if (!e || !(e->name = malloc(strlen(name) + 1))) {
        free(e);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", name);
    }
    memcpy(e->name, name, strlen(name) + 1);
    bvi_log_sink sink = {desc->log, desc->log_user_data};
    result = desc->path ? load_file(desc->path, edge, desc->cache_dir, &sink, e) : load_neutral(e);
    if (result != BV_SUCCESS) {
        bv_environment_destroy(e);
        return result;
    }
    e->stats.bytes = bvi_cube_chain_bytes(&e->specular) + bvi_cube_chain_bytes(&e->sheen) + sizeof e->sh;
    *out_environment = e;
    return BV_SUCCESS;
}

void bv_environment_destroy(bv_environment *environment)
{
    if (!environment) {
        return;
    }
    bvi_cube_chain_free(&environment->specular);
    bvi_cube_chain_free(&environment->sheen);
    free(environment->name);
    free(environment);
}

bv_result bv_environment_get_stats(const bv_environment *environment, bv_environment_stats *out_stats)
{
    if (!environment || !out_stats) {
        return bvi_fail(BV_ERROR_INVALID_ARGUMENT, "bv_environment_get_stats: no environment");
    }
    *out_stats = environment->stats;
    return BV_SUCCESS;
}

