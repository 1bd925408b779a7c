#include "environment_cache.h"

#include "cube_map.h"
#include "prefilter.h"

#include "util/error.h"
#include "util/output_file.h"

#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define FORMAT_VERSION 1u
static const char magic[8] = {'b', 'v', 'e', 'n', 'v', '\r', '\n', 0x1a};

/* Native byte order: entries are made and read on the same kind of machine. */
typedef struct entry_header {
    char magic[8];
    uint32_t format_version, prefilter_version;
    uint64_t key_a, key_b;
    int32_t specular_edge, specular_levels, sheen_edge, sheen_levels;
    int32_t source_width, source_height;
    uint64_t payload_size;
    uint64_t check_a, check_b;
} entry_header;

bool bvi_environment_cache_dir(const char *requested, char *out, size_t size)
{
    const char *env;
    int n;
    if (requested) {
        n = snprintf(out, size, "%s", requested);
    } else if ((env = getenv("BUMPVIEW_CACHE")) != NULL) {
        n = snprintf(out, size, "%s", env);
    } else if ((env = getenv("XDG_CACHE_HOME")) != NULL && env[0]) {
        n = snprintf(out, size, "%s/bumpview", env);
    } else if ((env = getenv("HOME")) != NULL && env[0]) {
        n = snprintf(out, size, "%s/.cache/bumpview", env);
    } else {
        return false;
    }
    return n > 0 && (size_t)n < size;
}

bvi_hash128 bvi_environment_cache_key(const void *bytes, size_t size, int specular_edge)
{
    bvi_hasher hasher;
    bvi_hasher_begin(&hasher, 0x62756d7076696577ull);
    bvi_hasher_add(&hasher, bytes, size);
    uint32_t settings[3] = {FORMAT_VERSION, BVI_PREFILTER_VERSION, (uint32_t)specular_edge};
    bvi_hasher_add(&hasher, settings, sizeof settings);
    return bvi_hasher_end(&hasher);
}

static void entry_path(const char *dir, bvi_hash128 key, char *out, size_t size)
{
    snprintf(out, size, "%s/%016" PRIx64 "%016" PRIx64 ".bvenv", dir, key.a, key.b);
}

static size_t payload_size(const bv_environment *e)
{
    return sizeof e->sh + bvi_cube_chain_bytes(&e->specular) + bvi_cube_chain_bytes(&e->sheen);
}

/* The payload's pieces in order, for writing, reading and checking alike. */
static int payload_pieces(bv_environment *e, void **piece, size_t *bytes)
{
    int n = 0;
    piece[n] = e->sh;
    bytes[n++] = sizeof e->sh;
    for (int i = 0; i < e->specular.levels; i++) {
        piece[n] = e->specular.level[i];
        bytes[n++] = bvi_cube_level_bytes(e->specular.edge, i);
    }
    for (int i = 0; i < e->sheen.levels; i++) {
        piece[n] = e->sheen.level[i];
        bytes[n++] = bvi_cube_level_bytes(e->sheen.edge, i);
    }
    return n;
}

static bvi_hash128 payload_check(void **piece, const size_t *bytes, int count)
{
    bvi_hasher hasher;
    bvi_hasher_begin(&hasher, 0x636865636b73756dull);
    for (int i = 0; i < count; i++) {
        bvi_hasher_add(&hasher, piece[i], bytes[i]);
    }
    return bvi_hasher_end(&hasher);
}

/* Every missing folder of `dir`, as mkdir -p. */
static bv_result make_dirs(const char *dir)
{
    char path[4096];
    int n = snprintf(path, sizeof path, "%s", dir);
    if (n <= 0 || (size_t)n >= sizeof path) {
        return bvi_fail(BV_ERROR_IO, "%s: cache folder name too long", dir);
    }
    for (char *p = path + 1; ; p++) {
        if (*p == '/' || *p == '\0') {
            char kept = *p;
            *p = '\0';
            if (mkdir(path, 0777) != 0 && errno != EEXIST) {
                return bvi_fail(BV_ERROR_IO, "%s: cannot make the cache folder: %s", path, strerror(errno));
            }
            *p = kept;
            if (kept == '\0') {
                break;
            }
        }
    }
    return BV_SUCCESS;
}

static void header_of(const bv_environment *e, bvi_hash128 key, bvi_hash128 check, entry_header *h)
{
    memset(h, 0, sizeof *h);
    memcpy(h->magic, magic, sizeof magic);
    h->format_version = FORMAT_VERSION;
    h->prefilter_version = BVI_PREFILTER_VERSION;
    h->key_a = key.a;
    h->key_b = key.b;
    h->specular_edge = e->specular.edge;
    h->specular_levels = e->specular.levels;
    h->sheen_edge = e->sheen.edge;
    h->sheen_levels = e->sheen.levels;
    h->source_width = e->stats.source_width;
    h->source_height = e->stats.source_height;
    h->payload_size = payload_size(e);
    h->check_a = check.a;
    h->check_b = check.b;
}

