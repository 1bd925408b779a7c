/* Benchmark of MikkTSpace generation (not a pass/fail test): a generated wavy grid with mirrored
 * UV islands of about 2 million triangles, on one thread and on all cores; the same grid with 10%
 * of its triangles collapsed into collinear slivers (no quadratic path: it should cost about the
 * same); medians over RUNS runs, triangles per second, the median time of each phase, peak memory.
 * With --dump FILE it also writes the de-indexed grid for tests/bench/tangent_oracle_time.cjs,
 * which times the reference on the same triangles.
 *
 * --hold (Linux) is for a machine shared with other work, run at real-time priority (chrt -f 10):
 * while one thread is timed, it is pinned to its core and every other core is held by a thread
 * spinning on a pause instruction, so that no other process runs there and takes memory
 * bandwidth from it (the all-core runs keep every core to themselves the same way); between
 * runs it sleeps 0.2 s, so that the kernel's real-time throttling (5% of each second left to
 * other processes) never falls inside a run. It also times one thread on each core: cores of a
 * virtual machine can differ in speed, and then two cores can at best reach
 * 1 / (1 / t0 + 1 / t1), which it prints beside the all-core time.
 * usage: tangent_bench [RUNS] [CELLS] [--dump FILE] [--hold] */
#if defined(__linux__)
#define _GNU_SOURCE /* pthread_setaffinity_np, sched_getcpu: for --hold */
#endif
#include "bench_util.h"
#include "meshes.h"
#include "tangents/mikk_tangents.h"
#include "util/parallel.h"

#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>
#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

static double median_of(double *values, int count)
{
    qsort(values, (size_t)count, sizeof values[0], compare_doubles);
    return values[count / 2];
}

/* ---- --hold: the other cores held while one thread is timed ---------------------------------- */

enum { HOLD_IDLE, HOLD_SPIN, HOLD_QUIT };

typedef struct holder {
    atomic_int state;
    int cpu;
#if defined(__linux__)
    pthread_t thread;
#endif
} holder;

static holder holders[BVI_PARALLEL_MAX_THREADS];
static int holder_count;
static bool holding; /* --hold given and set up */

static void pause_briefly(long nanoseconds)
{
    struct timespec t = {nanoseconds / 1000000000L, nanoseconds % 1000000000L};
    nanosleep(&t, NULL);
}

#if defined(__linux__)
static void pin_to(pthread_t thread, int cpu)
{
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    pthread_setaffinity_np(thread, sizeof set, &set);
}

static void *hold_core(void *argument)
{
    holder *h = argument;
    pin_to(pthread_self(), h->cpu);
    for (;;) {
        int state = atomic_load(&h->state);
        if (state == HOLD_QUIT) {
            return NULL;
        }
        if (state == HOLD_SPIN) {
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        } else {
            pause_briefly(200000);
        }
    }
}

static cpu_set_t all_cpus;
#endif

static void start_holding(void)
{
#if defined(__linux__)
    sched_getaffinity(0, sizeof all_cpus, &all_cpus);
    holder_count = bvi_core_count();
    for (int c = 0; c < holder_count; c++) {
        holders[c].cpu = c;
        atomic_init(&holders[c].state, HOLD_IDLE);
        if (pthread_create(&holders[c].thread, NULL, hold_core, &holders[c]) != 0) {
            fprintf(stderr, "tangent_bench: --hold: no thread for core %d\n", c);
            exit(1);
        }
    }
    holding = true;
#else
    fprintf(stderr, "tangent_bench: --hold works on Linux only; ignored\n");
#endif
}

static void stop_holding(void)
{
#if defined(__linux__)
    for (int c = 0; holding && c < holder_count; c++) {
        atomic_store(&holders[c].state, HOLD_QUIT);
        pthread_join(holders[c].thread, NULL);
    }
#endif
}

/* Before a run: on one thread (cpu >= 0), pins this thread to `cpu` and holds the others. */
static void begin_run(int cpu)
{
    if (!holding) {
        return;
    }
    pause_briefly(200000000L);
#if defined(__linux__)
    if (cpu >= 0) {
        pin_to(pthread_self(), cpu);
        for (int c = 0; c < holder_count; c++) {
            atomic_store(&holders[c].state, c == cpu ? HOLD_IDLE : HOLD_SPIN);
        }
        pause_briefly(1000000L); /* the holders are spinning */
    }
#else
    (void)cpu;
#endif
}

static void end_run(void)
{
#if defined(__linux__)
    if (!holding) {
        return;
    }
    for (int c = 0; c < holder_count; c++) {
        atomic_store(&holders[c].state, HOLD_IDLE);
    }
    pthread_setaffinity_np(pthread_self(), sizeof all_cpus, &all_cpus); /* threads inherit it */
#endif
}

/* The core a one-thread run is pinned to with --hold: the one this thread is on. */
static int current_cpu(void)
{
#if defined(__linux__)
    int cpu = sched_getcpu();
    return cpu >= 0 && cpu < holder_count ? cpu : 0;
#else
    return 0;
#endif
}

/* The median time of a whole generation, and in phase_ms the median of each phase (so the
 * phases need not add up to the whole exactly). On one thread with --hold, pinned to `cpu`. */
