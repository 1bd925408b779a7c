#include "parallel.h"

#include <pthread.h>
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
