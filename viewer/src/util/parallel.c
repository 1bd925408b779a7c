#include "parallel.h"

#include <pthread.h>
#include <stdatomic.h>
#include <unistd.h>

#define MAX_THREADS BVI_PARALLEL_MAX_THREADS

typedef struct slice {
    uint32_t begin, end;
    int worker;
    bvi_range_fn body;
    void *user;
} slice;

static void *run_slice(void *argument)
{
    const slice *s = argument;
    s->body(s->begin, s->end, s->worker, s->user);
    return NULL;
}

int bvi_core_count(void)
{
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    return cores < 1 ? 1 : cores > MAX_THREADS ? MAX_THREADS : (int)cores;
}

int bvi_thread_count(int threads)
{
    return threads > 0 ? (threads > MAX_THREADS ? MAX_THREADS : threads) : bvi_core_count();
}

bool bvi_parallel_for(uint32_t count, int threads, bvi_range_fn body, void *user)
{
    int n = bvi_thread_count(threads);
    if ((uint32_t)n > count) {
        n = count ? (int)count : 1;
    }
    slice slices[MAX_THREADS];
    pthread_t ids[MAX_THREADS];
    bool started[MAX_THREADS] = {false};
    bool all_started = true;
    for (int i = 0; i < n; i++) {
        slices[i] = (slice){(uint32_t)((uint64_t)count * i / n), (uint32_t)((uint64_t)count * (i + 1) / n), i, body, user};
    }
    for (int i = 1; i < n; i++) {
        started[i] = pthread_create(&ids[i], NULL, run_slice, &slices[i]) == 0;
        all_started = all_started && started[i];
    }
    run_slice(&slices[0]);
    for (int i = 1; i < n; i++) {
        if (started[i]) {
            pthread_join(ids[i], NULL);
        } else {
            run_slice(&slices[i]);
        }
    }
    return all_started;
}

/* Each thread starts on its own contiguous share of the chunks, in order, so that the threads
 * work far apart (no cache line written by two at once, where neighbouring chunks share some);
 * a thread done with its share takes the next chunks of the others' shares. A chunk is taken
 * by one atomic add on its share's counter: one per chunk, none inside the body. */
typedef struct share {
    _Alignas(64) atomic_uint_fast64_t next; /* the next chunk of this share; a line of its own */
    uint64_t end;
} share;

typedef struct chunked {
    share shares[MAX_THREADS];
    int count_of_shares;
    uint32_t count, chunk;
    bvi_range_fn body;
    void *user;
} chunked;

/* Takes chunks of share `from` until none is left. */
static void run_share(chunked *c, int from, int worker)
{
    share *s = &c->shares[from];
    for (;;) {
        uint64_t taken = atomic_fetch_add_explicit(&s->next, 1, memory_order_relaxed);
        if (taken >= s->end) {
            return;
        }
        uint64_t first = taken * c->chunk, last = first + c->chunk;
        c->body((uint32_t)first, (uint32_t)(last < c->count ? last : c->count), worker, c->user);
    }
}

static void run_chunks(uint32_t begin, uint32_t end, int worker, void *user)
{
    (void)begin, (void)end;
    chunked *c = user;
    for (int k = 0; k < c->count_of_shares; k++) {
        run_share(c, (worker + k) % c->count_of_shares, worker);
    }
}

bool bvi_parallel_chunks(uint32_t count, uint32_t chunk, int threads, bvi_range_fn body, void *user)
{
    chunked whole = {.count = count, .chunk = chunk ? chunk : 1, .body = body, .user = user}, *c = &whole;
    uint64_t chunks = ((uint64_t)count + c->chunk - 1) / c->chunk;
    int n = bvi_thread_count(threads);
    n = (uint64_t)n > chunks ? (chunks ? (int)chunks : 1) : n;
    c->count_of_shares = n;
    for (int i = 0; i < n; i++) {
        atomic_init(&c->shares[i].next, chunks * (uint64_t)i / (uint64_t)n);
        c->shares[i].end = chunks * (uint64_t)(i + 1) / (uint64_t)n;
    }
    return bvi_parallel_for((uint32_t)n, n, run_chunks, c);
}