static double median_ms(const bvi_primitive *p, int threads, int cpu, int runs, float *out,
                        double phase_ms[BVI_MIKK_PHASE_COUNT])
{
    double times[64], phases[BVI_MIKK_PHASE_COUNT][64];
    bvi_mikk_input in = {p->positions, p->normals, p->uv0, p->vertex_count, p->indices, p->index_count, threads};
    for (int r = 0; r < runs; r++) {
        begin_run(threads == 1 ? cpu : -1);
        bvi_mikk_stats stats;
        double started = now_ms();
        if (bvi_mikktspace_corners(&in, out, NULL, &stats) != BV_SUCCESS) {
            fprintf(stderr, "tangent_bench: generation failed\n");
            exit(1);
        }
        times[r] = now_ms() - started;
        end_run();
        for (int phase = 0; phase < BVI_MIKK_PHASE_COUNT; phase++) {
            phases[phase][r] = stats.phase_ms[phase];
        }
    }
    for (int phase = 0; phase < BVI_MIKK_PHASE_COUNT; phase++) {
        phase_ms[phase] = median_of(phases[phase], runs);
    }
    return median_of(times, runs);
}

static void print_phases(const char *label, const double phase_ms[BVI_MIKK_PHASE_COUNT])
{
    printf("    %-21s", label);
    for (int phase = 0; phase < BVI_MIKK_PHASE_COUNT; phase++) {
        printf(" %s %.1f", bvi_mikk_phase_names[phase], phase_ms[phase]);
    }
    printf("\n");
}

static void add_slivers(bvi_primitive *p)
{
    for (uint32_t t = 0; t < p->index_count / 3; t += 10) {
        uint32_t *tri = &p->indices[3 * t];
        for (int k = 0; k < 3; k++) {
            p->positions[3 * tri[2] + k] = 0.5f * (p->positions[3 * tri[0] + k] + p->positions[3 * tri[1] + k]);
        }
    }
}

static void dump(const bvi_primitive *p, const char *path)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        perror(path);
        exit(1);
    }
    const float *arrays[] = {p->positions, p->normals, p->uv0};
    const int components[] = {3, 3, 2};
    for (int a = 0; a < 3; a++) {
        for (uint32_t k = 0; k < p->index_count; k++) {
            fwrite(&arrays[a][(size_t)p->indices[k] * components[a]], sizeof(float), (size_t)components[a], f);
        }
    }
    fclose(f);
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 5;
    int cells = argc > 2 ? atoi(argv[2]) : 1000;
    runs = runs < 1 ? 1 : runs > 64 ? 64 : runs;
    for (int i = 3; i < argc; i++) {
        if (strcmp(argv[i], "--hold") == 0) {
            start_holding();
        }
    }
    bvi_primitive clean, slivers;
    if (!mesh_mirrored_grid(&clean, cells) || !mesh_mirrored_grid(&slivers, cells)) {
        fprintf(stderr, "tangent_bench: out of memory\n");
        return 1;
    }
    add_slivers(&slivers);
    float *out = malloc((size_t)clean.index_count * 4 * sizeof(float));
    double triangles = clean.index_count / 3.0;
    double one_phases[BVI_MIKK_PHASE_COUNT], all_phases[BVI_MIKK_PHASE_COUNT],
        sliver_phases[BVI_MIKK_PHASE_COUNT];
    int home = current_cpu();
    double one = median_ms(&clean, 1, home, runs, out, one_phases);
    double all = median_ms(&clean, 0, -1, runs, out, all_phases);
    double sliver_one = median_ms(&slivers, 1, home, runs, out, sliver_phases);
    double by_core[BVI_PARALLEL_MAX_THREADS], scratch[BVI_MIKK_PHASE_COUNT], rate = 0;
    for (int c = 0; holding && c < holder_count; c++) {
        by_core[c] = median_ms(&clean, 1, c, runs, out, scratch);
        rate += 1 / by_core[c];
    }
    stop_holding();
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    printf("MikkTSpace on a %dx%d wavy grid with mirrored UV islands: %.0f triangles, median of %d runs\n",
           cells, cells, triangles, runs);
    printf("  1 thread          %8.1f ms  %6.2f M triangles/s\n", one, triangles / one / 1e3);
    printf("  all cores         %8.1f ms  %6.2f M triangles/s  (%.2fx one thread)\n", all,
           triangles / all / 1e3, one / all);
    printf("  10%% slivers, 1 thread %5.1f ms  (%.2fx the clean grid)\n", sliver_one, sliver_one / one);
    if (holding) {
        printf("  1 thread by core   ");
        for (int c = 0; c < holder_count; c++) {
            printf(" cpu%d %.1f ms", c, by_core[c]);
        }
        printf("; together at best %.1f ms: all cores reached %.0f%% of that (1 thread ran on cpu%d)\n",
               1 / rate, 100 / rate / all, home);
    }
    printf("  phases (median ms):\n");
    print_phases("1 thread", one_phases);
    print_phases("all cores", all_phases);
    print_phases("slivers, 1 thread", sliver_phases);
    printf("  peak memory (max RSS) %.0f MiB, of which the mesh and output %.0f MiB\n",
           usage.ru_maxrss / 1024.0,
           (clean.vertex_count * 32.0 * 2 + clean.index_count * 4.0 * 2 + clean.index_count * 16.0) / 1048576.0);
    for (int i = 3; i + 1 < argc; i++) {
        if (strcmp(argv[i], "--dump") == 0) {
            dump(&clean, argv[i + 1]);
        }
    }
    free(out);
    mesh_free(&clean);
    mesh_free(&slivers);
    return 0;
}
