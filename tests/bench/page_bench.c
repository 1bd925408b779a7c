/* What fresh memory costs on this machine: touching a new 64 MiB block in 4 KiB pages (a plain
 * anonymous mapping, what malloc returns for big blocks) against bvi_large_alloc's block advised
 * as transparent huge pages, and first the process's first 256 MiB. The figures behind
 * viewer/src/large_alloc.h. */
#define _DEFAULT_SOURCE
#include "bench_util.h"
#include "util/large_alloc.h"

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
    /* The process's first block: pages the machine may not have handed this guest lately, which
     * is what a short-lived command (a screenshot) mostly gets; the runs below map and free the
     * same size again and again, and get pages just returned. */
    unsigned char *first = bvi_large_alloc(4 * size);
    if (!first) {
        fprintf(stderr, "page_bench: out of memory\n");
        return 1;
    }
    double first_ms = touch_ms(first, 4 * size);
    bvi_large_free(first);
    bvi_large_trim();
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
    printf("the process's first %d MiB in huge pages   %8.1f ms  %6.3f ms/MiB\n", 4 * BLOCK_MIB,
           first_ms, first_ms / (4 * BLOCK_MIB));
    printf("first touch of a fresh %d MiB block, median of %d runs\n", BLOCK_MIB, RUNS);
    printf("  4 KiB pages (plain mapping)      %8.1f ms  %6.3f ms/MiB\n", a, a / BLOCK_MIB);
    printf("  bvi_large_alloc (huge pages)     %8.1f ms  %6.3f ms/MiB  (%.1fx faster)\n", b,
           b / BLOCK_MIB, a / b);
    return 0;
}
