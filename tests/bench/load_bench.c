/* Load-time benchmark of bv_scene_create (driven by load_bench.sh, which also runs the tinygltf
 * baseline): the median over RUNS loads of the wall time around bv_scene_create and of the
 * phases its load report gives. One unmeasured load comes first: it warms the file cache and
 * OpenImageIO's one-time plugin set-up, which no later load pays.
 *
 * usage: load_bench FILE [RUNS]      prints one line of medians, in milliseconds:
 *          total=.. parse=.. decode=.. convert=.. draco=.. threads=.. triangles=.. images=..
 *          (convert includes draco)
 *        load_bench --generate DIR   writes DIR/skip_with.gltf (a triangle beside a large unused
 *          mesh and large unused images), DIR/skip_without.gltf (the triangle alone) and
 *          DIR/skipglb_with.glb (skip_with as a GLB) */
#include "bench_util.h"
#include "bumpview.h"
#include "unused_scene.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define DEFAULT_RUNS 9

static double median(double *values, int count)
{
    qsort(values, (size_t)count, sizeof *values, compare_doubles);
    return count % 2 ? values[count / 2] : 0.5 * (values[count / 2 - 1] + values[count / 2]);
}

typedef struct samples {
    double *total, *parse, *decode, *convert, *draco;
} samples;

/* One load: the wall time around bv_scene_create and its report; false on a load error. */
static bool load_once(const char *path, double *total, bv_scene_info *info)
{
    bv_scene *scene = NULL;
    double started = now_ms();
    bv_result result = bv_scene_create(&(bv_scene_desc){.path = path}, &scene);
    *total = now_ms() - started;
    if (result != BV_SUCCESS) {
        fprintf(stderr, "load_bench: %s\n", bv_last_error());
        return false;
    }
    bv_scene_get_info(scene, info);
    bv_scene_destroy(scene); /* outside the clock, as the baseline's model is */
    return true;
}

static int bench(const char *path, int runs)
{
    samples s = {calloc((size_t)runs, sizeof(double)), calloc((size_t)runs, sizeof(double)),
                 calloc((size_t)runs, sizeof(double)), calloc((size_t)runs, sizeof(double)),
                 calloc((size_t)runs, sizeof(double))};
    bv_scene_info info = {0};
    double warm_up;
    bool ok = s.total && s.parse && s.decode && s.convert && s.draco &&
              load_once(path, &warm_up, &info);
    for (int run = 0; ok && run < runs; run++) {
        ok = load_once(path, &s.total[run], &info);
        s.parse[run] = info.load.parse_ms;
        s.decode[run] = info.load.image_decode_ms;
        s.convert[run] = info.load.convert_ms;
        s.draco[run] = info.load.draco_ms;
    }
    if (ok) {
        printf("total=%.3f parse=%.3f decode=%.3f convert=%.3f draco=%.3f threads=%d triangles=%u "
               "images=%u\n",
               median(s.total, runs), median(s.parse, runs), median(s.decode, runs),
               median(s.convert, runs), median(s.draco, runs), info.load.image_threads,
               info.triangle_count, info.load.images.loaded);
    }
    free(s.total), free(s.parse), free(s.decode), free(s.convert), free(s.draco);
    return ok ? 0 : 1;
}

static int generate(const char *directory)
{
    bvt_unused_scene with, without, glb;
    if (!bvt_write_unused_scene(directory, "skip_with", true, &with) ||
        !bvt_write_unused_scene(directory, "skip_without", false, &without) ||
        !bvt_write_unused_scene_glb(directory, "skipglb_with", &glb)) {
        return 1;
    }
    printf("%s\n%s\n%s\n", with.gltf_path, without.gltf_path, glb.gltf_path);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 3 && strcmp(argv[1], "--generate") == 0) {
        return generate(argv[2]);
    }
    if (argc < 2 || argc > 3 || argv[1][0] == '-') {
        fprintf(stderr, "usage: load_bench FILE [RUNS]\n       load_bench --generate DIR\n");
        return 2;
    }
    int runs = argc == 3 ? atoi(argv[2]) : DEFAULT_RUNS;
    if (runs < 1) {
        fprintf(stderr, "load_bench: RUNS must be at least 1\n");
        return 2;
    }
    return bench(argv[1], runs);
}