bv_result bvi_environment_cache_write(const char *dir, bvi_hash128 key, const bv_environment *environment)
{
    bv_result result = make_dirs(dir);
    if (result != BV_SUCCESS) {
        return result;
    }
    char path[4200], temp[4300];
    entry_path(dir, key, path, sizeof path);
    if ((result = bvi_output_begin(path, temp, sizeof temp)) != BV_SUCCESS) {
        return result;
    }
    void *piece[2 * BVI_ENVIRONMENT_MAX_LEVELS + 1];
    size_t bytes[2 * BVI_ENVIRONMENT_MAX_LEVELS + 1];
    int count = payload_pieces((bv_environment *)environment, piece, bytes);
    entry_header header;
    header_of(environment, key, payload_check(piece, bytes, count), &header);
    FILE *file = fopen(temp, "wb");
    bool ok = file && fwrite(&header, sizeof header, 1, file) == 1;
    for (int i = 0; ok && i < count; i++) {
        ok = fwrite(piece[i], bytes[i], 1, file) == 1;
    }
    int error = errno;
    ok = file && fclose(file) == 0 && ok;
    if (!ok) {
        bvi_output_discard(temp);
        return bvi_fail(BV_ERROR_IO, "%s: cannot write the cache entry: %s", path, strerror(error));
    }
    return bvi_output_commit(temp, path);
}

/* The header as this build would write it for `key` and `specular_edge`. */
static const char *header_problem(const entry_header *h, bvi_hash128 key, int specular_edge)
{
    int specular_levels, sheen_edge, sheen_levels;
    bvi_prefilter_shape(specular_edge, &specular_levels, &sheen_edge, &sheen_levels);
    if (memcmp(h->magic, magic, sizeof magic) != 0) {
        return "not a bumpview environment cache entry";
    }
    if (h->format_version != FORMAT_VERSION || h->prefilter_version != BVI_PREFILTER_VERSION) {
        return "made by another version";
    }
    if (h->key_a != key.a || h->key_b != key.b || h->specular_edge != specular_edge ||
        h->specular_levels != specular_levels || h->sheen_edge != sheen_edge ||
        h->sheen_levels != sheen_levels || h->source_width < 1 || h->source_height < 1) {
        return "its header does not match its name";
    }
    return NULL;
}

static const char *read_payload(FILE *file, const entry_header *h, bv_environment *e)
{
    if (bvi_cube_chain_alloc(h->specular_edge, h->specular_levels, &e->specular) != BV_SUCCESS ||
        bvi_cube_chain_alloc(h->sheen_edge, h->sheen_levels, &e->sheen) != BV_SUCCESS) {
        return "out of memory";
    }
    if (h->payload_size != payload_size(e)) {
        return "its payload size does not match its header";
    }
    void *piece[2 * BVI_ENVIRONMENT_MAX_LEVELS + 1];
    size_t bytes[2 * BVI_ENVIRONMENT_MAX_LEVELS + 1];
    int count = payload_pieces(e, piece, bytes);
    for (int i = 0; i < count; i++) {
        if (fread(piece[i], bytes[i], 1, file) != 1) {
            return "it is truncated";
        }
    }
    bvi_hash128 check = payload_check(piece, bytes, count);
    if (check.a != h->check_a || check.b != h->check_b || fgetc(file) != EOF) {
        return "its checksum does not match (corrupted)";
    }
    return NULL;
}

bvi_cache_status bvi_environment_cache_read(const char *dir, bvi_hash128 key, int specular_edge,
                                            const bvi_log_sink *sink, bv_environment *environment)
{
    char path[4200];
    entry_path(dir, key, path, sizeof path);
    FILE *file = fopen(path, "rb");
    if (!file) {
        return BVI_CACHE_MISS;
    }
    entry_header header;
    const char *problem = fread(&header, sizeof header, 1, file) == 1
                              ? header_problem(&header, key, specular_edge)
                              : "it is truncated";
    if (!problem) {
        problem = read_payload(file, &header, environment);
    }
    fclose(file);
    if (problem) {
        bvi_cube_chain_free(&environment->specular);
        bvi_cube_chain_free(&environment->sheen);
        environment->specular.levels = environment->sheen.levels = 0;
        bvi_log(sink, BV_LOG_WARNING, "%s: cache entry not used, prefiltering again: %s", path, problem);
        return BVI_CACHE_BAD;
    }
    environment->stats.source_width = header.source_width;
    environment->stats.source_height = header.source_height;
    return BVI_CACHE_HIT;
}
