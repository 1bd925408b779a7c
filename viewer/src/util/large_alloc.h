/* Internal: allocations of many megabytes (decoded images, big mesh arrays).
 * On the machines this project runs on (virtual machines that hand the host back freed pages),
 * touching fresh memory costs about 5 ms per MiB in 4 KiB pages and under 0.1 ms per MiB in
 * transparent huge pages (tests/bench/page_bench.c measures both), so big blocks are mapped on
 * their own and advised as huge pages, and freed ones are kept for the next request of about
 * their size until bvi_large_trim. Small requests fall through to malloc. */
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
/* Returns the kept blocks to the system: before the driver allocates a texture and after a
 * render, where blocks kept would count in the process's peak memory. */
void bvi_large_trim(void);

#ifdef __cplusplus
}
#endif

#endif
