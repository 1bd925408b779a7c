/* What every benchmark here needs: a wall clock in milliseconds and a comparison for sorting
 * samples to take their median. */
#ifndef BV_BENCH_UTIL_H
#define BV_BENCH_UTIL_H

#include <time.h>

static inline double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

static inline int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

#endif
