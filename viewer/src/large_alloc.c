#define _DEFAULT_SOURCE /* MAP_ANONYMOUS and MADV_HUGEPAGE */
#include "large_alloc.h"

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
        munmap(header, header->mapped_bytes);
    } else {
        free(header);
    }
}
