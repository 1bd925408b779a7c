/* Benchmark of MikkTSpace generation (not a pass/fail test): a generated wavy grid with mirrored
 * UV islands of about 2 million triangles, on one thread and on all cores; the same grid with 10%
 * of its triangles collapsed into collinear slivers (no quadratic path: it should cost about the
 * same); medians over RUNS runs, triangles per second, the median time of each phase, peak memory. With --dump FILE it also
 * writes the de-indexed grid for tests/bench/tangent_oracle_time.cjs, which times the reference
 * on the same triangles.
 * usage: tangent_bench [RUNS] [CELLS] [--dump FILE] */
#include "meshes.h"
#include "mikk_tangents.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

static double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static int compare_doubles(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median_of(double *values, int count)
{
    qsort(values, (size_t)count, sizeof values[0], compare_doubles);
    return values[count / 2];
}

/* The median time of a whole generation, and in phase_ms the median of each phase (so the
 * phases need not add up to the whole exactly). */
static double median_ms(const bvi_primitive *p, int threads, int runs, float *out,
                        double phase_ms[BVI_MIKK_PHASE_COUNT])
{
    double times[64], phases[BVI_MIKK_PHASE_COUNT][64];
    bvi_mikk_input in = {p->positions, p->normals, p->uv0, p->vertex_count, p->indices, p->index_count, threads};
    for (int r = 0; r < runs; r++) {
        bvi_mikk_stats stats;
        double started = now_ms();
        if (bvi_mikktspace_corners(&in, out, NULL, &stats) != BV_SUCCESS) {
            fprintf(stderr, "tangent_bench: generation failed\n");
            exit(1);
        }
        times[r] = now_ms() - started;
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
    double one = median_ms(&clean, 1, runs, out, one_phases);
    double all = median_ms(&clean, 0, runs, out, all_phases);
    double sliver_one = median_ms(&slivers, 1, runs, out, sliver_phases);
    struct rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    printf("MikkTSpace on a %dx%d wavy grid with mirrored UV islands: %.0f triangles, median of %d runs\n",
           cells, cells, triangles, runs);
    printf("  1 thread          %8.1f ms  %6.2f M triangles/s\n", one, triangles / one / 1e3);
    printf("  all cores         %8.1f ms  %6.2f M triangles/s  (%.2fx one thread)\n", all,
           triangles / all / 1e3, one / all);
    printf("  10%% slivers, 1 thread %5.1f ms  (%.2fx the clean grid)\n", sliver_one, sliver_one / one);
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
