/* What every benchmark here needs: the wall clock in milliseconds and a comparison for sorting
 * samples to take their median. */
#ifndef BV_BENCH_UTIL_H
#define BV_BENCH_UTIL_H

#include "bumpview.h"

/* The clock the API's own times are measured with. */
static inline double now_ms(void)
{
    return bv_now_ms();
}

static inline int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

#endif
