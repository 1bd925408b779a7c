/* Internal: wall-clock milliseconds for the timings the API reports (bv_now_ms, clock.c, is the
 * same clock for callers); inline, since hot paths read it per draw. */
#ifndef BV_CLOCK_H
#define BV_CLOCK_H

#include <time.h>

static inline double bvi_now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

#endif
