/* The cost of an environment file (issue 15): its first load (read and decode, prefilter, cache
 * write) against a load the cache serves, medians of 5 runs each, phase by phase, and their
 * ratio. Prints figures, checks nothing. Usage: environment_bench FILE.hdr [SPECULAR_SIZE] */
#include "bumpview.h"

#include "bench_util.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define RUNS 5

typedef struct figures {
    double total, read, prefilter, cache;
} figures;

static double median(double *v)
{
    qsort(v, RUNS, sizeof *v, compare_doubles);
    return v[RUNS / 2];
}

/* One load; `fresh` empties the cache first, so that the load prefilters and writes it. */
static int run(const char *path, const char *cache, int size, bool fresh, figures *out)
{
    if (fresh) {
        char command[4200];
        snprintf(command, sizeof command, "rm -rf '%s'", cache);
        if (system(command) != 0) {
            return 1;
        }
    }
    bv_environment_desc desc = {.path = path, .cache_dir = cache, .specular_size = size};
    bv_environment *e = NULL;
    double start = now_ms();
    if (bv_environment_load(&desc, &e) != BV_SUCCESS) {
        fprintf(stderr, "%s\n", bv_last_error());
        return 1;
    }
    out->total = now_ms() - start;
    bv_environment_stats stats;
    bv_environment_get_stats(e, &stats);
    out->read = stats.read_ms;
    out->prefilter = stats.prefilter_ms;
    out->cache = stats.cache_ms;
    if (stats.from_cache == fresh) {
        fprintf(stderr, "%s: the %s load %s the cache\n", path, fresh ? "first" : "cached",
                fresh ? "was served by" : "missed");
        return 1;
    }
    bv_environment_destroy(e);
    return 0;
}

static figures medians(const char *path, const char *cache, int size, bool fresh)
{
    double total[RUNS], read[RUNS], prefilter[RUNS], cached[RUNS];
    for (int i = 0; i < RUNS; i++) {
        figures f;
        if (run(path, cache, size, fresh, &f) != 0) {
            exit(1);
        }
        total[i] = f.total, read[i] = f.read, prefilter[i] = f.prefilter, cached[i] = f.cache;
    }
    figures m = {median(total), median(read), median(prefilter), median(cached)};
    return m;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: environment_bench FILE.hdr [SPECULAR_SIZE]\n");
        return 2;
    }
    int size = argc > 2 ? atoi(argv[2]) : 0;
    char cache[256];
    snprintf(cache, sizeof cache, "/tmp/environment_bench_%d", (int)getpid());
    /* A first load outside the timing: the OpenImageIO module's one-time loading (about 0.5 s
     * the first time a process reads an image through it) is not the prefilter's cost. */
    figures warm;
    if (run(argv[1], cache, size, true, &warm) != 0) {
        return 1;
    }
    figures first = medians(argv[1], cache, size, true);
    figures again = medians(argv[1], cache, size, false);
    printf("%s, specular size %d, medians of %d:\n", argv[1], size ? size : 256, RUNS);
    printf("  first load   %8.1f ms (read %.1f, prefilter %.1f, cache write %.1f)\n", first.total,
           first.read, first.prefilter, first.cache);
    printf("  cached load  %8.1f ms (read %.1f, cache read %.1f)\n", again.total, again.read, again.cache);
    printf("  first / cached: %.0fx; prefilter share of the first load %.0f%%\n",
           first.total / again.total, 100.0 * first.prefilter / first.total);
    char command[4200];
    snprintf(command, sizeof command, "rm -rf '%s'", cache);
    return system(command) == 0 ? 0 : 1;
}
