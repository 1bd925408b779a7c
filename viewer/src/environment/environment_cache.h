/* Internal: the on-disk cache of prefiltered environments. One file per entry,
 * `<dir>/<32 hex digits of the key>.bvenv`: a header (magic, format and prefilter versions, the
 * key, the chains' shapes, the source's size, the payload's size and 128-bit checksum) and the
 * payload (the irradiance SH, then every GGX level, then every sheen level, as uploaded).
 * Entries are written whole or not at all (a temporary renamed over the name); an entry that
 * does not match or check out is reported and never used. */
#ifndef BV_ENVIRONMENT_CACHE_H
#define BV_ENVIRONMENT_CACHE_H

#include "content_hash.h"
#include "environment_data.h"

#include "util/log.h"

#include <stdbool.h>

/* The folder to use: `requested` if not NULL, else $BUMPVIEW_CACHE, else
 * $XDG_CACHE_HOME/bumpview, else $HOME/.cache/bumpview. False when caching is off ("" or no
 * folder can be named). */
bool bvi_environment_cache_dir(const char *requested, char *out, size_t size);

/* The key of a file's bytes under this build's prefilter and these settings. */
bvi_hash128 bvi_environment_cache_key(const void *bytes, size_t size, int specular_edge);

typedef enum bvi_cache_status {
    BVI_CACHE_HIT = 0,
    BVI_CACHE_MISS, /* no entry */
    BVI_CACHE_BAD,  /* an entry that cannot be used (reported to `sink` as a warning) */
} bvi_cache_status;

/* On a hit, fills environment->specular, ->sheen (allocated here), ->sh and the source's size
 * in ->stats. */
bvi_cache_status bvi_environment_cache_read(const char *dir, bvi_hash128 key, int specular_edge,
                                            const bvi_log_sink *sink, bv_environment *environment);
bv_result bvi_environment_cache_write(const char *dir, bvi_hash128 key,
                                      const bv_environment *environment);

#endif
