#define _DEFAULT_SOURCE /* MAP_ANONYMOUS and MADV_HUGEPAGE */
#include "large_alloc.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <sys/mman.h>

/* Below this, malloc's own pools are cheaper than a mapping of our own. */
#define BVI_LARGE_THRESHOLD ((size_t)1 << 20)

/* Every block starts with its header, so that the free needs no size from the caller; 64 bytes
 * keep the data aligned to a cache line. */
typedef struct bvi_large_header {
    size_t mapped_bytes; /* 0: the block came from malloc */
    unsigned char padding[64 - sizeof(size_t)];
} bvi_large_header;

/* Freed mappings kept for the next allocation of about their size: a fresh mapping pays its
 * page faults and the kernel's zeroing again even for memory just returned, and a render frees
 * and asks again for blocks of the same few sizes texture after texture. Few and small enough
 * to be about one texture's working set, so that keeping them adds little to the peak; the
 * oldest go first. */
#define CACHE_SLOTS 6
#define CACHE_MAX_BYTES ((size_t)40 << 20)
static pthread_mutex_t cache_lock = PTHREAD_MUTEX_INITIALIZER;
static bvi_large_header *cache[CACHE_SLOTS]; /* oldest first, the used ones at the front */
static int cache_count;
static size_t cache_bytes;

static bvi_large_header *remove_cached(int i)
{
    bvi_large_header *header = cache[i];
    cache_bytes -= header->mapped_bytes;
    for (int j = i + 1; j < cache_count; j++) {
        cache[j - 1] = cache[j];
    }
    cache_count--;
    return header;
}

/* A cached block of at least `total` bytes and not over twice that (a small request does not
 * pin a big block), the smallest such; NULL if none. */
static bvi_large_header *take_cached(size_t total)
{
    pthread_mutex_lock(&cache_lock);
    int best = -1;
    for (int i = 0; i < cache_count; i++) {
        size_t mapped = cache[i]->mapped_bytes;
        if (mapped >= total && mapped / 2 <= total &&
            (best < 0 || mapped < cache[best]->mapped_bytes)) {
            best = i;
        }
    }
    bvi_large_header *header = best >= 0 ? remove_cached(best) : NULL;
    pthread_mutex_unlock(&cache_lock);
    return header;
}

/* Keeps `header`, returning the oldest blocks to the system to make room. */
static void put_cached(bvi_large_header *header)
{
    bvi_large_header *evicted[CACHE_SLOTS];
    int evicted_count = 0;
    bool kept = header->mapped_bytes <= CACHE_MAX_BYTES;
    pthread_mutex_lock(&cache_lock);
    while (kept && cache_count > 0 &&
           (cache_count == CACHE_SLOTS || cache_bytes + header->mapped_bytes > CACHE_MAX_BYTES)) {
        evicted[evicted_count++] = remove_cached(0);
    }
    if (kept) {
        cache[cache_count++] = header;
        cache_bytes += header->mapped_bytes;
    }
    pthread_mutex_unlock(&cache_lock);
    for (int i = 0; i < evicted_count; i++) {
        munmap(evicted[i], evicted[i]->mapped_bytes);
    }
    if (!kept) {
        munmap(header, header->mapped_bytes);
    }
}

void bvi_large_trim(void)
{
    pthread_mutex_lock(&cache_lock);
    while (cache_count > 0) {
        bvi_large_header *header = remove_cached(cache_count - 1);
        munmap(header, header->mapped_bytes);
    }
    pthread_mutex_unlock(&cache_lock);
}

void *bvi_large_alloc(size_t size)
{
    if (size > SIZE_MAX - sizeof(bvi_large_header)) {
        return NULL;
    }
    size_t total = size + sizeof(bvi_large_header);
    bvi_large_header *header;
    if (total < BVI_LARGE_THRESHOLD) {
        header = malloc(total);
        if (!header) {
            return NULL;
        }
        header->mapped_bytes = 0;
    } else if ((header = take_cached(total)) != NULL) {
        return header + 1;
    } else {
        void *mapped = mmap(NULL, total, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (mapped == MAP_FAILED) {
            return NULL;
        }
#ifdef MADV_HUGEPAGE
        /* Advice only: where huge pages are off or none are free, the kernel uses small ones. */
        (void)madvise(mapped, total, MADV_HUGEPAGE);
#endif
        header = mapped;
        header->mapped_bytes = total;
    }
    return header + 1;
}

void bvi_large_free(void *block)
{
    if (!block) {
        return;
    }
    bvi_large_header *header = (bvi_large_header *)block - 1;
    if (header->mapped_bytes) {
        put_cached(header);
    } else {
        free(header);
    }
}
