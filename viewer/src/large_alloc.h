/* Internal: allocations of many megabytes (decoded images, big mesh arrays).
 * On the machines this project runs on (virtual machines that hand the host back freed pages),
 * touching fresh memory costs about 5 ms per MiB in 4 KiB pages and under 0.1 ms per MiB in
 * transparent huge pages (tests/bench/page_bench.c measures both), so big blocks are mapped on
 * their own and advised as huge pages. Small requests fall through to malloc. */
#ifndef BV_LARGE_ALLOC_H
#define BV_LARGE_ALLOC_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Uninitialised memory of `size` bytes, aligned for any type, or NULL. */
void *bvi_large_alloc(size_t size);
/* Frees what bvi_large_alloc returned (NULL is ignored). */
void bvi_large_free(void *block);

#ifdef __cplusplus
}
#endif

#endif
