/* Internal: splitting a loop over both cores (or however many there are). */
#ifndef BV_PARALLEL_H
#define BV_PARALLEL_H

#include <stdbool.h>
#include <stdint.h>

/* Runs body(begin, end, worker, user) over [0, count) in up to `threads` contiguous slices, one
 * per thread (0: one per core), the calling thread taking the first. Returns false when a thread
 * could not be started (the work is then done on the calling thread, so it is never lost). */
#define BVI_PARALLEL_MAX_THREADS 16

typedef void (*bvi_range_fn)(uint32_t begin, uint32_t end, int worker, void *user);
bool bvi_parallel_for(uint32_t count, int threads, bvi_range_fn body, void *user);
/* The same loop in chunks of `chunk` (the last one shorter): each thread takes the chunks of its
 * own contiguous share in order, then those left in the others' shares, so that a thread slowed
 * by other work on its core does less of the loop instead of holding up the rest. body may run
 * several times on one worker, in no set order. */
bool bvi_parallel_chunks(uint32_t count, uint32_t chunk, int threads, bvi_range_fn body, void *user);
/* The number of threads bvi_parallel_for uses for threads = 0. */
int bvi_core_count(void);
/* The number of slices bvi_parallel_for makes of a loop at least that long for `threads`
 * (0: one per core), so that callers can keep one result per slice (worker < this). */
int bvi_thread_count(int threads);

#endif
