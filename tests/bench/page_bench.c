/* What fresh memory costs on this machine: touching a new 64 MiB block in 4 KiB pages (a plain
 * anonymous mapping, what malloc returns for big blocks) against bvi_large_alloc's block advised
 * as transparent huge pages. The figures behind viewer/src/large_alloc.h. */
#define _DEFAULT_SOURCE
#include "bench_util.h"
#include "large_alloc.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/mman.h>
#include <time.h>

#define BLOCK_MIB 64
#define RUNS 7

static double touch_ms(volatile unsigned char *block, size_t size)
{
    double start = now_ms();
    for (size_t at = 0; at < size; at += 4096) {
        block[at] = 1;
    }
    return now_ms() - start;
}

int main(void)
{
    const size_t size = (size_t)BLOCK_MIB << 20;
    double small[RUNS], huge[RUNS];
    for (int run = 0; run < RUNS; run++) {
        unsigned char *plain = mmap(NULL, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        unsigned char *advised = bvi_large_alloc(size);
        if (plain == MAP_FAILED || !advised) {
            fprintf(stderr, "page_bench: out of memory\n");
            return 1;
        }
        small[run] = touch_ms(plain, size);
        huge[run] = touch_ms(advised, size);
        munmap(plain, size);
        bvi_large_free(advised);
    }
    qsort(small, RUNS, sizeof *small, compare_doubles);
    qsort(huge, RUNS, sizeof *huge, compare_doubles);
    double a = small[RUNS / 2], b = huge[RUNS / 2];
    printf("first touch of a fresh %d MiB block, median of %d runs\n", BLOCK_MIB, RUNS);
    printf("  4 KiB pages (plain mapping)      %8.1f ms  %6.3f ms/MiB\n", a, a / BLOCK_MIB);
    printf("  bvi_large_alloc (huge pages)     %8.1f ms  %6.3f ms/MiB  (%.1fx faster)\n", b,
           b / BLOCK_MIB, a / b);
    return 0;
}
